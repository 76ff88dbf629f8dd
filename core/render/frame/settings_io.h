// Settings files: RenderSettings plus the camera, the scene path and the animation time as JSON,
// read and written, so that a viewer screenshot's settings reproduce the same image with
// `specula render --settings FILE`. The fields of RenderSettings are listed once, in a table
// (settingFields()) that the viewer's tuning panel and script also use. No GL; nlohmann_json
// stays inside settings_io.cpp.
//
// A file, every member optional:
//   { "format": "specula-settings", "version": 1,
//     "scene": "/abs/path/scene.gltf", "time": 0.0,
//     "settings": { "width": 512, "height": 512, "method": "reflection-tracing",
//                   "maxDepth": "scene", "mapSize": 0, "culling": true, "maxReflections": 4096,
//                   "curved": "view-independent", "envSize": 256 },
//     "camera": { "eye": [x, y, z], "viewMatrix": [16 numbers, column-major],
//                 "perspective": true, "yfov": 0.8, "ymag": 1, "znear": 0.05, "zfar": 0,
//                 "name": "..." } }
// The camera is placed by "viewMatrix" (world -> view; "eye" is then optional and derived when
// missing) or by "eye" + "target" (+ "up", default +Y). Unknown keys are errors naming the key;
// so are numbers outside their ranges (the table's, and kTimeRange and the others below).
// "maxDepth" is a number or "scene" (the scene's depth; files of earlier versions wrote -1 for
// it, still read).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/render/frame/render_settings.h"
#include "core/scene/scene.h"

namespace specula {

// ---- The table of RenderSettings fields ----------------------------------------------------
// The one source of every render setting's name, range and spelling. To add a RenderSettings
// field: add one row to kFields in settings_io.cpp. The JSON key, the viewer's widget and
// script name, the `--sweep` key, the CLI option of every command that takes render settings
// (app/cli_common.h, addRenderSettingOptions: name, help, validator, the default shown from
// RenderSettings{}) and the range check all come from that row.

enum class SettingKind { Int, Float, Bool, Enum };

struct SettingField {
  const char* key;    // JSON key in "settings", e.g. "maxDepth"
  const char* name;   // short name of the viewer script and the CLI option, e.g. "depth"
  const char* label;  // the viewer's widget label, e.g. "Max depth"
  const char* help;   // one line for tooltips and --help
  SettingKind kind = SettingKind::Int;
  double min = 0.0;   // Int, Float: the accepted range (inclusive)
  double max = 0.0;
  // Int, Float: the viewer slider's drag span ends here where the accepted range is too wide to
  // drag (typing still reaches max); 0: max. `sliderStep`: its dragged values are multiples of
  // this (0: integers step by one, floats are continuous). Together they keep an integer
  // slider at a few pixels per value.
  double sliderMax = 0.0;
  double sliderStep = 0.0;
  // Int: one value outside [min, max] that stands for something and is spelled by name
  // (maxDepth's RenderSettings::kSceneDepth is "scene"). Text and files use the name; files
  // also read the number, which earlier versions wrote.
  const char* specialName = nullptr;
  int specialValue = 0;
  int RenderSettings::*intMember = nullptr;      // Int
  float RenderSettings::*floatMember = nullptr;  // Float
  bool RenderSettings::*boolMember = nullptr;    // Bool
  // Enum: the values are 0..choices.size()-1 in the order of `choices` (their file spelling).
  std::vector<std::string_view> choices = {};
  // Enum: other accepted spellings (earlier names) and the index each stands for.
  std::vector<std::pair<std::string_view, int>> aliases = {};
  int (*getIndex)(const RenderSettings&) = nullptr;
  void (*setIndex)(RenderSettings&, int) = nullptr;
  // Whether the view-independent environment maps hold something else once the field changes
  // (their faces' trees, LOD, lookups): SceneRenderer regenerates them when any such field
  // changed (envMapSettingsHash). True unless the faces never read it, so that a new field
  // regenerates the maps until shown otherwise (tests/render/curved/env_map_settings_gl_test.cpp
  // checks every field both ways).
  bool envMaps = true;
};

// Every RenderSettings field, in the order files list them.
std::span<const SettingField> settingFields();
// The field whose key or name is `keyOrName`, or null.
const SettingField* findSettingField(std::string_view keyOrName);
// Width and height: set together by size (--size WxH, `--sweep size=`), not one at a time.
bool isSizeField(const SettingField& field);
// A hash of the fields marked envMaps: equal for two settings whose view-independent
// environment maps hold the same (CubeSettings::settingsHash).
std::uint64_t envMapSettingsHash(const RenderSettings& settings);

// The words setSettingFromText accepts for a field besides numbers: an Enum's choices and then
// its aliases, a Bool's "true", "false", "on", "off", "1", "0", an Int's specialName.
std::vector<std::string_view> settingWords(const SettingField& field);

// The field's value as text: integers (or the specialName), "%g" floats, "true"/"false", the
// enum's spelling.
std::string settingText(const SettingField& field, const RenderSettings& settings);
// Sets a field from text (the forms above; booleans also "on"/"off", "1"/"0"). Fails with
// "<name>: expected ..., got '<text>'" when out of range or malformed (a specialValue given as
// a number, e.g. depth -1, is out of range: only its name is accepted).
Status setSettingFromText(const SettingField& field, RenderSettings& settings, std::string_view text);

// ---- The ranges of the values beside RenderSettings --------------------------------------
// The animation time, the camera's numbers and the background colour, which settings files and
// CLI options (--time, --look-at, --background) and the viewer script's `set time` all give:
// each range is written here once and every source checks it with checkRange, so that a value
// refused on the command line is refused in a file too. Inclusive bounds.

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

// Seconds. Beyond it a float's step exceeds half a 60 Hz frame.
inline constexpr ValueRange kTimeRange{-1e5, 1e5};
// World-space coordinates (eye, target, up, view matrix entries) and lens sizes (ymag, xmag,
// znear, zfar). The camera's maths squares differences of coordinates: 3 * (2e18)^2 stays well
// inside a float.
inline constexpr ValueRange kCoordinateRange{-1e18, 1e18};
inline constexpr ValueRange kLensSizeRange{1e-18, 1e18};  // > 0
// A perspective camera's vertical field of view, radians: tan(yfov / 2) finite and above 0 as
// a float (the glTF loader clamps its cameras to the same 3.1).
inline constexpr ValueRange kYfovRange{1e-6, 3.1};
// Colours that are radiances (--background): what the half-float render targets hold.
inline constexpr ValueRange kRadianceRange{0.0, kMaxRadiance};

// "NAME: VALUE is out of range [MIN, MAX]" when `value` (NaN and Inf included) is outside
// `range`; `name` says where it came from ("--time", "shot.json: time").
Status checkRange(const ValueRange& range, double value, const std::string& name);

// ---- Files ---------------------------------------------------------------------------------

struct SettingsFile {
  RenderSettings settings;          // fields missing from a file keep the values given to read
  std::optional<std::string> scene; // path as stored (written absolute by the viewer)
  std::optional<float> time;        // animation time in seconds
  std::optional<View> view;         // the camera: placement and lens
  // The viewer's panels by title and whether each is collapsed ("panels": {"Graphs":
  // {"collapsed": true}}): the viewer writes and restores them; other commands ignore them.
  std::map<std::string, bool> panelsCollapsed;
};

// The JSON text of `file` (pretty-printed, a trailing newline). Floats are written so that they
// read back to the same bits.
std::string formatSettingsJson(const SettingsFile& file);

// Parses JSON text; `source` names it in errors ("shot.json: settings.maxDepth: expected
// "scene" or an integer from 0 to 64, got 99"). Fields missing from the text keep `defaults`'
// values. Errors: malformed JSON, unknown keys, wrong types, values out of range, a camera with no
// placement or with both "viewMatrix" and "target", a singular view matrix.
Result<SettingsFile> parseSettingsJson(std::string_view text, const std::string& source,
                                       const RenderSettings& defaults = {});

// Reads a file. A relative "scene" path is resolved against the file's folder.
Result<SettingsFile> readSettingsFile(const std::string& path, const RenderSettings& defaults = {});

// Writes atomically (a temporary file beside it, then a rename). An existing file is an error
// unless `overwrite`.
Status writeSettingsFile(const std::string& path, const SettingsFile& file, bool overwrite = false);

}  // namespace specula
