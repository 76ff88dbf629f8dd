// `specula soak`: long-run stability check (core/render/soak.h). Renders an animated scene
// headless for many frames while cycling through every reflection method, curved method,
// environment map kind, update mode and several depths; prints a progress line to stderr and a
// table per configuration; exits 1 when a frame had NaN/Inf pixels, a GL error or a failed draw,
// or live GL objects or resident memory grew after the warm-up.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/base/memory.h"
#include "core/gl/context.h"
#include "core/render/soak.h"

namespace specula::app {
namespace {

struct SoakCliOptions {
  ViewOptions view;
  int frames = 3000;
  int every = 10;
  int perConfiguration = 1;
  int timeSamples = 0;
  int warmup = -1;
  std::string depths;  // "" = 0, 1 and the scene's depth
  RenderSettingOptions settings;  // --map-size, --env-size, --env-slice: the settings table's
  double rssToleranceMiB = 16.0;
  double heapToleranceMiB = 3.0;
};

// The settings every configuration starts from: the defaults with small environment maps.
RenderSettings soakDefaults() {
  RenderSettings settings;
  settings.envSize = 16;
  return settings;
}

// "0,1,3" -> {0, 1, 3}; each 0..kMaxReflectionDepth.
Result<std::vector<int>> parseDepths(const std::string& text) {
  std::vector<int> depths;
  std::stringstream stream(text);
  const auto fail = [&] {
    return makeError("--depths: expected comma-separated depths 0.." +
                     std::to_string(kMaxReflectionDepth) + ", got '" + text + "'");
  };
  for (std::string item; std::getline(stream, item, ',');) {
    try {
      std::size_t used = 0;
      const int depth = std::stoi(item, &used);
      if (used != item.size() || depth < 0 || depth > kMaxReflectionDepth) return fail();
      depths.push_back(depth);
    } catch (const std::exception&) {
      return fail();
    }
  }
  if (depths.empty()) return fail();
  return depths;
}

int runSoakCommand(const SoakCliOptions& options) {
  const auto size = parseSize(options.view.size);
  if (!size) {
    std::fprintf(stderr, "specula: %s\n", size.error().message.c_str());
    return kExitBadInput;
  }
  if (options.frames < 1 || options.frames > 10000000) {
    std::fprintf(stderr, "specula: --frames must be 1..10000000\n");
    return kExitBadInput;
  }
  if (options.every < 1) {
    std::fprintf(stderr, "specula: --every must be at least 1\n");
    return kExitBadInput;
  }
  if (options.perConfiguration < 1) {
    std::fprintf(stderr, "specula: --per-config must be at least 1\n");
    return kExitBadInput;
  }
  if (options.timeSamples < 0) {
    std::fprintf(stderr, "specula: --time-samples must be 0 (automatic) or more\n");
    return kExitBadInput;
  }
  RenderSettings base = soakDefaults();
  base.width = size->width;
  base.height = size->height;
  if (Status set = options.settings.apply(base); !set) {
    std::fprintf(stderr, "specula: %s\n", set.error().message.c_str());
    return kExitBadInput;
  }
  if (!(options.rssToleranceMiB >= 0.0)) {
    std::fprintf(stderr, "specula: --rss-tolerance must be 0 or more MiB\n");
    return kExitBadInput;
  }
  if (!(options.heapToleranceMiB >= 0.0)) {
    std::fprintf(stderr, "specula: --heap-tolerance must be 0 or more MiB\n");
    return kExitBadInput;
  }
  auto scene = loadSceneFor(options.view);
  if (!scene) {
    std::fprintf(stderr, "specula: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  auto firstView = viewFor(*scene, options.view, *size);
  if (!firstView) {
    std::fprintf(stderr, "specula: %s\n", firstView.error().message.c_str());
    return kExitBadInput;
  }
  std::vector<int> depths;
  if (options.depths.empty()) {
    const int sceneDepth = RenderSettings{}.effectiveDepth(scene->defaultDepth);
    depths = {0, 1};
    if (sceneDepth > 1) depths.push_back(sceneDepth);
  } else {
    auto parsed = parseDepths(options.depths);
    if (!parsed) {
      std::fprintf(stderr, "specula: %s\n", parsed.error().message.c_str());
      return kExitBadInput;
    }
    depths = std::move(parsed).value();
  }

  const std::vector<SoakConfiguration> configurations = soakConfigurations(base, depths);
  SoakOptions soak;
  soak.frames = options.frames;
  soak.readEvery = options.every;
  soak.framesPerConfiguration = options.perConfiguration;
  soak.timeSamples = options.timeSamples;
  soak.warmupFrames = options.warmup;
  soak.rssToleranceBytes = static_cast<std::int64_t>(options.rssToleranceMiB * 1048576.0);
  soak.heapToleranceBytes = static_cast<std::int64_t>(options.heapToleranceMiB * 1048576.0);

  auto context = gl::Context::createHeadless();
  if (!context) {
    std::fprintf(stderr, "specula: %s\n", context.error().message.c_str());
    return kExitFailure;
  }

  // The camera follows the scene's time (an animated camera node); the options were checked
  // on the first frame, so a later failure can only repeat the first view.
  const View fallback = *firstView;
  const SoakView view = [&](const Scene& s, float) {
    auto v = viewFor(s, options.view, *size);
    return v ? *v : fallback;
  };
  // A progress line: rewritten in place on a terminal, else one line per 5% of the run.
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const int step = std::max(1, options.frames / 20);
  const auto started = std::chrono::steady_clock::now();
  auto lastPrint = started;
  const SoakProgress progress = [&](int frame, const SoakReport& r) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = frame + 1 == options.frames;
    if (terminal ? (now - lastPrint < std::chrono::milliseconds(250) && !last)
                 : ((frame + 1) % step != 0 && !last))
      return;
    lastPrint = now;
    const double seconds = std::chrono::duration<double>(now - started).count();
    std::fprintf(stderr,
                 "%ssoak: frame %d/%d, %.1f frames/s, GL objects %lld, RSS %.1f MiB, "
                 "heap %.1f MiB, NaN frames %d, GL errors %llu%s",
                 terminal ? "\r" : "", frame + 1, options.frames,
                 seconds > 0.0 ? (frame + 1) / seconds : 0.0,
                 static_cast<long long>(r.end.objects.totalCount()),
                 static_cast<double>(r.end.rss) / 1048576.0,
                 static_cast<double>(r.end.heap) / 1048576.0, r.totalNanFrames(),
                 static_cast<unsigned long long>(r.totalGlErrors()),
                 terminal && !last ? "   " : "\n");
    std::fflush(stderr);
  };

  auto report = runSoak(*scene, **context, configurations, soak, view, progress);
  if (!report) {
    // "soak: ..." is about the options (too few frames); anything else is the renderer failing.
    const std::string& message = report.error().message;
    std::fprintf(stderr, "specula: %s\n", message.c_str());
    return message.rfind("soak: ", 0) == 0 ? kExitBadInput : kExitFailure;
  }
  std::printf("scene       %s\n", scene->sourcePath.c_str());
  std::printf("image       %dx%d, map size %d, env size %d, read back every %d frames\n",
              size->width, size->height, base.mapSize, base.envSize, options.every);
  std::printf("gl          %s\n\n", (*context)->renderer().c_str());
  std::printf("%s", formatSoakReport(*report).c_str());
  return report->passed() ? kExitOk : kExitFailure;
}

}  // namespace

Command addSoakCommand(CLI::App& app) {
  auto options = std::make_shared<SoakCliOptions>();
  options->view.size = "64x48";
  CLI::App* cmd = app.add_subcommand(
      "soak",
      "Render an animated scene for many frames through every method, curved method, env map "
      "kind, update mode and depth; fail on NaN, GL errors or growth of GL objects or memory");
  cmd->add_option("scene", options->view.scene,
                  std::string("glTF scene (.gltf or .glb); default: ") + kDefaultSceneHelp);
  cmd->add_option("--size", options->view.size, "Frame size WxH in pixels")
      ->default_str("64x48")
      ->check(sizeValidator());
  cmd->add_option("--camera", options->view.camera, "Use glTF camera N (0-based)");
  cmd->add_option("--frames", options->frames,
                  "Frames to draw; at least the warm-up plus two schedule periods (2790 for the "
                  "default 30 configurations)")
      ->default_str("3000");
  cmd->add_option("--every", options->every,
                  "Read every K-th frame back and check it for NaN/Inf pixels")
      ->default_str("10");
  cmd->add_option("--depths", options->depths,
                  "Reflection depths to cycle through, e.g. 1,2,3; default: 0, 1 and the scene's");
  cmd->add_option("--per-config", options->perConfiguration,
                  "Consecutive frames in each configuration")
      ->default_str("1");
  cmd->add_option("--time-samples", options->timeSamples,
                  "Animation times per loop, one per frame; 0 = one more than the frames of a "
                  "configuration cycle, so every configuration meets every time")
      ->default_str("0");
  cmd->add_option("--warmup", options->warmup,
                  "Frames before the growth checks; default and minimum: one schedule period");
  addRenderSettingOptions(*cmd, options->settings, soakDefaults(),
                          {"map-size", "env-size", "env-slice"});
  cmd->add_option("--rss-tolerance", options->rssToleranceMiB,
                  "Allowed growth of the resident memory's floor (lowest RSS of a period) from "
                  "the period after the warm-up to the last, MiB")
      ->default_str("16");
  cmd->add_option("--heap-tolerance", options->heapToleranceMiB,
                  "Allowed growth of the malloc heap's floor (lowest bytes in use of a period) "
                  "from the period after the warm-up to the last, MiB")
      ->default_str("3");
  return [options] { return runSoakCommand(*options); };
}

}  // namespace specula::app
