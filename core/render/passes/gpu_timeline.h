// GpuTimeline: marks through a frame (nested passes included) read back at its end, for the
// per-node and per-pass times of the frame statistics: GL_TIMESTAMP queries, or in fenced
// timing the CPU's steady clock after glFinish (core/render/passes/pass_timing.h). Depends on
// core/gl.
#pragma once

#include <chrono>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/gl/query.h"
#include "core/render/passes/pass_timing.h"

namespace specula {

// A pass between two marks of the frame, nested in the pass that was open when it began.
struct TimedPass {
  PassKind kind = PassKind::MainView;
  int parent = -1;  // index into GpuTimeline::passes(); -1 at the top of the frame
  int node = -1;    // MainView, Reflection, Gloss: the node of the tree being drawn (the main
                    // tree's, or an environment-map face's tree for passes inside an EnvFace)
  int object = -1;  // Scene::objects index: Reflection, Gloss: the node's reflector; EnvFace,
                    // EnvMips: the curved reflector
  int face = -1;    // EnvFace: cube face 0..5 (GL order +X, -X, +Y, -Y, +Z, -Z) or half 0..1
  int start = -1, end = -1;  // marks; end = -1 while open
};

class GpuTimeline {
 public:
  // How marks are taken from the next beginFrame() on; GpuTimestamps by default.
  void setTiming(PassTiming timing) { mNextTiming = timing; }
  PassTiming timing() const { return mTiming; }

  // Forgets the marks and passes of the previous frame (the query objects are kept for reuse).
  void beginFrame();
  // Marks the point after every command issued so far; returns its index. Fenced timing waits
  // here until the GPU has executed them.
  int mark();
  // Milliseconds between two marks of this frame (0 if `to` reads earlier), waiting for the
  // GPU if needed.
  double milliseconds(int from, int to) const;

  // Opens a pass at a new mark, nested in the innermost open one; returns its index.
  int beginPass(PassKind kind, int node = -1, int object = -1, int face = -1);
  // Closes pass `pass` (the innermost open one) at a new mark; returns its marks (start, end).
  std::pair<int, int> endPass(int pass);
  // This frame's passes, parents before children; closed ones have end >= 0.
  const std::vector<TimedPass>& passes() const { return mPasses; }

 private:
  PassTiming mTiming = PassTiming::GpuTimestamps;
  PassTiming mNextTiming = PassTiming::GpuTimestamps;
  std::vector<gl::TimestampQuery> mQueries;                  // GpuTimestamps
  std::vector<std::chrono::steady_clock::time_point> mTimes;  // Fenced
  std::size_t mUsed = 0;
  std::vector<TimedPass> mPasses;
  std::vector<int> mOpen;  // open passes, innermost last
};

}  // namespace specula
