#include "core/bench/neighbours.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/render/frame/settings_io.h"

namespace specula::bench {
namespace {

// The smallest map a neighbour halves to: below it a reflection is a blur of a few texels.
constexpr int kSmallestMap = 16;
// The cut-off a neighbour of "off" tries: one screen pixel's worth of reflected light.
constexpr const char* kCutoffOn = "1";

void addIfField(std::vector<Combination>& out, const char* key, const std::string& value) {
  if (const SettingField* field = findSettingField(key)) out.push_back({{field->name, value}});
}

}  // namespace

std::vector<Combination> neighbourCombinations(const RenderSettings& current, int effectiveDepth,
                                               int mapMax) {
  std::vector<Combination> out;
  out.push_back({});
  if (effectiveDepth > 0) addIfField(out, "maxDepth", std::to_string(effectiveDepth - 1));
  if (effectiveDepth < kMaxReflectionDepth) addIfField(out, "maxDepth", std::to_string(effectiveDepth + 1));
  addIfField(out, "culling", current.culling ? "off" : "on");
  if (mapMax / 2 >= kSmallestMap) addIfField(out, "mapSize", std::to_string(mapMax / 2));

  // The savings (LOD, area scaling), where this build has them: flipped.
  for (const char* key : {"lod", "areaScaling"}) {
    const SettingField* field = findSettingField(key);
    if (field == nullptr || field->kind != SettingKind::Bool) continue;
    out.push_back({{field->name, current.*(field->boolMember) ? "off" : "on"}});
  }
  if (const SettingField* field = findSettingField("cutoff"); field && field->kind == SettingKind::Float) {
    out.push_back({{field->name, current.*(field->floatMember) > 0.0f ? "0" : kCutoffOn}});
  }

  // The baselines: the other planar methods.
  const SettingField* method = findSettingField("method");
  for (ReflectionMethod m : {ReflectionMethod::ReflectionTracing, ReflectionMethod::Stencil,
                             ReflectionMethod::Traditional}) {
    if (m != current.method && method != nullptr) out.push_back({{method->name, toString(m)}});
  }
  return out;
}

}  // namespace specula::bench
