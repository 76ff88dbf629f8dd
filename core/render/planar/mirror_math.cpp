// Planar reflection view geometry (see mirror_math.h).
#include "core/render/planar/mirror_math.h"

#include <algorithm>
#include <cmath>

namespace specula {

glm::mat4 reflectionMatrix(const glm::vec3& n, float d) {
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = (r == c ? 1.0f : 0.0f) - 2.0f * n[r] * n[c];
  m[3] = glm::vec4(2.0f * d * n, 1.0f);
  return m;
}

glm::vec4 planeFromNormalDistance(const glm::vec3& n, float d) { return glm::vec4(n, -d); }

glm::vec4 transformPlane(const glm::mat4& m, const glm::vec4& plane) {
  // Planes transform by the inverse transpose of the point transform.
  glm::vec4 p = glm::transpose(glm::inverse(m)) * plane;
  const float len = glm::length(glm::vec3(p));
  return len > 0.0f ? p / len : p;
}

std::optional<glm::mat4> obliqueProjection(const glm::mat4& projection, const glm::vec4& viewPlane,
                                           float farDistance, float maxDepthError) {
  const float len = glm::length(glm::vec3(viewPlane));
  if (!(len > 0.0f) || !(farDistance > 0.0f)) return std::nullopt;
  const glm::vec4 c = viewPlane / len;
  // c.w is the signed distance of the eye from the plane; the kept side must not contain the
  // eye, and an eye (nearly) on the plane leaves depth with no range at all.
  if (!(c.w < -1e-6f * farDistance)) return std::nullopt;
  const float sx = c.x >= 0.0f ? 1.0f : -1.0f;
  const float sy = c.y >= 0.0f ? 1.0f : -1.0f;
  // The corner of the far slice that lies deepest on the kept side (derivation in
  // core/render/README.md: every point of the frustum up to farDistance stays inside).
  const glm::vec4 q(sx * farDistance / projection[0][0], sy * farDistance / projection[1][1],
                    -farDistance, 1.0f);
  const float cq = glm::dot(c, q);
  if (!(cq > 1e-6f * farDistance)) return std::nullopt;
  const float a = farDistance / cq;
  if (!std::isfinite(a) || a <= 0.0f) return std::nullopt;
  // Along a pixel ray at distance t, depth = K + a |c.w| / (t cos) with K the ray's limit at
  // infinity, so one float step (2^-24 near depth 1) spans a distance step of relative size
  // 2^-24 t / (a |c.w|) at worst: too coarse when the eye is nearly on the plane.
  const float depthError = 5.9604645e-8f * farDistance / (a * -c.w);
  if (!(depthError <= maxDepthError)) return std::nullopt;
  // Rows of the projection: row 3 gives w_c = -z_v; the new depth row is row3 - a * c, so
  // w_c - z_c = a (c . v) vanishes on the plane (the new near plane) and z_c = 0 passes
  // through q (the new far plane).
  glm::mat4 m = projection;
  for (int col = 0; col < 4; ++col) m[col][2] = projection[col][3] - a * c[col];
  return m;
}

std::vector<glm::vec4> frustumPlanes(const glm::mat4& viewProj, glm::vec2 ndcMin, glm::vec2 ndcMax,
                                     bool finiteFar) {
  const glm::mat4 t = glm::transpose(viewProj);  // t[i] = row i of viewProj
  const glm::vec4 rx = t[0], ry = t[1], rz = t[2], rw = t[3];
  std::vector<glm::vec4> planes = {
      rx - ndcMin.x * rw,  // x_ndc >= ndcMin.x
      ndcMax.x * rw - rx,  // x_ndc <= ndcMax.x
      ry - ndcMin.y * rw,
      ndcMax.y * rw - ry,
      rw - rz,             // reversed Z: near where z_c = w_c
  };
  if (finiteFar) planes.push_back(rz);
  for (glm::vec4& p : planes) {
    const float len = glm::length(glm::vec3(p));
    if (len > 0.0f) p /= len;
  }
  return planes;
}

std::vector<glm::vec3> clipPolygon(std::vector<glm::vec3> polygon,
                                   const std::vector<glm::vec4>& planes) {
  std::vector<glm::vec3> next;
  for (const glm::vec4& plane : planes) {
    if (polygon.empty()) break;
    next.clear();
    const glm::vec3 n(plane);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const glm::vec3& a = polygon[i];
      const glm::vec3& b = polygon[(i + 1) % polygon.size()];
      const float da = glm::dot(n, a) + plane.w;
      const float db = glm::dot(n, b) + plane.w;
      if (da >= 0.0f) next.push_back(a);
      if ((da >= 0.0f) != (db >= 0.0f)) {
        const float t = da / (da - db);
        next.push_back(a + t * (b - a));
      }
    }
    polygon.swap(next);
  }
  return polygon;
}

PixelRect PixelRect::intersect(const PixelRect& o) const {
  PixelRect r{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  if (r.empty()) r = PixelRect{};
  return r;
}

PixelRect screenBounds(const std::vector<glm::vec3>& points, const glm::mat4& viewProj, int width,
                       int height) {
  if (points.empty()) return {};
  float lx = 1e30f, ly = 1e30f, hx = -1e30f, hy = -1e30f;
  for (const glm::vec3& p : points) {
    const glm::vec4 c = viewProj * glm::vec4(p, 1.0f);
    // Points come clipped to the near plane, but a point exactly on the eye plane can still
    // reach here through rounding; it then spans the whole screen.
    if (!(c.w > 1e-30f)) return PixelRect{0, 0, width, height};
    const float x = (c.x / c.w * 0.5f + 0.5f) * static_cast<float>(width);
    const float y = (c.y / c.w * 0.5f + 0.5f) * static_cast<float>(height);
    lx = std::min(lx, x);
    ly = std::min(ly, y);
    hx = std::max(hx, x);
    hy = std::max(hy, y);
  }
  const auto clampTo = [](float v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0f, static_cast<float>(hi)));
  };
  PixelRect r{clampTo(std::floor(lx) - 1.0f, width), clampTo(std::floor(ly) - 1.0f, height),
              clampTo(std::ceil(hx) + 1.0f, width), clampTo(std::ceil(hy) + 1.0f, height)};
  if (r.empty()) r = PixelRect{};
  return r;
}

void rectToNdc(const PixelRect& r, int width, int height, glm::vec2& ndcMin, glm::vec2& ndcMax) {
  ndcMin = glm::vec2(2.0f * static_cast<float>(r.x0) / static_cast<float>(width) - 1.0f,
                     2.0f * static_cast<float>(r.y0) / static_cast<float>(height) - 1.0f);
  ndcMax = glm::vec2(2.0f * static_cast<float>(r.x1) / static_cast<float>(width) - 1.0f,
                     2.0f * static_cast<float>(r.y1) / static_cast<float>(height) - 1.0f);
}

bool sphereInside(const glm::vec3& centre, float radius, const std::vector<glm::vec4>& planes) {
  for (const glm::vec4& p : planes)
    if (glm::dot(glm::vec3(p), centre) + p.w < -radius) return false;
  return true;
}

}  // namespace specula
