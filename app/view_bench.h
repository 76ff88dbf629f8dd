// LiveBench: the viewer's small bench of the current view (Bench panel, B key, script `bench`):
// the current settings and their neighbours (core/bench/neighbours.h), one configuration per
// viewer frame, each rendered by a renderer of its own (the viewer's keeps its maps, cube-map
// generations and history) for a few warm-up and timed frames; its median CPU time and
// reflective-pixel PSNR against the ray-traced reference of the same view become a point of
// the error-against-time chart (core/bench/chart.h), redrawn as each one comes in, with the
// Pareto front. GL through SceneRenderer; no window system.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/bench/reference_cache.h"
#include "core/bench/results.h"
#include "core/image/image.h"
#include "core/render/frame/render_settings.h"
#include "core/render/scene_renderer.h"
#include "core/scene/scene.h"

namespace specula::app {

class LiveBench {
 public:
  static constexpr int kWarmupFrames = 2;  // maps allocated, environment maps settled
  static constexpr int kTimedFrames = 5;

  // Starts a bench of `view` with `settings` and their neighbours against `reference` (and its
  // reflective-pixel `mask`), traced for this view at the settings' size and effective depth.
  // Errors: a reference of another size, or no renderer for the scene.
  Status start(const Scene& scene, const View& view, const RenderSettings& settings,
               const Image& reference, const Image& mask);
  void cancel();
  // Cancels and drops the renderer made for the scene the bench ran on: for a new scene.
  void forgetScene();

  // Measures the next configuration (kWarmupFrames + kTimedFrames frames). False when nothing
  // was left to do. A configuration that fails becomes a row without a point and its message.
  bool step(const Scene& scene);

  bool running() const { return mNext < mCombinations.size(); }
  bool started() const { return !mCombinations.empty(); }
  std::size_t done() const { return mNext; }
  std::size_t total() const { return mCombinations.size(); }
  // Rows measured so far, the current settings first; Pareto marks up to date.
  const std::vector<bench::BenchRow>& rows() const { return mRows; }
  const std::vector<std::string>& errors() const { return mErrors; }
  // The chart of the rows so far; an error only when the font cannot be opened.
  Result<Image> chart(int width, int height) const;

 private:
  std::unique_ptr<SceneRenderer> mRenderer;
  View mView;
  RenderSettings mSettings;
  bench::CachedReference mReference;  // the reference image and its reflective-pixel mask
  std::string mSceneName;
  std::vector<bench::Combination> mCombinations;
  std::size_t mNext = 0;
  std::vector<bench::BenchRow> mRows;
  std::vector<std::string> mErrors;
};

}  // namespace specula::app
