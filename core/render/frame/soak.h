// Soak: renders an animated scene headless for many frames while cycling through the reflection
// methods, curved methods, environment-map kinds, update modes and depths, and checks that
// nothing goes wrong over time: no NaN/Inf pixel, no GL error, no failed frame, no growth of
// live GL objects (core/gl/live_objects.h) or resident memory (core/base/memory.h).
// Used by `specula soak` and the soak tests. Depends on core/render, core/gl, core/scene and
// core/image.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/gl/context.h"
#include "core/gl/live_objects.h"
#include "core/image/image.h"
#include "core/render/frame/render_settings.h"
#include "core/scene/scene.h"

namespace specula {

// One combination of settings the soak visits.
struct SoakConfiguration {
  std::string name;  // e.g. "reflection-tracing view-independent cube every-frame, depth 2"
  RenderSettings settings;
};

// Every configuration, at each depth of `depths` (in that order, each depth in full before the
// next): stencil, traditional, reflection tracing with curved none, view-dependent and traced,
// and reflection tracing view-independent with each EnvMap x EnvUpdate. Everything else (size,
// map size, env size, ...) comes from `base`. Eleven configurations per depth.
std::vector<SoakConfiguration> soakConfigurations(const RenderSettings& base,
                                                  const std::vector<int>& depths);

struct SoakOptions {
  int frames = 500;
  // The NaN/Inf check reads back every `readEvery`-th frame of each configuration (1 = every
  // frame; the read-back costs a GPU-CPU transfer), starting with its first; the last frame of
  // the run is always read.
  int readEvery = 10;
  // Consecutive frames in one configuration before moving to the next.
  int framesPerConfiguration = 1;
  // The animation is sampled at `timeSamples` evenly spaced times per loop (its duration, the
  // longest of Scene::animations), advancing one sample per frame. 0 = one more than the frames
  // of a configuration cycle, so that over a schedule period every configuration meets every
  // sample. A scene without animation uses 1.
  int timeSamples = 0;
  // Frames before the growth checks start; -1 = one schedule period (every configuration has
  // been visited, at every time sample). At least one period either way.
  int warmupFrames = -1;
  // Allowed growth of the memory floors: the lowest value of the last period minus the lowest
  // value of the reference period (the one after the warm-up), for resident memory and for the
  // malloc heap in use. Floors, not single frames: both have transient peaks of a few MiB
  // within a period; RSS also steps up now and then without the heap growing (pages the
  // allocator and the driver keep). docs/soak.md has the measurements behind the values.
  std::int64_t rssToleranceBytes = std::int64_t{16} << 20;
  std::int64_t heapToleranceBytes = std::int64_t{3} << 20;
};

// What the counters said at one frame.
struct SoakSnapshot {
  int frame = 0;
  gl::LiveObjects objects;
  std::int64_t rss = 0;   // resident bytes (core/base/memory.h); 0 when unknown
  std::int64_t heap = 0;  // malloc'd bytes in use (heapInUseBytes); 0 when unknown
};

struct SoakConfigurationResult {
  std::string name;
  int frames = 0;      // frames drawn in this configuration
  int framesRead = 0;  // of which read back for the NaN/Inf check
  int nanFrames = 0;   // read-back frames with a non-finite channel
  std::int64_t nanPixels = 0;
  std::uint64_t glErrors = 0;   // KHR_debug errors raised while drawing its frames
  int failedFrames = 0;         // draw() returned an error
  std::string firstError;       // the first draw() error, "" when none
  gl::LiveObjects lastObjects;  // live objects after its last frame
  // Wall time of its draw() calls (CPU and GPU: draw() waits for the frame), for the table
  // only; nothing checks it.
  double milliseconds = 0.0;
};

struct SoakReport {
  int frames = 0;        // frames drawn
  int period = 0;        // frames after which the schedule (configuration, time) repeats
  int warmupFrames = 0;  // growth checks start after these
  int timeSamples = 1;
  float duration = 0.0f;  // animation loop, seconds
  std::vector<SoakConfigurationResult> configurations;
  SoakSnapshot start;                   // before the renderer was created
  SoakSnapshot warm;                    // after the warm-up
  SoakSnapshot end;                     // after the last frame
  SoakSnapshot released;                // after the renderer was destroyed
  std::int64_t rssPeakAfterWarmup = 0;  // highest RSS seen after the warm-up (for the table)
  std::int64_t rssFloorReference = 0;   // lowest RSS of the period after the warm-up
  std::int64_t rssFloorEnd = 0;         // lowest RSS of the last period
  std::int64_t rssToleranceBytes = 0;
  std::int64_t heapFloorReference = 0;  // the same for heapInUseBytes()
  std::int64_t heapFloorEnd = 0;
  std::int64_t heapToleranceBytes = 0;
  // Frames after warm-up + one period whose live objects differed from those of the frame one
  // period earlier (same configuration, same animation time, same predecessor).
  int objectMismatches = 0;
  int objectFramesChecked = 0;
  // One line per failed check; empty when the soak passed.
  std::vector<std::string> failures;

  bool passed() const { return failures.empty(); }
  int totalNanFrames() const;
  std::uint64_t totalGlErrors() const;
};

// Called after every frame with the frame index (0-based) and the report so far.
using SoakProgress = std::function<void(int frame, const SoakReport& report)>;
// The view of a frame, from the scene at that frame's time.
using SoakView = std::function<View(const Scene& scene, float aspect)>;

// The default view: the first glTF camera, else frameBounds().
View soakDefaultView(const Scene& scene, float aspect);

// Runs the soak: creates a SceneRenderer for `scene` on the current context, draws
// options.frames frames (frame f in configuration (f / framesPerConfiguration) mod N at
// animation sample f mod timeSamples, through Scene::setTime), checks every frame as SoakOptions
// says, destroys the renderer and fills the report. The checks (each failure one line in
// report.failures):
//  - every read-back frame is finite; no GL error; every draw() succeeds;
//  - live GL objects: from frame warm-up + period on, every frame's live objects (count and
//    bytes per kind) equal exactly those of the frame one period earlier. The renderer's
//    objects are a function of the configuration and scene state (the traditional method has
//    one texture per reflection this frame, reflection tracing one map per level), so they vary
//    within a period but must repeat; anything that grows breaks the equality;
//  - after the renderer is destroyed, live objects equal those before it was created;
//  - memory: the lowest RSS of the last period exceeds the lowest RSS of the reference period
//    (the one after the warm-up) by at most rssToleranceBytes, and likewise the malloc heap in
//    use by at most heapToleranceBytes. A leak raises the floors for good; transient peaks
//    within a period do not. Skipped where the figure is unknown (0).
// Fails (Error) only on unusable input: no configurations, frames < warm-up + 2 periods (the
// object check would not cover a period), readEvery or framesPerConfiguration < 1, or a renderer
// that cannot be created. Input errors start with "soak: ", renderer errors do not. The scene's
// time is left at the last frame's. Frames needed: warm-up + 2 x period (a reference period,
// then at least one period compared with it).
Result<SoakReport> runSoak(Scene& scene, const gl::Context& context,
                           const std::vector<SoakConfiguration>& configurations,
                           const SoakOptions& options, const SoakView& view = soakDefaultView,
                           const SoakProgress& progress = {});

// The schedule: the configuration and animation sample of frame `frame`, and its period.
int soakConfigurationOf(int frame, int configurations, int framesPerConfiguration);
int soakTimeSampleOf(int frame, int timeSamples);
int soakPeriod(int configurations, int framesPerConfiguration, int timeSamples);
// SoakOptions::timeSamples resolved (0 -> cycle + 1; 1 for a static scene).
int soakTimeSamples(const SoakOptions& options, int configurations, float duration);

// The table `specula soak` prints: per configuration frames, read-backs, NaN frames, GL errors,
// failed frames and live objects; then live objects and RSS at start, after warm-up, at the end
// and after release; then PASS or the failures.
std::string formatSoakReport(const SoakReport& report);

}  // namespace specula
