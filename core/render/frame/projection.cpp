// Reversed-Z projection matrices (see projection.h).
#include "core/render/frame/projection.h"

#include <cmath>

namespace specula {

glm::mat4 projectionMatrix(const Camera& camera, float aspect) {
  glm::mat4 m(0.0f);  // m[column][row]
  const float n = camera.znear;
  if (camera.perspective) {
    const float f = 1.0f / std::tan(0.5f * camera.yfov);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][3] = -1.0f;  // w_clip = -z_view
    if (camera.zfar > n) {
      const float farPlane = camera.zfar;
      // depth = (A z + B) / -z with depth(-n) = 1 and depth(-far) = 0.
      m[2][2] = n / (farPlane - n);
      m[3][2] = n * farPlane / (farPlane - n);
    } else {
      m[2][2] = 0.0f;  // the limit far -> infinity: depth = n / -z
      m[3][2] = n;
    }
    return m;
  }
  const float farPlane = camera.zfar > n ? camera.zfar : kDefaultOrthographicFar;
  m[0][0] = 1.0f / (camera.ymag * aspect);
  m[1][1] = 1.0f / camera.ymag;
  m[2][2] = 1.0f / (farPlane - n);  // depth = (z + far) / (far - n)
  m[3][2] = farPlane / (farPlane - n);
  m[3][3] = 1.0f;
  return m;
}

glm::vec2 pixelCenterNdc(int x, int y, int width, int height) {
  return {(static_cast<float>(x) + 0.5f) / static_cast<float>(width) * 2.0f - 1.0f,
          1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(height) * 2.0f};
}

}  // namespace specula
