// `specula render`: one headless frame of a scene to PNG or EXR, with the planar reflection
// method, depth, map size and culling chosen on the command line, the reflection statistics
// (--stats, --stats-json, with per-pass times: --stats-timing) and a frame-time loop for
// benchmarks (--frames, the first frame and its shader compilation reported apart), which also
// lets the curved reflectors' environment maps converge (--curved, --env, --env-size, ...).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/gl/context.h"
#include "core/image/image_io.h"
#include "core/render/scene_renderer.h"
#include "core/render/settings_io.h"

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
  std::string statsTiming = "auto";  // auto, fenced or gpu-timestamps (core/render/pass_timing.h)
  int frames = 0;
  std::string settingsPath;     // --settings: a settings file (a viewer screenshot's .json)
  CLI::App* command = nullptr;  // to tell options given on the command line from defaults
};

// Without --out: "<scene>.png" in the current folder, or the first "<scene>-N.png" that does
// not exist, so that running the same command twice never overwrites an earlier image.
std::string defaultOutput(const std::string& scenePath) {
  const std::string stem = fs::path(scenePath).stem().string();
  std::string candidate = stem + ".png";
  for (int n = 1; fs::exists(candidate); ++n) candidate = stem + "-" + std::to_string(n) + ".png";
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

int runRender(const RenderOptions& given) {
  // --settings FILE: its scene, size, time, camera and render settings, except where the
  // command line gives the option itself.
  RenderOptions options = given;
  std::optional<SettingsFile> file;
  const auto fromCli = [&](const char* option) { return !file || options.command->count(option) > 0; };
  if (!options.settingsPath.empty()) {
    auto read = readSettingsFile(options.settingsPath);
    if (!read) {
      std::fprintf(stderr, "specula: %s\n", read.error().message.c_str());
      return kExitBadInput;
    }
    file = std::move(read).value();
    if (options.view.scene.empty() && file->scene) options.view.scene = *file->scene;
    if (!fromCli("--size"))
      options.view.size = std::to_string(file->settings.width) + "x" + std::to_string(file->settings.height);
    if (!fromCli("--time") && file->time) options.view.time = *file->time;
  }
  const auto size = parseSize(options.view.size);
  if (!size) {
    std::fprintf(stderr, "specula: %s\n", size.error().message.c_str());
    return kExitBadInput;
  }
  // The settings file's render settings (or the defaults), then the options given here.
  RenderSettings settings = file ? file->settings : RenderSettings{};
  settings.width = size->width;
  settings.height = size->height;
  if (Status set = options.settings.apply(settings); !set) {
    std::fprintf(stderr, "specula: %s\n", set.error().message.c_str());
    return kExitBadInput;
  }
  const bool autoTiming = options.statsTiming == "auto";  // chosen once the context is known
  PassTiming passTiming = PassTiming::GpuTimestamps;
  if (!autoTiming) {
    const std::optional<PassTiming> parsed = parsePassTiming(options.statsTiming);
    if (!parsed) {
      std::fprintf(stderr,
                   "specula: --stats-timing: expected auto, fenced or gpu-timestamps, got '%s'\n",
                   options.statsTiming.c_str());
      return kExitBadInput;
    }
    passTiming = *parsed;
  }
  if (options.frames < 0 || options.frames > 100000) {
    std::fprintf(stderr, "specula: --frames must be between 0 and 100000\n");
    return kExitBadInput;
  }
  const std::string out =
      options.out.empty()
          ? defaultOutput(options.view.scene.empty() ? defaultScenePath() : options.view.scene)
          : options.out;
  if (!isWritableImagePath(out)) {
    std::fprintf(stderr, "specula: %s: unsupported output format (use .png or .exr)\n",
                 out.c_str());
    return kExitBadInput;
  }
  for (const std::string& path : {out, options.statsJson}) {
    if (!path.empty() && fs::exists(path) && !options.force) {
      std::fprintf(stderr, "specula: %s: file exists; use --force to overwrite it\n", path.c_str());
      return kExitBadInput;
    }
  }

  const auto start = std::chrono::steady_clock::now();
  auto scene = loadSceneFor(options.view);
  if (!scene) {
    std::fprintf(stderr, "specula: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  const bool fileView = file && file->view && !fromCli("--camera") && !fromCli("--look-at");
  auto view = fileView ? Result<View>(*file->view) : viewFor(*scene, options.view, *size);
  if (!view) {
    std::fprintf(stderr, "specula: %s\n", view.error().message.c_str());
    return kExitBadInput;
  }

  auto context = gl::Context::createHeadless();
  if (!context) {
    std::fprintf(stderr, "specula: %s\n", context.error().message.c_str());
    return kExitFailure;
  }
  auto renderer = SceneRenderer::create(*scene);
  if (!renderer) {
    std::fprintf(stderr, "specula: %s\n", renderer.error().message.c_str());
    return kExitFailure;
  }
  // Pass times: auto is fenced on a software rasteriser when statistics are asked for (its
  // timestamps stamp the queueing of commands, not their execution), else GPU timestamps (the
  // GPU never stalls for them).
  const bool wantStats = options.stats || !options.statsJson.empty();
  if (autoTiming && wantStats && isSoftwareRenderer((*context)->renderer()))
    passTiming = PassTiming::Fenced;
  (*renderer)->setPassTiming(passTiming);
  const auto frameStart = std::chrono::steady_clock::now();
  auto image = (*renderer)->render(*scene, *view, settings);
  const auto frameEnd = std::chrono::steady_clock::now();
  if (!image) {
    std::fprintf(stderr, "specula: %s\n", image.error().message.c_str());
    return kExitFailure;
  }
  FrameStats firstStats = (*renderer)->lastStats();
  const auto printFrame = [&](int index, const FrameStats& stats) {
    if (!options.stats || stats.curved == CurvedMethod::None) return;
    std::printf("frame %-5d %s faces %d, %d maps completed (generation %d), %s %.3f ms\n", index,
                toString(stats.envMap), stats.cubeFacesRendered, stats.envMapsCompleted,
                stats.cubeGenerations, timeWord(stats), stats.gpuMs);
  };
  printFrame(0, firstStats);
  const FrameStats frame0 = firstStats;  // its compile time is reported apart

  // --frames: the same frame again N times (no read-back), for the median frame time.
  std::vector<double> frameMs, gpuMs;
  for (int i = 0; i < options.frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    if (auto drawn = (*renderer)->draw(*scene, *view, settings); !drawn) {
      std::fprintf(stderr, "specula: %s\n", drawn.error().message.c_str());
      return kExitFailure;
    }
    frameMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    gpuMs.push_back((*renderer)->lastStats().gpuMs);
    printFrame(i + 1, (*renderer)->lastStats());
  }
  // With --frames the last frame is written: curved reflections converge over frames (planar
  // reflections give the same image every frame).
  if (options.frames > 0) {
    image = (*renderer)->readColor();
    firstStats = (*renderer)->lastStats();
  }

  WriteOptions write;
  write.overwrite = options.force;
  if (auto written = writeImage(out, *image, write); !written) {
    std::fprintf(stderr, "specula: %s\n", written.error().message.c_str());
    return kExitFailure;
  }
  if (!options.statsJson.empty()) {
    if (auto written = writeTextFile(options.statsJson, formatStatsJson(firstStats), options.force);
        !written) {
      std::fprintf(stderr, "specula: %s\n", written.error().message.c_str());
      return kExitFailure;
    }
  }

  std::size_t planar = 0, curved = 0;
  for (const Object& o : scene->objects) {
    planar += o.reflector == ReflectorClass::Planar;
    curved += o.reflector == ReflectorClass::Curved;
  }
  const auto ms = [](auto a, auto b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::printf("scene       %s\n", scene->sourcePath.c_str());
  std::printf("objects     %zu (%zu triangles), %zu planar and %zu curved reflectors\n",
              scene->objects.size(), scene->triangleCount(), planar, curved);
  std::printf("image       %dx%d, frame %.1f ms (%d shader programs compiled in %.1f ms), "
              "total %.1f ms\n",
              size->width, size->height, ms(frameStart, frameEnd), frame0.programsCompiled,
              frame0.compileMs, ms(start, frameEnd));
  std::printf("method      %s, depth %d, culling %s, maps %dx%d\n", toString(settings.method),
              firstStats.maxDepth, settings.culling ? "on" : "off", firstStats.mapWidth,
              firstStats.mapHeight);
  std::printf("reflections %d rendered, %lld texels, %zu bytes of reflection textures\n",
              firstStats.reflections, firstStats.texelsRendered, firstStats.textureBytes);
  if (firstStats.curved == CurvedMethod::ViewDependent) {
    int maps = 0;
    for (const NodeStats& n : firstStats.nodes) maps += n.curved && n.status == NodeStatus::Rendered;
    std::printf("curved      view-dependent, %d reflectors, %d sphere maps (%s) in the levels' "
                "maps\n",
                firstStats.curvedReflectors, maps, sphereProjectionText(firstStats).c_str());
  } else if (firstStats.curved != CurvedMethod::None) {
    std::printf("curved      %s, %s maps (%s), %d reflectors, %d faces of %dx%d per map, %d faces "
                "this frame, %zu bytes\n",
                toString(firstStats.curved), toString(firstStats.envMap),
                toString(firstStats.envUpdate), firstStats.curvedReflectors,
                firstStats.envFacesPerMap, firstStats.envSize, firstStats.envSize,
                firstStats.cubeFacesRendered, firstStats.cubeBytes);
  } else if (curved > 0 && settings.curved != CurvedMethod::None) {
    std::printf("curved      R = 0 (%s needs --method reflection-tracing or traditional)\n",
                toString(settings.curved));
  }
  if (options.frames > 0) {
    // The first frame compiles the shader variants it needs: apart from the steady ones.
    std::printf("frames      %d: median %.3f ms (min %.3f), %s median %.3f ms; the first "
                "frame apart\n",
                options.frames, median(frameMs), *std::min_element(frameMs.begin(), frameMs.end()),
                timeWord(frame0), median(gpuMs));
    std::printf("first frame %.3f ms cpu, %s %.3f ms, %d shader programs compiled in %.1f ms\n",
                frame0.cpuMs, timeWord(frame0), frame0.gpuMs, frame0.programsCompiled,
                frame0.compileMs);
  }
  std::printf("gl          %s\n", (*context)->renderer().c_str());
  if ((*context)->glErrorCount() > 0)
    std::printf("gl errors   %llu (see the log above)\n",
                static_cast<unsigned long long>((*context)->glErrorCount()));
  if (options.stats) std::printf("%s", formatStatsText(firstStats).c_str());
  std::printf("wrote       %s\n", out.c_str());
  if (!options.statsJson.empty()) std::printf("stats       %s\n", options.statsJson.c_str());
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
                  "Draw the frame N more times: prints the median frame time, lets curved "
                  "interreflections converge (the last frame is written; --stats: one line per "
                  "frame)")
      ->default_str("0");
  cmd->add_option("--settings", options->settingsPath,
                  "Settings file (a viewer screenshot's .json): scene, size, camera, time and "
                  "render settings; options given here win over it");
  options->command = cmd;
  return [options] { return runRender(*options); };
}

}  // namespace specula::app
