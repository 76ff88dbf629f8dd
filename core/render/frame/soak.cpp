// The soak driver (see soak.h). Sections: configurations and schedule · the frame loop ·
// the report table.
#include "core/render/frame/soak.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/base/memory.h"
#include "core/render/scene_renderer.h"

namespace specula {

// ---------------------------------------------------------------------------------------------
// Configurations and schedule

std::vector<SoakConfiguration> soakConfigurations(const RenderSettings& base,
                                                  const std::vector<int>& depths) {
  std::vector<SoakConfiguration> list;
  for (int depth : depths) {
    const std::string suffix = ", depth " + std::to_string(depth);
    const auto add = [&](std::string name, RenderSettings s) {
      s.maxDepth = depth;
      list.push_back({std::move(name) + suffix, s});
    };
    for (ReflectionMethod method : {ReflectionMethod::Stencil, ReflectionMethod::Traditional}) {
      RenderSettings s = base;
      s.method = method;
      s.curved = CurvedMethod::None;
      add(toString(method), s);
    }
    // Traced: its BVH is made on first use and freed by the other configurations, and its top
    // level is refit every frame as the objects move.
    for (CurvedMethod curved :
         {CurvedMethod::None, CurvedMethod::ViewDependent, CurvedMethod::Traced}) {
      RenderSettings s = base;
      s.method = ReflectionMethod::ReflectionTracing;
      s.curved = curved;
      add(std::string("reflection-tracing ") + toString(curved), s);
    }
    for (EnvMap map : {EnvMap::Cube, EnvMap::Paraboloid}) {
      for (EnvUpdate update : {EnvUpdate::OnChange, EnvUpdate::EveryFrame, EnvUpdate::TimeSliced}) {
        RenderSettings s = base;
        s.method = ReflectionMethod::ReflectionTracing;
        s.curved = CurvedMethod::ViewIndependent;
        s.envMap = map;
        s.envUpdate = update;
        add(std::string("reflection-tracing view-independent ") + toString(map) + " " +
                toString(update),
            s);
      }
    }
  }
  return list;
}

int soakConfigurationOf(int frame, int configurations, int framesPerConfiguration) {
  return (frame / framesPerConfiguration) % configurations;
}

int soakTimeSampleOf(int frame, int timeSamples) { return frame % timeSamples; }

int soakPeriod(int configurations, int framesPerConfiguration, int timeSamples) {
  return std::lcm(configurations * framesPerConfiguration, timeSamples);
}

int soakTimeSamples(const SoakOptions& options, int configurations, float duration) {
  if (!(duration > 0.0f)) return 1;
  if (options.timeSamples > 0) return options.timeSamples;
  return configurations * options.framesPerConfiguration + 1;
}

View soakDefaultView(const Scene& scene, float aspect) {
  return scene.cameras.empty() ? frameBounds(scene, aspect) : scene.cameraView(0);
}

int SoakReport::totalNanFrames() const {
  int total = 0;
  for (const SoakConfigurationResult& c : configurations) total += c.nanFrames;
  return total;
}

std::uint64_t SoakReport::totalGlErrors() const {
  std::uint64_t total = 0;
  for (const SoakConfigurationResult& c : configurations) total += c.glErrors;
  return total;
}

// ---------------------------------------------------------------------------------------------
// The frame loop

namespace {

SoakSnapshot snapshot(int frame) {
  return SoakSnapshot{frame, gl::liveObjects(), residentBytes().value_or(0),
                      heapInUseBytes().value_or(0)};
}

float animationDuration(const Scene& scene) {
  float duration = 0.0f;
  for (const Animation& a : scene.animations) duration = std::max(duration, a.duration);
  return duration;
}

// "texture 9 vs 8, texture bytes 1.2 MiB vs ..." for the kinds that differ.
std::string describeDifference(const gl::LiveObjects& now, const gl::LiveObjects& before) {
  return gl::formatLiveObjects(now - before);
}

}  // namespace

Result<SoakReport> runSoak(Scene& scene, const gl::Context& context,
                           const std::vector<SoakConfiguration>& configurations,
                           const SoakOptions& options, const SoakView& view,
                           const SoakProgress& progress) {
  if (configurations.empty()) return makeError("soak: no configurations to run");
  if (options.readEvery < 1) return makeError("soak: the read-back interval must be at least 1");
  if (options.framesPerConfiguration < 1)
    return makeError("soak: frames per configuration must be at least 1");
  if (options.timeSamples < 0) return makeError("soak: time samples must be 0 (automatic) or more");
  const int count = static_cast<int>(configurations.size());
  const int first = configurations.front().settings.width;
  const int firstHeight = configurations.front().settings.height;
  for (const SoakConfiguration& c : configurations) {
    if (c.settings.width != first || c.settings.height != firstHeight)
      return makeError("soak: every configuration must have the same size");
  }

  SoakReport report;
  report.duration = animationDuration(scene);
  report.timeSamples = soakTimeSamples(options, count, report.duration);
  report.period = soakPeriod(count, options.framesPerConfiguration, report.timeSamples);
  report.warmupFrames = std::max(options.warmupFrames, report.period);
  report.rssToleranceBytes = options.rssToleranceBytes;
  report.heapToleranceBytes = options.heapToleranceBytes;
  const int needed = report.warmupFrames + 2 * report.period;
  if (options.frames < needed) {
    return makeError("soak: " + std::to_string(options.frames) +
                     " frames are too few: the live-object check needs the warm-up (" +
                     std::to_string(report.warmupFrames) + " frames, at least one period of " +
                     std::to_string(count) + " configurations x " +
                     std::to_string(options.framesPerConfiguration) + " frames against " +
                     std::to_string(report.timeSamples) +
                     " animation samples), a reference period and a period to compare with it, " +
                     std::to_string(needed) + " frames");
  }
  for (const SoakConfiguration& c : configurations) {
    SoakConfigurationResult result;
    result.name = c.name;
    report.configurations.push_back(std::move(result));
  }

  report.start = snapshot(0);
  {
    Result<std::unique_ptr<SceneRenderer>> created = SceneRenderer::create(scene);
    if (!created) return created.error();
    SceneRenderer& renderer = **created;
    const float aspect = static_cast<float>(first) / static_cast<float>(firstHeight);
    // The live objects of the last `period` frames, by frame % period.
    std::vector<gl::LiveObjects> history(static_cast<std::size_t>(report.period));
    std::vector<std::int64_t> rssHistory(static_cast<std::size_t>(report.period), 0);
    std::vector<std::int64_t> heapHistory(static_cast<std::size_t>(report.period), 0);
    const auto lowest = [](const std::vector<std::int64_t>& v) {
      return *std::min_element(v.begin(), v.end());
    };
    std::string firstMismatch;

    for (int frame = 0; frame < options.frames; ++frame) {
      const int index = soakConfigurationOf(frame, count, options.framesPerConfiguration);
      const SoakConfiguration& config = configurations[static_cast<std::size_t>(index)];
      SoakConfigurationResult& result = report.configurations[static_cast<std::size_t>(index)];
      const int sample = soakTimeSampleOf(frame, report.timeSamples);
      scene.setTime(report.duration * static_cast<float>(sample) /
                    static_cast<float>(report.timeSamples));

      const std::uint64_t errorsBefore = context.glErrorCount();
      const auto drawStart = std::chrono::steady_clock::now();
      Status drawn = renderer.draw(scene, view(scene, aspect), config.settings);
      result.milliseconds +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - drawStart)
              .count();
      // Every readEvery-th frame of each configuration (counted per configuration, so that
      // no configuration escapes the check whatever the cycle length), and the last frame.
      const bool read = result.frames % options.readEvery == 0 || frame == options.frames - 1;
      ++result.frames;
      if (!drawn) {
        if (result.failedFrames++ == 0) result.firstError = drawn.error().message;
      } else if (read) {
        const std::int64_t bad = countNonFinitePixels(renderer.readColor());
        ++result.framesRead;
        result.nanPixels += bad;
        result.nanFrames += bad > 0 ? 1 : 0;
      }
      result.glErrors += context.glErrorCount() - errorsBefore;

      const SoakSnapshot now = snapshot(frame);
      result.lastObjects = now.objects;
      gl::LiveObjects& before = history[static_cast<std::size_t>(frame % report.period)];
      if (frame >= report.warmupFrames + report.period) {
        ++report.objectFramesChecked;
        if (now.objects != before) {
          if (report.objectMismatches++ == 0) {
            firstMismatch = "frame " + std::to_string(frame) + " (" + config.name +
                            "): live GL objects differ from frame " +
                            std::to_string(frame - report.period) + " one period earlier by " +
                            describeDifference(now.objects, before);
          }
        }
      }
      before = now.objects;
      if (frame + 1 == report.warmupFrames) report.warm = now;
      rssHistory[static_cast<std::size_t>(frame % report.period)] = now.rss;
      heapHistory[static_cast<std::size_t>(frame % report.period)] = now.heap;
      if (frame >= report.warmupFrames) {
        report.rssPeakAfterWarmup = std::max(report.rssPeakAfterWarmup, now.rss);
        if (frame + 1 == report.warmupFrames + report.period) {
          report.rssFloorReference = lowest(rssHistory);
          report.heapFloorReference = lowest(heapHistory);
        }
      }
      report.end = now;
      report.frames = frame + 1;
      if (progress) progress(frame, report);
    }
    // The ring holds the last period now.
    report.rssFloorEnd = lowest(rssHistory);
    report.heapFloorEnd = lowest(heapHistory);
    if (report.objectMismatches > 0) {
      report.failures.push_back(
          firstMismatch +
          (report.objectMismatches > 1
               ? " (and " + std::to_string(report.objectMismatches - 1) + " more frames)"
               : std::string()));
    }
  }
  report.released = snapshot(report.frames);

  // The per-frame checks, one line each.
  for (const SoakConfigurationResult& c : report.configurations) {
    if (c.nanFrames > 0)
      report.failures.push_back(
          c.name + ": " + std::to_string(c.nanFrames) + " of " + std::to_string(c.framesRead) +
          " frames read had non-finite pixels (" + std::to_string(c.nanPixels) + " pixels)");
    if (c.glErrors > 0)
      report.failures.push_back(c.name + ": " + std::to_string(c.glErrors) + " GL errors");
    if (c.failedFrames > 0)
      report.failures.push_back(c.name + ": " + std::to_string(c.failedFrames) +
                                " frames failed: " + c.firstError);
  }
  if (report.released.objects != report.start.objects) {
    report.failures.push_back(
        "live GL objects after the renderer was destroyed differ from before it was created by " +
        describeDifference(report.released.objects, report.start.objects));
  }
  const auto checkFloor = [&](const char* what, std::int64_t reference, std::int64_t end,
                              std::int64_t tolerance) {
    if (reference <= 0 || end <= 0 || end - reference <= tolerance) return;
    char line[240];
    std::snprintf(line, sizeof line,
                  "%s grew: its floor rose %.1f MiB from the period after the warm-up to the "
                  "last (%.1f -> %.1f MiB), more than the %.1f MiB allowed",
                  what, static_cast<double>(end - reference) / 1048576.0,
                  static_cast<double>(reference) / 1048576.0, static_cast<double>(end) / 1048576.0,
                  static_cast<double>(tolerance) / 1048576.0);
    report.failures.push_back(line);
  };
  checkFloor("resident memory", report.rssFloorReference, report.rssFloorEnd,
             report.rssToleranceBytes);
  checkFloor("heap in use", report.heapFloorReference, report.heapFloorEnd,
             report.heapToleranceBytes);
  return report;
}

// ---------------------------------------------------------------------------------------------
// The report table

namespace {

std::string mib(std::int64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / 1048576.0);
  return text;
}

}  // namespace

std::string formatSoakReport(const SoakReport& report) {
  std::string out;
  char line[512];
  std::size_t width = 13;
  for (const SoakConfigurationResult& c : report.configurations)
    width = std::max(width, c.name.size());
  const int w = static_cast<int>(width);
  std::snprintf(line, sizeof line, "%-*s %7s %6s %5s %9s %6s %8s %12s %9s\n", w, "configuration",
                "frames", "read", "NaN", "GL errors", "failed", "objects", "tex memory",
                "ms/frame");
  out += line;
  for (const SoakConfigurationResult& c : report.configurations) {
    std::snprintf(
        line, sizeof line, "%-*s %7d %6d %5d %9llu %6d %8lld %12s %9.2f\n", w, c.name.c_str(),
        c.frames, c.framesRead, c.nanFrames, static_cast<unsigned long long>(c.glErrors),
        c.failedFrames, static_cast<long long>(c.lastObjects.totalCount()),
        mib(c.lastObjects.textureBytes()).c_str(), c.frames > 0 ? c.milliseconds / c.frames : 0.0);
    out += line;
  }
  char timing[96];
  if (report.duration > 0.0f) {
    std::snprintf(timing, sizeof timing, "%d animation samples over %.2f s", report.timeSamples,
                  static_cast<double>(report.duration));
  } else {
    std::snprintf(timing, sizeof timing, "no animation");
  }
  std::snprintf(line, sizeof line,
                "\n%d frames, schedule period %d (%zu configurations, %s), warm-up %d frames\n",
                report.frames, report.period, report.configurations.size(), timing,
                report.warmupFrames);
  out += line;
  const auto row = [&](const char* label, const SoakSnapshot& s) {
    std::snprintf(line, sizeof line,
                  "%-16s frame %-6d GL objects %5lld (%s textures, %s in all), RSS %s, heap %s\n",
                  label, s.frame, static_cast<long long>(s.objects.totalCount()),
                  mib(s.objects.textureBytes()).c_str(), mib(s.objects.totalBytes()).c_str(),
                  s.rss > 0 ? mib(s.rss).c_str() : "unknown",
                  s.heap > 0 ? mib(s.heap).c_str() : "unknown");
    out += line;
  };
  row("start", report.start);
  row("after warm-up", report.warm);
  row("end", report.end);
  row("after release", report.released);
  std::snprintf(line, sizeof line,
                "GL objects: %d frames compared with the frame one period earlier, %d differ\n"
                "RSS floor (lowest of a period): after warm-up %s, last period %s, growth %s "
                "(allowed %s); peak after warm-up %s\n"
                "heap floor (lowest of a period): after warm-up %s, last period %s, growth %s "
                "(allowed %s)\n",
                report.objectFramesChecked, report.objectMismatches,
                mib(report.rssFloorReference).c_str(), mib(report.rssFloorEnd).c_str(),
                mib(report.rssFloorEnd - report.rssFloorReference).c_str(),
                mib(report.rssToleranceBytes).c_str(), mib(report.rssPeakAfterWarmup).c_str(),
                mib(report.heapFloorReference).c_str(), mib(report.heapFloorEnd).c_str(),
                mib(report.heapFloorEnd - report.heapFloorReference).c_str(),
                mib(report.heapToleranceBytes).c_str());
  out += line;
  if (report.passed()) {
    out += "PASS\n";
  } else {
    for (const std::string& failure : report.failures) out += "FAIL " + failure + "\n";
  }
  return out;
}

}  // namespace specula
