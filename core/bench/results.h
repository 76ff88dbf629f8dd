// Benchmark results: one row per scene and configuration (and one per scene for the reference
// ray tracer and per scene and size for the plain pass, the floor), the Pareto front of error
// against time, each row's time over the plain pass's, and the CSV, JSON and markdown forms
// `specula bench` writes. No GL.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/bench/sweep.h"

namespace specula::bench {

struct Spread {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  double q1 = 0.0;  // first and third quartiles (linear interpolation)
  double q3 = 0.0;
};

// Median, min, max and quartiles; all zero for no samples.
Spread spreadOf(std::vector<double> samples);

// Plain: the scene at depth 0 by the minimal shader of core/render/passes/plain_pass.h, the floor
// every row's time is divided by (BenchRow::plainRatio).
enum class RowKind { Renderer, Reference, Plain };

struct BenchRow {
  RowKind kind = RowKind::Renderer;
  std::string scene;   // the scene file's stem, e.g. "paper_a"
  std::string config;  // combinationLabel(), "reference ray tracer" or "plain"
  Combination combination;
  // Effective settings (after the scene's defaults):
  std::string method;  // reflection-tracing, stencil, traditional; "reference"; "plain"
  std::string curved;  // none, view-dependent, view-independent
  bool culling = true;
  int width = 0, height = 0;
  int depth = 0;
  int frames = 0;     // timed frames
  Spread cpuMs;       // wall time per frame (draw() returns once the GPU finished)
  Spread gpuMs;       // GPU timestamps (unreliable on software rasterisers)
  int reflections = 0;        // planar reflections (and view-dependent sphere maps) rendered
  int cubeFaces = 0;          // environment map faces rendered in the last timed frame
  long long texels = 0;       // reflection-map texels rendered
  double textureBytes = 0.0;  // reflectionBytes(): maps, env maps, gloss, traced buffers
  double traditionalBytes = 0.0;  // what the traditional method would allocate for this tree
  double psnr = 0.0;          // reflective pixels against the reference, dB (NaN: not compared,
  double rmse = 0.0;          // the plain row)
  long long reflectivePixels = 0;
  // The same over the pixels that show a curved reflector (NaN: none, or not compared).
  double curvedPsnr = NAN;
  long long curvedPixels = 0;
  bool pareto = false;        // on its scene's front of configurations (see markPareto)
  // The reflected rays the reference needs for one sample per pixel (reflectedSamples() of
  // its mask) and texels / that (core/render/README.md, "Area-scaled maps"); 0 for the
  // reference's own row.
  long long reflectedSamples = 0;
  double texelEfficiency = 0.0;
  // cpuMs.median over the cpuMs.median of the plain row of the same scene and size, measured in
  // the same run (1 for the plain row itself); NaN where there is none (setPlainRatios).
  double plainRatio = NAN;
  // Not empty: the config of the row measured for this one, whose effective settings are the
  // same (core/bench/effective_settings.h), so is its frame; every number is that row's, copied.
  std::string sameAs;
  // psnr, rmse and curvedPsnr are against the reference of the scene with its curved reflectors
  // at R = 0 (withoutCurvedReflections(), core/bench/stability.h), as `specula stability` scores
  // them: the stencil method has no curved path, so it is scored on what it means to draw.
  bool curvedR0 = false;
};

// The config cell of the markdown tables: "curved=auto distance-correction=off (same as
// curved=auto distance-correction=auto)" for a row measured as another, "method=stencil
// (PSNR against curved R = 0)" for a row with curvedR0.
std::string configText(const BenchRow& row);

// For each point (time, psnr): true when no other point is at least as fast and at least as
// accurate and strictly better in one of them. Points with a non-finite coordinate are never on
// the front and dominate nothing.
std::vector<bool> paretoFront(const std::vector<double>& times, const std::vector<double>& psnrs);

// Sets BenchRow::pareto per scene from cpuMs.median and psnr: the front of the renderer's
// configurations among themselves. Plain and reference rows are never on it and dominate
// nothing (the chart draws the tracer apart, as its own marker).
void markPareto(std::vector<BenchRow>& rows);

// Sets BenchRow::plainRatio of every row: cpuMs.median over that of the first plain row with the
// same scene, width and height; exactly 1 for that plain row; NaN where no such plain row exists
// or its median is not a positive finite number.
void setPlainRatios(std::vector<BenchRow>& rows);

// The plain row of `row`'s scene and size in `rows` (the first one), or null.
const BenchRow* plainRowFor(const std::vector<BenchRow>& rows, const BenchRow& row);

// A CSV field: as it is, or quoted (quotes doubled) where it holds a comma, quote or newline.
std::string csvField(const std::string& text);

// One header line and one line per row; strings quoted where they contain a comma or quote.
// x_plain is plainRatio, empty where it is NaN; then same_as (sameAs) and curved_r0 (1 or 0).
std::string formatCsv(const std::vector<BenchRow>& rows);
// {"format": "specula-bench", "version": 2, "note": ..., "gl": ..., "rows": [...]},
// pretty-printed; "gl" (the GL renderer, version and context platform) only where `gl` is not
// empty; each row's xPlain is plainRatio (null where NaN), sameAs its sameAs (null where empty),
// curvedR0 its curvedR0. Version 2 added plain rows, xPlain and gl; version 3 sameAs and curvedR0.
std::string formatJson(const std::vector<BenchRow>& rows, const std::string& note,
                       const std::string& gl = "");

// The paper's Table 1 (Nielsen & Christensen 2002) for scene (a)..(d).
struct PaperFigures {
  const char* scene;  // "paper_a"
  int depth;
  int vdReflections;       // view-dependent: reflections generated
  double vdFps;
  double vdMemoryMB;
  double vdTraditionalMB;  // the traditional method's memory beside it
  int viPlanarDynamic;     // view-independent: planar reflections, dynamic (static)
  int viPlanarStatic;
  int viCurved;            // 6 * curved objects
  double viFpsDynamic;
  double viFpsStatic;
  double viMemoryMB;
  double viTraditionalMB;
};
const std::vector<PaperFigures>& paperTable1();

// A markdown table: every row of a paper scene rendered at the paper's depth by reflection
// tracing (view-dependent or view-independent) or the traditional method, beside the paper's
// figures for that method, each with its config (the swept keys and values, combinationLabel())
// so that rows of one method that differ in another key read apart. Empty when no row qualifies.
std::string formatPaperTable(const std::vector<BenchRow>& rows);

// Every row as a markdown table (scene, config, times, x plain, reflections, memory, PSNR).
std::string formatMarkdownRows(const std::vector<BenchRow>& rows);

}  // namespace specula::bench
