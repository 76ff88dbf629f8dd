// The projection shared by the rasterizer and the reference ray tracer, so both see the same
// pixels (core/SHADING.md, "Camera"). Depends on GLM and core/scene/scene.h (Camera) only.
//
// Clip space is GL's with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and reversed Z:
// depth 1 at the near plane, 0 at the far plane (or at infinity). View space is right-handed,
// looking down -Z with +Y up.
#pragma once

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace specula {

// Far plane of an orthographic camera whose zfar is not greater than znear (glTF requires a
// far plane for orthographic cameras; in-memory scenes may leave it 0), in scene units.
inline constexpr float kDefaultOrthographicFar = 1.0e4f;

// View -> clip for `camera` rendered at `aspect` = output width / height.
// Aspect: always the output's; Camera::aspectRatio is ignored so the image is never stretched.
// Perspective: vertical field of view camera.yfov is kept, the horizontal one follows the
// aspect. zfar == 0 (or zfar <= znear) gives an infinite far plane.
// Orthographic: the vertical half extent camera.ymag is kept, the horizontal one is
// ymag * aspect (camera.xmag is ignored). Preconditions: aspect > 0, znear > 0 (perspective).
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

// Normalised device coordinates of the centre of pixel (x, y) of a width x height image with
// row 0 at the TOP: ((x + 0.5) / width * 2 - 1, 1 - (y + 0.5) / height * 2).
glm::vec2 pixelCenterNdc(int x, int y, int width, int height);

}  // namespace specula
