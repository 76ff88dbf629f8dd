// `specula render`: a headless image of a scene to PNG or EXR, with every render setting from
// the command line, the reflection statistics (--stats, --stats-json, with per-pass times:
// --stats-timing) and a frame-time loop for benchmarks (--frames). The image written is the
// converged one: the frames that curved interreflections need are drawn first, the first
// frame and its shader compilation reported apart.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/base/file_check.h"
#include "core/base/message_text.h"
#include "core/base/text_file.h"
#include "core/gl/context.h"
#include "core/image/image_io.h"
#include "core/render/frame/settings_io.h"
#include "core/render/scene_renderer.h"

namespace specula::app {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  ViewOptions view;
  std::string out;
  bool force = false;
  // Every render setting (--method, --depth, --curved, ...) from the settings table
  // (app/cli_common.h, addRenderSettingOptions).
  RenderSettingOptions settings;
  bool stats = false;
  std::string statsJson;
  // auto, fenced or gpu-timestamps (core/render/passes/pass_timing.h)
  std::string statsTiming = "auto";
  int frames = 0;
  std::string settingsPath;     // --settings: a settings file (a viewer screenshot's .json)
  CLI::App* command = nullptr;  // to tell options given on the command line from defaults
};

// Without --out: "<scene>.png" in the current folder, or the first "<scene>-N.png" that does
// not exist, so that running the same command twice never overwrites an earlier image. Two
// runs at once may both pick one name: publishing never replaces, and the one that finds the
// name taken asks again (writeOutputs).
std::string defaultOutput(const std::string& scenePath) {
  const std::string stem = fs::path(scenePath).stem().string();
  std::string candidate = stem + ".png";
  for (int n = 1; pathExists(candidate); ++n) candidate = stem + "-" + std::to_string(n) + ".png";
  return candidate;
}

// "fenced" or "gpu": what a frame's times are (FrameStats::passTiming).
const char* timeWord(const FrameStats& stats) {
  return stats.passTiming == PassTiming::Fenced ? "fenced" : "gpu";
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// What a render needs once its options are checked: the scene, the view, the settings and
// where the outputs go.
struct RenderJob {
  Scene scene;
  View view;
  RenderSettings settings;
  std::string out;
  std::string defaultFor;  // without --out: the scene whose default name `out` is
  PassTiming passTiming = PassTiming::GpuTimestamps;
  bool autoTiming = true;  // passTiming chosen once the GL is known
};

// What the frames gave: the written image, the first frame apart (its shader compilation),
// the frames that let the maps settle, then --frames timed frames.
struct RenderRun {
  Image image;
  FrameStats first;     // the first frame's statistics (compile time and first-frame times)
  FrameStats last;      // the written frame's
  double firstMs = 0.0;
  int settleFrames = 0;  // frames drawn until the maps settled, the first included
  std::vector<double> frameMs, gpuMs;  // --frames
  std::string glRenderer;
  unsigned long long glErrors = 0;
  std::optional<RenderPlan> plan;  // what the renderer allocated by and chose (lookups)
};

// The settings file's scene, size and time where the command line does not give them.
// Returns the file (empty without --settings) or an exit code.
std::variant<std::optional<SettingsFile>, int> readSettingsFor(RenderOptions& options) {
  if (options.settingsPath.empty()) return std::optional<SettingsFile>{};
  auto read = readSettingsFile(options.settingsPath);
  if (!read) {
    std::fprintf(stderr, "specula: %s\n", read.error().message.c_str());
    return kExitBadInput;
  }
  const auto fromCli = [&](const char* option) { return options.command->count(option) > 0; };
  if (options.view.scene.empty() && read->scene) options.view.scene = *read->scene;
  if (!fromCli("--size"))
    options.view.size = std::to_string(read->settings.width) + "x" + std::to_string(read->settings.height);
  if (!fromCli("--time") && read->time) options.view.time = *read->time;
  return std::optional<SettingsFile>(std::move(read).value());
}

// Checks every option and output path before any work, then loads the scene and places the
// view. Returns kExitOk with `job` filled, or the exit code after a one-line error.
int prepareRender(const RenderOptions& given, RenderJob& job) {
  RenderOptions options = given;
  auto read = readSettingsFor(options);
  if (const int* code = std::get_if<int>(&read)) return *code;
  const std::optional<SettingsFile> file = std::get<0>(std::move(read));
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "specula: %s\n", message.c_str());
    return kExitBadInput;
  };
  const auto size = parseSize(options.view.size);
  if (!size) return fail(size.error().message);
  // The settings file's render settings (or the defaults), then the options given here.
  job.settings = file ? file->settings : RenderSettings{};
  job.settings.width = size->width;
  job.settings.height = size->height;
  if (Status set = options.settings.apply(job.settings); !set) return fail(set.error().message);
  job.autoTiming = options.statsTiming == "auto";
  if (!job.autoTiming) {
    const std::optional<PassTiming> parsed = parsePassTiming(options.statsTiming);
    if (!parsed)
      return fail("--stats-timing: expected auto, fenced or gpu-timestamps, got '" +
                  printableForMessage(options.statsTiming) + "'");
    job.passTiming = *parsed;
  }
  if (options.frames < 0 || options.frames > 100000)
    return fail("--frames must be between 0 and 100000");
  if (options.out.empty())
    job.defaultFor = options.view.scene.empty() ? defaultScenePath() : options.view.scene;
  job.out = options.out.empty() ? defaultOutput(job.defaultFor) : options.out;
  if (Status out = checkImageOutput(job.out, options.force); !out) return fail(out.error().message);
  if (!options.statsJson.empty())
    if (Status stats = checkOutputFile(options.statsJson, options.force); !stats)
      return fail(stats.error().message);
  if (Status distinct = checkDistinctOutputs({{"--out", job.out}, {"--stats-json", options.statsJson}});
      !distinct)
    return fail(distinct.error().message);
  auto scene = loadSceneFor(options.view);
  if (!scene) return fail(scene.error().message);
  const bool fileView = file && file->view && options.command->count("--camera") == 0 &&
                        options.command->count("--look-at") == 0;
  auto view = fileView ? Result<View>(*file->view) : viewFor(*scene, options.view, *size);
  if (!view) return fail(view.error().message);
  job.scene = std::move(scene).value();
  job.view = *view;
  return kExitOk;
}

void printFrameLine(const RenderOptions& options, int index, const FrameStats& stats) {
  if (!options.stats || stats.curved == CurvedMethod::None) return;
  std::printf("frame %-5d %s faces %d, %d maps completed (generation %d), %s %.3f ms\n", index,
              toString(stats.envMap), stats.cubeFacesRendered, stats.envMapsCompleted,
              stats.cubeGenerations, timeWord(stats), stats.gpuMs);
}

// The first frame (timed apart: it compiles the shaders), the frames until the maps settle,
// then options.frames timed frames. Returns kExitOk or the exit code after an error.
int drawFrames(const RenderOptions& options, RenderJob& job, RenderRun& run) {
  auto context = gl::Context::createHeadless();
  if (!context) {
    std::fprintf(stderr, "specula: %s\n", context.error().message.c_str());
    return kExitFailure;
  }
  auto renderer = SceneRenderer::create(job.scene);
  if (!renderer) {
    std::fprintf(stderr, "specula: %s\n", renderer.error().message.c_str());
    return kExitFailure;
  }
  // Pass times: auto is fenced on a software rasteriser when statistics are asked for (its
  // timestamps stamp the queueing of commands, not their execution), else GPU timestamps (the
  // GPU never stalls for them).
  const bool wantStats = options.stats || !options.statsJson.empty();
  if (job.autoTiming && wantStats && isSoftwareRenderer((*context)->renderer()))
    job.passTiming = PassTiming::Fenced;
  (*renderer)->setPassTiming(job.passTiming);
  SceneRenderer& r = **renderer;
  int index = 0;  // --stats: frame 0 is the first
  const auto draw = [&]() -> bool {
    const auto t0 = std::chrono::steady_clock::now();
    if (Status drawn = r.draw(job.scene, job.view, job.settings); !drawn) {
      std::fprintf(stderr, "specula: %s\n", drawn.error().message.c_str());
      return false;
    }
    run.frameMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    run.gpuMs.push_back(r.lastStats().gpuMs);
    printFrameLine(options, index++, r.lastStats());
    return true;
  };
  if (!draw()) return kExitFailure;
  run.first = r.lastStats();
  run.firstMs = run.frameMs.front();
  // Curved interreflections build up one bounce per generation of the environment maps: the
  // image is written once they have settled, as the viewer shows the scene after a moment.
  const int bound = SceneRenderer::framesToSettle(job.scene, job.settings);
  for (run.settleFrames = 1; !r.settled(); ++run.settleFrames) {
    if (run.settleFrames >= bound) {
      std::fprintf(stderr, "specula: internal error: environment maps not settled after %d frames\n",
                   run.settleFrames);
      return kExitFailure;
    }
    if (!draw()) return kExitFailure;
  }
  run.frameMs.clear();
  run.gpuMs.clear();
  for (int i = 0; i < options.frames; ++i)
    if (!draw()) return kExitFailure;
  run.image = r.readColor();
  run.last = r.lastStats();
  run.plan = r.lastPlan();
  run.glRenderer = (*context)->renderer();
  run.glErrors = (*context)->glErrorCount();
  return kExitOk;
}

// The image and the statistics file, written first, then published together: both or neither.
// A name another run took meanwhile is an error (exit 2), or for a default name the next free
// one (job.out is then that). Returns kExitOk, or the exit code after an error.
int writeOutputs(const RenderOptions& options, RenderJob& job, const RenderRun& run) {
  if (Status finite = checkFinitePixels(run.image, job.out); !finite) {
    std::fprintf(stderr, "specula: %s\n", finite.error().message.c_str());
    return kExitFailure;
  }
  OutputSet outputs;
  auto image = writeImageTemporary(job.out, run.image);
  if (!image) {
    std::fprintf(stderr, "specula: %s\n", image.error().message.c_str());
    return kExitFailure;
  }
  outputs.add(std::move(image).value());
  if (!options.statsJson.empty()) {
    auto stats = writeTemporaryFile(options.statsJson, formatStatsJson(run.last));
    if (!stats) {
      std::fprintf(stderr, "specula: %s\n", stats.error().message.c_str());
      return kExitFailure;
    }
    outputs.add(std::move(stats).value());
  }
  int tries = 0;
  const auto nextDefaultName = [&](PendingFile& file) {
    if (job.defaultFor.empty() || &file != &outputs[0] || ++tries > 1000) return false;
    file.setTarget(defaultOutput(job.defaultFor));
    return true;
  };
  const int code = publishOutputs(outputs, options.force, nextDefaultName);
  job.out = outputs[0].target().string();
  return code;
}

void printCurvedLine(const RenderJob& job, const FrameStats& stats) {
  const bool anyCurved = std::any_of(job.scene.objects.begin(), job.scene.objects.end(),
                                     [](const Object& o) { return o.reflector == ReflectorClass::Curved; });
  if (stats.curved == CurvedMethod::ViewDependent) {
    int maps = 0;
    for (const NodeStats& n : stats.nodes) maps += n.curved && n.status == NodeStatus::Rendered;
    std::printf("curved      view-dependent, %d reflectors, %d sphere maps (%s) in the levels' "
                "maps\n",
                stats.curvedReflectors, maps, sphereProjectionText(stats).c_str());
  } else if (stats.curved == CurvedMethod::Traced) {
    std::printf("curved      traced, %d reflectors, %llu rays (%s), BVH %d top + %d mesh nodes "
                "over %d triangles, %zu bytes\n",
                stats.curvedReflectors, static_cast<unsigned long long>(stats.tracedRays),
                tracedRaysText(stats).c_str(), stats.traceTopNodes, stats.traceMeshNodes,
                stats.traceTriangles, stats.traceBytes);
  } else if (stats.curved != CurvedMethod::None) {
    std::printf("curved      %s, %s maps (%s), %d reflectors, %d faces of %dx%d per map, %zu "
                "bytes; lookup %s: %d distance, %d box, %d off\n",
                toString(stats.curved), toString(stats.envMap), toString(stats.envUpdate),
                stats.curvedReflectors, stats.envFacesPerMap, stats.envSize, stats.envSize,
                stats.cubeBytes, toString(stats.envCorrection), stats.distanceReflectors,
                stats.proxyBoxReflectors, stats.directionReflectors);
  } else if (anyCurved && job.settings.curved != CurvedMethod::None) {
    // Not drawn: the stencil method has no curved path; the others reflect nothing at depth 0
    // or where no curved reflector can reflect (the render plan's traceable ones).
    if (job.settings.method == ReflectionMethod::Stencil)
      std::printf("curved      R = 0 (%s needs --method reflection-tracing or traditional)\n",
                  toString(job.settings.curved));
    else
      std::printf("curved      R = 0 (%s)\n",
                  stats.maxDepth == 0 ? "depth 0" : "no curved reflector to trace");
  }
  if (!stats.curvedChoice.empty() && stats.curved != CurvedMethod::None && stats.curvedReflectors > 0)
    std::printf("            %s chosen by auto: %s\n", toString(stats.curved),
                stats.curvedChoice.c_str());
}

void printSummary(const RenderOptions& options, const RenderJob& job, const RenderRun& run,
                  double totalMs) {
  const FrameStats& stats = run.last;
  std::size_t planar = 0, curved = 0;
  for (const Object& o : job.scene.objects) {
    planar += o.reflector == ReflectorClass::Planar;
    curved += o.reflector == ReflectorClass::Curved;
  }
  std::printf("scene       %s\n", job.scene.sourcePath.c_str());
  std::printf("objects     %zu (%zu triangles), %zu planar and %zu curved reflectors\n",
              job.scene.objects.size(), job.scene.triangleCount(), planar, curved);
  std::printf("image       %dx%d, first frame %.1f ms (%d shader programs compiled in %.1f ms), "
              "%d frames until the maps settled, total %.1f ms\n",
              job.settings.width, job.settings.height, run.firstMs, run.first.programsCompiled,
              run.first.compileMs, run.settleFrames, totalMs);
  std::printf("method      %s, depth %d, culling %s, maps %dx%d\n", toString(job.settings.method),
              stats.maxDepth, job.settings.culling ? "on" : "off", stats.mapWidth, stats.mapHeight);
  std::printf("reflections %d rendered, %lld texels, %zu bytes of reflection textures\n",
              stats.reflections, stats.texelsRendered, stats.textureBytes);
  printCurvedLine(job, stats);
  if (options.frames > 0) {
    std::printf("frames      %d after the maps settled: median %.3f ms (min %.3f), %s median "
                "%.3f ms\n",
                options.frames, median(run.frameMs),
                *std::min_element(run.frameMs.begin(), run.frameMs.end()), timeWord(stats),
                median(run.gpuMs));
    std::printf("first frame %.3f ms cpu, %s %.3f ms, %d shader programs compiled in %.1f ms\n",
                run.first.cpuMs, timeWord(run.first), run.first.gpuMs,
                run.first.programsCompiled, run.first.compileMs);
  }
  std::printf("gl          %s\n", run.glRenderer.c_str());
  if (run.glErrors > 0) std::printf("gl errors   %llu (see the log above)\n", run.glErrors);
  if (options.stats) {
    std::printf("%s", formatStatsText(stats).c_str());
    if (run.plan) std::printf("%s", formatPlanText(*run.plan).c_str());
  }
  std::printf("wrote       %s\n", job.out.c_str());
  if (!options.statsJson.empty()) std::printf("stats       %s\n", options.statsJson.c_str());
}

int runRender(const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RenderJob job;
  if (const int code = prepareRender(options, job); code != kExitOk) return code;
  RenderRun run;
  if (const int code = drawFrames(options, job, run); code != kExitOk) return code;
  const double totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (const int code = writeOutputs(options, job, run); code != kExitOk) return code;
  printSummary(options, job, run, totalMs);
  return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render one frame headless to a PNG or EXR file");
  addViewOptions(*cmd, options->view);
  cmd->add_option("-o,--out", options->out,
                  "Output file (.png sRGB, .exr linear); default: SCENE.png, never overwriting");
  cmd->add_flag("--force", options->force,
                "Overwrite the output (and --stats-json) file if it exists");
  // --method, --depth, --map-size, --culling (--no-culling), --curved, --env-size, ...: the
  // settings table's, its help, checks and defaults.
  addRenderSettingOptions(*cmd, options->settings);
  cmd->add_flag("--stats", options->stats,
                "Print the reflection tree (nodes by level, culled ones with the reason), "
                "reflections per level, texels, texture memory, the time of every pass (see "
                "--stats-timing) and the shaders compiled");
  cmd->add_option("--stats-json", options->statsJson,
                  "Write the frame's statistics as JSON to FILE");
  cmd->add_option("--stats-timing", options->statsTiming,
                  "How pass times are measured: fenced (each pass waits for the GPU, wall-clock; "
                  "serialises the frame), gpu-timestamps (GL_TIMESTAMP queries), or auto: fenced "
                  "on a software rasteriser (llvmpipe, softpipe) with --stats or --stats-json, "
                  "else gpu-timestamps")
      ->default_str("auto");
  cmd->add_option("--frames", options->frames,
                  "After the frames curved interreflections need to settle (always drawn), draw "
                  "N more: prints their median time; the last frame is written (--stats: one "
                  "line per frame)")
      ->default_str("0");
  cmd->add_option("--settings", options->settingsPath,
                  "Settings file (a viewer screenshot's .json): scene, size, camera, time and "
                  "render settings; options given here win over it");
  options->command = cmd;
  return [options] { return runRender(*options); };
}

}  // namespace specula::app
