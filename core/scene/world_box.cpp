// World boxes of placed meshes (see world_box.h).
#include "core/scene/world_box.h"

#include <limits>

namespace specula {

Aabb worldBox(const Mesh& mesh, const glm::mat4& world) {
  Aabb box{glm::vec3(std::numeric_limits<float>::max()),
           glm::vec3(-std::numeric_limits<float>::max())};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 local((corner & 1) ? mesh.boundsMax.x : mesh.boundsMin.x,
                          (corner & 2) ? mesh.boundsMax.y : mesh.boundsMin.y,
                          (corner & 4) ? mesh.boundsMax.z : mesh.boundsMin.z);
    const glm::vec3 w(world * glm::vec4(local, 1.0f));
    box.min = glm::min(box.min, w);
    box.max = glm::max(box.max, w);
  }
  return box;
}

}  // namespace specula
