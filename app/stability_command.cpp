// `specula stability`: the stability report. Renders every stiff and extreme scene
// (assets/scenes/stiff_*.gltf by default) with every method (core/bench/stability.h) at each
// depth of --depths, a few frames each, and prints one row per scene, method and depth: NaN or
// Inf pixels, GL errors, reflective-pixel PSNR against the reference ray tracer (cached as
// `specula bench` caches it), texture memory against the render plan, frame time and a status.
// Exit 1 when a row failed (NaN/Inf, a GL error, a failed frame: bugs); memory off the plan and
// PSNR under --psnr-floor are warnings and exit 0. The tables are written before exiting.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "core/base/file_check.h"
#include "core/base/text_file.h"
#include "core/bench/measure.h"
#include "core/bench/reference_cache.h"
#include "core/bench/results.h"
#include "core/bench/stability.h"
#include "core/bench/value_text.h"
#include "core/gl/context.h"
#include "core/render/scene_renderer.h"

namespace specula::app {
namespace {

namespace fs = std::filesystem;
using namespace specula::bench;

struct StabilityOptions {
  std::vector<std::string> scenes;
  std::string depths = "1,2,4,8,16";
  std::string methods;  // "" = all
  std::string size = "128x96";
  int frames = 5;
  int warmup = -1;
  RenderSettingOptions settings;  // --env-size: the settings table's
  int glossSamples = 16;
  double psnrFloor = 30.0;
  std::string cache = "stability-cache";
  std::string csv, json, markdown;
  bool force = false;
};

// What every row starts from: the defaults with 64-texel environment maps.
RenderSettings stabilityDefaults() {
  RenderSettings settings;
  settings.envSize = 64;
  return settings;
}

Result<std::vector<StabilityMethod>> parseMethodList(const std::string& text) {
  if (text.empty()) return stabilityMethods();
  std::vector<StabilityMethod> list;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    const auto& all = stabilityMethods();
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](const StabilityMethod& m) { return m.name == item; });
    if (it == all.end())
      return makeError("--methods: unknown method '" + item + "' (expected " +
                       stabilityMethodNames() + ")");
    list.push_back(*it);
  }
  if (list.empty()) return makeError("--methods: expected at least one method");
  return list;
}

// assets/scenes/stiff_*.gltf, sorted.
std::vector<std::string> defaultStiffScenes() {
  std::vector<std::string> paths;
  const fs::path dir = fs::path(defaultScenePath()).parent_path();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("stiff_", 0) == 0 && entry.path().extension() == ".gltf")
      paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

// Untimed frames: --warmup, or the method's own (StabilityMethod::warmupFrames).
int warmupFor(const StabilityOptions& options, const StabilityMethod& method, int depth) {
  return options.warmup >= 0 ? options.warmup : method.warmupFrames(depth);
}

// What a report needs once its options are checked: the depths, methods, size and base settings
// of every row, and the scenes.
struct StabilityJob {
  std::vector<int> depths;
  std::vector<StabilityMethod> methods;
  Size size;
  RenderSettings base;  // stabilityDefaults() with the options' settings
  std::vector<std::string> names;  // the scenes' file stems, each once
  std::vector<Scene> scenes;
};

// The progress bar over every frame of every row.
struct StabilityProgress {
  ProgressBar bar{"stability"};
  long long done = 0, total = 0;
};

// The options' numbers, lists and output paths. Returns kExitOk with `job`'s depths, methods,
// size and base filled, or the exit code after a one-line error.
int checkStabilityOptions(const StabilityOptions& options, StabilityJob& job) {
  auto depths = parseDepthList(options.depths, DepthRepeats::Refused);
  if (!depths) return fail(kExitBadInput, "--" + depths.error().message);
  auto methods = parseMethodList(options.methods);
  if (!methods) return fail(kExitBadInput, methods.error().message);
  auto size = parseSize(options.size);
  if (!size) return fail(kExitBadInput, size.error().message);
  if (options.frames < 1 || options.frames > 10000)
    return fail(kExitBadInput, "--frames must be between 1 and 10000");
  if (options.warmup < -1 || options.warmup > 1000)
    return fail(kExitBadInput, "--warmup must be between 0 and 1000 (or -1: automatic)");
  job.base = stabilityDefaults();
  if (Status set = options.settings.apply(job.base); !set)
    return fail(kExitBadInput, set.error().message);
  if (options.glossSamples < 1 || options.glossSamples > 4096)
    return fail(kExitBadInput, "--gloss-samples must be between 1 and 4096");
  if (!std::isfinite(options.psnrFloor))
    return fail(kExitBadInput, "--psnr-floor must be a finite number of dB");
  if (Status distinct = checkDistinctOutputs(
          {{"--csv", options.csv}, {"--json", options.json}, {"--markdown", options.markdown}});
      !distinct)
    return fail(kExitBadInput, distinct.error().message);
  for (const std::string& path : {options.csv, options.json, options.markdown})
    if (!path.empty())
      if (Status target = checkOutputFile(path, options.force); !target)
        return fail(kExitBadInput, target.error().message);
  job.depths = std::move(depths).value();
  job.methods = std::move(methods).value();
  job.size = *size;
  return kExitOk;
}

// Checks every option, then loads the scenes (default: the stiff ones), each stem once.
int prepareStability(const StabilityOptions& options, StabilityJob& job) {
  if (const int code = checkStabilityOptions(options, job); code != kExitOk) return code;
  const std::vector<std::string> paths = options.scenes.empty() ? defaultStiffScenes() : options.scenes;
  if (paths.empty()) return fail(kExitBadInput, "no scenes: assets/scenes has no stiff_*.gltf");
  for (const std::string& path : paths) {
    const std::string stem = fs::path(path).stem().string();
    if (std::find(job.names.begin(), job.names.end(), stem) != job.names.end())
      return fail(kExitBadInput, path + ": a scene named '" + stem + "' is given twice");
    ViewOptions viewOptions;
    viewOptions.scene = path;
    auto scene = loadSceneFor(viewOptions);
    if (!scene) return fail(kExitBadInput, scene.error().message);
    job.names.push_back(stem);
    job.scenes.push_back(std::move(scene).value());
  }
  return kExitOk;
}

// What the columns mean, printed above the table and written into the JSON and markdown.
std::string stabilityNote(const StabilityOptions& options, const StabilityJob& job,
                          const std::string& glRenderer) {
  char sizeText[64];
  std::snprintf(sizeText, sizeof sizeText, "%dx%d", job.size.width, job.size.height);
  return std::string("specula stability at ") + sizeText + ", " + std::to_string(options.frames) +
         " timed frames after " +
         (options.warmup >= 0
              ? std::to_string(options.warmup) + " warm-up frames"
              : std::string("1 warm-up frame (view-independent: depth; traced: 1)")) +
         ", env maps " + std::to_string(job.base.envSize) + ", GL " + glRenderer +
         ". nan/inf: pixels of the last frame (every frame is checked; a row fails on any); gl err: "
         "KHR_debug errors while drawing the row; levels: the deepest level with a rendered "
         "reflection in the last frame; psnr: reflective pixels against the reference "
         "ray tracer at the same depth (a 'p' suffix: methods that leave curved reflectors without "
         "reflection, against the reference of the scene with R = 0 on them; n/a: no reflective "
         "pixel); maps: planar reflection-map KiB allocated/planned (env: environment maps, face "
         "target and planar maps inside faces against the plan's maps + its bound on the rest; "
         "trace: the traced method's buffers against the plan's upper bound); ms: median wall "
         "time per frame.";
}

// What a scene's rows share: its renderer, its view and its cached references, with those of the
// scene without curved reflections (for the methods without a curved path: R = 0 on curved
// reflectors). Filled in place: the references keep the addresses of the scenes.
struct StabilityScene {
  const Scene* scene = nullptr;
  std::string name;
  std::unique_ptr<SceneRenderer> renderer;
  Scene withoutCurved;
  std::optional<SceneReferences> references, referencesWithoutCurved;
  bool hasCurved = false;
  View view;
};

int openStabilityScene(const StabilityOptions& options, const StabilityJob& job, std::size_t si,
                       StabilityScene& at) {
  at.scene = &job.scenes[si];
  at.name = job.names[si];
  auto sceneHash = sceneContentHash(at.scene->sourcePath);
  if (!sceneHash) return fail(kExitFailure, sceneHash.error().message);
  auto renderer = SceneRenderer::create(*at.scene);
  if (!renderer) return fail(kExitFailure, at.name + ": " + renderer.error().message);
  at.renderer = std::move(renderer).value();
  at.references.emplace(*at.scene, at.name, *sceneHash, options.cache);
  at.withoutCurved = withoutCurvedReflections(*at.scene);
  at.referencesWithoutCurved.emplace(at.withoutCurved, at.name + "-curved-r0",
                                     fnv1a("curved reflectors R = 0", *sceneHash), options.cache);
  at.hasCurved = std::any_of(at.scene->objects.begin(), at.scene->objects.end(),
                             [](const Object& o) { return o.reflector == ReflectorClass::Curved; });
  ViewOptions viewOptions;
  viewOptions.scene = at.scene->sourcePath;
  auto view = viewFor(*at.scene, viewOptions, job.size);
  if (!view) return fail(kExitBadInput, view.error().message);
  at.view = *view;
  return kExitOk;
}

// A reference at `depth` from `refs`, traced (with its own progress bar) on a miss.
Result<const CachedReference*> lookupReference(const StabilityOptions& options,
                                               const StabilityJob& job, StabilityScene& at,
                                               SceneReferences& refs, int depth,
                                               StabilityProgress& progress) {
  progress.bar.finish();
  ProgressBar referenceBar("reference " + at.name + " depth " + std::to_string(depth));
  auto found = refs.get(at.view, job.size.width, job.size.height, depth, options.glossSamples,
                        [&referenceBar](float f) { referenceBar.update(f); });
  referenceBar.finish();
  if (!found) return found.error();
  return found->reference;
}

// The row's measurements from its frames.
void fillRow(const Measurement& measured, StabilityRow& row) {
  const FrameStats& stats = measured.stats;
  row.nonFinitePixels = measured.nonFinitePixels;
  row.nonFiniteFrames = measured.nonFiniteFrames;
  row.glErrors = measured.glErrors;
  if (measured.comparison && measured.comparison->masked && measured.comparison->masked->pixels > 0) {
    row.psnr = measured.comparison->masked->psnr;
    row.reflectivePixels = static_cast<long long>(measured.comparison->masked->pixels);
  }
  row.reflections = stats.reflections;
  for (std::size_t level = 0; level < stats.reflectionsPerLevel.size(); ++level)
    if (stats.reflectionsPerLevel[level] > 0) row.levels = static_cast<int>(level) + 1;
  row.mapBytes = stats.textureBytes;
  row.mapPlanBytes = stats.predictedTextureBytes;
  row.envBytes = stats.cubeBytes;
  row.envPlanBytes = measured.plan.envBytes;
  row.envFacePlanBytes = measured.plan.envFaceBytes;
  row.glossBytes = stats.glossBytes;
  row.glossPlanBytes = measured.plan.glossBytes;
  row.traceBytes = stats.traceBytes;
  row.tracePlanBytes = measured.plan.traceBytes;
  row.medianMs = spreadOf(measured.cpuMs).median;
}

// One row: the scene with one method at one depth. A failed frame is the row's error, not the
// command's.
StabilityRow measureRow(const StabilityOptions& options, const StabilityJob& job,
                        StabilityScene& at, const StabilityMethod& method, int depth,
                        const CachedReference* reference, gl::Context& context,
                        StabilityProgress& progress) {
  RenderSettings settings = job.base;
  settings.width = job.size.width;
  settings.height = job.size.height;
  settings.method = method.method;
  settings.curved = method.curved;
  settings.envMap = method.envMap;
  settings.maxDepth = depth;

  StabilityRow row;
  row.scene = at.name;
  row.method = method.name;
  row.depth = depth;
  row.width = settings.width;
  row.height = settings.height;
  row.curvedWithoutR = at.hasCurved && !method.rendersCurved();

  MeasureOptions measure;
  measure.warmup = warmupFor(options, method, depth);
  measure.frames = options.frames;
  measure.checkEveryFrame = true;
  measure.context = &context;
  measure.onFrame = [&] {
    progress.bar.update(static_cast<float>(++progress.done) / static_cast<float>(progress.total));
  };
  row.frames = measure.warmup + measure.frames;
  const std::uint64_t errorsBefore = context.glErrorCount();
  auto measured = measureConfiguration(*at.renderer, *at.scene, at.view, settings, reference, measure);
  if (!measured) {
    row.error = measured.error().message;
    row.glErrors = context.glErrorCount() - errorsBefore;
    return row;
  }
  fillRow(*measured, row);
  return row;
}

// A scene's rows: at each depth its references (the one without curved reflections traced only
// when a method needs it), then every method.
int measureStabilityScene(const StabilityOptions& options, const StabilityJob& job,
                          std::size_t si, gl::Context& context, StabilityProgress& progress,
                          std::vector<StabilityRow>& rows) {
  StabilityScene at;
  if (const int code = openStabilityScene(options, job, si, at); code != kExitOk) return code;
  const bool needsWithoutCurved =
      at.hasCurved && std::any_of(job.methods.begin(), job.methods.end(),
                                  [](const StabilityMethod& m) { return !m.rendersCurved(); });
  for (int depth : job.depths) {
    auto reference = lookupReference(options, job, at, *at.references, depth, progress);
    if (!reference) return fail(kExitFailure, reference.error().message);
    const CachedReference* referenceWithoutCurved = *reference;
    if (needsWithoutCurved) {
      auto found = lookupReference(options, job, at, *at.referencesWithoutCurved, depth, progress);
      if (!found) return fail(kExitFailure, found.error().message);
      referenceWithoutCurved = *found;
    }
    for (const StabilityMethod& method : job.methods) {
      const bool withoutR = at.hasCurved && !method.rendersCurved();
      rows.push_back(measureRow(options, job, at, method, depth,
                                withoutR ? referenceWithoutCurved : *reference, context, progress));
    }
  }
  return kExitOk;
}

// The table on stdout, then the files asked for. Returns kExitOk or kExitFailure after a failed
// write.
int writeStabilityOutputs(const StabilityOptions& options, const std::vector<StabilityRow>& rows,
                          const std::string& note) {
  std::printf("%s\n\n%s", note.c_str(), formatStabilityText(rows, options.psnrFloor).c_str());
  const std::string md = "# specula stability\n\n" + note + "\n\n## By scene\n\n" +
                         formatStabilitySceneMarkdown(rows, options.psnrFloor) +
                         "\n## By scene and method\n\n" +
                         formatStabilitySummaryMarkdown(rows, options.psnrFloor) +
                         "\n## Every row\n\n" + formatStabilityMarkdown(rows, options.psnrFloor);
  OutputSet outputs;
  for (const auto& [path, text] :
       {std::pair{options.csv, formatStabilityCsv(rows, options.psnrFloor)},
        std::pair{options.json, formatStabilityJson(rows, options.psnrFloor, note)},
        std::pair{options.markdown, md}}) {
    if (path.empty()) continue;
    auto written = writeTemporaryFile(path, text);
    if (!written) return fail(kExitFailure, written.error().message);
    outputs.add(std::move(written).value());
  }
  // Published together: all three new, or none (core/base/output_file.h).
  if (const int code = publishOutputs(outputs, options.force); code != kExitOk) return code;
  for (const std::string& path : {options.csv, options.json, options.markdown})
    if (!path.empty()) std::printf("wrote       %s\n", path.c_str());
  return kExitOk;
}

int runStability(const StabilityOptions& options) {
  StabilityJob job;
  if (const int code = prepareStability(options, job); code != kExitOk) return code;
  if (Status made = createOutDir(options.cache); !made) return fail(kExitFailure, made.error().message);
  auto context = gl::Context::createHeadless();
  if (!context) return fail(kExitFailure, context.error().message);
  const std::string note = stabilityNote(options, job, (*context)->renderer());

  StabilityProgress progress;
  for (std::size_t si = 0; si < job.scenes.size(); ++si)
    for (int depth : job.depths)
      for (const StabilityMethod& m : job.methods)
        progress.total += warmupFor(options, m, depth) + options.frames;
  std::vector<StabilityRow> rows;
  for (std::size_t si = 0; si < job.scenes.size(); ++si)
    if (const int code = measureStabilityScene(options, job, si, **context, progress, rows);
        code != kExitOk)
      return code;
  progress.bar.finish();
  if (const int code = writeStabilityOutputs(options, rows, note); code != kExitOk) return code;
  return anyFailure(rows, options.psnrFloor) ? kExitFailure : kExitOk;
}

}  // namespace

Command addStabilityCommand(CLI::App& app) {
  auto options = std::make_shared<StabilityOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stability",
      "Render the stiff and extreme scenes with every method and depth; report NaN/Inf pixels, "
      "GL errors, PSNR against the reference, memory against the plan and frame time");
  cmd->add_option("scenes", options->scenes, "glTF scenes; default: assets/scenes/stiff_*.gltf");
  cmd->footer("Exit 1 when a row has NaN/Inf pixels, a GL error or a failed frame (the tables are "
              "still written); memory off the plan and PSNR under --psnr-floor are warnings.");
  cmd->add_option("--depths", options->depths, "Comma-separated recursion depths")->default_str("1,2,4,8,16");
  // The list from the table, so that a new method shows up here.
  cmd->add_option("--methods", options->methods,
                  "Comma-separated subset of " + stabilityMethodNames() +
                      " (view-dependent ... traced: reflection tracing with that curved method; "
                      "traditional-...: the traditional method with it); default: all");
  cmd->add_option("--size", options->size, "Image size WxH")
      ->default_str("128x96")
      ->check(sizeValidator());
  cmd->add_option("--frames", options->frames, "Timed frames per row")->default_str("5");
  cmd->add_option("--warmup", options->warmup,
                  "Untimed frames before them; default: 1, view-independent: the depth (maps "
                  "settle), traced: 1 (nothing builds up over frames)");
  addRenderSettingOptions(*cmd, options->settings, stabilityDefaults(), {"env-size"});
  cmd->add_option("--gloss-samples", options->glossSamples, "Reference lobe samples per glossy hit")
      ->default_str("16");
  cmd->add_option("--psnr-floor", options->psnrFloor,
                  "Reflective-pixel PSNR under this is a warning (not a failure)")->default_str("30");
  cmd->add_option("--cache", options->cache, "Folder of the cached reference images")
      ->default_str("stability-cache");
  cmd->add_option("--csv", options->csv, "Also write the rows as CSV to this file");
  cmd->add_option("--json", options->json, "Also write the rows as JSON to this file");
  cmd->add_option("--markdown", options->markdown, "Also write the table as markdown to this file");
  cmd->add_flag("--force", options->force, "Overwrite existing output files");
  return [options] { return runStability(*options); };
}

}  // namespace specula::app
