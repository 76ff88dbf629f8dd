// OpenImageIO, loaded on first use. Debian 12's OpenImageIO brings 260 shared libraries with it
// (OpenCV, GDAL, FFmpeg, OpenVDB, ...): a process that links it spends about half a second and
// 130 MB before main(). Most runs of `specula` read or write no image before they end (`--help`,
// `info`, every refused option, the viewer until a screenshot), so OpenImageIO lives in a module
// of its own, libspecula_image_oiio.so (core/image/oiio/), which imageLibrary() opens with dlopen
// the first time an image is read, written, drawn into or colour-mapped.
//
// This header is all the module and the image layer share: plain data, one reader interface and
// a table of functions. The module links no Specula library, so no Specula state (logging, the
// settings) exists twice. Both sides are built together, with the same compiler and standard
// library, so std::string and std::unique_ptr cross the boundary; kVersion guards against a
// module left from another build.
#pragma once

#include <memory>
#include <string>

#include "core/base/result.h"

namespace specula::imagelib {

inline constexpr int kVersion = 1;

// The module's file name. It is looked for beside the running executable: in the build tree's
// lib/specula, or installed in <libdir>/specula (cmake/SpeculaImageModule.cmake).
inline constexpr const char* kModuleFile = "libspecula_image_oiio.so";
// Its one exported function: returns the table below.
inline constexpr const char* kEntryPoint = "specula_image_library";

struct Header {
  int width = 0, height = 0, depth = 1;
  int channels = 0;
  bool floating = false;  // stored as floating point (linear), otherwise integers (sRGB)
};

// An open image file.
class Reader {
 public:
  virtual ~Reader() = default;
  virtual const Header& header() const = 0;
  // Decodes every pixel as `channels` (at most header().channels) floats, or bytes, each.
  virtual bool readFloats(int channels, float* out) = 0;
  virtual bool readBytes(int channels, unsigned char* out) = 0;
  // The reader's own error message since the last call (taken, so it is not printed at close).
  // Destroying the reader takes what is left and closes the file.
  virtual std::string takeError() = 0;
};

// What a write did: where it stopped and why, in OpenImageIO's words or, where it gave none,
// the system's (strerror(errno) taken right after the failing call).
struct WriteResult {
  enum class Stage { Written, Create, Open, Write } stage = Stage::Written;
  std::string message;
};

// An ink box in pixels, as OpenImageIO's text_size gives it; empty when x1 <= x0 or y1 <= y0.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct Library {
  int version = kVersion;
  // Opens `path` for reading; nullptr when it cannot (then takeError() says why).
  std::unique_ptr<Reader> (*open)(const std::string& path);
  // Writes w x h RGBA pixels to `path`, whose extension picks the format: `bytes` (8-bit) to a
  // PNG, `floats` (stored as half) otherwise; the other pointer is null. `colorSpace` goes to
  // the file's metadata ("sRGB", "linear").
  WriteResult (*write)(const std::string& path, int w, int h, const unsigned char* bytes,
                       const float* floats, const char* colorSpace);
  // OpenImageIO's global error message since the last call (taken).
  std::string (*takeError)();
  // The ink box of `text` (printable ASCII) drawn with the TrueType font `font` at `pixelSize`,
  // its pen at (0, 0) on the baseline.
  Box (*textSize)(const std::string& text, int pixelSize, const std::string& font);
  // Draws `text`'s coverage (0..1) into the w x h single-channel `coverage`, its pen at (x, y).
  bool (*renderText)(float* coverage, int w, int h, int x, int y, const std::string& text,
                     int pixelSize, const std::string& font);
  // Maps the w x h values (0..1) through OpenImageIO's colour map `map` ("inferno") to display
  // RGB triples in `rgb`; "" or the error.
  std::string (*colorMap)(const float* values, int w, int h, const char* map, float* rgb);
};

}  // namespace specula::imagelib

namespace specula {

// The module's table, opened on the first call (any thread; later calls return the same). The
// error names the module and where it was looked for, or what dlopen said.
Result<const imagelib::Library*> imageLibrary();

}  // namespace specula
