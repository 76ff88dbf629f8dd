// Settings files and the table of RenderSettings fields (see settings_io.h).
//
// Sections: the field table · text values · JSON writing · JSON reading · files.
#include "core/render/frame/settings_io.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <system_error>

#include "core/base/hash.h"
#include "core/base/message_text.h"
#include "core/base/text_file.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// ---------------------------------------------------------------------------------------------
// The field table

template <typename E, E RenderSettings::*Member>
int enumIndex(const RenderSettings& s) {
  return static_cast<int>(s.*Member);
}
template <typename E, E RenderSettings::*Member>
void setEnumIndex(RenderSettings& s, int index) {
  s.*Member = static_cast<E>(index);
}

// The spellings of an enum's values 0..N-1, in order.
template <typename E>
std::vector<std::string_view> choicesOf(std::initializer_list<E> values) {
  std::vector<std::string_view> names;
  for (E value : values) names.emplace_back(toString(value));
  return names;
}

const std::vector<SettingField>& fieldTable() {
  static const std::vector<SettingField> kFields = {
      {.key = "width", .name = "width", .label = "Width", .help = "output width in pixels",
       .kind = SettingKind::Int, .min = 1, .max = kMaxImageSize,
       .intMember = &RenderSettings::width, .envMaps = false},
      {.key = "height", .name = "height", .label = "Height", .help = "output height in pixels",
       .kind = SettingKind::Int, .min = 1, .max = kMaxImageSize,
       .intMember = &RenderSettings::height, .envMaps = false},
      {.key = "method", .name = "method", .label = "Method",
       .help = "planar reflections: reflection-tracing (one map per level), stencil, traditional",
       .kind = SettingKind::Enum, .choices = choicesOf({ReflectionMethod::ReflectionTracing, ReflectionMethod::Stencil,
                                   ReflectionMethod::Traditional}),
       .getIndex = &enumIndex<ReflectionMethod, &RenderSettings::method>,
       .setIndex = &setEnumIndex<ReflectionMethod, &RenderSettings::method>, .envMaps = false},
      {.key = "maxDepth", .name = "depth", .label = "Max depth",
       .help = "recursion depth: 0 = no reflections; scene = the scene's default, else 2",
       .kind = SettingKind::Int, .min = 0, .max = kMaxReflectionDepth, .sliderMax = 16,
       .specialName = "scene", .specialValue = RenderSettings::kSceneDepth,
       .intMember = &RenderSettings::maxDepth},
      {.key = "mapSize", .name = "map-size", .label = "Map size",
       .help = "reflection map size (larger dimension, texels); 0 = the screen's",
       .kind = SettingKind::Int, .min = 0, .max = kMaxImageSize, .sliderMax = 2048,
       .sliderStep = 64, .intMember = &RenderSettings::mapSize, .envMaps = false},
      {.key = "culling", .name = "culling", .label = "Culling",
       .help = "frustum culling and narrowing of every reflection view", .kind = SettingKind::Bool,
       .boolMember = &RenderSettings::culling},
      {.key = "maxReflections", .name = "max-reflections", .label = "Max reflections",
       .help = "at most this many reflections per frame (breadth first)",
       .kind = SettingKind::Int, .min = 0, .max = 1 << 30, .sliderMax = 4096,
       .sliderStep = 128, .intMember = &RenderSettings::maxReflections},
      {.key = "curved", .name = "curved", .label = "Curved method",
       .help = "curved reflectors: none (R = 0), view-dependent (a sphere map per view), "
               "view-independent (an environment map each), traced (each pixel's mirror ray "
               "traced on the GPU) or auto (the plan's choice: traced where the GL can); not "
               "with the stencil method",
       .kind = SettingKind::Enum,
       .choices = choicesOf({CurvedMethod::None, CurvedMethod::ViewDependent,
                             CurvedMethod::ViewIndependent, CurvedMethod::Traced,
                             CurvedMethod::Auto}),
       .aliases = {{"cube", static_cast<int>(CurvedMethod::ViewIndependent)}},
       .getIndex = &enumIndex<CurvedMethod, &RenderSettings::curved>,
       .setIndex = &setEnumIndex<CurvedMethod, &RenderSettings::curved>, .envMaps = false},
      {.key = "sphereProjection", .name = "sphere-projection", .label = "Sphere projection",
       .help = "view-dependent sphere maps: ball (the mirror-ball mapping towards the eye, "
               "covering the whole reflector) or perspective (the paper's, sphere-fov wide)",
       .kind = SettingKind::Enum,
       .choices = choicesOf({SphereProjection::Ball, SphereProjection::Perspective}),
       .getIndex = &enumIndex<SphereProjection, &RenderSettings::sphereProjection>,
       .setIndex = &setEnumIndex<SphereProjection, &RenderSettings::sphereProjection>,
       .envMaps = false},
      {.key = "sphereFov", .name = "sphere-fov", .label = "Sphere map FOV",
       .help = "field of view of perspective view-dependent sphere maps, degrees",
       .kind = SettingKind::Float, .min = 1, .max = 170,
       .floatMember = &RenderSettings::sphereFov, .envMaps = false},
      {.key = "envMap", .name = "env", .label = "Environment map",
       .help = "view-independent maps: cube (six faces) or paraboloid (two hemispheres)",
       .kind = SettingKind::Enum, .choices = choicesOf({EnvMap::Cube, EnvMap::Paraboloid}),
       .getIndex = &enumIndex<EnvMap, &RenderSettings::envMap>,
       .setIndex = &setEnumIndex<EnvMap, &RenderSettings::envMap>},
      {.key = "envSize", .name = "env-size", .label = "Env map size",
       .help = "environment map face (or paraboloid) size in texels", .kind = SettingKind::Int,
       .min = 1, .max = kMaxImageSize, .sliderMax = 1024, .sliderStep = 32,
       .intMember = &RenderSettings::envSize},
      {.key = "envCorrection", .name = "distance-correction", .label = "Env correction",
       .help = "environment lookups: off (direction only), distance (distance impostors), box "
               "(the reflector's proxy box) or auto (per reflector, what its surroundings need: "
               "box with a proxy box, off where all else is far, else distance)",
       .kind = SettingKind::Enum,
       .choices = choicesOf({EnvCorrection::Off, EnvCorrection::Distance, EnvCorrection::Box,
                             EnvCorrection::Auto}),
       .getIndex = &enumIndex<EnvCorrection, &RenderSettings::envCorrection>,
       .setIndex = &setEnumIndex<EnvCorrection, &RenderSettings::envCorrection>},
      {.key = "envUpdate", .name = "env-update", .label = "Env update",
       .help = "when environment maps are regenerated: on-change, every-frame or time-sliced",
       .kind = SettingKind::Enum,
       .choices = choicesOf({EnvUpdate::OnChange, EnvUpdate::EveryFrame, EnvUpdate::TimeSliced}),
       .getIndex = &enumIndex<EnvUpdate, &RenderSettings::envUpdate>,
       .setIndex = &setEnumIndex<EnvUpdate, &RenderSettings::envUpdate>, .envMaps = false},
      {.key = "gloss", .name = "gloss", .label = "Gloss",
       .help = "glossy reflections: filter the maps of reflectors with roughness > 0",
       .kind = SettingKind::Bool, .boolMember = &RenderSettings::gloss},
      {.key = "glossFilter", .name = "gloss-filter", .label = "Gloss filter",
       .help = "gaussian (width per texel from the distance behind the mirror) or uniform",
       .kind = SettingKind::Enum,
       .choices = choicesOf({GlossFilter::Gaussian, GlossFilter::Uniform}),
       .getIndex = &enumIndex<GlossFilter, &RenderSettings::glossFilter>,
       .setIndex = &setEnumIndex<GlossFilter, &RenderSettings::glossFilter>, .envMaps = false},
      {.key = "traceSamples", .name = "trace-samples", .label = "Trace samples",
       .help = "traced curved reflections: paths per pixel where glossy reflectors are met "
               "(one lobe sample per glossy hit each)",
       .kind = SettingKind::Int, .min = 1, .max = 1024, .sliderMax = 64,
       .intMember = &RenderSettings::traceSamples, .envMaps = false},
      {.key = "frameBudget", .name = "frame-budget", .label = "Frame budget",
       .help = "curved auto in the viewer: view-independent maps once traced frames take "
               "longer than this, ms (0: no budget; images made once are not timed)",
       .kind = SettingKind::Float, .min = 0, .max = 60000, .sliderMax = 200,
       .floatMember = &RenderSettings::frameBudget, .envMaps = false},
      {.key = "envSlice", .name = "env-slice", .label = "Faces per frame",
       .help = "time-sliced updates: faces (or paraboloid halves) rendered per frame",
       .kind = SettingKind::Int, .min = 1, .max = 64, .sliderMax = 12,
       .intMember = &RenderSettings::envSlice, .envMaps = false},
      {.key = "cutoff", .name = "cutoff", .label = "Cut-off",
       .help = "end a reflection branch when reflectance times screen area is below this many "
               "pixels; 0 = off",
       .kind = SettingKind::Float, .min = 0, .max = 1e6, .sliderMax = 100,
       .floatMember = &RenderSettings::cutoff, .envMaps = false},
      {.key = "areaScaling", .name = "area-scaling", .label = "Area scaling",
       .help = "scale each reflection's part of its map to the screen pixels that can show it "
               "(a glossy one to the texels its blur needs)",
       .kind = SettingKind::Bool, .boolMember = &RenderSettings::areaScaling, .envMaps = false},
      {.key = "lod", .name = "lod", .label = "LOD",
       .help = "level of detail in reflection views: simplified meshes where their error is "
               "below lod-pixels",
       .kind = SettingKind::Bool, .boolMember = &RenderSettings::lod},
      {.key = "lodPixels", .name = "lod-pixels", .label = "LOD pixels",
       .help = "LOD error budget at reflection level 1, map texels (doubling per level)",
       .kind = SettingKind::Float, .min = 0.01, .max = 64, .sliderMax = 8,
       .floatMember = &RenderSettings::lodPixels},
  };
  return kFields;
}

// ---------------------------------------------------------------------------------------------
// Text values

std::string formatNumber(double value) { return numberText(value); }

std::string rangeText(const SettingField& field) {
  return formatNumber(field.min) + " to " + formatNumber(field.max);
}

// "an integer from 0 to 64", "scene or an integer from 0 to 64" (`quote`: "\"scene\" or ...").
std::string integerText(const SettingField& field, bool quote) {
  std::string text = "an integer from " + rangeText(field);
  if (field.specialName == nullptr) return text;
  const std::string name = field.specialName;
  return (quote ? "\"" + name + "\"" : name) + " or " + text;
}

constexpr std::string_view kTrueWords[] = {"true", "on", "1"};
constexpr std::string_view kFalseWords[] = {"false", "off", "0"};

std::string choicesText(const SettingField& field) {
  std::string text;
  for (std::size_t i = 0; i < field.choices.size(); ++i) {
    if (i > 0) text += i + 1 == field.choices.size() ? " or " : ", ";
    text += field.choices[i];
  }
  return text;
}

// The index of an Enum field's value spelled `text` (a choice or an alias).
std::optional<int> choiceIndex(const SettingField& field, std::string_view text) {
  for (std::size_t i = 0; i < field.choices.size(); ++i) {
    if (field.choices[i] == text) return static_cast<int>(i);
  }
  for (const auto& [alias, index] : field.aliases) {
    if (alias == text) return index;
  }
  return std::nullopt;
}

std::optional<long long> parseInteger(std::string_view text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

std::optional<double> parseReal(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const std::string copy(text);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(copy.c_str(), &end);
  if (errno != 0 || end != copy.c_str() + copy.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// ---------------------------------------------------------------------------------------------
// JSON writing

json vecJson(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

json matrixJson(const glm::mat4& m) {
  json out = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m[c][r]);
  return out;
}

json settingsJson(const RenderSettings& settings) {
  json out = json::object();
  for (const SettingField& field : fieldTable()) {
    switch (field.kind) {
      case SettingKind::Int: out[field.key] = settings.*field.intMember; break;
      case SettingKind::Float: out[field.key] = settings.*field.floatMember; break;
      case SettingKind::Bool: out[field.key] = settings.*field.boolMember; break;
      case SettingKind::Enum:
        out[field.key] = std::string(field.choices[static_cast<std::size_t>(field.getIndex(settings))]);
        break;
    }
    if (field.kind == SettingKind::Int && field.specialName != nullptr &&
        settings.*field.intMember == field.specialValue)
      out[field.key] = field.specialName;  // never the number
  }
  return out;
}

json cameraJson(const View& view) {
  json out = json::object();
  if (!view.camera.name.empty()) out["name"] = view.camera.name;
  out["eye"] = vecJson(view.eye);
  out["viewMatrix"] = matrixJson(view.viewMatrix);
  out["perspective"] = view.camera.perspective;
  if (view.camera.perspective) {
    out["yfov"] = view.camera.yfov;
  } else {
    out["ymag"] = view.camera.ymag;
  }
  out["znear"] = view.camera.znear;
  out["zfar"] = view.camera.zfar;
  return out;
}

// ---------------------------------------------------------------------------------------------
// JSON reading: every reader names the element it is in ("settings.maxDepth", "camera.eye").

class Reader {
 public:
  explicit Reader(std::string source) : mSource(std::move(source)) {}

  Error fail(const std::string& where, const std::string& what) const {
    return makeError(mSource + ": " + where + ": " + what);
  }

  // Every key of `object` must be in `known`.
  Status checkKeys(const json& object, const std::string& where,
                   std::initializer_list<std::string_view> known) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool found = false;
      for (std::string_view k : known) found = found || it.key() == k;
      if (!found) return unknownKey(where, it.key());
    }
    return Ok{};
  }

  Error unknownKey(const std::string& where, const std::string& key) const {
    return makeError(mSource + ": " + (where.empty() ? "" : where + ": ") + "unknown key '" + key +
                     "'");
  }

  // "panels": an object of panel titles, each {"collapsed": true|false}. A title is at most
  // kMaxPanelTitle bytes of printable text (the viewer's are short).
  Result<std::map<std::string, bool>> panels(const json& value) const {
    constexpr std::size_t kMaxPanelTitle = 64, kMaxPanels = 64;
    if (!value.is_object()) return fail("panels", "expected an object of panel titles");
    if (value.size() > kMaxPanels) return fail("panels", "more than 64 panels");
    std::map<std::string, bool> out;
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string& title = it.key();
      const bool printable = std::all_of(title.begin(), title.end(), [](char c) {
        return static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
      });
      if (title.empty() || title.size() > kMaxPanelTitle || !printable)
        return fail("panels", "expected a panel title of 1 to 64 printable bytes");
      const std::string where = "panels." + title;
      if (!it->is_object()) return fail(where, "expected {\"collapsed\": true or false}");
      if (Status keys = checkKeys(*it, where, {"collapsed"}); !keys) return keys.error();
      if (!it->contains("collapsed") || !(*it)["collapsed"].is_boolean())
        return fail(where + ".collapsed", "expected true or false");
      out[title] = (*it)["collapsed"].get<bool>();
    }
    return out;
  }

  Result<double> number(const json& value, const std::string& where) const {
    if (!value.is_number()) return fail(where, "expected a number, got " + value.dump());
    const double v = value.get<double>();
    if (!std::isfinite(v)) return fail(where, "expected a finite number");
    return v;
  }

  // A number within `range` (settings_io.h), refused as checkRange says it everywhere.
  Result<double> ranged(const json& value, const std::string& where,
                        const ValueRange& range) const {
    auto v = number(value, where);
    if (!v) return v;
    if (Status in = checkRange(range, *v, mSource + ": " + where); !in) return in.error();
    return v;
  }

  // Three coordinates (kCoordinateRange).
  Result<glm::vec3> vec3(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != 3)
      return fail(where, "expected an array of 3 numbers, got " + value.dump());
    glm::vec3 v(0.0f);
    for (int i = 0; i < 3; ++i) {
      auto c = ranged(value[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]",
                      kCoordinateRange);
      if (!c) return c.error();
      v[i] = static_cast<float>(*c);
    }
    return v;
  }

  Result<glm::mat4> mat4(const json& value, const std::string& where) const {
    if (!value.is_array() || value.size() != 16)
      return fail(where, "expected an array of 16 numbers (column-major), got " + value.dump());
    glm::mat4 m(0.0f);
    for (int i = 0; i < 16; ++i) {
      auto c = ranged(value[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]",
                      kCoordinateRange);
      if (!c) return c.error();
      m[i / 4][i % 4] = static_cast<float>(*c);
    }
    return m;
  }

  Status settings(const json& object, RenderSettings& out) const {
    if (!object.is_object()) return fail("settings", "expected an object");
    for (auto it = object.begin(); it != object.end(); ++it) {
      const SettingField* field = nullptr;
      for (const SettingField& f : fieldTable())
        if (it.key() == f.key) field = &f;
      if (field == nullptr) return unknownKey("settings", it.key());
      Status status = setting(*field, it.value(), out);
      if (!status) return status;
    }
    return Ok{};
  }

  Status setting(const SettingField& field, const json& value, RenderSettings& out) const {
    const std::string where = std::string("settings.") + field.key;
    switch (field.kind) {
      case SettingKind::Int: {
        if (field.specialName != nullptr && value.is_string() &&
            value.get<std::string>() == field.specialName) {
          out.*field.intMember = field.specialValue;
          return Ok{};
        }
        const bool integral = value.is_number_integer() ||
                              (value.is_number_float() && std::trunc(value.get<double>()) == value.get<double>());
        const double v = value.is_number() ? value.get<double>() : 0.0;
        // The special value as a number: what earlier versions wrote (maxDepth -1), still read.
        const bool special = field.specialName != nullptr && integral && v == field.specialValue;
        if (!special && (!integral || v < field.min || v > field.max))
          return fail(where, "expected " + integerText(field, true) + ", got " + value.dump());
        out.*field.intMember = static_cast<int>(v);
        return Ok{};
      }
      case SettingKind::Float: {
        const double v = value.is_number() ? value.get<double>() : std::nan("");
        if (!value.is_number() || !(v >= field.min && v <= field.max))
          return fail(where, "expected a number from " + rangeText(field) + ", got " + value.dump());
        out.*field.floatMember = static_cast<float>(v);
        return Ok{};
      }
      case SettingKind::Bool:
        if (!value.is_boolean()) return fail(where, "expected true or false, got " + value.dump());
        out.*field.boolMember = value.get<bool>();
        return Ok{};
      case SettingKind::Enum:
        if (value.is_string()) {
          if (const auto index = choiceIndex(field, value.get<std::string>())) {
            field.setIndex(out, *index);
            return Ok{};
          }
        }
        return fail(where, "expected " + choicesText(field) + ", got " + value.dump());
    }
    return Ok{};
  }

  // The lens' numbers, each in its range (settings_io.h), after "perspective". 0 is also taken
  // for zfar (infinite) and an orthographic znear (glTF allows both); zfar is otherwise beyond
  // znear.
  Status lensNumbers(const json& object, Camera& lens) const {
    struct Number {
      const char* key;
      float* value;
      const ValueRange& range;
      bool zero;
    };
    for (const Number& n : {Number{"yfov", &lens.yfov, kYfovRange, false},
                            Number{"ymag", &lens.ymag, kLensSizeRange, false},
                            Number{"xmag", &lens.xmag, kLensSizeRange, false},
                            Number{"znear", &lens.znear, kLensSizeRange, !lens.perspective},
                            Number{"zfar", &lens.zfar, kLensSizeRange, true}}) {
      if (!object.contains(n.key)) continue;
      const json& value = object[n.key];
      if (n.zero && value.is_number() && value.get<double>() == 0.0) {
        *n.value = 0.0f;
        continue;
      }
      const std::string where = std::string("camera.") + n.key;
      auto v = ranged(value, where, n.range);
      if (!v) return v.error();
      *n.value = static_cast<float>(*v);
    }
    if (lens.zfar != 0.0f && !(lens.zfar > lens.znear))
      return fail("camera.zfar", formatNumber(lens.zfar) + " must be greater than znear " +
                                     formatNumber(lens.znear) + " (or 0 = infinite)");
    return Ok{};
  }

  Result<View> camera(const json& object) const {
    if (!object.is_object()) return fail("camera", "expected an object");
    Status keys = checkKeys(object, "camera",
                            {"name", "eye", "target", "up", "viewMatrix", "perspective", "yfov",
                             "ymag", "xmag", "znear", "zfar"});
    if (!keys) return keys.error();
    Camera lens;
    lens.name = "settings camera";
    if (object.contains("name")) {
      if (!object["name"].is_string()) return fail("camera.name", "expected a string");
      lens.name = object["name"].get<std::string>();
    }
    if (object.contains("perspective")) {
      if (!object["perspective"].is_boolean())
        return fail("camera.perspective", "expected true or false");
      lens.perspective = object["perspective"].get<bool>();
    }
    Status numbers = lensNumbers(object, lens);
    if (!numbers) return numbers.error();

    const bool hasMatrix = object.contains("viewMatrix");
    const bool hasTarget = object.contains("target");
    if (hasMatrix && hasTarget)
      return fail("camera", "give either \"viewMatrix\" or \"eye\" and \"target\", not both");
    if (object.contains("up") && !hasTarget) return fail("camera.up", "needs \"eye\" and \"target\"");
    std::optional<glm::vec3> eye;
    if (object.contains("eye")) {
      auto e = vec3(object["eye"], "camera.eye");
      if (!e) return e.error();
      eye = *e;
    }
    if (hasMatrix) {
      auto m = mat4(object["viewMatrix"], "camera.viewMatrix");
      if (!m) return m.error();
      const float det = glm::determinant(*m);
      if (!std::isfinite(det) || std::abs(det) < 1e-12f)
        return fail("camera.viewMatrix", "the matrix is singular");
      View view;
      view.viewMatrix = *m;
      view.eye = eye ? *eye : glm::vec3(glm::inverse(*m)[3]);
      view.camera = lens;
      return view;
    }
    if (!hasTarget || !eye)
      return fail("camera", "place the camera with \"viewMatrix\" or with \"eye\" and \"target\"");
    auto target = vec3(object["target"], "camera.target");
    if (!target) return target.error();
    if (*target == *eye) return fail("camera.target", "the target equals the eye");
    if (!object.contains("up")) return lookAt(*eye, *target, lens);
    auto up = vec3(object["up"], "camera.up");
    if (!up) return up.error();
    const glm::vec3 forward = glm::normalize(*target - *eye);
    if (glm::length(*up) == 0.0f || glm::length(glm::cross(forward, glm::normalize(*up))) < 1e-6f)
      return fail("camera.up", "must not be zero or parallel to the view direction");
    View view;
    view.eye = *eye;
    view.viewMatrix = glm::lookAt(*eye, *target, *up);
    view.camera = lens;
    return view;
  }

 private:
  std::string mSource;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// The table and text values

std::span<const SettingField> settingFields() { return fieldTable(); }

const SettingField* findSettingField(std::string_view keyOrName) {
  for (const SettingField& field : fieldTable())
    if (keyOrName == field.key || keyOrName == field.name) return &field;
  return nullptr;
}

Status checkRange(const ValueRange& range, double value, const std::string& name) {
  if (value >= range.min && value <= range.max) return Ok{};
  return makeError(name + ": " + formatNumber(value) + " is out of range [" +
                   formatNumber(range.min) + ", " + formatNumber(range.max) + "]");
}

bool isSizeField(const SettingField& field) {
  return field.intMember == &RenderSettings::width || field.intMember == &RenderSettings::height;
}

std::uint64_t envMapSettingsHash(const RenderSettings& settings) {
  Fnv1a hash;  // over each marked field's value, as 64 bits
  auto mix = [&hash](std::int64_t value) { hash.value(value); };
  for (const SettingField& field : fieldTable()) {
    if (!field.envMaps) continue;
    switch (field.kind) {
      case SettingKind::Int: mix(settings.*field.intMember); break;
      case SettingKind::Float: mix(std::bit_cast<std::int32_t>(settings.*field.floatMember)); break;
      case SettingKind::Bool: mix(settings.*field.boolMember ? 1 : 0); break;
      case SettingKind::Enum: mix(field.getIndex(settings)); break;
    }
  }
  return hash.h;
}

std::vector<std::string_view> settingWords(const SettingField& field) {
  std::vector<std::string_view> words;
  switch (field.kind) {
    case SettingKind::Int:
      if (field.specialName != nullptr) words.emplace_back(field.specialName);
      break;
    case SettingKind::Float: break;
    case SettingKind::Bool:
      for (std::size_t i = 0; i < std::size(kTrueWords); ++i) {
        words.push_back(kTrueWords[i]);
        words.push_back(kFalseWords[i]);
      }
      break;
    case SettingKind::Enum:
      words = field.choices;
      for (const auto& [alias, index] : field.aliases) words.push_back(alias);
      break;
  }
  return words;
}

std::string settingText(const SettingField& field, const RenderSettings& settings) {
  switch (field.kind) {
    case SettingKind::Int:
      if (field.specialName != nullptr && settings.*field.intMember == field.specialValue)
        return field.specialName;
      return std::to_string(settings.*field.intMember);
    case SettingKind::Float: return formatNumber(settings.*field.floatMember);
    case SettingKind::Bool: return settings.*field.boolMember ? "true" : "false";
    case SettingKind::Enum:
      return std::string(field.choices[static_cast<std::size_t>(field.getIndex(settings))]);
  }
  return "";
}

Status setSettingFromText(const SettingField& field, RenderSettings& settings, std::string_view text) {
  const std::string got = ", got '" + printableForMessage(text) + "'";
  switch (field.kind) {
    case SettingKind::Int: {
      if (field.specialName != nullptr && text == field.specialName) {
        settings.*field.intMember = field.specialValue;
        return Ok{};
      }
      const auto v = parseInteger(text);
      if (!v || static_cast<double>(*v) < field.min || static_cast<double>(*v) > field.max)
        return makeError(std::string(field.name) + ": expected " + integerText(field, false) + got);
      settings.*field.intMember = static_cast<int>(*v);
      return Ok{};
    }
    case SettingKind::Float: {
      const auto v = parseReal(text);
      if (!v || *v < field.min || *v > field.max)
        return makeError(std::string(field.name) + ": expected a number from " + rangeText(field) + got);
      settings.*field.floatMember = static_cast<float>(*v);
      return Ok{};
    }
    case SettingKind::Bool:
      for (std::size_t i = 0; i < std::size(kTrueWords); ++i) {
        if (text == kTrueWords[i] || text == kFalseWords[i]) {
          settings.*field.boolMember = text == kTrueWords[i];
          return Ok{};
        }
      }
      return makeError(std::string(field.name) + ": expected on or off" + got);
    case SettingKind::Enum:
      if (const auto index = choiceIndex(field, text)) {
        field.setIndex(settings, *index);
        return Ok{};
      }
      return makeError(std::string(field.name) + ": expected " + choicesText(field) + got);
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// JSON

std::string formatSettingsJson(const SettingsFile& file) {
  json root = json::object();
  root["format"] = "specula-settings";
  root["version"] = 1;
  if (file.scene) root["scene"] = *file.scene;
  if (file.time) root["time"] = *file.time;
  root["settings"] = settingsJson(file.settings);
  if (file.view) root["camera"] = cameraJson(*file.view);
  if (!file.panelsCollapsed.empty()) {
    json panels = json::object();
    for (const auto& [title, collapsed] : file.panelsCollapsed) panels[title] = {{"collapsed", collapsed}};
    root["panels"] = panels;
  }
  return root.dump(2) + "\n";
}

Result<SettingsFile> parseSettingsJson(std::string_view text, const std::string& source,
                                       const RenderSettings& defaults) {
  Reader reader(source);
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ...".
    std::string what = e.what();
    if (const auto at = what.find("parse error"); at != std::string::npos) what = what.substr(at);
    return makeError(source + ": invalid JSON: " + what);
  }
  if (!root.is_object()) return makeError(source + ": expected a JSON object at the top level");
  Status keys = reader.checkKeys(root, "", {"format", "version", "scene", "time", "settings", "camera", "panels"});
  if (!keys) return keys.error();
  if (root.contains("format") &&
      (!root["format"].is_string() || root["format"].get<std::string>() != "specula-settings"))
    return reader.fail("format", "expected \"specula-settings\", got " + root["format"].dump());
  // Compared as JSON: get<int>() would wrap 4294967297 to 1.
  if (root.contains("version") && (!root["version"].is_number_integer() || root["version"] != 1))
    return reader.fail("version", "expected 1 (this version of specula), got " + root["version"].dump());

  SettingsFile file;
  file.settings = defaults;
  if (root.contains("scene")) {
    if (!root["scene"].is_string() || root["scene"].get<std::string>().empty())
      return reader.fail("scene", "expected a file path");
    file.scene = root["scene"].get<std::string>();
  }
  if (root.contains("time")) {
    auto t = reader.ranged(root["time"], "time", kTimeRange);
    if (!t) return t.error();
    file.time = static_cast<float>(*t);
  }
  if (root.contains("settings")) {
    Status status = reader.settings(root["settings"], file.settings);
    if (!status) return status.error();
  }
  if (root.contains("camera")) {
    auto view = reader.camera(root["camera"]);
    if (!view) return view.error();
    file.view = std::move(view).value();
  }
  if (root.contains("panels")) {
    auto panels = reader.panels(root["panels"]);
    if (!panels) return panels.error();
    file.panelsCollapsed = std::move(panels).value();
  }
  return file;
}

Result<SettingsFile> readSettingsFile(const std::string& path, const RenderSettings& defaults) {
  // A settings file is a few kilobytes; a regular file only (never a FIFO or /dev/urandom).
  constexpr std::uint64_t kMaxSettingsFileBytes = 1u << 20;
  auto text = readTextFile(path, kMaxSettingsFileBytes);
  if (!text) return text.error();
  auto file = parseSettingsJson(*text, path, defaults);
  if (!file) return file;
  if (file->scene && fs::path(*file->scene).is_relative())
    file->scene = (fs::path(path).parent_path() / *file->scene).lexically_normal().string();
  return file;
}

Status writeSettingsFile(const std::string& path, const SettingsFile& file, bool overwrite) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(path + ": is a directory");
  if (fs::exists(path, ec) && !overwrite) return makeError(path + ": file exists; not overwriting it");
  // Without overwrite the publish itself refuses a file that appeared since the check.
  return writeFileAtomically(path, formatSettingsJson(file), overwrite);
}

}  // namespace specula
