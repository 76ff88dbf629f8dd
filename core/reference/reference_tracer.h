// The reference: a Whitted-style ray tracer on Embree 3 over the same Scene, reproducing
// core/SHADING.md so that differences from the rasterizer come from the reflection method alone.
// Depends on core/scene, core/image and core/trace (texture sampling); never on GL
// or core/render.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "core/base/result.h"
#include "core/image/image.h"
#include "core/scene/scene.h"

namespace specula {

struct ReferenceSettings {
  int width = 512;
  int height = 512;
  // Maximum recursion depth, as in the rasterizer: 0 = no reflections (reflectors show their
  // non-reflective part only), 1 = reflections with no reflections inside them, ...
  int depth = 2;
  // Samples per pixel. 1 = one ray through each pixel centre (the rasterizer's sampling);
  // N > 1 = N stratified jittered samples with a fixed seed, averaged (a box filter).
  int samplesPerPixel = 1;
  // Rays per glossy bounce: glossy reflectors (roughness > 0) average this many samples of
  // the lobe of core/SHADING.md "Glossy lobe" at each glossy hit, with fixed seeds.
  int glossSamples = 16;
  // Called from worker threads with the fraction done in [0, 1]; may be empty.
  std::function<void(float)> progress;
  // Set to true from another thread to stop early; render() then returns an error.
  const std::atomic<bool>* cancel = nullptr;
};

// Per pixel: which reflector the primary ray hit (object index + 1, 0 = none or not a
// reflector) and how many reflection bounces its deepest traced path made.
struct ReferenceMask {
  int width = 0;
  int height = 0;
  std::vector<std::int32_t> reflector;  // row 0 = top
  std::vector<std::uint8_t> pathDepth;
  bool reflective(int x, int y) const {
    return reflector[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x)] > 0;
  }
  // As an image: R = reflector index + 1, G = path depth, B = 1 where reflective, A = 1.
  Image toImage() const;
};

struct ReferenceResult {
  Image image;          // linear RGBA, alpha 1
  ReferenceMask mask;
  std::uint64_t rays = 0;  // every ray cast (primary and reflected)
  double seconds = 0.0;    // wall time of the trace, excluding the BVH build
  double buildSeconds = 0.0;
};

class ReferenceTracer {
 public:
  ~ReferenceTracer();
  ReferenceTracer(const ReferenceTracer&) = delete;
  ReferenceTracer& operator=(const ReferenceTracer&) = delete;

  // Builds the Embree scene from `scene` at its current time (object world matrices).
  // Keeps a pointer to `scene`, which must outlive the tracer and not change.
  static Result<std::unique_ptr<ReferenceTracer>> create(const Scene& scene);

  // Traces `view`. Thread-safe for concurrent calls on one tracer.
  Result<ReferenceResult> render(const View& view, const ReferenceSettings& settings) const;

  // The radiance along one ray (world space, `direction` unit), for tests. `depth` as above.
  glm::vec3 trace(const glm::vec3& origin, const glm::vec3& direction, int depth) const;

  struct Impl;

 private:
  explicit ReferenceTracer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> mImpl;
};

// The primary ray through a point of the image plane, shared with the rasterizer's projection
// (core/SHADING.md "Camera"): (px, py) in pixels from the top-left corner, so the centre of
// pixel (x, y) is (x + 0.5, y + 0.5). `direction` is unit length, in world space.
void primaryRay(const View& view, int width, int height, float px, float py, glm::vec3& origin,
                glm::vec3& direction);

}  // namespace specula
