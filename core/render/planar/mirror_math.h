// The geometry of planar reflection views: reflection matrices, oblique near planes for
// reversed-Z projections (Lengyel 2005), frustum planes, polygon clipping and screen bounds
// for culling reflection-tree nodes. Pure math on GLM; no GL.
//
// Conventions: planes are glm::vec4 (a, b, c, d) meaning a*x + b*y + c*z + d >= 0 is inside
// (kept). Clip space is GL's with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and reversed
// Z: near at z_c = w_c, far at z_c = 0 (core/render/frame/projection.h).
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace specula {

// The world-space reflection in the plane n . x = d (n unit): x' = x - 2 (n . x - d) n.
// Its determinant is -1, so it flips the winding of every triangle.
glm::mat4 reflectionMatrix(const glm::vec3& n, float d);

// The plane (a, b, c, d) of points on the side n points to: n . x - d >= 0.
glm::vec4 planeFromNormalDistance(const glm::vec3& n, float d);

// Transforms a plane by a point transform `m` (world -> view, say): the plane of the images.
glm::vec4 transformPlane(const glm::mat4& m, const glm::vec4& plane);

// Relative depth resolution (distance step / distance, at farDistance) below which an oblique
// projection is refused: float depth near the oblique near plane loses the reversed-Z property
// of constant relative precision (derivation in core/render/README.md).
inline constexpr float kObliqueMaxDepthError = 1e-4f;

// Replaces the near plane of the reversed-Z perspective `projection` by `viewPlane` (view
// space, inside = kept), so that geometry behind a mirror is clipped for free and depth keeps
// its range. `farDistance` (view-space depth, > znear) bounds what the view must contain; the
// new far plane passes through the far corner of that frustum opposite the plane, as in
// Lengyel's method. Returns nothing when the construction degenerates (the plane nearly
// through the eye, grazing, or not cutting the frustum) or when the depth resolution at
// farDistance would be coarser than `maxDepthError`: then clip with a clip distance.
std::optional<glm::mat4> obliqueProjection(const glm::mat4& projection, const glm::vec4& viewPlane,
                                           float farDistance,
                                           float maxDepthError = kObliqueMaxDepthError);

// The view frustum of `viewProj` (world -> clip) as inside-positive world planes: left,
// right, bottom, top, near, and far when the projection has a finite far plane.
// `ndcMin`/`ndcMax` narrow the sides to a sub-rectangle of normalised device coordinates.
std::vector<glm::vec4> frustumPlanes(const glm::mat4& viewProj, glm::vec2 ndcMin = glm::vec2(-1.0f),
                                     glm::vec2 ndcMax = glm::vec2(1.0f), bool finiteFar = false);

// Sutherland-Hodgman clipping of a convex or concave planar polygon against each plane in
// turn; the result may be empty.
std::vector<glm::vec3> clipPolygon(std::vector<glm::vec3> polygon, const std::vector<glm::vec4>& planes);

// Pixel rectangle [x0, x1) x [y0, y1) with y = 0 at the BOTTOM (GL window coordinates).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(width()) * height(); }
  PixelRect intersect(const PixelRect& o) const;
  bool operator==(const PixelRect&) const = default;
};

// The screen bounds of world points already clipped to the near plane (w > 0), in a
// `width` x `height` viewport, grown by one pixel for rasterisation rules and clamped.
PixelRect screenBounds(const std::vector<glm::vec3>& points, const glm::mat4& viewProj, int width,
                       int height);

// Normalised device coordinates of a pixel rectangle's edges.
void rectToNdc(const PixelRect& r, int width, int height, glm::vec2& ndcMin, glm::vec2& ndcMax);

// True when the sphere is at least partly inside every plane.
bool sphereInside(const glm::vec3& centre, float radius, const std::vector<glm::vec4>& planes);

}  // namespace specula
