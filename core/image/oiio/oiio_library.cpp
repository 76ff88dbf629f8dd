// libspecula_image_oiio.so: OpenImageIO behind the table of core/image/image_library.h. The only
// file that includes OpenImageIO; it links no Specula library. What the calls mean, and the
// messages Specula builds from them, are the image layer's (image_io.cpp, text.cpp, metrics.cpp).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>

#include "core/image/image_library.h"

namespace specula::imagelib {
namespace {

class OiioReader final : public Reader {
 public:
  explicit OiioReader(std::unique_ptr<OIIO::ImageInput> in) : mIn(std::move(in)) {
    const OIIO::ImageSpec& spec = mIn->spec();
    mHeader = {spec.width, spec.height, spec.depth, spec.nchannels,
               spec.format.is_floating_point()};
  }
  // An ImageInput destroyed with an unretrieved error prints it and leaks it (OpenImageIO 2.4,
  // seen under LeakSanitizer): take it first.
  ~OiioReader() override {
    (void)mIn->geterror();
    mIn->close();
  }

  const Header& header() const override { return mHeader; }
  bool readFloats(int channels, float* out) override {
    return mIn->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, out);
  }
  bool readBytes(int channels, unsigned char* out) override {
    return mIn->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, out);
  }
  std::string takeError() override { return mIn->geterror(); }

 private:
  std::unique_ptr<OIIO::ImageInput> mIn;
  Header mHeader;
};

std::unique_ptr<Reader> open(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return nullptr;
  return std::make_unique<OiioReader>(std::move(in));
}

std::string takeError() { return OIIO::geterror(); }

// OpenImageIO's message, or where it has none, the system's for the call that just failed.
std::string why(const std::string& message, int error) {
  return message.empty() ? std::string(std::strerror(error)) : message;
}

WriteResult write(const std::string& path, int w, int h, const unsigned char* bytes,
                  const float* floats, const char* colorSpace) {
  using Stage = WriteResult::Stage;
  auto out = OIIO::ImageOutput::create(path);
  if (!out) return {Stage::Create, OIIO::geterror()};
  OIIO::ImageSpec spec(w, h, 4, bytes ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  spec.attribute("oiio:ColorSpace", colorSpace);
  if (!out->open(path, spec)) {
    const int error = errno;
    return {Stage::Open, why(OIIO::geterror(), error)};
  }
  const bool written = bytes ? out->write_image(OIIO::TypeDesc::UINT8, bytes)
                             : out->write_image(OIIO::TypeDesc::FLOAT, floats);
  const bool closed = out->close();
  const int error = errno;
  out.reset();
  if (!written || !closed) return {Stage::Write, why(OIIO::geterror(), error)};
  return {};
}

Box textSize(const std::string& text, int pixelSize, const std::string& font) {
  const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(text, pixelSize, font);
  if (!roi.defined()) return {};
  return {roi.xbegin, roi.ybegin, roi.xend, roi.yend};
}

bool renderText(float* coverage, int w, int h, int x, int y, const std::string& text,
                int pixelSize, const std::string& font) {
  OIIO::ImageBuf buffer(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT), coverage);
  OIIO::ImageBufAlgo::zero(buffer);
  const float one = 1.0f;
  return OIIO::ImageBufAlgo::render_text(buffer, x, y, text, pixelSize, font,
                                         OIIO::cspan<float>(&one, 1));
}

std::string colorMap(const float* values, int w, int h, const char* map, float* rgb) {
  const OIIO::ImageBuf in(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT),
                          const_cast<float*>(values));  // wrapped, only read
  OIIO::ImageBuf out(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT), rgb);
  if (!OIIO::ImageBufAlgo::color_map(out, in, 0, map)) {
    std::string message = out.geterror();
    return message.empty() ? "colour map failed" : message;
  }
  return "";
}

const Library kLibrary{kVersion, open, write, takeError, textSize, renderText, colorMap};

}  // namespace
}  // namespace specula::imagelib

extern "C" __attribute__((visibility("default"))) const specula::imagelib::Library*
specula_image_library() {
  return &specula::imagelib::kLibrary;
}
