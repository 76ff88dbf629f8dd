// The frame budget of curved: auto (see curved_budget.h).
#include "core/render/frame/curved_budget.h"

#include <algorithm>
#include <cstdio>

namespace specula {

RenderSettings CurvedBudget::apply(const RenderSettings& requested) const {
  RenderSettings settings = requested;
  if (mOver && requested == mKey) settings.curved = CurvedMethod::ViewIndependent;
  return settings;
}

void CurvedBudget::observe(const RenderSettings& requested, const FrameStats& stats) {
  if (!mMeasuring || !(requested == mKey)) {
    reset();
    mKey = requested;
    mMeasuring = true;
  }
  // Only auto's traced frames are timed; an explicit method is what the user asked for.
  if (mOver || requested.curved != CurvedMethod::Auto || requested.frameBudget <= 0.0f ||
      stats.curved != CurvedMethod::Traced)
    return;
  if (mSkipped < 1) {
    ++mSkipped;
    return;
  }
  mTracedMs.push_back(stats.cpuMs);
  if (static_cast<int>(mTracedMs.size()) < kMeasuredFrames) return;
  std::vector<double> sorted = mTracedMs;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  mTracedMs.clear();
  if (median <= requested.frameBudget) return;
  mOver = true;
  char text[160];
  std::snprintf(text, sizeof text,
                "traced frames took %.1f ms (median of %d), over the frame budget of %g ms",
                median, kMeasuredFrames, static_cast<double>(requested.frameBudget));
  mReason = text;
}

void CurvedBudget::reset() {
  mMeasuring = false;
  mSkipped = 0;
  mTracedMs.clear();
  mOver = false;
  mReason.clear();
}

}  // namespace specula
