// Image files through OpenImageIO (see image_io.h). The only OpenImageIO user besides metrics.
#include "core/image/image_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string oiioError(const std::string& fallback) {
  std::string message = OIIO::geterror();
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message.empty() ? fallback : message;
}

// True when `path` opens as a w x h image and every pixel decodes.
bool readsBack(const std::string& path, int w, int h) {
  auto in = OIIO::ImageInput::open(path);
  bool ok = in && in->spec().width == w && in->spec().height == h;
  if (ok) {
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    ok = in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, pixels.data());
  }
  // Take (and drop) the reader's own message before it is destroyed: an ImageInput destroyed
  // with an unretrieved error prints it and leaks it (OpenImageIO 2.4, seen under LSan).
  if (in && !ok) (void)in->geterror();
  if (in) in->close();
  if (!ok) (void)OIIO::geterror();  // the caller words its own message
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

  const bool png = lowerExtension(path) == ".png";
  const int w = image.width(), h = image.height();
  const std::size_t count = image.pixelCount() * 4;

  // The temporary name keeps the extension so OpenImageIO picks the right writer.
  PendingFile file(fs::path(path), /*keepExtension=*/true);
  const std::string temp = file.temporary().string();

  auto out = OIIO::ImageOutput::create(temp);
  if (!out) return makeError(path + ": cannot create writer: " + oiioError("unknown format"));
  OIIO::ImageSpec spec(w, h, 4, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  spec.attribute("oiio:ColorSpace", png ? "sRGB" : "linear");
  if (!out->open(temp, spec)) {
    return makeError(path + ": cannot write: " + oiioError(std::strerror(errno)));
  }

  bool written = false;
  if (png) {
    std::vector<std::uint8_t> bytes(count);
    const float* src = &image.data()->x;
    for (std::size_t i = 0; i < count; ++i) {
      const float v = (i % 4 == 3) ? std::clamp(src[i], 0.0f, 1.0f) : linearToSrgb(src[i]);
      bytes[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
    written = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    written = out->write_image(OIIO::TypeDesc::FLOAT, image.data());
  }
  const bool closed = out->close();
  out.reset();
  if (!written || !closed)
    return makeError(path + ": write failed: " + oiioError(std::strerror(errno)));
  // OpenImageIO's PNG writer reports success when the disk fills up under it (measured: a
  // truncated file and true from write_image and close), so the temporary file must read back
  // whole before it may replace anything.
  if (!readsBack(temp, w, h))
    return makeError(path + ": write failed: the written file does not read back (disk full?)");
  return file;
}

Result<Image> readImage(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return makeError(path + ": no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) return makeError(path + ": cannot read image: " + oiioError("unknown format"));
  const OIIO::ImageSpec& spec = in->spec();
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    return makeError(path + ": unsupported image size " + size + " with " +
                     std::to_string(spec.nchannels) + " channels");
  // Before any pixel memory: a 109-byte PNG header may claim 30000x30000 (18 GB decoded).
  if (spec.width > kMaxReadImageSize || spec.height > kMaxReadImageSize)
    return makeError(path + ": image is " + size + "; at most " +
                     std::to_string(kMaxReadImageSize) + "x" + std::to_string(kMaxReadImageSize) +
                     " pixels are read");
  if (spec.depth > 1)
    return makeError(path + ": a volume image (depth " + std::to_string(spec.depth) +
                     "), not a 2D image");
  const int channels = std::min(spec.nchannels, 4);
  const bool linear = spec.format.is_floating_point();
  std::vector<float> pixels;
  Image image;
  bool decoded = false;
  try {
    pixels.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                  static_cast<std::size_t>(channels));
    image = Image(spec.width, spec.height);
    decoded = in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data());
  } catch (const std::bad_alloc&) {
    return makeError(path + ": out of memory reading a " + size + " image");
  }
  if (!decoded) return makeError(path + ": cannot decode image: " + oiioError("read failed"));
  in->close();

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

}  // namespace specula
