// Shared sub-command options (see cli_common.h).
#include "app/cli_common.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <system_error>

#include "core/base/file_check.h"
#include "core/base/message_text.h"
#include "core/base/text_file.h"
#include "core/image/image_io.h"
#include "core/render/frame/settings_io.h"
#include "core/scene/gltf_loader.h"

namespace specula::app {

namespace fs = std::filesystem;

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "specula: %s\n", message.c_str());
  return code;
}

void addViewOptions(CLI::App& command, ViewOptions& options) {
  command.add_option("scene", options.scene,
                     std::string("glTF scene (.gltf or .glb); default: ") + kDefaultSceneHelp);
  command.add_option("--size", options.size, "Output size WxH in pixels")
      ->default_str("512x512")
      ->check(sizeValidator());
  command.add_option("--camera", options.camera, "Use glTF camera N (0-based)")
      ->check(cameraIndexValidator());
  command.add_option("--look-at", options.lookAt,
                     "Camera from EYE to TARGET: ex,ey,ez,tx,ty,tz (world space)")
      ->check(floatsValidator(6, "EX,EY,EZ,TX,TY,TZ", kCoordinateRange));
  command.add_option("--time", options.time, "Animation time in seconds")
      ->default_str("0")
      ->check(rangeValidator(kTimeRange));
  command.add_option("--background", options.background,
                     "Background colour R,G,B (linear radiance, each 0 to " +
                         std::to_string(static_cast<int>(kMaxRadiance)) +
                         ", the half-float maximum), overriding the scene's")
      ->check(floatsValidator(3, "R,G,B", kRadianceRange));
}

std::vector<std::string> defaultSceneCandidates() {
  if (const char* assets = std::getenv("SPECULA_ASSETS"); assets && *assets)
    return {(fs::path(assets) / "scenes" / "default.gltf").string()};
  std::vector<std::string> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty())
    candidates.push_back(
        (exe.parent_path() / SPECULA_INSTALLED_SCENES / "default.gltf").lexically_normal().string());
  candidates.push_back(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/default.gltf");
  return candidates;
}

Result<std::string> findDefaultScene() {
  const std::vector<std::string> candidates = defaultSceneCandidates();
  std::string tried;
  for (const std::string& path : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return path;
    tried += (tried.empty() ? "" : ", ") + path;
  }
  return makeError("no default scene (looked for " + tried +
                   "); give a scene file, or set SPECULA_ASSETS to a folder holding scenes/");
}

std::string defaultScenePath() {
  auto found = findDefaultScene();
  return found ? *found : defaultSceneCandidates().front();
}

Result<Size> parseSize(const std::string& text) {
  auto size = bench::parseSizeText(text);
  if (!size) return makeError("--" + size.error().message);
  return size;
}

namespace {

// `text` as a number (strtod's forms: leading spaces, "+", "inf"; a magnitude beyond a double
// is Inf, for the range check to refuse), else nothing when characters are left over.
std::optional<double> wholeNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0') return std::nullopt;
  return value;
}

}  // namespace

Result<std::vector<float>> parseFloats(const std::string& text, std::size_t count,
                                       const std::string& option, const ValueRange& range) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string item;
  auto fail = [&] {
    return makeError(option + ": expected " + std::to_string(count) +
                     " comma-separated numbers, got '" + printableForMessage(text) + "'");
  };
  while (std::getline(stream, item, ',')) {
    const std::optional<double> v = wholeNumber(item);
    if (!v) return fail();
    if (Status in = checkRange(range, *v, option); !in) return in.error();
    values.push_back(static_cast<float>(*v));
  }
  if (values.size() != count) return fail();
  return values;
}

Status checkImageOutput(const std::string& path, bool force) {
  if (Status target = checkOutputFile(path, force); !target) return target;
  if (!isWritableImagePath(path))
    return makeError(printableForMessage(path) + ": unsupported output format (use .png or .exr)");
  return Ok{};
}

Status writeTextFile(const std::string& path, const std::string& text, bool overwrite) {
  if (Status target = checkOutputFile(path, overwrite); !target) return target;
  return writeFileAtomically(path, text, overwrite);
}

Status checkFinitePixels(const Image& image, const std::string& path) {
  // EXR files hold half floats (core/image/image_io.h): a larger magnitude would be read back
  // as Inf. PNG clamps every finite value.
  const bool half = fs::path(path).extension() != ".png";
  const float limit = half ? static_cast<float>(kMaxRadiance) : std::numeric_limits<float>::max();
  std::size_t bad = 0;
  const glm::vec4* pixels = image.data();
  for (std::size_t i = 0; i < image.pixelCount(); ++i) {
    const glm::vec4 m = glm::abs(pixels[i]);
    bad += !(m.r <= limit && m.g <= limit && m.b <= limit && m.a <= limit);  // NaN fails too
  }
  if (bad == 0) return Ok{};
  const std::string beyond =
      half ? " or above the half-float maximum " + std::to_string(static_cast<int>(kMaxRadiance))
           : "";
  return makeError(path + ": " + std::to_string(bad) + " of " + std::to_string(image.pixelCount()) +
                   " pixels are Inf or NaN" + beyond +
                   " (lights or emission too strong for the render targets); not written");
}

namespace {

// `path` absolute, its existing part with symlinks resolved, the rest normalised.
fs::path normalisedPath(const std::string& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = fs::path(path);
  fs::path resolved = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : resolved;
}

bool sameFile(const std::string& a, const std::string& b) {
  if (normalisedPath(a) == normalisedPath(b)) return true;
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

}  // namespace

Status checkDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const auto& [optionA, a] = outputs[i];
      const auto& [optionB, b] = outputs[j];
      if (a.empty() || b.empty() || !sameFile(a, b)) continue;
      return makeError(optionA + " and " + optionB + " are the same file: " +
                       (a == b ? a : a + " and " + b) + "; give each its own path");
    }
  return Ok{};
}

int publishOutputs(OutputSet& outputs, bool force,
                   const std::function<bool(PendingFile&)>& nextName) {
  if (Status published = outputs.publish(force, nextName); !published) {
    std::fprintf(stderr, "specula: %s\n", published.error().message.c_str());
    return outputs.targetExists() ? kExitBadInput : kExitFailure;
  }
  return kExitOk;
}

fs::path outDirFile(const std::string& folder, const std::string& file) {
  if (folder.empty() || fs::path(file).is_absolute()) return fs::path(file);
  return fs::path(folder) / file;
}

Status createOutDir(const std::string& folder, const std::string& sub) {
  std::error_code ec;
  fs::create_directories(sub.empty() ? fs::path(folder) : outDirFile(folder, sub), ec);
  if (ec) return makeError(folder + ": cannot create the folder: " + ec.message());
  return Ok{};
}

Result<Scene> loadSceneFor(const ViewOptions& options) {
  std::string path = options.scene;
  if (path.empty()) {
    auto found = findDefaultScene();
    if (!found) return found.error();
    path = *found;
  }
  std::optional<glm::vec3> background;
  if (!options.background.empty()) {
    auto rgb = parseFloats(options.background, 3, "--background", kRadianceRange);
    if (!rgb) return rgb.error();
    background = glm::vec3((*rgb)[0], (*rgb)[1], (*rgb)[2]);
  }
  if (Status in = checkRange(kTimeRange, options.time, "--time"); !in) return in.error();
  auto scene = loadScene(path);
  if (!scene) return scene.error();
  if (background) scene->background = *background;
  scene->setTime(options.time);
  return scene;
}

Result<View> viewFor(const Scene& scene, const ViewOptions& options, const Size& size) {
  const float aspect = static_cast<float>(size.width) / static_cast<float>(size.height);
  if (!options.lookAt.empty()) {
    if (options.camera >= 0) return makeError("--look-at and --camera exclude each other");
    auto v = parseFloats(options.lookAt, 6, "--look-at", kCoordinateRange);
    if (!v) return v.error();
    const glm::vec3 eye((*v)[0], (*v)[1], (*v)[2]), target((*v)[3], (*v)[4], (*v)[5]);
    if (eye == target) return makeError("--look-at: eye and target are the same point");
    // Near plane relative to the scene's size, so millimetre and kilometre scenes both work;
    // reversed-Z float depth keeps precision with a near plane this small.
    glm::vec3 lo, hi;
    scene.worldBounds(lo, hi);
    Camera lens;
    lens.name = "look-at camera";
    lens.znear = std::max(1e-4f * glm::length(hi - lo), 1e-7f);
    return lookAt(eye, target, lens);
  }
  if (options.camera >= 0) {
    if (options.camera >= static_cast<int>(scene.cameras.size()))
      return makeError("--camera " + std::to_string(options.camera) + ": the scene has " +
                       std::to_string(scene.cameras.size()) + " camera(s)");
    return scene.cameraView(options.camera);
  }
  if (!scene.cameras.empty()) return scene.cameraView(0);
  return frameBounds(scene, aspect);
}

namespace {

// "Recursion depth: ..." from the table's "recursion depth: ...".
std::string capitalised(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

// --method's shortcuts: reflection tracing with that curved method.
constexpr std::pair<std::string_view, CurvedMethod> kMethodShortcuts[] = {
    {"view-dependent", CurvedMethod::ViewDependent},
    {"view-independent", CurvedMethod::ViewIndependent}};

// The curved method of `text` when it is a --method shortcut.
std::optional<CurvedMethod> methodShortcut(const SettingField& field, std::string_view text) {
  if (std::string_view(field.name) != "method") return std::nullopt;
  for (const auto& [word, curved] : kMethodShortcuts)
    if (word == text) return curved;
  return std::nullopt;
}

// The validator of a table field: what setSettingFromText accepts, as CLI11 validators.
CLI::Validator fieldValidator(const SettingField& field) {
  std::vector<std::string> words;
  for (std::string_view word : settingWords(field)) words.emplace_back(word);
  switch (field.kind) {
    case SettingKind::Int: {
      const CLI::Validator range =
          CLI::Range(static_cast<int>(field.min), static_cast<int>(field.max));
      if (words.empty()) return range;
      std::string shown;
      for (const std::string& word : words) shown += (shown.empty() ? "" : ",") + word;
      return (CLI::IsMember(words) | range)
          .description("{" + shown + "} or " + range.get_description());
    }
    case SettingKind::Float: return CLI::Range(field.min, field.max);
    case SettingKind::Bool: return CLI::IsMember(words);
    case SettingKind::Enum: {
      // The help lists the choices; the aliases (earlier spellings) are accepted quietly.
      std::string shown;
      for (std::string_view choice : field.choices)
        shown += (shown.empty() ? "" : ",") + std::string(choice);
      if (std::string_view(field.name) == "method")
        for (const auto& [word, curved] : kMethodShortcuts) {
          words.emplace_back(word);
          shown += "," + std::string(word);
        }
      return CLI::IsMember(words).description("{" + shown + "}");
    }
  }
  return CLI::Validator();
}

}  // namespace

void addRenderSettingOptions(CLI::App& command, RenderSettingOptions& options,
                             const RenderSettings& defaults,
                             std::initializer_list<std::string_view> only) {
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;  // --size WxH
    if (only.size() > 0 && std::find(only.begin(), only.end(), field.name) == only.end()) continue;
    RenderSettingOptions::Entry& entry = options.entries.emplace_back();
    entry.field = &field;
    entry.text = settingText(field, defaults);
    std::string help = capitalised(field.help);
    if (std::string_view(field.name) == "method")
      help += "; view-dependent or view-independent: reflection-tracing with that --curved";
    const std::string name = std::string("--") + field.name;
    // CLI11's checks and the table's parse both: a value passes only if setSettingFromText
    // takes it too (no "nan" past a range), and a refused value is said as the table says it
    // everywhere ("--depth: expected scene or an integer from 0 to 64, got '99'"). The checks'
    // description is the value's type in the help: "--depth {scene} or INT in [0 - 64]=scene".
    const CLI::Validator checks = fieldValidator(field);
    const CLI::Validator validator(
        [checks, &field](std::string& text) {
          const std::string problem = checks(text);
          RenderSettings scratch;
          const Status set = setSettingFromText(field, scratch, text);
          if (problem.empty() && (set || methodShortcut(field, text))) return std::string();
          if (set) return problem;
          const std::string& message = set.error().message;  // "depth: expected ..."
          return message.substr(message.find(": ") + 2);
        },
        "");
    entry.option = command.add_option(name, entry.text, help)
                       ->default_str(entry.text)
                       ->check(validator)
                       ->type_name(checks.get_description());
    if (field.kind == SettingKind::Bool && defaults.*field.boolMember)
      entry.negation = command.add_flag("--no-" + std::string(field.name))
                           ->description("Same as " + name + " off");
  }
}

Status RenderSettingOptions::apply(RenderSettings& settings) const {
  std::optional<CurvedMethod> shortcut;
  for (const Entry& entry : entries) {
    if (entry.negation != nullptr && entry.negation->count() > 0) {
      if (entry.option->count() > 0)
        return makeError(entry.negation->get_name() + " and " + entry.option->get_name() +
                         " exclude each other");
      settings.*entry.field->boolMember = false;
    }
    if (entry.option->count() == 0) continue;
    if (const auto curved = methodShortcut(*entry.field, entry.text)) {
      settings.method = ReflectionMethod::ReflectionTracing;
      shortcut = curved;  // over --curved, whatever the order
      continue;
    }
    if (Status set = setSettingFromText(*entry.field, settings, entry.text); !set)
      return makeError("--" + set.error().message);
  }
  if (shortcut) settings.curved = *shortcut;
  return Ok{};
}

namespace {

// The reason of a parse error without its "--option: " (CLI11 puts the option's name back).
std::string reasonOf(const std::string& message) {
  const std::size_t colon = message.find(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

}  // namespace

CLI::Validator cameraIndexValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int index = -1;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, index);
        if (text.empty() || ec != std::errc() || ptr != end || index < 0)
          return "expected a camera index, an integer 0 or more, got '" +
                 printableForMessage(text) + "'";
        return "";
      },
      "INT >= 0", "camera index");
}

CLI::Validator floatsValidator(std::size_t count, const std::string& shape,
                               const ValueRange& range) {
  return CLI::Validator(
      [count, range](std::string& text) -> std::string {
        const auto values = parseFloats(text, count, "-", range);
        return values ? "" : reasonOf(values.error().message);
      },
      shape, "floats");
}

namespace {

// "FLOAT in [-100000 - 100000]", as CLI11 shows its own ranges in --help.
std::string rangeTypeName(const ValueRange& range) {
  char text[96];
  std::snprintf(text, sizeof text, "FLOAT in [%g - %g]", range.min, range.max);
  return text;
}

}  // namespace

CLI::Validator rangeValidator(const ValueRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const std::optional<double> value = wholeNumber(text);
        if (!value) return "expected a number, got '" + printableForMessage(text) + "'";
        const Status in = checkRange(range, *value, "-");
        return in ? "" : reasonOf(in.error().message);
      },
      rangeTypeName(range), "range");
}

CLI::Validator positiveNumberValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) ||
            !(value > 0.0))
          return "expected a finite number greater than 0, got '" + printableForMessage(text) + "'";
        return "";
      },
      "FLOAT > 0", "positive number");
}

CLI::Validator sizeValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto size = parseSize(text);
        if (size) return "";
        const std::string& message = size.error().message;  // "--size: expected ..."
        return message.substr(message.find(": ") + 2);
      },
      "WxH in [1 - " + std::to_string(kMaxImageSize) + "]", "size");
}

}  // namespace specula::app
