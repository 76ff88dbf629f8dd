// `specula bench`: for each scene and each combination of swept settings, a warm-up and N timed
// headless frames (CPU wall time and GPU timestamps per frame), the reflection statistics, and
// the reflective-pixel PSNR against the reference ray tracer, whose images are cached on disk
// under the output folder (core/bench/reference_cache.h). Per scene and size a plain row first:
// the same view at depth 0 by core/render/plain_pass.h, the floor every row's time is divided
// by (x plain). Writes bench.csv, bench.json, bench.md and one error-against-time chart per
// scene with the plain pass as a vertical line (core/bench/chart.h). The loop over frames is
// core/bench/measure.h, shared with `specula stability`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "core/bench/chart.h"
#include "core/bench/measure.h"
#include "core/bench/reference_cache.h"
#include "core/bench/results.h"
#include "core/bench/sweep.h"
#include "core/gl/context.h"
#include "core/image/image_io.h"
#include "core/metrics/metrics.h"
#include "core/render/gpu_scene.h"
#include "core/render/plain_pass.h"
#include "core/render/scene_renderer.h"

namespace specula::app {
namespace {

namespace fs = std::filesystem;
using namespace specula::bench;

struct BenchOptions {
  std::vector<std::string> scenes;
  std::vector<std::string> sweeps;
  int frames = 10;
  int warmup = 3;
  std::string size = "320x240";
  std::string outDir = "bench";
  int glossSamples = 16;
  bool baselines = true;
  bool force = false;
  std::string chartSize = "960x720";
};

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "specula: %s\n", message.c_str());
  return code;
}

bool isBaselineMethod(ReflectionMethod m) {
  return m == ReflectionMethod::Traditional || m == ReflectionMethod::Stencil;
}

// The chart's label of a plain row: "plain pass 1.23 ms", with its size where the scene has
// several.
std::string plainLabel(const std::vector<BenchRow>& rows, const BenchRow& plain) {
  const bool sized = std::any_of(rows.begin(), rows.end(), [&](const BenchRow& r) {
    return r.kind == RowKind::Plain && r.scene == plain.scene && &r != &plain;
  });
  char text[96];
  if (sized)
    std::snprintf(text, sizeof text, "plain pass %dx%d %.3g ms", plain.width, plain.height, plain.cpuMs.median);
  else
    std::snprintf(text, sizeof text, "plain pass %.3g ms", plain.cpuMs.median);
  return text;
}

// ", 3.42x plain", or nothing without a plain row for the size.
std::string ratioNote(const std::vector<BenchRow>& rows, const BenchRow& row) {
  const BenchRow* plain = plainRowFor(rows, row);
  if (!plain || !(plain->cpuMs.median > 0.0)) return "";
  char text[48];
  std::snprintf(text, sizeof text, ", %.2fx plain", row.cpuMs.median / plain->cpuMs.median);
  return text;
}

int runBench(const BenchOptions& options) {
  // ---- Everything checked before any work.
  auto axes = parseSweeps(options.sweeps);
  if (!axes) return fail(kExitBadInput, axes.error().message);
  auto baseSize = parseSizeText(options.size);
  if (!baseSize) return fail(kExitBadInput, "--" + baseSize.error().message);
  auto chartSize = parseSizeText(options.chartSize);
  if (!chartSize || chartSize->first < 200 || chartSize->second < 150)
    return fail(kExitBadInput, "--chart-size: expected WxH of at least 200x150, got '" + options.chartSize + "'");
  if (options.frames < 1 || options.frames > 100000)
    return fail(kExitBadInput, "--frames must be between 1 and 100000");
  if (options.warmup < 0 || options.warmup > 1000)
    return fail(kExitBadInput, "--warmup must be between 0 and 1000");
  if (options.glossSamples < 1 || options.glossSamples > 4096)
    return fail(kExitBadInput, "--gloss-samples must be between 1 and 4096");

  std::vector<std::string> scenePaths = options.scenes;
  if (scenePaths.empty()) {
    const fs::path dir = fs::path(defaultScenePath()).parent_path();
    for (const char* s : {"paper_a", "paper_b", "paper_c", "paper_d"})
      scenePaths.push_back((dir / (std::string(s) + ".gltf")).string());
  }
  std::vector<std::string> names;
  for (const std::string& path : scenePaths) {
    const std::string stem = fs::path(path).stem().string();
    if (std::find(names.begin(), names.end(), stem) != names.end())
      return fail(kExitBadInput, path + ": a scene named '" + stem + "' is given twice");
    names.push_back(stem);
  }

  std::vector<Combination> combinations = expandSweeps(*axes);
  const bool methodSwept = std::any_of(axes->begin(), axes->end(),
                                       [](const SweepAxis& a) { return a.key == "method"; });
  if (options.baselines && !methodSwept) {
    // The traditional and stencil baselines at the default settings, beside the sweep.
    combinations.push_back({{"method", "traditional"}});
    combinations.push_back({{"method", "stencil"}});
  }

  const fs::path outDir(options.outDir);
  std::vector<fs::path> outputs = {outDir / "bench.csv", outDir / "bench.json", outDir / "bench.md"};
  for (const std::string& name : names) outputs.push_back(outDir / ("chart-" + name + ".png"));
  for (const fs::path& path : outputs)
    if (fs::exists(path) && !options.force)
      return fail(kExitBadInput, path.string() + ": file exists; use --force to overwrite it");

  // ---- Scenes, checked up front so that a bad one fails before minutes of rendering.
  std::vector<Scene> scenes;
  for (const std::string& path : scenePaths) {
    ViewOptions viewOptions;
    viewOptions.scene = path;
    auto scene = loadSceneFor(viewOptions);
    if (!scene) return fail(kExitBadInput, scene.error().message);
    scenes.push_back(std::move(scene).value());
  }

  std::error_code ec;  // only once the input is known good: bad input leaves no folder behind
  fs::create_directories(outDir / "references", ec);
  if (ec) return fail(kExitFailure, outDir.string() + ": cannot create the folder: " + ec.message());

  auto context = gl::Context::createHeadless();
  if (!context) return fail(kExitFailure, context.error().message);
  const std::string glRenderer = (*context)->renderer();
  const std::string glLine = glRenderer + ", " + (*context)->version() + ", " + (*context)->platform();
  std::printf("gl          %s\n", glLine.c_str());
  const bool softwareGl = glRenderer.find("llvmpipe") != std::string::npos ||
                          glRenderer.find("softpipe") != std::string::npos;
  const std::string note =
      "cpu ms: wall time of one frame, draw() returning after the GPU finished; gpu ms: timer "
      "queries" + std::string(softwareGl ? " (unreliable here: " + glRenderer +
                                               " is a software rasteriser, its timestamps do not "
                                               "measure the work; compare cpu ms)"
                                         : "") +
      "; x plain: median cpu ms over that of the plain row of the same scene and size (the same "
      "view at depth 0 by a minimal Lambert shader, measured in this run: the floor); psnr: "
      "reflective pixels against the reference ray tracer (200 = identical); reference rows: the "
      "tracer's own time for the image.";
  if (softwareGl)
    std::printf("note        GPU times come from timer queries, unreliable on %s: compare CPU "
                "times\n", glRenderer.c_str());

  std::vector<BenchRow> rows;
  std::vector<std::vector<PointStyle>> styles(scenes.size());
  // Frames of the plain rows are not counted: one per size, cheap beside the configurations.
  const long long totalFrames =
      static_cast<long long>(scenes.size() * combinations.size()) * (options.warmup + options.frames);
  long long framesDone = 0;
  ProgressBar bar("bench");  // over every frame; finish()ed before each line printed
  auto plainPass = PlainPass::create();
  if (!plainPass) return fail(kExitFailure, plainPass.error().message);

  for (std::size_t si = 0; si < scenes.size(); ++si) {
    Scene& scene = scenes[si];
    const std::string& name = names[si];
    auto sceneHash = sceneContentHash(scene.sourcePath);
    if (!sceneHash) return fail(kExitFailure, sceneHash.error().message);
    auto renderer = SceneRenderer::create(scene);
    if (!renderer) return fail(kExitFailure, renderer.error().message);
    // The plain pass's own upload of the same scene: the renderer's is read-only outside it, and
    // the plain rows are measured before any of the renderer's frames.
    auto plainGpu = GpuScene::create(scene);
    if (!plainGpu) return fail(kExitFailure, plainGpu.error().message);
    (*plainGpu)->updateLights(scene.placedLights());
    SceneReferences references(scene, name, *sceneHash, outDir / "references");

    for (const Combination& combination : combinations) {
      RenderSettings settings;
      settings.width = baseSize->first;
      settings.height = baseSize->second;
      if (auto applied = applyCombination(combination, settings); !applied)
        return fail(kExitBadInput, applied.error().message);
      const int depth = settings.effectiveDepth(scene.defaultDepth);

      ViewOptions viewOptions;
      viewOptions.scene = scene.sourcePath;
      auto view = viewFor(scene, viewOptions, Size{settings.width, settings.height});
      if (!view) return fail(kExitBadInput, view.error().message);

      // The plain row of this size, before its first configuration: the same view at depth 0.
      BenchRow sizeRow;
      sizeRow.scene = name;
      sizeRow.width = settings.width;
      sizeRow.height = settings.height;
      if (!plainRowFor(rows, sizeRow)) {
        MeasureOptions plainOptions;
        plainOptions.warmup = options.warmup;
        plainOptions.frames = options.frames;
        auto plain = measurePlain(*plainPass, **plainGpu, scene, *view, settings.width,
                                  settings.height, plainOptions);
        bar.finish();
        if (!plain) return fail(kExitFailure, name + ": plain: " + plain.error().message);
        BenchRow row = sizeRow;
        row.kind = RowKind::Plain;
        row.config = "plain";
        row.method = "plain";
        row.curved = "none";
        row.culling = false;
        row.depth = 0;
        row.frames = options.frames;
        row.cpuMs = spreadOf(plain->cpuMs);
        row.gpuMs = spreadOf(plain->gpuMs);
        row.psnr = NAN;  // no reflections, not compared
        row.rmse = NAN;
        std::printf("%-11s plain %dx%d: %.2f ms [%.2f, %.2f], gpu %.2f ms (the floor: x plain = "
                    "1)\n",
                    name.c_str(), row.width, row.height, row.cpuMs.median, row.cpuMs.min,
                    row.cpuMs.max, row.gpuMs.median);
        std::fflush(stdout);
        rows.push_back(row);  // no PointStyle: on the chart it is a line, not a point
      }

      // The reference for this view, size and depth.
      ProgressBar referenceBar("reference " + name);  // shown only while tracing
      auto lookup = references.get(*view, settings.width, settings.height, depth,
                                   options.glossSamples,
                                   [&referenceBar](float f) { referenceBar.update(f); });
      referenceBar.finish();
      if (!lookup) return fail(kExitFailure, lookup.error().message);
      const CachedReference& reference = *lookup->reference;
      if (lookup->first) {
        bar.finish();
        std::printf("reference %s %s %dx%d depth %d: %s (%.1f ms to trace)\n",
                    reference.cached ? "cached" : "traced", name.c_str(), settings.width,
                    settings.height, depth, lookup->file.string().c_str(), reference.seconds * 1e3);
        BenchRow row;
        row.kind = RowKind::Reference;
        row.scene = name;
        row.config = "reference ray tracer " + std::to_string(settings.width) + "x" +
                     std::to_string(settings.height) + " depth " + std::to_string(depth);
        row.method = "reference";
        row.curved = "exact";
        row.width = settings.width;
        row.height = settings.height;
        row.depth = depth;
        row.frames = 1;
        row.cpuMs = spreadOf({reference.seconds * 1e3});
        row.psnr = kMaxPsnr;
        rows.push_back(row);
        styles[si].push_back(PointStyle::Reference);
      }

      // Warm-up (maps allocated, shaders compiled, environment maps converged), then timing.
      MeasureOptions measureOptions;
      measureOptions.warmup = options.warmup;
      measureOptions.frames = options.frames;
      measureOptions.onFrame = [&] {
        bar.update(static_cast<float>(++framesDone) / static_cast<float>(totalFrames));
      };
      auto measured = measureConfiguration(**renderer, scene, *view, settings, &reference, measureOptions);
      bar.finish();
      if (!measured) return fail(kExitFailure, name + ": " + combinationLabel(combination) + ": " + measured.error().message);
      const FrameStats& stats = measured->stats;
      const Comparison& comparison = *measured->comparison;

      BenchRow row;
      row.scene = name;
      row.config = combinationLabel(combination);
      row.combination = combination;
      row.method = toString(settings.method);
      row.curved = toString(stats.curved);  // what was rendered: none where the method has no curved path
      row.culling = settings.culling;
      row.width = settings.width;
      row.height = settings.height;
      row.depth = depth;
      row.frames = options.frames;
      row.cpuMs = spreadOf(measured->cpuMs);
      row.gpuMs = spreadOf(measured->gpuMs);
      row.reflections = stats.reflections;
      row.cubeFaces = stats.cubeFacesRendered;
      row.texels = stats.texelsRendered;
      row.textureBytes = static_cast<double>(stats.textureBytes + stats.cubeBytes + stats.glossBytes);
      row.traditionalBytes = static_cast<double>(stats.traditionalBytes);
      row.psnr = comparison.masked ? comparison.masked->psnr : 0.0;
      row.rmse = comparison.masked ? comparison.masked->rmse : 0.0;
      row.reflectivePixels = comparison.masked ? static_cast<long long>(comparison.masked->pixels) : 0;
      if (const auto& curved = measured->curvedComparison; curved && curved->masked) {
        row.curvedPixels = static_cast<long long>(curved->masked->pixels);
        if (row.curvedPixels > 0) row.curvedPsnr = curved->masked->psnr;
      }
      row.reflectedSamples = reflectedSamples(reference.mask);
      row.texelEfficiency = texelEfficiency(row.texels, row.reflectedSamples);
      std::printf("%-11s %s: %.2f ms [%.2f, %.2f]%s, gpu %.2f ms, %d reflections, %.2f MB, "
                  "PSNR %.2f dB, texel efficiency %.2f\n",
                  name.c_str(), row.config.c_str(), row.cpuMs.median, row.cpuMs.min,
                  row.cpuMs.max, ratioNote(rows, row).c_str(), row.gpuMs.median,
                  row.reflections, row.textureBytes / 1048576.0, row.psnr, row.texelEfficiency);
      std::fflush(stdout);
      rows.push_back(row);
      styles[si].push_back(isBaselineMethod(settings.method) ? PointStyle::Baseline
                                                              : PointStyle::Renderer);
    }
  }
  // As `specula render`: GL errors are reported (and logged above as they happened), the
  // measurements still written.
  if ((*context)->glErrorCount() > 0)
    std::printf("gl errors   %llu (see the log above)\n",
                static_cast<unsigned long long>((*context)->glErrorCount()));

  markPareto(rows);
  setPlainRatios(rows);
  const std::string md = "# specula bench\n\n" + note + "\n\nGL: " + glLine + "\n\n" +
                         formatMarkdownRows(rows) +
                         [&] {
                           const std::string paper = formatPaperTable(rows);
                           return paper.empty() ? std::string()
                                                : "\n## Against the paper's Table 1\n\n" + paper;
                         }();
  for (const auto& [path, text] :
       {std::pair{outputs[0], formatCsv(rows)}, std::pair{outputs[1], formatJson(rows, note, glLine)},
        std::pair{outputs[2], md}}) {
    if (auto w = writeTextFile(path.string(), text, options.force); !w) return fail(kExitFailure, w.error().message);
  }
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    std::vector<ChartPoint> points;
    std::vector<ChartLine> lines;
    std::size_t k = 0;
    for (const BenchRow& row : rows) {
      if (row.scene != names[si]) continue;
      if (row.kind == RowKind::Plain) {
        lines.push_back({row.cpuMs.median, plainLabel(rows, row)});
        continue;
      }
      const std::string label = row.kind == RowKind::Reference ? "reference ray tracer" : shortLabel(row.combination);
      points.push_back({row.cpuMs.median, row.psnr, label, styles[si][k++], row.pareto});
    }
    // The reference sits above everything: 200 dB would squash the axis, so it is drawn at the
    // best renderer's PSNR + 10 dB and labelled exact.
    double best = 0.0;
    for (const ChartPoint& p : points)
      if (p.style != PointStyle::Reference) best = std::max(best, p.psnr);
    for (ChartPoint& p : points)
      if (p.style == PointStyle::Reference) {
        p.psnr = best + 10.0;
        p.label += " (exact, at +10 dB)";
      }
    const Image chart = drawChart(points, names[si] + ": reflective-pixel PSNR against frame time",
                                  chartSize->first, chartSize->second, lines);
    WriteOptions write;
    write.overwrite = options.force;
    const std::string path = (outDir / ("chart-" + names[si] + ".png")).string();
    if (auto w = writeImage(path, chart, write); !w) return fail(kExitFailure, w.error().message);
  }
  for (const fs::path& path : outputs) std::printf("wrote       %s\n", path.string().c_str());
  return kExitOk;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time scenes over swept settings and measure their error against the reference");
  cmd->add_option("scenes", options->scenes,
                  "glTF scenes; default: assets/scenes/paper_{a,b,c,d}.gltf");
  cmd->add_option("--sweep", options->sweeps,
                  "KEY=V1,V2,...: render every combination of the swept values, each checked as "
                  "`specula render` checks its option; KEY is size (WxH), savings (on|off: "
                  "culling, area scaling, LOD and cut-off together) or a setting's name (" +
                      sweepSettingKeys() + "), e.g. depth=scene,1,2")
      ->allow_extra_args(false);
  cmd->add_option("--frames", options->frames, "Timed frames per configuration")->default_str("10");
  cmd->add_option("--warmup", options->warmup, "Untimed frames before them")->default_str("3");
  cmd->add_option("--size", options->size, "Image size WxH (unless swept)")
      ->default_str("320x240")
      ->check(sizeValidator());
  cmd->add_option("--out-dir", options->outDir,
                  "Folder for bench.csv, bench.json, bench.md, chart-SCENE.png and the cached "
                  "references")
      ->default_str("bench");
  cmd->add_option("--gloss-samples", options->glossSamples, "Reference lobe samples per glossy hit")
      ->default_str("16");
  cmd->add_option("--chart-size", options->chartSize, "Chart image size WxH")->default_str("960x720");
  cmd->add_flag("!--no-baselines", options->baselines,
                "Without a method sweep, do not add the traditional and stencil baselines");
  cmd->add_flag("--force", options->force, "Overwrite existing output files");
  return [options] { return runBench(*options); };
}

}  // namespace specula::app
