// Viewer screenshots: a name that never overwrites (specula-YYYYMMDD-HHMMSS[-N]), the rendered
// image as PNG and/or EXR, and the settings, camera, scene and time beside it as JSON
// (core/render/frame/settings_io.h), so that `specula render --settings FILE.json` reproduces it.
// No window system, no GL.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/image/image.h"
#include "core/render/frame/settings_io.h"

namespace specula::app {

// "<dir>/specula-YYYYMMDD-HHMMSS" (local time of `now`), with "-1", "-2", ... appended when any
// of <base>.png, <base>.exr or <base>.json exists already.
std::string uniqueScreenshotBase(const std::string& dir, std::chrono::system_clock::time_point now);

struct ScreenshotFiles {
  std::vector<std::string> written;  // image files and the JSON, in order
};

// Writes `image` as <base>.png (when png) and <base>.exr (when exr), and <base>.json. Never
// overwrites: an existing file is an error and nothing after it is written.
Result<ScreenshotFiles> saveScreenshot(const std::string& base, const Image& image,
                                       const SettingsFile& settings, bool png, bool exr);

// A screenshot at an explicit path: the format follows its extension (.png or .exr), the JSON
// goes beside it with the extension replaced.
Result<ScreenshotFiles> saveScreenshotAs(const std::string& imagePath, const Image& image,
                                         const SettingsFile& settings);

}  // namespace specula::app
