// The level-of-detail choice's math (see lod_select.h).
#include "core/render/frame/lod_select.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace specula {

float pixelsPerWorldUnit(const PassView& view, int gridWidth, int gridHeight,
                         const glm::vec3& centre, float radius) {
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  const glm::vec3 c = glm::vec3(view.viewMatrix * glm::vec4(centre, 1.0f));
  if (view.paraboloid || view.ball) {
    // Texels per radian: 1/2 of texelsPerUv at a paraboloid's or ball's centre, growing
    // towards the rim (the ball's tangential scale without bound): twice the centre's value,
    // as the paraboloid has it over the part it draws.
    const float texelsPerUnit =
        view.paraboloid ? view.paraboloid->texelsPerUv : view.ball->texelsPerUnit;
    const float distance = glm::length(c) - radius;
    return distance > 0.0f ? texelsPerUnit / distance : kInfinity;
  }
  const glm::mat4& p = view.projection;
  // Pixels per unit of x and y at view depth 1 (perspective) or anywhere (orthographic): the
  // projection's scale times half the grid. An oblique near plane changes only the z row.
  const float scale = std::max(std::abs(p[0][0]) * 0.5f * static_cast<float>(gridWidth),
                               std::abs(p[1][1]) * 0.5f * static_cast<float>(gridHeight));
  const bool perspective = p[2][3] != 0.0f;  // w depends on z
  if (!perspective) return scale;
  const float depth = -c.z - radius;
  return depth > 0.0f ? scale / depth : kInfinity;
}

float lodPixelBudget(float pixels, int level) {
  if (level < 1 || !(pixels > 0.0f)) return 0.0f;
  return pixels * std::ldexp(1.0f, std::min(level, 31) - 1);
}

float maxScale(const glm::mat4& world) {
  return std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])),
                   glm::length(glm::vec3(world[2]))});
}

}  // namespace specula
