// Viewer screenshots (see view_screenshot.h).
#include "app/view_screenshot.h"

#include <ctime>
#include <filesystem>
#include <system_error>

#include "app/cli_common.h"
#include "core/image/image_io.h"

namespace specula::app {
namespace {

namespace fs = std::filesystem;

bool anyExists(const std::string& base) {
  std::error_code ec;
  for (const char* ext : {".png", ".exr", ".json"})
    if (fs::exists(base + ext, ec)) return true;
  return false;
}

}  // namespace

std::string uniqueScreenshotBase(const std::string& dir, std::chrono::system_clock::time_point now) {
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm local{};
  localtime_r(&t, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "specula-%Y%m%d-%H%M%S", &local);
  const std::string base = outDirFile(dir, stamp).string();
  std::string candidate = base;
  for (int n = 1; anyExists(candidate); ++n) candidate = base + "-" + std::to_string(n);
  return candidate;
}

Result<ScreenshotFiles> saveScreenshot(const std::string& base, const Image& image,
                                       const SettingsFile& settings, bool png, bool exr) {
  // Check every target first, so that a clash leaves no half-written screenshot behind.
  std::error_code ec;
  for (const auto& [wanted, ext] : {std::pair{png, ".png"}, std::pair{exr, ".exr"}, std::pair{true, ".json"}}) {
    if (wanted && fs::exists(base + ext, ec))
      return makeError(base + ext + ": file exists; screenshots never overwrite");
  }
  // No file for pixels it cannot hold (Inf or NaN; an EXR's half floats above 65504), as render.
  for (const auto& [wanted, ext] : {std::pair{png, ".png"}, std::pair{exr, ".exr"}}) {
    if (!wanted) continue;
    if (Status finite = checkFinitePixels(image, base + ext); !finite) return finite.error();
  }
  ScreenshotFiles files;
  WriteOptions options;
  options.overwrite = false;
  for (const auto& [wanted, ext] : {std::pair{png, ".png"}, std::pair{exr, ".exr"}}) {
    if (!wanted) continue;
    const std::string path = base + ext;
    if (Status written = writeImage(path, image, options); !written) return written.error();
    files.written.push_back(path);
  }
  const std::string json = base + ".json";
  if (Status written = writeSettingsFile(json, settings, false); !written) return written.error();
  files.written.push_back(json);
  return files;
}

Result<ScreenshotFiles> saveScreenshotAs(const std::string& imagePath, const Image& image,
                                         const SettingsFile& settings) {
  const fs::path path(imagePath);
  const std::string ext = path.extension().string();
  if (ext != ".png" && ext != ".exr")
    return makeError(imagePath + ": screenshots are .png or .exr files");
  std::string base = imagePath.substr(0, imagePath.size() - ext.size());
  return saveScreenshot(base, image, settings, ext == ".png", ext == ".exr");
}

}  // namespace specula::app
