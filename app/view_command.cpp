// `specula view`: the interactive viewer (a GLFW window with the debug overlay). The options
// are parsed here; the viewer itself is app/view_viewer.h.
#include <memory>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/view_viewer.h"
#include "core/render/frame/settings_io.h"

namespace specula::app {

Command addViewCommand(CLI::App& app) {
  auto options = std::make_shared<ViewerOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Open a window: orbit/fly cameras, live tuning of every render setting, reflection maps and "
      "tree, graphs, ray-traced reference, screenshots (F1 lists the keys)");
  cmd->add_option("scene", options->scene,
                  std::string("glTF scene (.gltf or .glb); default: the --settings file's, else ") +
                      kDefaultSceneHelp);
  cmd->add_option("--size", options->size,
                  "Window size WxH; default: the --settings file's, else 1280x720")
      ->check(sizeValidator());
  cmd->add_option("--settings", options->settingsPath,
                  "Start from a settings file (a screenshot's .json): settings, camera, scene, time");
  cmd->add_option("--script", options->scriptPath,
                  "Run the commands of FILE, one per frame (see README: set, wait, screenshot, quit, ...)");
  cmd->add_option("--out-dir", options->outDir, "Folder for screenshots; default: the current folder");
  cmd->add_option("--camera", options->camera, "Start at glTF camera N (0-based)")
      ->check(cameraIndexValidator());
  cmd->add_option("--time", options->time, "Animation time in seconds at the start")
      ->check(rangeValidator(kTimeRange));
  // The render settings to start with (over the --settings file's): the settings table's.
  addRenderSettingOptions(*cmd, options->settings);
  return [options, cmd] {
    ViewerOptions o = *options;
    o.timeGiven = cmd->count("--time") > 0;
    return runViewer(o);
  };
}

}  // namespace specula::app
