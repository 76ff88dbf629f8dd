// The stability report (`specula stability`): every stiff and extreme scene rendered
// with every method at several depths, one row each with what must never happen (NaN or Inf
// pixels, GL errors, a failed frame), what should hold (texture memory as the render plan
// predicts, reflective-pixel PSNR against the reference above a floor) and the frame time.
// This file holds the rows, their status and the text, CSV, JSON and markdown forms. No GL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/render/frame/render_settings.h"
#include "core/scene/scene.h"

namespace specula::bench {

// A method of the report: a planar method with a curved method (none for stencil).
struct StabilityMethod {
  // "reflection-tracing", "stencil", "traditional", "view-dependent", "view-independent-cube",
  // "view-independent-paraboloid", "traced" (reflection tracing with that curved method), and
  // "traditional-view-dependent", ..., "traditional-traced" (the traditional method with it);
  // also the spelling of `specula stability --methods`
  std::string name;
  ReflectionMethod method = ReflectionMethod::ReflectionTracing;
  CurvedMethod curved = CurvedMethod::None;
  EnvMap envMap = EnvMap::Cube;
  // Whether the method gives curved reflectors their reflection (R): stencil and the methods
  // with curved none do not, so they are compared with the reference of
  // withoutCurvedReflections().
  bool rendersCurved() const;
  // Untimed frames before the timed ones when --warmup does not say: one (shaders compiled,
  // maps allocated), and for view-independent maps one generation per depth level, so that
  // interreflections have settled (CubeReflections: a chain of k bounces needs k generations,
  // one per frame under on-change updates). The traced method needs no more than one: its BVH
  // is built in the first frame and nothing builds up over frames.
  int warmupFrames(int depth) const;
};

// Every method, in the table's order (the eleven above).
const std::vector<StabilityMethod>& stabilityMethods();
// Their names joined with ", ", for help texts and errors.
std::string stabilityMethodNames();

// The scene as the methods without a curved path render it: a copy whose curved reflectors
// have tint 0, so that the reference ray tracer gives them R = 0 too (their base shading,
// core/SHADING.md: emission + (1 - reflectivity) * diffuse) while they stay reflectors in its
// mask. Those methods are compared with this scene's reference.
Scene withoutCurvedReflections(const Scene& scene);

struct StabilityRow {
  std::string scene;   // file stem
  std::string method;  // StabilityMethod::name
  int depth = 0;
  int width = 0, height = 0;
  int frames = 0;  // frames drawn (warm-up + timed)
  std::string error;  // a failed draw's message; the measurements below are then unset
  std::int64_t nonFinitePixels = 0;  // in the last frame
  int nonFiniteFrames = 0;           // frames (of all drawn) with a NaN or Inf pixel
  std::uint64_t glErrors = 0;        // KHR_debug errors while drawing its frames
  // Reflective-pixel PSNR against the reference at the same depth; unset when the reference
  // has no reflective pixel.
  std::optional<double> psnr;
  long long reflectivePixels = 0;
  bool curvedWithoutR = false;  // against withoutCurvedReflections()'s reference
  int reflections = 0;            // planar reflections (and sphere maps) in the last frame
  // The deepest level of the last frame's reflection tree with a rendered reflection
  // (FrameStats::reflectionsPerLevel); 0 when none was rendered.
  int levels = 0;
  // Texture memory after the last frame against the render plan's prediction:
  // planar maps (FrameStats::textureBytes against predictedTextureBytes: one map per level the
  // frame's tree renders into for reflection tracing, one texture per rendered reflection for
  // traditional, none for stencil),
  // environment maps (FrameStats::cubeBytes, which holds the maps, the face render target and
  // the planar maps used inside faces, against RenderPlan::envBytes, the maps, and
  // RenderPlan::envFaceBytes, an upper bound of the rest), the gloss intermediate and the
  // traced method's storage buffers (FrameStats::traceBytes against RenderPlan::traceBytes).
  std::size_t mapBytes = 0, mapPlanBytes = 0;
  std::size_t envBytes = 0, envPlanBytes = 0, envFacePlanBytes = 0;
  std::size_t glossBytes = 0, glossPlanBytes = 0;
  std::size_t traceBytes = 0, tracePlanBytes = 0;
  double medianMs = 0.0;  // wall time per timed frame, median
};

enum class RowStatus {
  Clean,
  Warning,  // memory off the plan, PSNR under the floor: to explain, not a failure
  Failure,  // NaN/Inf, GL errors, a failed frame: bugs
};
const char* toString(RowStatus status);  // "clean", "warning", "FAIL"

struct RowVerdict {
  RowStatus status = RowStatus::Clean;
  std::vector<std::string> reasons;  // one short phrase each, failures first
  std::string text() const;          // "clean", or the reasons joined with "; "
};

// The checks, in order: a failed frame, NaN/Inf pixels, GL errors (failures); planar maps not
// equal to the plan, environment maps allocated below the plan's maps, above the maps and the
// face bound together, or where it plans none, a gloss intermediate larger than planned, traced buffers above the plan's estimate (an
// upper bound: every mesh tree at its largest) or missing where it plans them (warnings); PSNR
// under `psnrFloor` (warning).
RowVerdict judgeRow(const StabilityRow& row, double psnrFloor);

// The exit status the command derives: true when some row is a failure.
bool anyFailure(const std::vector<StabilityRow>& rows, double psnrFloor);

// Aligned text table for stdout (one line per row, then a count of clean, warning and failed
// rows).
std::string formatStabilityText(const std::vector<StabilityRow>& rows, double psnrFloor);
std::string formatStabilityCsv(const std::vector<StabilityRow>& rows, double psnrFloor);
// {"note": ..., "psnrFloor": ..., "rows": [...]}, pretty-printed.
std::string formatStabilityJson(const std::vector<StabilityRow>& rows, double psnrFloor,
                                const std::string& note);
// One markdown table (scene, method, depth, levels, NaN/Inf, GL errors, PSNR, memory, ms,
// status).
std::string formatStabilityMarkdown(const std::vector<StabilityRow>& rows, double psnrFloor);
// The same folded to one line per scene and method (in the order they first appear): NaN/Inf
// pixels and GL errors summed over the depths, levels, PSNR and frame time per depth
// ("a / b / ..."),
// whether memory matched the plan at every depth, the worst status and the distinct reasons.
std::string formatStabilitySummaryMarkdown(const std::vector<StabilityRow>& rows, double psnrFloor);
// Folded further to one line per scene: rows, NaN/Inf pixels and GL errors summed, the PSNR
// range of the methods without curved R ("p" rows) and of those with it, whether memory matched
// the plan everywhere, the slowest median frame, and clean/warning/failed row counts.
std::string formatStabilitySceneMarkdown(const std::vector<StabilityRow>& rows, double psnrFloor);

}  // namespace specula::bench
