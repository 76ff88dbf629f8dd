// Options shared by the sub-commands (scene path, size, camera choice) and the helpers that turn
// them into a loaded Scene and a View. Part of the app: may use CLI11, never GL directly.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/base/result.h"
#include "core/scene/scene.h"

namespace specula::app {

// Exit codes of every sub-command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the work failed: no GL context, a write failed
inline constexpr int kExitBadInput = 2;  // the input was wrong: bad scene, bad option value

struct ViewOptions {
  std::string scene;          // "" = the default scene
  std::string size = "512x512";
  int camera = -1;            // glTF camera index; -1 = the first camera, or framing
  std::string lookAt;         // "ex,ey,ez,tx,ty,tz"
  float time = 0.0f;
  std::string background;     // "r,g,b" linear, overrides the scene's
};

// Adds SCENE, --size, --camera, --look-at, --time and --background to a sub-command.
void addViewOptions(CLI::App& command, ViewOptions& options);

// The default scene that ships in assets/scenes (SPECULA_ASSETS overrides the folder).
std::string defaultScenePath();

struct Size {
  int width = 0;
  int height = 0;
};
Result<Size> parseSize(const std::string& text);
// Comma-separated floats; exactly `count` of them, all finite.
Result<std::vector<float>> parseFloats(const std::string& text, std::size_t count,
                                       const std::string& option);

// Writes `text` through a temporary file beside `path` and a rename, like the images, so that
// a failed write never damages a file the user already had. An existing file is an error
// ("... exists; use --force to overwrite it") unless `overwrite`.
Status writeTextFile(const std::string& path, const std::string& text, bool overwrite);

// Loads the scene named in the options (or the default), applies --time and --background.
Result<Scene> loadSceneFor(const ViewOptions& options);
// The view the options ask for: --look-at, else --camera N, else the first glTF camera, else a
// camera that frames the scene's bounds.
Result<View> viewFor(const Scene& scene, const ViewOptions& options, const Size& size);

}  // namespace specula::app
