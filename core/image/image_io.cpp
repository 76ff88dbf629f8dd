// Image files through OpenImageIO, loaded on first use (see image_io.h, image_library.h).
#include "core/image/image_io.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

#include "core/base/file_check.h"
#include "core/base/log.h"
#include "core/base/message_text.h"
#include "core/image/image_library.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// OpenImageIO's errors, one a line, as one line: "first; second".
std::string oneLine(std::string message) {
  while (!message.empty() && message.back() == '\n') message.pop_back();
  for (std::size_t at; (at = message.find('\n')) != std::string::npos;)
    message.replace(at, 1, "; ");
  return message;
}

std::string orElse(std::string message, const std::string& fallback) {
  message = oneLine(std::move(message));
  return message.empty() ? fallback : message;
}

// libpng, inside OpenImageIO's PNG reader, prints "libpng error: ..." and "libpng warning: ..."
// straight to stderr, past OpenImageIO's error mechanism, which would put a second line beside
// the one-line error. While one of these lives, descriptor 2 goes to a temporary file; finish()
// puts it back and returns libpng's lines, and writes any other line (another thread's) to
// stderr after all. One at a time: descriptor 2 is the process's.
class LibpngCapture {
 public:
  LibpngCapture() : mLock(gMutex) {
    std::fflush(stderr);
    mFile = std::tmpfile();
    if (mFile == nullptr) return;
    mSaved = ::dup(2);
    if (mSaved < 0 || ::dup2(::fileno(mFile), 2) < 0) restore();
  }
  ~LibpngCapture() { finish(); }
  LibpngCapture(const LibpngCapture&) = delete;
  LibpngCapture& operator=(const LibpngCapture&) = delete;

  // libpng's lines without their "libpng error: " prefixes, joined by "; ".
  std::string finish() {
    if (mFile == nullptr) return "";
    std::fflush(stderr);
    restore();
    std::string captured, libpng, other;
    std::rewind(mFile);
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, mFile)) > 0;)
      captured.append(buffer, n);
    std::fclose(mFile);
    mFile = nullptr;
    std::size_t start = 0;
    while (start < captured.size()) {
      const std::size_t end = std::min(captured.find('\n', start), captured.size());
      std::string line = captured.substr(start, end - start);
      start = end + 1;
      if (line.rfind("libpng ", 0) != 0) {
        other += line + "\n";
        continue;
      }
      const std::size_t colon = line.find(": ");
      libpng += (libpng.empty() ? "" : "; ") +
                (colon == std::string::npos ? line : line.substr(colon + 2));
    }
    if (!other.empty()) std::fputs(other.c_str(), stderr);
    return libpng;
  }

 private:
  void restore() {
    if (mSaved >= 0) {
      ::dup2(mSaved, 2);
      ::close(mSaved);
    }
    mSaved = -1;
  }

  static inline std::mutex gMutex;
  std::lock_guard<std::mutex> mLock;
  std::FILE* mFile = nullptr;
  int mSaved = -1;
};

// True when `path` opens as a w x h image and every pixel decodes.
bool readsBack(const imagelib::Library& library, const std::string& path, int w, int h) {
  LibpngCapture capture;  // a truncated file makes libpng talk; the caller words the error
  auto in = library.open(path);
  bool ok = in && in->header().width == w && in->header().height == h;
  if (ok) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    ok = in->readBytes(4, pixels.data());
  }
  in.reset();  // takes the reader's own message, if any, and closes it
  if (!ok) (void)library.takeError();  // the caller words its own message
  return ok;
}

}  // namespace

bool isWritableImagePath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".png" || ext == ".exr";
}

Status writeImage(const std::string& path, const Image& image, const WriteOptions& options) {
  std::error_code ec;
  if (isWritableImagePath(path) && fs::exists(path, ec) && !options.overwrite)
    return makeError(path + ": file exists; use --force to overwrite it");
  auto file = writeImageTemporary(path, image);
  if (!file) return file.error();
  return file->publish(options.overwrite);
}

Result<PendingFile> writeImageTemporary(const std::string& path, const Image& image) {
  if (!isWritableImagePath(path))
    return makeError(path + ": unsupported output format (use .png or .exr)");
  if (image.empty()) return makeError(path + ": image is empty");
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(path + ": is a directory");
  // A device, FIFO or socket (say /dev/full, or a link to it) would be replaced by the rename
  // that publishes, and for root that deletes the device node: refuse it.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    return makeError(path + ": not a regular file; refusing to replace it");

  Result<const imagelib::Library*> library = imageLibrary();
  if (!library) return makeError(path + ": " + library.error().message);
  const bool png = lowerExtension(path) == ".png";
  const int w = image.width(), h = image.height();
  const std::size_t count = image.pixelCount() * 4;

  // The temporary name keeps the extension so OpenImageIO picks the right writer.
  PendingFile file(fs::path(path), /*keepExtension=*/true);
  const std::string temp = file.temporary().string();

  std::vector<std::uint8_t> bytes;
  if (png) {
    bytes.resize(count);
    const float* src = &image.data()->x;
    for (std::size_t i = 0; i < count; ++i) {
      const float v = (i % 4 == 3) ? std::clamp(src[i], 0.0f, 1.0f) : linearToSrgb(src[i]);
      bytes[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
  }
  using Stage = imagelib::WriteResult::Stage;
  const imagelib::WriteResult written =
      (*library)->write(temp, w, h, png ? bytes.data() : nullptr, png ? nullptr : &image.data()->x,
                        png ? "sRGB" : "linear");
  switch (written.stage) {
    case Stage::Written: break;
    case Stage::Create:
      return makeError(path + ": cannot create writer: " + orElse(written.message, "unknown format"));
    case Stage::Open: return makeError(path + ": cannot write: " + oneLine(written.message));
    case Stage::Write: return makeError(path + ": write failed: " + oneLine(written.message));
  }
  // OpenImageIO's PNG writer reports success when the disk fills up under it (measured: a
  // truncated file and true from write_image and close), so the temporary file must read back
  // whole before it may replace anything.
  if (!readsBack(**library, temp, w, h))
    return makeError(path + ": write failed: the written file does not read back (disk full?)");
  return file;
}

namespace {

Result<Image> readImageUncaptured(const imagelib::Library& library, const std::string& path) {
  const std::string shown = printableForMessage(path);
  auto in = library.open(path);
  if (!in)
    return makeError(shown + ": cannot read image: " + orElse(library.takeError(), "unknown format"));
  const imagelib::Header& spec = in->header();
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width <= 0 || spec.height <= 0 || spec.channels <= 0)
    return makeError(shown + ": unsupported image size " + size + " with " +
                     std::to_string(spec.channels) + " channels");
  // Before any pixel memory: a 109-byte PNG header may claim 30000x30000 (18 GB decoded).
  if (spec.width > kMaxReadImageSize || spec.height > kMaxReadImageSize)
    return makeError(shown + ": image is " + size + "; at most " +
                     std::to_string(kMaxReadImageSize) + "x" + std::to_string(kMaxReadImageSize) +
                     " pixels are read");
  if (spec.depth > 1)
    return makeError(shown + ": a volume image (depth " + std::to_string(spec.depth) +
                     "), not a 2D image");
  const int channels = std::min(spec.channels, 4);
  const bool linear = spec.floating;
  std::vector<float> pixels;
  Image image;
  bool decoded = false;
  try {
    pixels.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                  static_cast<std::size_t>(channels));
    image = Image(spec.width, spec.height);
    decoded = in->readFloats(channels, pixels.data());
  } catch (const std::bad_alloc&) {
    return makeError(shown + ": out of memory reading a " + size + " image");
  }
  if (!decoded) {
    std::string reason = oneLine(in->takeError());  // the reader's own error, not the global one
    return makeError(shown + ": cannot decode image: " +
                     (reason.empty() ? orElse(library.takeError(), "read failed") : reason));
  }
  in.reset();  // closes the file

  for (std::size_t i = 0; i < image.pixelCount(); ++i) {
    const float* p = &pixels[i * static_cast<std::size_t>(channels)];
    glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
    if (channels >= 3) v = glm::vec4(p[0], p[1], p[2], channels >= 4 ? p[3] : 1.0f);
    else v = glm::vec4(p[0], p[0], p[0], channels == 2 ? p[1] : 1.0f);
    if (!linear) {
      v.r = srgbToLinear(v.r);
      v.g = srgbToLinear(v.g);
      v.b = srgbToLinear(v.b);
    }
    image.data()[i] = v;
  }
  return image;
}

}  // namespace

Result<Image> readImage(const std::string& path) {
  if (Status file = checkInputFile(path); !file) return file.error();
  Result<const imagelib::Library*> library = imageLibrary();
  if (!library) return makeError(printableForMessage(path) + ": " + library.error().message);
  LibpngCapture capture;
  Result<Image> image = readImageUncaptured(**library, path);
  const std::string libpng = capture.finish();
  if (libpng.empty()) return image;
  if (image) {
    logDebug(path + ": libpng: " + libpng);  // warnings on an image that read
    return image;
  }
  // The reason OpenImageIO gives is often vaguer ("read failed") than libpng's own.
  std::string message = image.error().message;
  if (message.find(libpng) == std::string::npos)
    message += " (libpng: " + printableForMessage(libpng) + ")";
  return makeError(message);
}

}  // namespace specula
