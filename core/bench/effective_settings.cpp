// Effective settings: what of a RenderSettings changes a frame (see effective_settings.h).
#include "core/bench/effective_settings.h"

#include <algorithm>

#include "core/render/frame/render_plan.h"
#include "core/render/planar/reflection_tree.h"

namespace specula::bench {
namespace {

bool anyObject(const Scene& scene, bool (*test)(const Scene&, const Object&)) {
  return std::any_of(scene.objects.begin(), scene.objects.end(),
                     [&](const Object& o) { return test(scene, o); });
}

bool glossyReflector(const Scene& scene, const Object& o) {
  return (traceablePlanar(scene, o) || traceableCurved(scene, o)) && o.roughness > 0.0f;
}

// The curved method's own options, reset where the method in effect does not read them.
void resetCurvedOptions(const RenderSettings& defaults, bool glossy, RenderSettings& s) {
  if (s.curved != CurvedMethod::ViewIndependent) {
    s.envMap = defaults.envMap;
    s.envSize = defaults.envSize;
    s.envCorrection = defaults.envCorrection;
    s.envUpdate = defaults.envUpdate;
  }
  if (s.envUpdate != EnvUpdate::TimeSliced) s.envSlice = defaults.envSlice;
  if (s.curved != CurvedMethod::ViewDependent) s.sphereProjection = defaults.sphereProjection;
  if (s.curved != CurvedMethod::ViewDependent || s.sphereProjection == SphereProjection::Ball)
    s.sphereFov = defaults.sphereFov;
  // The traced method reads no samples where it meets no glossy hit (scene_renderer.cpp).
  if (s.curved != CurvedMethod::Traced || !s.gloss || !glossy) s.traceSamples = defaults.traceSamples;
}

}  // namespace

RenderSettings effectiveSettings(const Scene& scene, const RenderSettings& settings,
                                 bool canTrace) {
  const RenderSettings defaults;
  RenderSettings s = settings;
  s.maxDepth = settings.effectiveDepth(scene.defaultDepth);
  s.frameBudget = defaults.frameBudget;
  const bool planar = anyObject(scene, traceablePlanar);
  const bool curved = anyObject(scene, traceableCurved);
  if (s.maxDepth == 0 || (!planar && !curved)) {
    // Only the main view is drawn: the same frame whatever the reflection settings say.
    RenderSettings bare;
    bare.width = s.width;
    bare.height = s.height;
    bare.maxDepth = s.maxDepth;
    return bare;
  }
  const bool stencil = s.method == ReflectionMethod::Stencil;
  s.curved = stencil || !curved ? CurvedMethod::None : chooseCurved(scene, s, canTrace).method;
  const bool glossy = !stencil && anyObject(scene, glossyReflector);
  if (!glossy) s.gloss = defaults.gloss;
  if (!glossy || !s.gloss) s.glossFilter = defaults.glossFilter;
  resetCurvedOptions(defaults, glossy, s);
  if (stencil) s.mapSize = defaults.mapSize;
  if (s.method != ReflectionMethod::ReflectionTracing || !s.culling) s.areaScaling = defaults.areaScaling;
  if (!s.lod) s.lodPixels = defaults.lodPixels;
  return s;
}

namespace {

// Other values of `field` than the one in `settings`, in range: every other choice of an enum,
// the other boolean, and a number moved towards the far end of its range.
std::vector<RenderSettings> otherValues(const RenderSettings& settings, const SettingField& field) {
  std::vector<RenderSettings> others;
  RenderSettings s = settings;
  switch (field.kind) {
    case SettingKind::Bool:
      s.*field.boolMember = !(settings.*field.boolMember);
      others.push_back(s);
      break;
    case SettingKind::Enum:
      for (int i = 0; i < static_cast<int>(field.choices.size()); ++i) {
        if (i == field.getIndex(settings)) continue;
        field.setIndex(s, i);
        others.push_back(s);
      }
      break;
    case SettingKind::Int: {
      const int v = settings.*field.intMember;
      s.*field.intMember = v < field.max ? v + 1 : v - 1;
      others.push_back(s);
      break;
    }
    case SettingKind::Float: {
      const float v = settings.*field.floatMember;
      s.*field.floatMember = v < 0.5 * (field.min + field.max) ? static_cast<float>(field.max)
                                                               : static_cast<float>(field.min);
      others.push_back(s);
      break;
    }
  }
  return others;
}

}  // namespace

bool settingHasEffect(const Scene& scene, const RenderSettings& settings, const SettingField& field,
                      bool canTrace) {
  const RenderSettings now = effectiveSettings(scene, settings, canTrace);
  for (const RenderSettings& other : otherValues(settings, field))
    if (effectiveSettings(scene, other, canTrace) != now) return true;
  return false;
}

std::vector<std::size_t> sameAsFirst(const Scene& scene, const std::vector<RenderSettings>& settings,
                                     bool canTrace) {
  std::vector<RenderSettings> effective;
  for (const RenderSettings& s : settings) effective.push_back(effectiveSettings(scene, s, canTrace));
  std::vector<std::size_t> first(settings.size());
  for (std::size_t i = 0; i < settings.size(); ++i)
    first[i] = static_cast<std::size_t>(
        std::find(effective.begin(), effective.begin() + static_cast<std::ptrdiff_t>(i) + 1, effective[i]) -
        effective.begin());
  return first;
}

}  // namespace specula::bench
