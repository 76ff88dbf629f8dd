// Options shared by the sub-commands (scene path, size, camera choice) and the helpers that turn
// them into a loaded Scene and a View. Part of the app: may use CLI11, never GL directly.
#pragma once

#include <deque>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/base/output_file.h"
#include "core/base/result.h"
#include "core/bench/value_text.h"
#include "core/image/image.h"
#include "core/render/frame/render_settings.h"
#include "core/scene/scene.h"

namespace specula {
struct SettingField;
struct ValueRange;
}

namespace specula::app {

// Exit codes of every sub-command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the work failed: no GL context, a write failed
inline constexpr int kExitBadInput = 2;  // the input was wrong: bad scene, bad option value

// Prints "specula: MESSAGE" on stderr and returns `code`, for `return fail(kExitBadInput, ...)`.
int fail(int code, const std::string& message);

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

// The default scene, default.gltf, is looked for in order (the first that exists wins):
//   $SPECULA_ASSETS/scenes when SPECULA_ASSETS is set (then the only place looked in);
//   <exe dir>/../share/specula/scenes, where `cmake --install` and the .deb put the scenes;
//   the source tree's assets/scenes, for a binary run from its build tree.
// Says so in --help ("default: " + kDefaultSceneHelp).
inline constexpr const char* kDefaultSceneHelp =
    "<bin>/../share/specula/scenes/default.gltf (installed), else the source tree's "
    "assets/scenes/default.gltf";
std::vector<std::string> defaultSceneCandidates();
// The first candidate that exists, else an error naming every path tried.
Result<std::string> findDefaultScene();
// findDefaultScene()'s path, or the first candidate when none exists (its folder holds the
// other committed scenes).
std::string defaultScenePath();

using Size = bench::ImageSize;
// --size's value: bench::parseSizeText (the one WxH parser), its error naming the option
// ("--size: expected WxH ...").
Result<Size> parseSize(const std::string& text);
// Comma-separated numbers; exactly `count` of them, each within `range` (settings_io.h, the
// ranges settings files obey too). Errors name `option`.
Result<std::vector<float>> parseFloats(const std::string& text, std::size_t count,
                                       const std::string& option, const ValueRange& range);

// An image output (--out, --mask, --diff), checked before any work (exit 2 when refused): a
// .png or .exr name, not a directory, FIFO or device, and not an existing file unless `force`
// (checkOutputFile). Error: "x.bmp: unsupported output format (use .png or .exr)".
Status checkImageOutput(const std::string& path, bool force);

// Writes `text` through a temporary file beside `path` and a rename, like the images, so that
// a failed write never damages a file the user already had. An existing file is an error
// ("... exists; use --force to overwrite it") unless `overwrite`, also one that another run
// published while this one worked (the move never replaces without `overwrite`).
Status writeTextFile(const std::string& path, const std::string& text, bool overwrite);

// The last guard of the commands that write a rendered image (render, reference): an image
// with Inf or NaN pixels, or for an EXR (half floats) magnitudes above kMaxRadiance, is refused
// rather than written. Error: "out.exr: 3 of 262144 pixels are Inf or NaN ...; not written".
Status checkFinitePixels(const Image& image, const std::string& path);

// Refuses two of a command's outputs that name one file, before any work: `outputs` pairs an
// option's name with its path ("" = not given). Paths are compared absolute and normalised
// (./x.png, dir/../x.png, a symlinked folder), and where both exist by device and inode (a
// symlink or hard link to the same file). Error: "--out and --mask are the same file: x.exr".
Status checkDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// Publishes a command's outputs as one set (core/base/output_file.h), replacing existing files
// only with `force`. Returns kExitOk; or, after a one-line error, kExitBadInput when a file
// that another run published meanwhile refused it (none of the set is then left), else
// kExitFailure. `nextName`: see OutputSet::publish.
int publishOutputs(OutputSet& outputs, bool force,
                   const std::function<bool(PendingFile&)>& nextName = {});

// A file in a command's output folder (--out-dir, --cache): `file` as given when the folder is
// "" (the current folder) or `file` is absolute, else folder/file.
std::filesystem::path outDirFile(const std::string& folder, const std::string& file);
// Creates the output folder `folder` and, when given, its sub-folder `sub` (with any parents).
// Error: "FOLDER: cannot create the folder: REASON".
Status createOutDir(const std::string& folder, const std::string& sub = "");

// Loads the scene named in the options (or the default), applies --time and --background.
Result<Scene> loadSceneFor(const ViewOptions& options);
// The view the options ask for: --look-at, else --camera N, else the first glTF camera, else a
// camera that frames the scene's bounds.
Result<View> viewFor(const Scene& scene, const ViewOptions& options, const Size& size);

// The render settings a sub-command takes on its command line, generated from the settings
// table (core/render/frame/settings_io.h), the one source of their names, ranges and spellings: per
// field (width and height excepted: --size) an option `--NAME VALUE` with the table's help, the
// default shown from the command's base settings, and a validator built from the table
// (CLI::Range from min to max, CLI::IsMember of the enum's or boolean's words, an Int's special
// name such as depth's `scene`): a bad value is a parse error naming the option (exit 2). A
// boolean that is on by default also gets `--no-NAME` (= `--NAME off`); --method also takes
// view-dependent and view-independent (reflection tracing with that curved method).
struct RenderSettingOptions {
  struct Entry {
    const SettingField* field = nullptr;
    std::string text;                 // bound to the option (the default text until parsed)
    CLI::Option* option = nullptr;
    CLI::Option* negation = nullptr;  // --no-NAME, booleans on by default
  };
  std::deque<Entry> entries;  // a deque: CLI11 keeps references to the texts

  // After parsing: sets the fields whose options were given on the command line; the others
  // keep the values `settings` has (the base, or a settings file's). Errors name the option.
  Status apply(RenderSettings& settings) const;
};

// Adds the render-setting options to `command`, every field of the table or those named in
// `only` ({"depth"}); `defaults` are the values shown as defaults (those the command starts from).
void addRenderSettingOptions(CLI::App& command, RenderSettingOptions& options,
                             const RenderSettings& defaults = {},
                             std::initializer_list<std::string_view> only = {});

// The validator of every --size: WxH with 1 <= W, H <= kMaxImageSize (parseSize's rule).
CLI::Validator sizeValidator();
// --camera: an integer 0 or more (-1, the "not given" value, is refused as text).
CLI::Validator cameraIndexValidator();
// `count` comma-separated numbers within `range` (parseFloats' rule; "" is refused):
// --look-at, --background. `shape` is the type shown in --help ("R,G,B").
CLI::Validator floatsValidator(std::size_t count, const std::string& shape,
                               const ValueRange& range);
// One number within `range` (checkRange's rule and message): --time.
CLI::Validator rangeValidator(const ValueRange& range);
// A finite number greater than 0 (no 0, NaN or Inf): --diff-scale.
CLI::Validator positiveNumberValidator();

}  // namespace specula::app
