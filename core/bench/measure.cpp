// The measurement loop of one configuration and of the plain pass (see measure.h).
#include "core/bench/measure.h"

#include <chrono>
#include <cmath>

#include "core/gl/query.h"

namespace specula::bench {
namespace {

// The loop both measurements share: options.warmup untimed and options.frames timed calls of
// `draw` (one frame, returning once the GPU finished; its GPU time in ms in `gpuMs`), each
// frame read back through `readColor` when options.checkEveryFrame asks, then the last frame
// read and checked. Fills cpuMs, gpuMs, image, the non-finite counts and glErrors.
template <class Draw, class ReadColor>
Status timeFrames(const MeasureOptions& options, Draw&& draw, ReadColor&& readColor, Measurement& m) {
  const std::uint64_t errorsBefore = options.context ? options.context->glErrorCount() : 0;
  const int total = options.warmup + options.frames;
  for (int i = 0; i < total; ++i) {
    double gpuMs = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    if (Status drawn = draw(gpuMs); !drawn) return drawn;
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i >= options.warmup) {
      m.cpuMs.push_back(ms);
      m.gpuMs.push_back(gpuMs);
    }
    if (options.checkEveryFrame && i + 1 < total && countNonFinitePixels(readColor()) > 0)
      ++m.nonFiniteFrames;
    if (options.onFrame) options.onFrame();
  }
  m.image = readColor();
  m.nonFinitePixels = countNonFinitePixels(m.image);
  if (m.nonFinitePixels > 0) ++m.nonFiniteFrames;
  if (options.context) m.glErrors = options.context->glErrorCount() - errorsBefore;
  return Ok{};
}

}  // namespace

Image curvedReflectorMask(const Image& mask, const Scene& scene) {
  Image out = mask;
  for (int y = 0; y < mask.height(); ++y) {
    for (int x = 0; x < mask.width(); ++x) {
      glm::vec4& p = out.at(x, y);
      const int object = static_cast<int>(std::lround(p.r)) - 1;
      const bool curved = object >= 0 && object < static_cast<int>(scene.objects.size()) &&
                          scene.objects[static_cast<std::size_t>(object)].reflector ==
                              ReflectorClass::Curved;
      if (!curved) p.b = 0.0f;
    }
  }
  return out;
}

Result<Measurement> measureConfiguration(SceneRenderer& renderer, const Scene& scene,
                                         const View& view, const RenderSettings& settings,
                                         const CachedReference* reference,
                                         const MeasureOptions& options) {
  Measurement m;
  // Timed from where a user's frames are: the maps' interreflections settled.
  if (Result<int> settled = renderer.drawSettled(scene, view, settings); !settled)
    return settled.error();
  const auto draw = [&](double& gpuMs) {
    Status drawn = renderer.draw(scene, view, settings);
    if (drawn) gpuMs = renderer.lastStats().gpuMs;
    return drawn;
  };
  if (Status timed = timeFrames(options, draw, [&] { return renderer.readColor(); }, m); !timed)
    return timed.error();
  m.stats = renderer.lastStats();
  m.plan = renderer.lastPlan() ? *renderer.lastPlan() : planRender(scene, settings);
  if (reference) {
    auto comparison = compareImages(m.image, reference->image, &reference->mask);
    if (!comparison) return comparison.error();
    m.comparison = std::move(comparison).value();
    const Image curved = curvedReflectorMask(reference->mask, scene);
    auto curvedComparison = compareImages(m.image, reference->image, &curved);
    if (!curvedComparison) return curvedComparison.error();
    m.curvedComparison = std::move(curvedComparison).value();
  }
  return m;
}

Result<Measurement> measurePlain(PlainPass& pass, const GpuScene& gpu, const Scene& scene,
                                 const View& view, int width, int height,
                                 const MeasureOptions& options) {
  Measurement m;
  gl::TimestampQuery begin = gl::TimestampQuery::create();
  gl::TimestampQuery end = gl::TimestampQuery::create();
  const auto draw = [&](double& gpuMs) {
    begin.record();
    Status drawn = pass.draw(gpu, scene, view, width, height);
    if (!drawn) return drawn;
    end.record();  // draw() finished the GPU: both timestamps are available now
    const std::uint64_t t0 = begin.nanoseconds(), t1 = end.nanoseconds();
    gpuMs = t1 >= t0 ? static_cast<double>(t1 - t0) * 1e-6 : 0.0;
    return drawn;
  };
  if (Status timed = timeFrames(options, draw, [&] { return pass.readColor(); }, m); !timed)
    return timed.error();
  return m;
}

}  // namespace specula::bench
