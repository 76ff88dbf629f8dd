// `specula bench`: for each scene and each combination of swept settings, a warm-up and N timed
// headless frames (CPU wall time and GPU timestamps per frame), the reflection statistics, and
// the reflective-pixel PSNR against the reference ray tracer, whose images are cached on disk
// under the output folder (core/bench/reference_cache.h). Per scene and size a plain row first:
// the same view at depth 0 by core/render/passes/plain_pass.h, the floor every row's time is
// divided by (x plain), measured again after the scene's configurations (the lower median
// kept). Configurations whose effective settings are equal for a scene
// (core/bench/effective_settings.h) are measured once, the others' rows name the one they equal
// (BenchRow::sameAs). Writes bench.csv, bench.json, bench.md and one error-against-time chart per
// scene with the plain pass as a vertical line (core/bench/chart.h), as PNG and with --chart-svg
// also as SVG. The loop over frames is core/bench/measure.h, shared with `specula stability`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "core/base/file_check.h"
#include "core/base/font_path.h"
#include "core/base/message_text.h"
#include "core/base/text_file.h"
#include "core/bench/chart.h"
#include "core/bench/effective_settings.h"
#include "core/bench/measure.h"
#include "core/bench/reference_cache.h"
#include "core/bench/results.h"
#include "core/bench/stability.h"
#include "core/bench/sweep.h"
#include "core/gl/context.h"
#include "core/image/image_io.h"
#include "core/image/text.h"
#include "core/metrics/metrics.h"
#include "core/render/curved/traced_reflections.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/plain_pass.h"
#include "core/render/scene_renderer.h"

namespace specula::app {
namespace {

namespace fs = std::filesystem;
using namespace specula::bench;

// The cached references' folder under --out-dir (core/bench/reference_cache.h).
constexpr const char* kReferenceFolder = "references";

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
  bool chartSvg = false;
};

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

// What a bench needs once its options are checked: the scenes, the configurations, the sizes and
// the files it writes.
struct BenchJob {
  std::vector<std::string> names;  // the scenes' file stems, each once
  std::vector<Scene> scenes;
  std::vector<Combination> combinations;  // the sweep's, then the baselines
  Size size;                               // unless swept
  Size chartSize;
  // bench.csv, bench.json, bench.md, then chart-NAME.png per scene, then (--chart-svg)
  // chart-NAME.svg per scene.
  std::vector<fs::path> outputs;
  bool chartSvg = false;
};

// What the measurements gave.
struct BenchRun {
  std::vector<BenchRow> rows;
  std::vector<std::vector<PointStyle>> styles;  // per scene, one per row drawn as a chart point
  std::string glLine;  // "renderer, version, platform"
  std::string note;    // what the columns mean (bench.md, bench.json)
};

// The progress bar over every configuration frame.
struct BenchProgress {
  ProgressBar bar{"bench"};  // finish()ed before each line printed
  long long done = 0, total = 0;
};

// The scenes given, else the paper's four; each stem once (it names the rows and the charts).
int benchScenePaths(const BenchOptions& options, std::vector<std::string>& paths,
                    std::vector<std::string>& names) {
  paths = options.scenes;
  if (paths.empty()) {
    const fs::path dir = fs::path(defaultScenePath()).parent_path();
    for (const char* s : {"paper_a", "paper_b", "paper_c", "paper_d"})
      paths.push_back((dir / (std::string(s) + ".gltf")).string());
  }
  for (const std::string& path : paths) {
    const std::string stem = fs::path(path).stem().string();
    if (std::find(names.begin(), names.end(), stem) != names.end())
      return fail(kExitBadInput, path + ": a scene named '" + stem + "' is given twice");
    names.push_back(stem);
  }
  return kExitOk;
}

// Every combination of the sweeps, and without a method sweep the traditional and stencil
// baselines at the default settings beside them.
std::vector<Combination> benchCombinations(const BenchOptions& options,
                                           const std::vector<SweepAxis>& axes) {
  std::vector<Combination> combinations = expandSweeps(axes);
  const bool methodSwept = std::any_of(axes.begin(), axes.end(),
                                       [](const SweepAxis& a) { return a.key == "method"; });
  if (options.baselines && !methodSwept) {
    combinations.push_back({{"method", "traditional"}});
    combinations.push_back({{"method", "stencil"}});
  }
  return combinations;
}

// Checks every option and output path, then loads the scenes, so that a bad one fails before
// minutes of rendering. Returns kExitOk with `job` filled, or the exit code after an error.
int prepareBench(const BenchOptions& options, BenchJob& job) {
  auto axes = parseSweeps(options.sweeps);
  if (!axes) return fail(kExitBadInput, axes.error().message);
  auto size = parseSize(options.size);
  if (!size) return fail(kExitBadInput, size.error().message);
  auto chartSize = parseSizeText(options.chartSize);
  if (!chartSize || chartSize->width < 200 || chartSize->height < 150)
    return fail(kExitBadInput, "--chart-size: expected WxH of at least 200x150, got '" +
                                   printableForMessage(options.chartSize) + "'");
  if (options.frames < 1 || options.frames > 100000)
    return fail(kExitBadInput, "--frames must be between 1 and 100000");
  if (options.warmup < 0 || options.warmup > 1000)
    return fail(kExitBadInput, "--warmup must be between 0 and 1000");
  if (options.glossSamples < 1 || options.glossSamples > 4096)
    return fail(kExitBadInput, "--gloss-samples must be between 1 and 4096");
  job.size = *size;
  job.chartSize = *chartSize;

  std::vector<std::string> paths;
  if (const int code = benchScenePaths(options, paths, job.names); code != kExitOk) return code;
  job.combinations = benchCombinations(options, *axes);
  for (const char* file : {"bench.csv", "bench.json", "bench.md"})
    job.outputs.push_back(outDirFile(options.outDir, file));
  for (const char* extension : {".png", ".svg"}) {
    if (extension == std::string(".svg") && !options.chartSvg) continue;
    for (const std::string& name : job.names)
      job.outputs.push_back(outDirFile(options.outDir, "chart-" + name + extension));
  }
  job.chartSvg = options.chartSvg;
  for (const fs::path& path : job.outputs)
    if (Status target = checkOutputFile(path.string(), options.force); !target)
      return fail(kExitBadInput, target.error().message);
  // The charts' font, before minutes of rendering that could not be charted.
  if (auto font = TextFace::open(defaultFontPath(), 12); !font)
    return fail(kExitFailure, font.error().message);

  for (const std::string& path : paths) {
    ViewOptions viewOptions;
    viewOptions.scene = path;
    auto scene = loadSceneFor(viewOptions);
    if (!scene) return fail(kExitBadInput, scene.error().message);
    job.scenes.push_back(std::move(scene).value());
  }
  return kExitOk;
}

// Prints the GL line (and a warning on a software rasteriser) and sets run.glLine and run.note.
void describeGl(const gl::Context& context, BenchRun& run) {
  const std::string glRenderer = context.renderer();
  run.glLine = glRenderer + ", " + context.version() + ", " + context.platform();
  std::printf("gl          %s\n", run.glLine.c_str());
  const bool softwareGl = glRenderer.find("llvmpipe") != std::string::npos ||
                          glRenderer.find("softpipe") != std::string::npos;
  run.note =
      "cpu ms: wall time of one frame, draw() returning after the GPU finished; gpu ms: timer "
      "queries" + std::string(softwareGl ? " (unreliable here: " + glRenderer +
                                               " is a software rasteriser, its timestamps do not "
                                               "measure the work; compare cpu ms)"
                                         : "") +
      "; x plain: median cpu ms over that of the plain row of the same scene and size (the same "
      "view at depth 0 by a minimal Lambert shader, measured in this run before and after the "
      "scene's configurations, the lower median kept: the floor); psnr: "
      "reflective pixels against the reference ray tracer (200 = identical; the stencil method, "
      "which has no curved path, against the reference with curved reflectors at R = 0); "
      "reference rows: the tracer's own time for the image; same as: measured once for an "
      "earlier configuration with the same effective settings.";
  if (softwareGl)
    std::printf("note        GPU times come from timer queries, unreliable on %s: compare CPU "
                "times\n", glRenderer.c_str());
}

// What a scene's configurations share: its renderer, the plain pass's own upload of the scene
// (the renderer's is read-only outside it) and its cached references: of the scene, and of the
// scene with its curved reflectors at R = 0 (withoutCurvedReflections(), core/bench/stability.h)
// for the stencil method, which has no curved path: scored as `specula stability` scores it, on
// what it draws.
struct BenchScene {
  std::size_t index = 0;
  const Scene* scene = nullptr;
  const std::string* name = nullptr;
  std::unique_ptr<SceneRenderer> renderer;
  std::unique_ptr<GpuScene> plainGpu;
  std::optional<SceneReferences> references;
  Scene withoutCurved;  // referencesWithoutCurved's scene: BenchScene is never moved
  std::optional<SceneReferences> referencesWithoutCurved;
  bool hasCurved = false;
};

int openBenchScene(const BenchJob& job, std::size_t si, const fs::path& referenceDir,
                   BenchScene& open) {
  open.index = si;
  open.scene = &job.scenes[si];
  open.name = &job.names[si];
  auto sceneHash = sceneContentHash(open.scene->sourcePath);
  if (!sceneHash) return fail(kExitFailure, sceneHash.error().message);
  auto renderer = SceneRenderer::create(*open.scene);
  if (!renderer) return fail(kExitFailure, renderer.error().message);
  auto plainGpu = GpuScene::create(*open.scene);
  if (!plainGpu) return fail(kExitFailure, plainGpu.error().message);
  (*plainGpu)->updateLights(open.scene->placedLights());
  open.renderer = std::move(renderer).value();
  open.plainGpu = std::move(plainGpu).value();
  open.references.emplace(*open.scene, *open.name, *sceneHash, referenceDir);
  open.hasCurved = std::any_of(open.scene->objects.begin(), open.scene->objects.end(),
                               [](const Object& o) { return o.reflector == ReflectorClass::Curved; });
  open.withoutCurved = withoutCurvedReflections(*open.scene);
  // The key of stability's R = 0 references, so that both commands share a cache folder's files.
  open.referencesWithoutCurved.emplace(open.withoutCurved, *open.name + "-curved-r0",
                                       fnv1a("curved reflectors R = 0", *sceneHash), referenceDir);
  return kExitOk;
}

// The warm-up and timed frames of a plain row: the configurations' own.
MeasureOptions plainMeasureOptions(const BenchOptions& options) {
  MeasureOptions plain;
  plain.warmup = options.warmup;
  plain.frames = options.frames;
  return plain;
}

// The plain row of this size, before its first configuration: the same view at depth 0
// (remeasurePlainRows times it again after the scene's configurations).
int measurePlainRow(const BenchOptions& options, BenchScene& at, PlainPass& plainPass,
                    const View& view, const RenderSettings& settings, BenchProgress& progress,
                    BenchRun& run) {
  BenchRow row;
  row.scene = *at.name;
  row.width = settings.width;
  row.height = settings.height;
  if (plainRowFor(run.rows, row)) return kExitOk;
  auto plain = measurePlain(plainPass, *at.plainGpu, *at.scene, view, settings.width,
                            settings.height, plainMeasureOptions(options));
  progress.bar.finish();
  if (!plain) return fail(kExitFailure, *at.name + ": plain: " + plain.error().message);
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
              "1; timed again after the configurations)\n",
              at.name->c_str(), row.width, row.height, row.cpuMs.median, row.cpuMs.min,
              row.cpuMs.max, row.gpuMs.median);
  std::fflush(stdout);
  run.rows.push_back(row);  // no PointStyle: on the chart it is a line, not a point
  return kExitOk;
}

// Where the second plain timing became the floor: the scene's rows of that size against it,
// as the files give them (their console lines, printed before, used the first).
void printKeptRatios(const BenchRun& run, const BenchRow& plain) {
  for (const BenchRow& row : run.rows) {
    if (row.kind == RowKind::Plain || row.scene != plain.scene || row.width != plain.width ||
        row.height != plain.height || !row.sameAs.empty())
      continue;
    std::printf("%-11s   %.2fx plain: %s\n", row.scene.c_str(), row.cpuMs.median / plain.cpuMs.median,
                row.config.c_str());
  }
}

// The scene's plain rows again, after its configurations: each keeps the lower of its two
// medians. What else the machine does only ever adds time, and the first scene's first
// measurement comes out slow (docs/performance.md), so the lower median is the better floor.
// The console lines printed before use the first; where the second is kept, the ratios
// against it follow (printKeptRatios), as in the files.
int remeasurePlainRows(const BenchOptions& options, const BenchScene& at, PlainPass& plainPass,
                       BenchRun& run) {
  for (BenchRow& row : run.rows) {
    if (row.kind != RowKind::Plain || row.scene != *at.name) continue;
    ViewOptions viewOptions;
    viewOptions.scene = at.scene->sourcePath;
    auto view = viewFor(*at.scene, viewOptions, Size{row.width, row.height});
    if (!view) return fail(kExitBadInput, view.error().message);
    auto again = measurePlain(plainPass, *at.plainGpu, *at.scene, *view, row.width, row.height,
                              plainMeasureOptions(options));
    if (!again) return fail(kExitFailure, *at.name + ": plain: " + again.error().message);
    const Spread cpu = spreadOf(again->cpuMs);
    const bool lower = cpu.median < row.cpuMs.median;
    std::printf("%-11s plain %dx%d again: %.2f ms [%.2f, %.2f] (the floor: %s)\n",
                at.name->c_str(), row.width, row.height, cpu.median, cpu.min, cpu.max,
                lower ? "this one, the lower" : "the first, the lower");
    std::fflush(stdout);
    if (lower) {
      row.cpuMs = cpu;
      row.gpuMs = spreadOf(again->gpuMs);
      printKeptRatios(run, row);
    }
  }
  return kExitOk;
}

// The reference for this view, size and depth; its first lookup adds a reference row.
// `withoutCurved`: the one with curved reflectors at R = 0, a yardstick rather than a goal: no row.
Result<const CachedReference*> referenceFor(const BenchOptions& options, BenchScene& at,
                                            const View& view, const RenderSettings& settings,
                                            int depth, bool withoutCurved, BenchProgress& progress,
                                            BenchRun& run) {
  ProgressBar referenceBar("reference " + *at.name);  // shown only while tracing
  SceneReferences& references = withoutCurved ? *at.referencesWithoutCurved : *at.references;
  auto lookup = references.get(view, settings.width, settings.height, depth, options.glossSamples,
                               [&referenceBar](float f) { referenceBar.update(f); });
  referenceBar.finish();
  if (!lookup) return lookup.error();
  const CachedReference& reference = *lookup->reference;
  if (!lookup->first) return lookup->reference;
  progress.bar.finish();
  std::printf("reference %s %s %dx%d depth %d%s: %s (%.1f ms to trace)\n",
              reference.cached ? "cached" : "traced", at.name->c_str(), settings.width,
              settings.height, depth, withoutCurved ? ", curved R = 0" : "",
              lookup->file.string().c_str(), reference.seconds * 1e3);
  if (withoutCurved) return lookup->reference;
  BenchRow row;
  row.kind = RowKind::Reference;
  row.scene = *at.name;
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
  run.rows.push_back(row);
  run.styles[at.index].push_back(PointStyle::Reference);
  return lookup->reference;
}

// A configuration's row from its measurement.
BenchRow configurationRow(const BenchOptions& options, const std::string& name,
                          const Combination& combination, const RenderSettings& settings,
                          int depth, const Measurement& measured, const CachedReference& reference) {
  const FrameStats& stats = measured.stats;
  const Comparison& comparison = *measured.comparison;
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
  row.cpuMs = spreadOf(measured.cpuMs);
  row.gpuMs = spreadOf(measured.gpuMs);
  row.reflections = stats.reflections;
  row.cubeFaces = stats.cubeFacesRendered;
  row.texels = stats.texelsRendered;
  row.textureBytes = static_cast<double>(reflectionBytes(stats));  // the traced buffers too
  row.traditionalBytes = static_cast<double>(stats.traditionalBytes);
  row.psnr = comparison.masked ? comparison.masked->psnr : 0.0;
  row.rmse = comparison.masked ? comparison.masked->rmse : 0.0;
  row.reflectivePixels = comparison.masked ? static_cast<long long>(comparison.masked->pixels) : 0;
  if (const auto& curved = measured.curvedComparison; curved && curved->masked) {
    row.curvedPixels = static_cast<long long>(curved->masked->pixels);
    if (row.curvedPixels > 0) row.curvedPsnr = curved->masked->psnr;
  }
  row.reflectedSamples = reflectedSamples(reference.mask);
  row.texelEfficiency = texelEfficiency(row.texels, row.reflectedSamples);
  return row;
}

// A combination's settings at the job's size (unless it sweeps the size).
Result<RenderSettings> combinationSettings(const BenchJob& job, const Combination& combination) {
  RenderSettings settings;
  settings.width = job.size.width;
  settings.height = job.size.height;
  if (auto applied = applyCombination(combination, settings); !applied) return applied.error();
  return settings;
}

// For every scene, each combination's index of the first one with the same effective settings
// (core/bench/effective_settings.h): only that one is measured. Needs the current GL: curved
// auto resolves as the renderer will resolve it on this GL.
Result<std::vector<std::vector<std::size_t>>> benchGroups(const BenchJob& job) {
  std::vector<RenderSettings> settings;
  for (const Combination& combination : job.combinations) {
    auto s = combinationSettings(job, combination);
    if (!s) return s.error();
    settings.push_back(*s);
  }
  std::vector<std::vector<std::size_t>> groups;
  for (const Scene& scene : job.scenes) groups.push_back(sameAsFirst(scene, settings, tracingSupported()));
  return groups;
}

// The row of a combination whose frame is that of the row at `measured`: its numbers, its own
// name, and sameAs naming the measured one. Not a chart point: it would sit on the measured one.
void addSameRow(const Combination& combination, const RenderSettings& settings,
                std::size_t measured, BenchProgress& progress, BenchRun& run) {
  BenchRow row = run.rows[measured];
  row.sameAs = row.config;
  row.config = combinationLabel(combination);
  row.combination = combination;
  row.method = toString(settings.method);
  row.culling = settings.culling;
  progress.bar.finish();
  std::printf("%-11s %s: the same frame as %s, not measured again\n", row.scene.c_str(),
              row.config.c_str(), row.sameAs.c_str());
  std::fflush(stdout);
  run.rows.push_back(row);
}

// One configuration of one scene: its plain row and reference where they are new, a warm-up
// (maps allocated, shaders compiled, environment maps converged), then the timed frames.
int measureCombination(const BenchOptions& options, const BenchJob& job, BenchScene& at,
                       PlainPass& plainPass, const Combination& combination,
                       BenchProgress& progress, BenchRun& run) {
  auto combined = combinationSettings(job, combination);
  if (!combined) return fail(kExitBadInput, combined.error().message);
  const RenderSettings settings = *combined;
  const int depth = settings.effectiveDepth(at.scene->defaultDepth);
  ViewOptions viewOptions;
  viewOptions.scene = at.scene->sourcePath;
  auto view = viewFor(*at.scene, viewOptions, Size{settings.width, settings.height});
  if (!view) return fail(kExitBadInput, view.error().message);

  if (const int code = measurePlainRow(options, at, plainPass, *view, settings, progress, run);
      code != kExitOk)
    return code;
  auto reference = referenceFor(options, at, *view, settings, depth, false, progress, run);
  if (!reference) return fail(kExitFailure, reference.error().message);
  const bool curvedR0 = at.hasCurved && settings.method == ReflectionMethod::Stencil;
  auto scoredAgainst = curvedR0 ? referenceFor(options, at, *view, settings, depth, true, progress, run)
                                : reference;
  if (!scoredAgainst) return fail(kExitFailure, scoredAgainst.error().message);

  MeasureOptions measureOptions;
  measureOptions.warmup = options.warmup;
  measureOptions.frames = options.frames;
  measureOptions.onFrame = [&] {
    progress.bar.update(static_cast<float>(++progress.done) / static_cast<float>(progress.total));
  };
  auto measured = measureConfiguration(*at.renderer, *at.scene, *view, settings, *scoredAgainst, measureOptions);
  progress.bar.finish();
  if (!measured) return fail(kExitFailure, *at.name + ": " + combinationLabel(combination) + ": " + measured.error().message);
  BenchRow row =
      configurationRow(options, *at.name, combination, settings, depth, *measured, **scoredAgainst);
  row.curvedR0 = curvedR0;
  std::printf("%-11s %s: %.2f ms [%.2f, %.2f]%s, gpu %.2f ms, %d reflections, %.2f MB, "
              "PSNR %.2f dB%s, texel efficiency %.2f\n",
              at.name->c_str(), row.config.c_str(), row.cpuMs.median, row.cpuMs.min,
              row.cpuMs.max, ratioNote(run.rows, row).c_str(), row.gpuMs.median,
              row.reflections, row.textureBytes / 1048576.0, row.psnr,
              curvedR0 ? " (against curved R = 0)" : "", row.texelEfficiency);
  std::fflush(stdout);
  run.rows.push_back(row);
  run.styles[at.index].push_back(isBaselineMethod(settings.method) ? PointStyle::Baseline
                                                                  : PointStyle::Renderer);
  return kExitOk;
}

// Every scene with every configuration, the rows in run.rows.
int measureBench(const BenchOptions& options, const BenchJob& job, BenchRun& run) {
  run.styles.resize(job.scenes.size());
  auto groups = benchGroups(job);
  if (!groups) return fail(kExitBadInput, groups.error().message);
  BenchProgress progress;
  // Frames of the plain rows are not counted: one per size, cheap beside the configurations.
  for (const std::vector<std::size_t>& first : *groups)
    for (std::size_t ci = 0; ci < first.size(); ++ci)
      if (first[ci] == ci) progress.total += options.warmup + options.frames;
  auto plainPass = PlainPass::create();
  if (!plainPass) return fail(kExitFailure, plainPass.error().message);
  const fs::path referenceDir = outDirFile(options.outDir, kReferenceFolder);
  for (std::size_t si = 0; si < job.scenes.size(); ++si) {
    BenchScene at;
    if (const int code = openBenchScene(job, si, referenceDir, at); code != kExitOk) return code;
    const std::vector<std::size_t>& first = (*groups)[si];
    std::vector<std::size_t> rowOf(first.size());  // each measured combination's row
    for (std::size_t ci = 0; ci < first.size(); ++ci) {
      const Combination& combination = job.combinations[ci];
      if (first[ci] != ci) {
        addSameRow(combination, *combinationSettings(job, combination), rowOf[first[ci]], progress, run);
        continue;
      }
      if (const int code = measureCombination(options, job, at, *plainPass, combination, progress, run);
          code != kExitOk)
        return code;
      rowOf[ci] = run.rows.size() - 1;
    }
    if (const int code = remeasurePlainRows(options, at, *plainPass, run); code != kExitOk)
      return code;
  }
  return kExitOk;
}

// A scene's chart: its rows as points, its plain rows as vertical lines. The reference sits above
// everything: 200 dB would squash the axis, so it is drawn at the best renderer's PSNR + 10 dB and
// labelled exact; its triangle and legend entry set it apart from the configurations' front
// (markPareto leaves it out).
Result<ChartScene> benchChart(const BenchJob& job, const BenchRun& run, std::size_t si) {
  std::vector<ChartPoint> points;
  std::vector<ChartLine> lines;
  std::size_t k = 0;
  for (const BenchRow& row : run.rows) {
    if (row.scene != job.names[si]) continue;
    if (row.kind == RowKind::Plain) {
      lines.push_back({row.cpuMs.median, plainLabel(run.rows, row)});
      continue;
    }
    if (!row.sameAs.empty()) continue;  // drawn as the row it equals
    const std::string label = row.kind == RowKind::Reference ? "reference ray tracer" : shortLabel(row.combination);
    points.push_back({row.cpuMs.median, row.psnr, label, run.styles[si][k++], row.pareto});
  }
  double best = 0.0;
  for (const ChartPoint& p : points)
    if (p.style != PointStyle::Reference) best = std::max(best, p.psnr);
  for (ChartPoint& p : points)
    if (p.style == PointStyle::Reference) {
      p.psnr = best + 10.0;
      p.label += " (exact, at +10 dB; not on the front)";
    }
  return layoutChart(points, job.names[si] + ": reflective-pixel PSNR against frame time",
                     job.chartSize.width, job.chartSize.height, lines);
}

// bench.csv, bench.json, bench.md and a chart per scene (two with --chart-svg, one layout drawn
// twice), as one set: every file written to its
// temporary beside its target first, then all published (core/base/output_file.h). A failure or
// a signal before the end leaves the folder as it was, never new tables beside old charts.
// Returns kExitOk, or the exit code after an error (2: another run took a name meanwhile).
int writeBenchOutputs(const BenchOptions& options, const BenchJob& job, const BenchRun& run) {
  const std::string paper = formatPaperTable(run.rows);
  const std::string md = "# specula bench\n\n" + run.note + "\n\nGL: " + run.glLine + "\n\n" +
                         formatMarkdownRows(run.rows) +
                         (paper.empty() ? std::string()
                                        : "\n## Against the paper's Table 1\n\n" + paper);
  OutputSet outputs;
  for (const auto& [path, text] :
       {std::pair{job.outputs[0], formatCsv(run.rows)},
        std::pair{job.outputs[1], formatJson(run.rows, run.note, run.glLine)},
        std::pair{job.outputs[2], md}}) {
    auto written = writeTemporaryFile(path.string(), text);
    if (!written) return fail(kExitFailure, written.error().message);
    outputs.add(std::move(written).value());
  }
  const std::size_t scenes = job.scenes.size();
  for (std::size_t si = 0; si < scenes; ++si) {
    auto chart = benchChart(job, run, si);
    if (!chart) return fail(kExitFailure, chart.error().message);
    auto image = renderChart(*chart);
    if (!image) return fail(kExitFailure, image.error().message);
    auto written = writeImageTemporary(job.outputs[3 + si].string(), *image);
    if (!written) return fail(kExitFailure, written.error().message);
    outputs.add(std::move(written).value());
    if (!job.chartSvg) continue;
    auto svg = writeTemporaryFile(job.outputs[3 + scenes + si].string(), chartSvg(*chart));
    if (!svg) return fail(kExitFailure, svg.error().message);
    outputs.add(std::move(svg).value());
  }
  return publishOutputs(outputs, options.force);
}

int runBench(const BenchOptions& options) {
  BenchJob job;
  if (const int code = prepareBench(options, job); code != kExitOk) return code;
  // Only once the input is known good: bad input leaves no folder behind.
  if (Status made = createOutDir(options.outDir, kReferenceFolder); !made)
    return fail(kExitFailure, made.error().message);
  auto context = gl::Context::createHeadless();
  if (!context) return fail(kExitFailure, context.error().message);
  BenchRun run;
  describeGl(**context, run);
  if (const int code = measureBench(options, job, run); code != kExitOk) return code;
  // As `specula render`: GL errors are reported (and logged above as they happened), the
  // measurements still written.
  if ((*context)->glErrorCount() > 0)
    std::printf("gl errors   %llu (see the log above)\n",
                static_cast<unsigned long long>((*context)->glErrorCount()));
  markPareto(run.rows);
  setPlainRatios(run.rows);
  if (const int code = writeBenchOutputs(options, job, run); code != kExitOk) return code;
  for (const fs::path& path : job.outputs) std::printf("wrote       %s\n", path.string().c_str());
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
                  "Folder for bench.csv, bench.json, bench.md, chart-SCENE.png (and .svg) and the "
                  "cached references")
      ->default_str("bench");
  cmd->add_option("--gloss-samples", options->glossSamples, "Reference lobe samples per glossy hit")
      ->default_str("16");
  cmd->add_option("--chart-size", options->chartSize, "Chart image size WxH")->default_str("960x720");
  cmd->add_flag("--chart-svg", options->chartSvg,
                "Also write each chart as chart-SCENE.svg beside chart-SCENE.png");
  cmd->add_flag("!--no-baselines", options->baselines,
                "Without a method sweep, do not add the traditional and stencil baselines");
  cmd->add_flag("--force", options->force, "Overwrite existing output files");
  return [options] { return runBench(*options); };
}

}  // namespace specula::app
