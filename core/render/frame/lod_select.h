// Which level of detail a reflection view draws an object at (core/render/README.md, "LOD"):
// how large a world-space length looks in the view's grid, and the pixel budget of a recursion
// level. Pure math on PassView; no GL.
#pragma once

#include <glm/glm.hpp>

#include "core/render/passes/forward_pass.h"

namespace specula {

// Pixels (texels of the view's grid, gridWidth x gridHeight) that a world-space length at the
// nearest point of the sphere (centre, radius; world space) covers at most, per world unit:
// perspective views use the view-space depth of that point (a length off the axis looks no
// smaller), orthographic ones no distance at all, paraboloid halves the distance (uv per radian
// is at most 1). Infinity when the sphere reaches the eye's plane (or the eye): draw it in full.
float pixelsPerWorldUnit(const PassView& view, int gridWidth, int gridHeight,
                         const glm::vec3& centre, float radius);

// The error a view at recursion `level` may show, in its grid's pixels: 0 for the main view
// (level 0 is always drawn in full), `pixels` at level 1 and twice as much per further level.
// Why it grows: a level-L image is seen only through L mirrors, each of which shows it
// dimmer (reflectivity) and, on curved or narrowed reflectors, smaller; a geometric error of a
// few texels there moves fewer screen pixels than the same error one level up, and the
// triangles of deeper levels are the ones that multiply (every view redraws the scene).
float lodPixelBudget(float pixels, int level);

// The largest scale factor of a local -> world matrix (the longest column of its 3x3 part): a
// local length of 1 is at most this long in the world.
float maxScale(const glm::mat4& world);

}  // namespace specula
