// Test image output (see gl_test_images.h).
#include "tests/support/gl_test_images.h"

#include <filesystem>

#include "core/image/image_io.h"

namespace specula::test {

std::string writeTestImage(const Image& image, const std::string& fileName) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = SPECULA_TEST_OUTPUT_DIR;
  fs::create_directories(dir, ec);
  fs::path path = dir / fileName;
  if (path.extension() != ".exr") path += ".exr";
  WriteOptions options;
  options.overwrite = true;  // the last run's image of the same test
  if (Status written = writeImage(path.string(), image, options); !written)
    return "cannot write: " + written.error().message;
  return path.string();
}

}  // namespace specula::test
