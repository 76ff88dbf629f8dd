// The view-dependent sphere map's "ball" parameterization (core/SHADING.md, "Ball sphere
// maps"): the classic mirror-ball (GL_SPHERE_MAP) mapping oriented towards the eye, shared by
// the renders (the forward pass's tessellated BALL variant), the lookup in the forward shader
// and the tests. Pure math on GLM; no GL.
//
// Space: the sphere-map view's view space (TreeView::pass.viewMatrix, right-handed, the eye
// along -Z). A unit direction d at angle phi from -Z lands at disk coordinates
// q = d.xy / sqrt(2 (1 - d.z)), |q| = sin(phi / 2): the disk centre looks at the eye, the rim
// circle |q| = 1 is the single direction straight away from it (+Z). A mirror ball seen
// orthographically from -Z shows at disk radius r exactly the texel at radius r, so the map's
// texels are spread evenly over the ball's visible disk (the mapping is Lambert's azimuthal
// equal-area projection: every texel also covers the same solid angle).
#pragma once

#include <glm/glm.hpp>

#include "core/render/planar/mirror_math.h"

namespace specula {

// What the forward pass needs to rasterise a ball map (PassView::ball): it is applied to the
// view-space position p (the view matrix may mirror: planar reflections inside the map).
struct BallProjection {
  // NDC = q * scale: the disk fits the grid's smaller dimension (square texels).
  glm::vec2 scale{1.0f};
  float znear = 0.01f;  // depth = znear / |p| (reversed Z, by distance; closer is clipped)
  // cos of the widest angle from -Z that is still drawn (gl_ClipDistance[1]): the cone of
  // ballCutAngle around +Z, where the mapping is singular, is dropped.
  float cosWidest = -0.999f;
  // Tessellation (ForwardPass): texels per unit of q, to measure an edge's error in texels.
  float texelsPerUnit = 64.0f;
};

// Disk coordinates q of a view-space direction (any length > 0); |q| <= 1. The direction +Z
// itself (the rim) has no single image: it returns a point on the rim.
glm::vec2 ballDisk(const glm::vec3& direction);

// The inverse: the unit view-space direction at disk coordinates q (|q| <= 1).
glm::vec3 ballDirection(const glm::vec2& q);

// Half-angle (radians) of the cone around +Z that a ball map drops, for a reflector of
// bounding radius `radius` whose centre is `eyeDistance` from the eye: the reflector shows
// directions up to pi - asin(radius / eyeDistance) from -Z only, so half of the rest is left
// out, at least kMinBallCut (an eye at or inside the bounding sphere sees every direction).
inline constexpr float kMinBallCut = 0.004f;  // about 0.25 degrees
float ballCutAngle(float radius, float eyeDistance);

// The projection of a gridWidth x gridHeight ball map of a reflector (bounding radius,
// distance of the eye from its centre), near distance `znear`. Preconditions: sizes >= 1.
BallProjection ballProjection(int gridWidth, int gridHeight, float radius, float eyeDistance,
                              float znear);

// The texels of a gridWidth x gridHeight ball map (projection `p`) that a sphere (view-space
// centre, radius) can cover: the bounding box of the annular sector its cone of directions
// maps into, grown by one texel and clamped; the whole grid when the eye is inside it or the
// cone reaches +Z.
PixelRect ballSphereBounds(const glm::vec3& viewCentre, float radius, const BallProjection& p,
                           int gridWidth, int gridHeight);

}  // namespace specula
