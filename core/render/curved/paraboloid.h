// Dual-paraboloid environment maps (core/SHADING.md, "Paraboloid maps"): the mapping between
// a world direction from the map's centre and a texel, shared by the renders (the forward
// pass's tessellated variant), the lookup in the forward shader and the tests. The axis is
// world +Y: half 0 holds the directions with y >= 0 (looking up), half 1 the others. The two
// halves are stored side by side in one 2N x N texture, half h in columns h*N .. h*N + N - 1.
// Each half is slightly oversized (a border of kParaboloidBorder texels beyond the rim) so that
// bilinear lookups at the rim read rendered texels of their own half. Pure math on GLM; no GL.
#pragma once

#include <glm/glm.hpp>

#include "core/render/planar/mirror_math.h"

namespace specula {

// Texels of each half beyond the hemisphere's rim (|uv| = 1), filled by the render.
inline constexpr int kParaboloidBorder = 2;
// Smallest half size: below it the border would take a large part of the half.
inline constexpr int kMinParaboloidSize = 8;

// What the forward pass needs to rasterise a paraboloid half (ForwardPass, PassView): the
// projection replaces PassView::projection; it is applied to the view-space position p
// (the view matrix may mirror: planar reflections inside the half).
struct ParaboloidProjection {
  float extent = 1.0f;  // s: the half's square spans uv in [-s, s] (paraboloidExtent)
  float znear = 0.01f;  // depth = znear / |p| (reversed Z; closer than znear is clipped)
  // cos of the widest angle from the half's axis that is still drawn (gl_ClipDistance[1]): a
  // little more than the oversized square's inscribed circle, never the other pole.
  float cosWidest = -0.1f;
  // Tessellation (ForwardPass): texels per unit of uv, to measure an edge's error in texels.
  float texelsPerUv = 64.0f;
};

// s = size / (size - 2 * kParaboloidBorder): the rim lies kParaboloidBorder texels inside the
// half's edge. Precondition: size >= kMinParaboloidSize.
float paraboloidExtent(int size);

// The projection for halves of `size` texels with near distance `znear`.
ParaboloidProjection paraboloidProjection(int size, float znear);

// World -> view of half `half` (0 or 1) from `centre`: the view looks down -Z along +Y world
// (half 0) or -Y (half 1), x along world +X, right-handed (so winding and culling work as in
// any view).
glm::mat4 paraboloidViewMatrix(const glm::vec3& centre, int half);

// The half a direction (any length > 0) falls in.
int paraboloidHalf(const glm::vec3& direction);

// Paraboloid coordinates of a direction in half `half`: uv = (x, y) / (1 - z) of the unit
// direction in that half's view space (|uv| = 1 on the rim, 0 on the axis).
glm::vec2 paraboloidUv(const glm::vec3& direction, int half);

// Texture coordinates in [0, 1]^2 of the whole 2N x N texture for a direction: where the
// forward shader's lookup samples.
glm::vec2 paraboloidTexcoord(const glm::vec3& direction, int size);

// The inverse: the unit world direction at texture coordinates `st` of the whole texture (the
// half is the one `st.x` falls in). Defined over the whole half, border included.
glm::vec3 paraboloidDirection(const glm::vec2& st, int size);

// The image of a sphere (view-space centre of a half's view, eye at the origin) in that half:
// the cone of directions it covers is a circle on the sphere of directions, and the paraboloid
// (a stereographic projection) maps circles to circles, so the image is the disc with centre
// `centreUv` and radius `radiusUv`. False when it is unbounded (the eye in the sphere, or the
// cone reaching the back pole).
bool paraboloidSphereImage(const glm::vec3& viewCentre, float radius, glm::vec2& centreUv,
                           float& radiusUv);

// The pixels of a size x size half that the sphere can cover: its image's bounding box grown
// by one texel and clamped; the whole half when the image is unbounded.
PixelRect paraboloidSphereBounds(const glm::vec3& viewCentre, float radius, int size);

}  // namespace specula
