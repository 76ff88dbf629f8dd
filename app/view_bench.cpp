#include "app/view_bench.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>

#include "core/bench/chart.h"
#include "core/bench/measure.h"
#include "core/metrics/metrics.h"
#include "core/bench/neighbours.h"

namespace specula::app {

Status LiveBench::start(const Scene& scene, const View& view, const RenderSettings& settings,
                        const Image& reference, const Image& mask) {
  cancel();
  if (reference.width() != settings.width || reference.height() != settings.height ||
      mask.width() != reference.width() || mask.height() != reference.height())
    return makeError("bench: the reference is " + std::to_string(reference.width()) + "x" +
                     std::to_string(reference.height()) + ", the view " + std::to_string(settings.width) +
                     "x" + std::to_string(settings.height) + ": trace it again (R)");
  if (!mRenderer) {
    auto renderer = SceneRenderer::create(scene);
    if (!renderer) return makeError("bench: " + renderer.error().message);
    mRenderer = std::move(renderer).value();
  }
  mView = view;
  mSettings = settings;
  mReference.image = reference;
  mReference.mask = mask;
  mSceneName = std::filesystem::path(scene.sourcePath).stem().string();
  int mapWidth = 0, mapHeight = 0;
  SceneRenderer::mapSizeFor(settings.width, settings.height, settings.mapSize, mapWidth, mapHeight);
  mCombinations = bench::neighbourCombinations(settings, settings.effectiveDepth(scene.defaultDepth),
                                               std::max(mapWidth, mapHeight));
  return Ok{};
}

void LiveBench::cancel() {
  mCombinations.clear();
  mNext = 0;
  mRows.clear();
  mErrors.clear();
}

void LiveBench::forgetScene() {
  cancel();
  mRenderer.reset();
}

bool LiveBench::step(const Scene& scene) {
  if (!running()) return false;
  const bench::Combination& combination = mCombinations[mNext++];
  RenderSettings settings = mSettings;
  bench::BenchRow row;
  row.scene = mSceneName;
  row.config = mNext == 1 ? "current" : bench::combinationLabel(combination);
  row.combination = combination;
  std::string error;
  if (auto applied = bench::applyCombination(combination, settings); !applied) error = applied.error().message;

  if (error.empty()) {
    bench::MeasureOptions options;
    options.warmup = kWarmupFrames;
    options.frames = kTimedFrames;
    auto measured = bench::measureConfiguration(*mRenderer, scene, mView, settings, &mReference, options);
    if (!measured) {
      error = measured.error().message;
    } else {
      const FrameStats& stats = measured->stats;
      row.method = toString(settings.method);
      row.curved = toString(stats.curved);
      row.culling = settings.culling;
      row.width = settings.width;
      row.height = settings.height;
      row.depth = stats.maxDepth;
      row.frames = kTimedFrames;
      row.cpuMs = bench::spreadOf(measured->cpuMs);
      row.gpuMs = bench::spreadOf(measured->gpuMs);
      row.reflections = stats.reflections;
      row.cubeFaces = stats.cubeFacesRendered;
      row.texels = stats.texelsRendered;
      row.textureBytes = static_cast<double>(reflectionBytes(stats));
      row.traditionalBytes = static_cast<double>(stats.traditionalBytes);
      const auto& masked = measured->comparison->masked;
      row.psnr = masked ? masked->psnr : 0.0;
      row.rmse = masked ? masked->rmse : 0.0;
      row.reflectivePixels = masked ? static_cast<long long>(masked->pixels) : 0;
      row.reflectedSamples = reflectedSamples(mReference.mask);
      row.texelEfficiency = texelEfficiency(row.texels, row.reflectedSamples);
    }
  }
  if (!error.empty()) {
    mErrors.push_back(row.config + ": " + error);
    row.cpuMs = {};
    row.psnr = std::numeric_limits<double>::quiet_NaN();
  }
  mRows.push_back(row);
  bench::markPareto(mRows);
  return true;
}

Result<Image> LiveBench::chart(int width, int height) const {
  std::vector<bench::ChartPoint> points;
  for (const bench::BenchRow& row : mRows) {
    bench::ChartPoint p;
    p.timeMs = row.cpuMs.median;
    p.psnr = row.psnr;
    p.label = row.config;
    const bool baseline = row.method == "stencil" || row.method == "traditional";
    p.style = baseline && row.config != "current" ? bench::PointStyle::Baseline : bench::PointStyle::Renderer;
    p.pareto = row.pareto;
    points.push_back(p);
  }
  return bench::drawChart(points, mSceneName + ": this view and its neighbours", width, height);
}

}  // namespace specula::app
