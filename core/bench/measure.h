// One configuration measured: a scene rendered headless from one view with one RenderSettings,
// warm-up frames (maps allocated, shaders compiled, environment maps settled) and then timed
// frames, with each frame's CPU and GPU time, the last frame's statistics, image and render
// plan, the GL errors raised while drawing, the non-finite pixels, and the comparison with a
// reference. The loop `specula bench` and `specula stability` share, and the same loop over the
// plain pass (core/render/passes/plain_pass.h), the floor of every bench row. Needs a current
// context.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/base/result.h"
#include "core/bench/reference_cache.h"
#include "core/gl/context.h"
#include "core/image/image.h"
#include "core/metrics/metrics.h"
#include "core/render/frame/frame_stats.h"
#include "core/render/frame/render_plan.h"
#include "core/render/frame/render_settings.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/plain_pass.h"
#include "core/render/scene_renderer.h"
#include "core/scene/scene.h"

namespace specula::bench {

struct MeasureOptions {
  int warmup = 3;  // untimed frames first
  int frames = 10;  // timed frames, at least 1
  // Read back every frame (warm-up included) and count those with a NaN or Inf pixel, not only
  // the last one. Costs a read-back per frame.
  bool checkEveryFrame = false;
  // GL errors (KHR_debug, gl::Context::glErrorCount) raised during the frames are counted when
  // given.
  const gl::Context* context = nullptr;
  // Called after every frame (progress bars).
  std::function<void()> onFrame;
};

struct Measurement {
  std::vector<double> cpuMs;  // per timed frame: wall time of draw() (it waits for the GPU)
  std::vector<double> gpuMs;  // per timed frame: GPU timestamps
  FrameStats stats;           // the last frame's
  RenderPlan plan;            // planRender() for these settings, what the renderer allocates by
  Image image;                // the last frame
  std::optional<Comparison> comparison;  // against the reference, when one was given
  // The same over the curved reflectors' pixels alone (masked empty when none is seen).
  std::optional<Comparison> curvedComparison;
  std::int64_t nonFinitePixels = 0;      // in the last frame
  int nonFiniteFrames = 0;               // frames with a NaN or Inf pixel (checkEveryFrame: all
                                         // frames read, else the last one only)
  std::uint64_t glErrors = 0;            // with MeasureOptions::context
};

// The reference mask (ReferenceMask::toImage(): R = the hit reflector's object index + 1)
// narrowed to the pixels whose primary ray hit a curved reflector of `scene`.
Image curvedReflectorMask(const Image& mask, const Scene& scene);

// Draws `scene` (at its current time) from `view` until its maps settle
// (SceneRenderer::drawSettled), then options.warmup + options.frames frames.
// `reference`: compared with the last frame on the reference's reflective pixels (its mask),
// and on its curved reflectors' pixels alone.
// Errors: a failed draw() (its error) or a reference of another size; the GL errors up to the
// failure are not returned with it (count them around the call where they matter).
Result<Measurement> measureConfiguration(SceneRenderer& renderer, const Scene& scene,
                                         const View& view, const RenderSettings& settings,
                                         const CachedReference* reference,
                                         const MeasureOptions& options);

// The same warm-up and timed frames of the plain pass: PlainPass::draw of `scene` from `view` at
// width x height, cpuMs its wall time (it waits for the GPU), gpuMs from GPU timestamps around
// it. Fills cpuMs, gpuMs, image, the non-finite counts and glErrors; stats, plan and
// comparison stay empty (the pass has no reflections and is not compared with a reference).
// Preconditions: gpu.checkMatches(scene) succeeded and gpu.updateLights(scene.placedLights())
// was called for the scene's current time. Errors: a failed draw (its error).
Result<Measurement> measurePlain(PlainPass& pass, const GpuScene& gpu, const Scene& scene,
                                 const View& view, int width, int height,
                                 const MeasureOptions& options);

}  // namespace specula::bench
