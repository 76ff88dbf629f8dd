// `specula soak`: long-run stability check (core/render/frame/soak.h). Renders an animated scene
// headless for many frames while cycling through every reflection method, curved method,
// environment map kind, update mode and several depths; prints a progress line to stderr and a
// table per configuration; exits 1 when a frame had NaN/Inf pixels, a GL error or a failed draw,
// or live GL objects or resident memory grew after the warm-up.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/base/memory.h"
#include "core/bench/value_text.h"
#include "core/gl/context.h"
#include "core/render/frame/soak.h"

namespace specula::app {
namespace {

struct SoakCliOptions {
  ViewOptions view;
  int frames = 3400;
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

// The longest soak; every count option is at most this, and so must be the schedule's period.
constexpr int kMaxSoakFrames = 10000000;

int badInput(const std::string& message) {
  std::fprintf(stderr, "specula: %s\n", message.c_str());
  return kExitBadInput;
}

// What a soak needs once its options are checked.
struct SoakJob {
  Size size;
  RenderSettings base;  // soakDefaults() with the options' settings, at the frame size
  Scene scene;
  View firstView;
  std::vector<int> depths;
  SoakOptions soak;
};

// The options' numbers and the base settings, in the order the errors are reported.
int checkSoakOptions(const SoakCliOptions& options, SoakJob& job) {
  const auto size = parseSize(options.view.size);
  if (!size) return badInput(size.error().message);
  if (options.frames < 1 || options.frames > kMaxSoakFrames)
    return badInput("--frames must be 1.." + std::to_string(kMaxSoakFrames));
  if (options.every < 1) return badInput("--every must be at least 1");
  if (options.perConfiguration < 1) return badInput("--per-config must be at least 1");
  if (options.timeSamples < 0) return badInput("--time-samples must be 0 (automatic) or more");
  job.size = *size;
  job.base = soakDefaults();
  job.base.width = size->width;
  job.base.height = size->height;
  if (Status set = options.settings.apply(job.base); !set) return badInput(set.error().message);
  if (!(options.rssToleranceMiB >= 0.0)) return badInput("--rss-tolerance must be 0 or more MiB");
  if (!(options.heapToleranceMiB >= 0.0)) return badInput("--heap-tolerance must be 0 or more MiB");
  job.soak.frames = options.frames;
  job.soak.readEvery = options.every;
  job.soak.framesPerConfiguration = options.perConfiguration;
  job.soak.timeSamples = options.timeSamples;
  job.soak.warmupFrames = options.warmup;
  job.soak.rssToleranceBytes = static_cast<std::int64_t>(options.rssToleranceMiB * 1048576.0);
  job.soak.heapToleranceBytes = static_cast<std::int64_t>(options.heapToleranceMiB * 1048576.0);
  return kExitOk;
}

// Checks every option, loads the scene and places the first view. Returns kExitOk with `job`
// filled, or kExitBadInput after a one-line error.
int prepareSoak(const SoakCliOptions& options, SoakJob& job) {
  if (const int code = checkSoakOptions(options, job); code != kExitOk) return code;
  auto scene = loadSceneFor(options.view);
  if (!scene) return badInput(scene.error().message);
  auto firstView = viewFor(*scene, options.view, job.size);
  if (!firstView) return badInput(firstView.error().message);
  if (options.depths.empty()) {
    const int sceneDepth = RenderSettings{}.effectiveDepth(scene->defaultDepth);
    job.depths = {0, 1};
    if (sceneDepth > 1) job.depths.push_back(sceneDepth);
  } else {
    auto parsed = bench::parseDepthList(options.depths, bench::DepthRepeats::Allowed);
    if (!parsed) return badInput("--" + parsed.error().message);
    job.depths = std::move(parsed).value();
  }
  job.scene = std::move(scene).value();
  job.firstView = *firstView;
  return kExitOk;
}

// The schedule's length (SoakReport::period, warm-up and the frames needed) in 64-bit arithmetic,
// before runSoak computes it in int: anything over --frames (at most kMaxSoakFrames) is refused
// here, so runSoak's products cannot overflow (--per-config 2147483647 once wrapped to a
// negative period and passed after one configuration).
int checkSoakLength(const SoakCliOptions& options, const Scene& scene, std::size_t configurations) {
  float duration = 0.0f;
  for (const Animation& a : scene.animations) duration = std::max(duration, a.duration);
  const std::int64_t cycle = static_cast<std::int64_t>(configurations) * options.perConfiguration;
  const std::int64_t samples =
      !(duration > 0.0f) ? 1 : options.timeSamples > 0 ? options.timeSamples : cycle + 1;
  auto tooFew = [&](const std::string& why) {
    return badInput("soak: --frames " + std::to_string(options.frames) + " is too few: " + why +
                    " (" + std::to_string(configurations) + " configurations x " +
                    std::to_string(options.perConfiguration) + " frames against " +
                    std::to_string(samples) + " animation samples)");
  };
  if (cycle > options.frames)
    return tooFew("one configuration cycle alone is " + std::to_string(cycle) + " frames");
  // cycle, samples <= kMaxSoakFrames + 1: their lcm fits in 64 bits.
  const std::int64_t period = std::lcm(cycle, samples);
  const std::int64_t warmup = std::max<std::int64_t>(options.warmup, period);
  const std::int64_t needed = warmup + 2 * period;
  if (needed > options.frames)
    return tooFew("the warm-up (" + std::to_string(warmup) +
                  " frames, at least one schedule period of " + std::to_string(period) +
                  "), a reference period and a period to compare with it need " +
                  std::to_string(needed) + " frames");
  return kExitOk;
}

// The progress line on stderr: rewritten in place on a terminal, else one line per 5% of the run.
class ProgressLine {
 public:
  explicit ProgressLine(int frames)
      : mFrames(frames), mStep(std::max(1, frames / 20)), mLastPrint(mStarted) {}

  void print(int frame, const SoakReport& r) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = frame + 1 == mFrames;
    if (mTerminal ? (now - mLastPrint < std::chrono::milliseconds(250) && !last)
                  : ((frame + 1) % mStep != 0 && !last))
      return;
    mLastPrint = now;
    const double seconds = std::chrono::duration<double>(now - mStarted).count();
    std::fprintf(stderr,
                 "%ssoak: frame %d/%d, %.1f frames/s, GL objects %lld, RSS %.1f MiB, "
                 "heap %.1f MiB, NaN frames %d, GL errors %llu%s",
                 mTerminal ? "\r" : "", frame + 1, mFrames,
                 seconds > 0.0 ? (frame + 1) / seconds : 0.0,
                 static_cast<long long>(r.end.objects.totalCount()),
                 static_cast<double>(r.end.rss) / 1048576.0,
                 static_cast<double>(r.end.heap) / 1048576.0, r.totalNanFrames(),
                 static_cast<unsigned long long>(r.totalGlErrors()),
                 mTerminal && !last ? "   " : "\n");
    std::fflush(stderr);
  }

 private:
  const bool mTerminal = ::isatty(STDERR_FILENO) == 1;
  const int mFrames;
  const int mStep;
  const std::chrono::steady_clock::time_point mStarted = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point mLastPrint;
};

void printSoakSummary(const SoakCliOptions& options, const SoakJob& job,
                      const gl::Context& context, const SoakReport& report) {
  std::printf("scene       %s\n", job.scene.sourcePath.c_str());
  std::printf("image       %dx%d, map size %d, env size %d, read back every %d frames\n",
              job.size.width, job.size.height, job.base.mapSize, job.base.envSize, options.every);
  std::printf("gl          %s\n\n", context.renderer().c_str());
  std::printf("%s", formatSoakReport(report).c_str());
}

int runSoakCommand(const SoakCliOptions& options) {
  SoakJob job;
  if (const int code = prepareSoak(options, job); code != kExitOk) return code;
  const std::vector<SoakConfiguration> configurations = soakConfigurations(job.base, job.depths);
  if (const int code = checkSoakLength(options, job.scene, configurations.size()); code != kExitOk)
    return code;
  auto context = gl::Context::createHeadless();
  if (!context) {
    std::fprintf(stderr, "specula: %s\n", context.error().message.c_str());
    return kExitFailure;
  }
  // The camera follows the scene's time (an animated camera node); the options were checked
  // on the first frame, so a later failure can only repeat the first view.
  const SoakView view = [&](const Scene& s, float) {
    auto v = viewFor(s, options.view, job.size);
    return v ? *v : job.firstView;
  };
  ProgressLine line(options.frames);
  const SoakProgress progress = [&line](int frame, const SoakReport& r) { line.print(frame, r); };
  auto report = runSoak(job.scene, **context, configurations, job.soak, view, progress);
  if (!report) {
    // "soak: ..." is about the options (too few frames); anything else is the renderer failing.
    const std::string& message = report.error().message;
    std::fprintf(stderr, "specula: %s\n", message.c_str());
    return message.rfind("soak: ", 0) == 0 ? kExitBadInput : kExitFailure;
  }
  printSoakSummary(options, job, **context, *report);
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
  cmd->add_option("--camera", options->view.camera, "Use glTF camera N (0-based)")
      ->check(cameraIndexValidator());
  cmd->add_option("--frames", options->frames,
                  "Frames to draw; at least the warm-up plus two schedule periods (3366 for the "
                  "default 33 configurations)")
      ->default_str("3400")
      ->check(CLI::Range(1, kMaxSoakFrames));
  cmd->add_option("--every", options->every,
                  "Read every K-th frame back and check it for NaN/Inf pixels")
      ->default_str("10")
      ->check(CLI::Range(1, kMaxSoakFrames));
  cmd->add_option("--depths", options->depths,
                  "Reflection depths to cycle through, e.g. 1,2,3; default: 0, 1 and the scene's");
  cmd->add_option("--per-config", options->perConfiguration,
                  "Consecutive frames in each configuration")
      ->default_str("1")
      ->check(CLI::Range(1, kMaxSoakFrames));
  cmd->add_option("--time-samples", options->timeSamples,
                  "Animation times per loop, one per frame; 0 = one more than the frames of a "
                  "configuration cycle, so every configuration meets every time")
      ->default_str("0")
      ->check(CLI::Range(0, kMaxSoakFrames));
  cmd->add_option("--warmup", options->warmup,
                  "Frames before the growth checks; default and minimum: one schedule period")
      ->check(CLI::Range(0, kMaxSoakFrames));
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
