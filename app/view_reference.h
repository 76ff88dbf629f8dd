// ReferenceJob: the ray-traced reference of one view, on a background thread so that the viewer
// keeps drawing; progress, cancel, and the comparison with the rasterized frame it was started
// from (PSNR over all pixels and over the reflective ones). No GL, no window system.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/image/image.h"
#include "core/metrics/metrics.h"
#include "core/reference/reference_tracer.h"
#include "core/scene/scene.h"

namespace specula::app {

struct ReferenceOutcome {
  Image render;       // the rasterized frame the job started from
  Image reference;    // the ray tracer's image of the same view
  Image difference;   // false-colour difference (core/metrics differenceImage)
  Image mask;         // the reference's reflective pixels (ReferenceMask::toImage)
  View view;          // what was traced: the view, the depth and the scene's time
  int depth = 0;
  float time = 0.0f;
  Comparison comparison;  // masked = the reference's reflective pixels
  double seconds = 0.0;
  std::string error;  // set when tracing failed (or was cancelled); the images are then empty
};

class ReferenceJob {
 public:
  ReferenceJob() = default;
  ~ReferenceJob();  // cancels and joins
  ReferenceJob(const ReferenceJob&) = delete;
  ReferenceJob& operator=(const ReferenceJob&) = delete;

  // Starts tracing `scene` (copied, at its current time) from `view` at the render's size with
  // `depth` reflection bounces. A running job is cancelled first.
  void start(const Scene& scene, const View& view, int depth, Image render);
  void cancel();  // stops a running job; its outcome carries the error "cancelled"

  bool running() const { return mRunning.load(); }
  float progress() const { return mProgress.load(); }
  // The outcome once, when a job has finished since the last call.
  std::optional<ReferenceOutcome> takeOutcome();

 private:
  void join();

  std::thread mThread;
  std::atomic<bool> mRunning{false};
  std::atomic<bool> mCancel{false};
  std::atomic<float> mProgress{0.0f};
  std::mutex mMutex;
  std::optional<ReferenceOutcome> mOutcome;  // guarded by mMutex
};

}  // namespace specula::app
