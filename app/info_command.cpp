// `specula info`: what a scene holds and how Specula classified its reflectors, as text or JSON.
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/render/frame/render_plan.h"
#include "core/render/frame/settings_io.h"

namespace specula::app {
namespace {

struct InfoOptions {
  std::string scene;
  bool json = false;
  float time = 0.0f;
  std::string size = "512x512";
  RenderSettingOptions settings;  // the settings table's options, as `specula render` takes them
};

// The render plan for `specula render`'s defaults (or the given size and render settings).
nlohmann::json planJson(const RenderPlan& plan) {
  return {{"depth", plan.depth},
          {"reachableDepth", plan.reachableDepth},
          {"planarReflectors", plan.planarReflectors},
          {"curvedReflectors", plan.curvedReflectors},
          {"glossyReflectors", plan.glossyReflectors},
          {"mapLevels", plan.mapLevels},
          {"mapWidth", plan.mapWidth},
          {"mapHeight", plan.mapHeight},
          {"envMaps", plan.envMaps},
          {"glossFilter", plan.glossFilter},
          {"animated", plan.animated},
          {"mapBytes", plan.mapBytes},
          {"envBytes", plan.envBytes},
          {"envFaceBytes", plan.envFaceBytes},
          {"glossBytes", plan.glossBytes},
          {"totalBytes", plan.totalBytes()}};
}

nlohmann::json vec(const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

void objectBounds(const Scene& scene, const Object& o, glm::vec3& lo, glm::vec3& hi) {
  const Mesh& m = scene.meshes[static_cast<std::size_t>(o.mesh)];
  lo = glm::vec3(std::numeric_limits<float>::max());
  hi = glm::vec3(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : m.positions) {
    const glm::vec3 w = glm::vec3(o.world * glm::vec4(p, 1.0f));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
}

const char* lightType(LightType t) {
  switch (t) {
    case LightType::Directional: return "directional";
    case LightType::Point: return "point";
    case LightType::Spot: return "spot";
  }
  return "point";
}

nlohmann::json describe(const Scene& scene) {
  nlohmann::json j;
  j["scene"] = scene.sourcePath;
  j["triangles"] = scene.triangleCount();
  j["objects"] = scene.objects.size();
  j["meshes"] = scene.meshes.size();
  j["materials"] = scene.materials.size();
  j["images"] = scene.images.size();
  j["animations"] = scene.animations.size();
  j["background"] = vec(scene.background);
  j["ambient"] = vec(scene.ambient);
  if (scene.defaultDepth >= 0) j["depth"] = scene.defaultDepth;
  glm::vec3 lo, hi;
  scene.worldBounds(lo, hi);
  j["bounds"] = {{"min", vec(lo)}, {"max", vec(hi)}};

  j["cameras"] = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
    const Camera& c = scene.cameras[i];
    const View v = scene.cameraView(static_cast<int>(i));
    j["cameras"].push_back({{"index", i}, {"name", c.name},
                            {"type", c.perspective ? "perspective" : "orthographic"},
                            {"yfov", c.yfov}, {"znear", c.znear}, {"zfar", c.zfar},
                            {"eye", vec(v.eye)}});
  }
  j["lights"] = nlohmann::json::array();
  for (const PlacedLight& p : scene.placedLights()) {
    nlohmann::json l = {{"name", p.light.name}, {"type", lightType(p.light.type)},
                        {"color", vec(p.light.color)}, {"intensity", p.light.intensity},
                        {"default", p.light.node < 0}};
    if (p.light.type != LightType::Directional) l["position"] = vec(p.position);
    if (p.light.type != LightType::Point) l["direction"] = vec(p.direction);
    j["lights"].push_back(l);
  }
  j["reflectors"] = nlohmann::json::array();
  std::size_t planar = 0, curved = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (o.reflector == ReflectorClass::None) continue;
    const Mesh& m = scene.meshes[static_cast<std::size_t>(o.mesh)];
    const Node& n = scene.nodes[static_cast<std::size_t>(o.node)];
    nlohmann::json r = {{"object", i}, {"node", n.name}, {"mesh", m.name},
                        {"class", toString(o.reflector)}, {"reflectivity", o.reflectivity},
                        {"roughness", o.roughness}, {"tint", vec(o.tint)},
                        {"triangles", m.triangleCount()}, {"planarity", o.planarity},
                        {"animated", o.animated}};
    if (o.reflector == ReflectorClass::Planar) {
      ++planar;
      r["plane"] = {{"normal", vec(o.planeNormal)}, {"distance", o.planeDistance}};
    } else {
      ++curved;
    }
    objectBounds(scene, o, lo, hi);
    r["bounds"] = {{"min", vec(lo)}, {"max", vec(hi)}};
    j["reflectors"].push_back(r);
  }
  j["planar_reflectors"] = planar;
  j["curved_reflectors"] = curved;
  return j;
}

std::string fmt(const nlohmann::json& v) {
  if (v.is_array()) {
    std::string s = "(";
    for (std::size_t i = 0; i < v.size(); ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.4g", i ? ", " : "", v[i].get<double>());
      s += buf;
    }
    return s + ")";
  }
  return v.dump();
}

void printText(const nlohmann::json& j) {
  std::printf("scene       %s\n", j["scene"].get<std::string>().c_str());
  std::printf("triangles   %zu in %zu objects (%zu meshes, %zu materials, %zu images)\n",
              j["triangles"].get<std::size_t>(), j["objects"].get<std::size_t>(),
              j["meshes"].get<std::size_t>(), j["materials"].get<std::size_t>(),
              j["images"].get<std::size_t>());
  std::printf("bounds      %s to %s\n", fmt(j["bounds"]["min"]).c_str(),
              fmt(j["bounds"]["max"]).c_str());
  std::printf("background  %s, ambient %s%s\n", fmt(j["background"]).c_str(),
              fmt(j["ambient"]).c_str(),
              j.contains("depth") ? (", depth " + j["depth"].dump()).c_str() : "");
  std::printf("animations  %zu\n", j["animations"].get<std::size_t>());
  std::printf("cameras     %zu\n", j["cameras"].size());
  for (const auto& c : j["cameras"])
    std::printf("  [%zu] %s %s at %s\n", c["index"].get<std::size_t>(),
                c["type"].get<std::string>().c_str(), c["name"].get<std::string>().c_str(),
                fmt(c["eye"]).c_str());
  std::printf("lights      %zu\n", j["lights"].size());
  for (const auto& l : j["lights"])
    std::printf("  %s %s%s, intensity %.4g, colour %s\n", l["type"].get<std::string>().c_str(),
                l["name"].get<std::string>().c_str(),
                l["default"].get<bool>() ? " (added: the scene has no lights)" : "",
                l["intensity"].get<double>(), fmt(l["color"]).c_str());
  std::printf("reflectors  %zu planar, %zu curved\n", j["planar_reflectors"].get<std::size_t>(),
              j["curved_reflectors"].get<std::size_t>());
  for (const auto& r : j["reflectors"]) {
    std::printf("  [%zu] %-7s %s / %s: reflectivity %.3g, roughness %.3g, %zu triangles\n",
                r["object"].get<std::size_t>(), r["class"].get<std::string>().c_str(),
                r["node"].get<std::string>().c_str(), r["mesh"].get<std::string>().c_str(),
                r["reflectivity"].get<double>(), r["roughness"].get<double>(),
                r["triangles"].get<std::size_t>());
    if (r.contains("plane"))
      std::printf("          plane n = %s, d = %.6g\n", fmt(r["plane"]["normal"]).c_str(),
                  r["plane"]["distance"].get<double>());
    std::printf("          bounds %s to %s\n", fmt(r["bounds"]["min"]).c_str(),
                fmt(r["bounds"]["max"]).c_str());
  }
}

int runInfo(const InfoOptions& options) {
  ViewOptions view;
  view.scene = options.scene;
  view.time = options.time;
  auto scene = loadSceneFor(view);
  if (!scene) {
    std::fprintf(stderr, "specula: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  nlohmann::json j = describe(*scene);
  const auto size = parseSize(options.size);
  if (!size) {
    std::fprintf(stderr, "specula: %s\n", size.error().message.c_str());
    return kExitBadInput;
  }
  RenderSettings settings;
  settings.width = size->width;
  settings.height = size->height;
  if (Status set = options.settings.apply(settings); !set) {
    std::fprintf(stderr, "specula: %s\n", set.error().message.c_str());
    return kExitBadInput;
  }
  const RenderPlan plan = planRender(*scene, settings);
  j["plan"] = planJson(plan);
  if (options.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    printText(j);
    std::printf("%s", formatPlanText(plan).c_str());
  }
  return kExitOk;
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print a scene's triangles, objects, lights, cameras and reflectors");
  cmd->add_option("scene", options->scene, "glTF scene (.gltf or .glb); default: the default scene");
  cmd->add_flag("--json", options->json, "Print one JSON object instead of text");
  cmd->add_option("--time", options->time, "Animation time in seconds (moves the planes)")
      ->check(rangeValidator(kTimeRange));
  cmd->add_option("--size", options->size, "The render plan's output size")
      ->default_str("512x512")
      ->check(sizeValidator());
  // The render plan's settings: those of `specula render`.
  addRenderSettingOptions(*cmd, options->settings);
  return [options] { return runInfo(*options); };
}

}  // namespace specula::app
