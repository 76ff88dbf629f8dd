// Dual-paraboloid mapping (see paraboloid.h). The forward shader's GLSL
// (core/render/passes/forward_pass.cpp, paraboloidFetch and the tessellation evaluation shader) is
// the same arithmetic.
#include "core/render/curved/paraboloid.h"

#include <algorithm>
#include <cmath>

#include "core/base/check.h"

namespace specula {
namespace {

// Rows of each half's view rotation: x, y, z of the view in world coordinates.
glm::mat3 halfBasis(int half) {
  SPECULA_CHECK(half == 0 || half == 1);
  // Half 0: -Z = +Y world, x = +X, y = z cross x = +Z. Half 1: -Z = -Y, x = +X, y = -Z.
  const glm::vec3 x(1, 0, 0);
  const glm::vec3 z = half == 0 ? glm::vec3(0, -1, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 y = glm::cross(z, x);
  return glm::mat3(x, y, z);  // columns: the view axes in world coordinates
}

}  // namespace

float paraboloidExtent(int size) {
  SPECULA_CHECK(size >= kMinParaboloidSize);
  return static_cast<float>(size) / static_cast<float>(size - 2 * kParaboloidBorder);
}

ParaboloidProjection paraboloidProjection(int size, float znear) {
  ParaboloidProjection p;
  p.extent = paraboloidExtent(size);
  p.znear = znear;
  // Keep |uv| <= 1.25 s: beyond the texels' inscribed circle with a margin for the clipped
  // edges' interpolation; cos(2 atan(k)) = (1 - k^2) / (1 + k^2).
  const float k = 1.25f * p.extent;
  p.cosWidest = (1.0f - k * k) / (1.0f + k * k);
  p.texelsPerUv = 0.5f * static_cast<float>(size) / p.extent;
  return p;
}

glm::mat4 paraboloidViewMatrix(const glm::vec3& centre, int half) {
  const glm::mat3 axes = halfBasis(half);
  const glm::mat3 rotation = glm::transpose(axes);  // world -> view
  glm::mat4 view(rotation);
  view[3] = glm::vec4(-(rotation * centre), 1.0f);
  return view;
}

int paraboloidHalf(const glm::vec3& direction) { return direction.y >= 0.0f ? 0 : 1; }

glm::vec2 paraboloidUv(const glm::vec3& direction, int half) {
  const glm::vec3 d = glm::transpose(halfBasis(half)) * glm::normalize(direction);
  return glm::vec2(d.x, d.y) / (1.0f - d.z);
}

glm::vec2 paraboloidTexcoord(const glm::vec3& direction, int size) {
  const int half = paraboloidHalf(direction);
  const glm::vec2 st = 0.5f + 0.5f * paraboloidUv(direction, half) / paraboloidExtent(size);
  return glm::vec2((st.x + static_cast<float>(half)) * 0.5f, st.y);
}

glm::vec3 paraboloidDirection(const glm::vec2& st, int size) {
  const int half = st.x >= 0.5f ? 1 : 0;
  const glm::vec2 local(st.x * 2.0f - static_cast<float>(half), st.y);
  const glm::vec2 uv = (local * 2.0f - 1.0f) * paraboloidExtent(size);
  const float r2 = glm::dot(uv, uv);
  // The inverse of uv = (x, y) / (1 - z) on the unit sphere.
  const glm::vec3 view(2.0f * uv.x, 2.0f * uv.y, -(1.0f - r2));
  return halfBasis(half) * (view / (1.0f + r2));
}

bool paraboloidSphereImage(const glm::vec3& viewCentre, float radius, glm::vec2& centreUv,
                           float& radiusUv) {
  const float dist = glm::length(viewCentre);
  if (!(dist > radius)) return false;
  const float fromAxis = std::acos(std::clamp(-viewCentre.z / dist, -1.0f, 1.0f));
  const float halfAngle = std::asin(std::clamp(radius / dist, 0.0f, 1.0f));
  constexpr float kPi = 3.14159265358979f;
  if (fromAxis + halfAngle >= kPi * 0.999f) return false;
  // The cone's two directions in the plane of the axis and the centre: the image's diameter
  // (the first may lie across the axis: a negative radius along the azimuth).
  const float nearRadius = std::tan(0.5f * (fromAxis - halfAngle));
  const float farRadius = std::tan(0.5f * (fromAxis + halfAngle));
  const glm::vec2 xy(viewCentre.x, viewCentre.y);
  const float len = glm::length(xy);
  const glm::vec2 azimuth = len > 0.0f ? xy / len : glm::vec2(1.0f, 0.0f);
  centreUv = azimuth * (0.5f * (nearRadius + farRadius));
  radiusUv = 0.5f * (farRadius - nearRadius);
  return true;
}

PixelRect paraboloidSphereBounds(const glm::vec3& viewCentre, float radius, int size) {
  const PixelRect whole{0, 0, size, size};
  glm::vec2 centre;
  float r = 0.0f;
  if (!paraboloidSphereImage(viewCentre, radius, centre, r)) return whole;
  const float texelsPerUv = 0.5f * static_cast<float>(size) / paraboloidExtent(size);
  const glm::vec2 lo = (centre - r) * texelsPerUv + 0.5f * static_cast<float>(size);
  const glm::vec2 hi = (centre + r) * texelsPerUv + 0.5f * static_cast<float>(size);
  // Clamped as floats first: an image far outside the half has huge coordinates.
  const auto texel = [&](float v, bool up) {
    const float t = up ? std::ceil(v) + 1.0f : std::floor(v) - 1.0f;
    return static_cast<int>(std::clamp(t, 0.0f, static_cast<float>(size)));
  };
  PixelRect out{texel(lo.x, false), texel(lo.y, false), texel(hi.x, true), texel(hi.y, true)};
  if (out.empty()) return {};
  return out;
}

}  // namespace specula
