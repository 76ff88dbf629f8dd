// The measurement loop of one configuration (see measure.h).
#include "core/bench/measure.h"

#include <chrono>

namespace specula::bench {

Result<Measurement> measureConfiguration(SceneRenderer& renderer, const Scene& scene,
                                         const View& view, const RenderSettings& settings,
                                         const CachedReference* reference,
                                         const MeasureOptions& options) {
  Measurement m;
  const std::uint64_t errorsBefore = options.context ? options.context->glErrorCount() : 0;
  const int total = options.warmup + options.frames;
  for (int i = 0; i < total; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    if (auto drawn = renderer.draw(scene, view, settings); !drawn)
      return drawn.error();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i >= options.warmup) {
      m.cpuMs.push_back(ms);
      m.gpuMs.push_back(renderer.lastStats().gpuMs);
    }
    if (options.checkEveryFrame && i + 1 < total &&
        countNonFinitePixels(renderer.readColor()) > 0)
      ++m.nonFiniteFrames;
    if (options.onFrame) options.onFrame();
  }
  m.stats = renderer.lastStats();
  m.plan = renderer.lastPlan() ? *renderer.lastPlan() : planRender(scene, settings);
  m.image = renderer.readColor();
  m.nonFinitePixels = countNonFinitePixels(m.image);
  if (m.nonFinitePixels > 0) ++m.nonFiniteFrames;
  if (options.context) m.glErrors = options.context->glErrorCount() - errorsBefore;
  if (reference) {
    auto comparison = compareImages(m.image, reference->image, &reference->mask);
    if (!comparison) return comparison.error();
    m.comparison = std::move(comparison).value();
  }
  return m;
}

}  // namespace specula::bench
