// Marks and passes of a frame (see gpu_timeline.h).
#include "core/render/passes/gpu_timeline.h"

#include "core/base/check.h"
#include "core/gl/pipeline.h"

namespace specula {

void GpuTimeline::beginFrame() {
  mTiming = mNextTiming;
  mUsed = 0;
  mPasses.clear();
  mOpen.clear();
}

int GpuTimeline::mark() {
  if (mTiming == PassTiming::Fenced) {
    gl::finish();  // the commands so far have executed: the clock now is when they ended
    if (mUsed == mTimes.size()) mTimes.emplace_back();
    mTimes[mUsed] = std::chrono::steady_clock::now();
  } else {
    if (mUsed == mQueries.size()) mQueries.push_back(gl::TimestampQuery::create());
    mQueries[mUsed].record();
  }
  return static_cast<int>(mUsed++);
}

double GpuTimeline::milliseconds(int from, int to) const {
  SPECULA_CHECK(from >= 0 && to >= 0 && static_cast<std::size_t>(from) < mUsed &&
                static_cast<std::size_t>(to) < mUsed);
  const auto a = static_cast<std::size_t>(from);
  const auto b = static_cast<std::size_t>(to);
  if (mTiming == PassTiming::Fenced) {
    const double ms = std::chrono::duration<double, std::milli>(mTimes[b] - mTimes[a]).count();
    return ms > 0.0 ? ms : 0.0;
  }
  const std::uint64_t ta = mQueries[a].nanoseconds();
  const std::uint64_t tb = mQueries[b].nanoseconds();
  return tb >= ta ? static_cast<double>(tb - ta) * 1e-6 : 0.0;
}

int GpuTimeline::beginPass(PassKind kind, int node, int object, int face) {
  TimedPass pass;
  pass.kind = kind;
  pass.parent = mOpen.empty() ? -1 : mOpen.back();
  pass.node = node;
  pass.object = object;
  pass.face = face;
  pass.start = mark();
  mPasses.push_back(pass);
  mOpen.push_back(static_cast<int>(mPasses.size()) - 1);
  return mOpen.back();
}

std::pair<int, int> GpuTimeline::endPass(int pass) {
  SPECULA_CHECK(!mOpen.empty() && mOpen.back() == pass);
  mOpen.pop_back();
  TimedPass& p = mPasses[static_cast<std::size_t>(pass)];
  p.end = mark();
  return {p.start, p.end};
}

}  // namespace specula
