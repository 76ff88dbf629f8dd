// The ball parameterization (see ball_map.h). The forward shaders' GLSL (forward.tesc.glsl,
// forward.tese.glsl, forward.geom.glsl and sphereBallRadiance in forward.frag.glsl) is the same
// arithmetic: change them together.
#include "core/render/curved/ball_map.h"

#include <algorithm>
#include <cmath>

namespace specula {

glm::vec2 ballDisk(const glm::vec3& direction) {
  const float len = glm::length(direction);
  // 2 |p| (|p| - z) = 2 (1 - d.z) |p|^2; its root is 0 only at +Z, where the rim has no point.
  // Towards +Z, |p| - z cancels: (x^2 + y^2) / (|p| + z) keeps its digits (and |q| <= 1).
  const float lateral2 = direction.x * direction.x + direction.y * direction.y;
  const float away = direction.z > 0.0f ? lateral2 / (len + direction.z) : len - direction.z;
  const float denominator = std::sqrt(std::max(2.0f * len * away, 0.0f));
  if (!(denominator > 1e-30f * len)) return glm::vec2(1.0f, 0.0f);
  return glm::vec2(direction.x, direction.y) / denominator;
}

glm::vec3 ballDirection(const glm::vec2& q) {
  const float r2 = std::min(glm::dot(q, q), 1.0f);
  // |q| = sin(phi / 2): cos(phi) = 1 - 2 r^2, sin(phi) = 2 r sqrt(1 - r^2).
  const glm::vec2 xy = 2.0f * std::sqrt(1.0f - r2) * q;
  return glm::vec3(xy, 2.0f * r2 - 1.0f);
}

float ballCutAngle(float radius, float eyeDistance) {
  if (!(eyeDistance > radius) || !(radius > 0.0f)) return kMinBallCut;
  return std::max(0.5f * std::asin(std::clamp(radius / eyeDistance, 0.0f, 1.0f)), kMinBallCut);
}

BallProjection ballProjection(int gridWidth, int gridHeight, float radius, float eyeDistance,
                              float znear) {
  BallProjection p;
  const float w = static_cast<float>(std::max(gridWidth, 1));
  const float h = static_cast<float>(std::max(gridHeight, 1));
  p.scale = glm::vec2(std::min(1.0f, h / w), std::min(1.0f, w / h));
  p.znear = znear;
  p.cosWidest = -std::cos(ballCutAngle(radius, eyeDistance));
  p.texelsPerUnit = 0.5f * std::min(w, h);
  return p;
}

PixelRect ballSphereBounds(const glm::vec3& viewCentre, float radius, const BallProjection& p,
                           int gridWidth, int gridHeight) {
  const PixelRect whole{0, 0, gridWidth, gridHeight};
  constexpr float kPi = 3.14159265358979f;
  const float dist = glm::length(viewCentre);
  if (!(dist > radius)) return whole;
  const float half = std::asin(std::clamp(radius / dist, 0.0f, 1.0f));
  const float fromAxis = std::acos(std::clamp(-viewCentre.z / dist, -1.0f, 1.0f));  // from -Z
  if (fromAxis + half >= kPi * 0.999f) return whole;
  // The cone's directions lie within [fromAxis - half, fromAxis + half] of -Z and, when it
  // does not hold -Z, within asin(sin half / sin fromAxis) of its azimuth; |q| = sin(phi / 2).
  const float outer = std::sin(0.5f * (fromAxis + half));
  glm::vec2 lo(-outer), hi(outer);
  if (fromAxis > half) {
    const float inner = std::sin(0.5f * (fromAxis - half));
    const float azimuth = std::atan2(viewCentre.y, viewCentre.x);
    const float spread = std::asin(std::clamp(std::sin(half) / std::sin(fromAxis), 0.0f, 1.0f));
    lo = glm::vec2(outer);
    hi = glm::vec2(-outer);
    const auto add = [&](float r, float a) {
      const glm::vec2 q = r * glm::vec2(std::cos(a), std::sin(a));
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    };
    for (float a : {azimuth - spread, azimuth + spread}) {
      add(inner, a);
      add(outer, a);
    }
    // The outer arc's extremes along the axes it passes.
    for (int k = -4; k <= 4; ++k) {
      const float a = 0.5f * kPi * static_cast<float>(k);
      if (a > azimuth - spread && a < azimuth + spread) add(outer, a);
    }
  }
  const glm::vec2 size(static_cast<float>(gridWidth), static_cast<float>(gridHeight));
  const glm::vec2 texelLo = (lo * p.scale * 0.5f + 0.5f) * size;
  const glm::vec2 texelHi = (hi * p.scale * 0.5f + 0.5f) * size;
  const auto texel = [](float v, float limit, bool up) {
    const float t = up ? std::ceil(v) + 1.0f : std::floor(v) - 1.0f;
    return static_cast<int>(std::clamp(t, 0.0f, limit));
  };
  PixelRect out{texel(texelLo.x, size.x, false), texel(texelLo.y, size.y, false),
                texel(texelHi.x, size.x, true), texel(texelHi.y, size.y, true)};
  if (out.empty()) return {};
  return out;
}

}  // namespace specula
