// The world-space box of a mesh placed by a world matrix: its local bounds' eight corners
// transformed, so it costs 8 points whatever the mesh's size. Depends on scene/scene.h only.
#pragma once

#include <glm/glm.hpp>

#include "core/scene/scene.h"

namespace specula {

Aabb worldBox(const Mesh& mesh, const glm::mat4& world);

}  // namespace specula
