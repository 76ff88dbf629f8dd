// CurvedBudget: the frame budget of `curved: auto` where frames are shown live (the viewer).
// The render plan chooses the traced method for every scene it can trace (chooseCurved); a
// frame made once (render, bench, reference comparisons) takes what it costs, but a live view
// must stay interactive. Once the traced frames of one set of settings have been measured over
// RenderSettings::frameBudget, the viewer draws them with view-independent maps instead, says
// why, and writes the method in effect into a screenshot's settings file. Pure CPU, no GL.
#pragma once

#include <string>
#include <vector>

#include "core/render/frame/frame_stats.h"
#include "core/render/frame/render_settings.h"

namespace specula {

class CurvedBudget {
 public:
  // Traced frames measured before deciding, after the first (shader compilation, the BVH).
  static constexpr int kMeasuredFrames = 3;

  // The settings to draw `requested` with: the same, or with view-independent maps in place of
  // auto once its traced frames were over budget.
  RenderSettings apply(const RenderSettings& requested) const;
  // After a frame drawn with apply(requested): its statistics (the method in effect, cpuMs).
  // Another `requested` (any setting, the size included) starts measuring again.
  void observe(const RenderSettings& requested, const FrameStats& stats);
  // Forgets every measurement (a new scene).
  void reset();

  bool overBudget() const { return mOver; }
  // "traced frames took 180.0 ms (median of 3), over the frame budget of 50 ms"; empty unless
  // overBudget().
  const std::string& reason() const { return mReason; }

 private:
  RenderSettings mKey;
  bool mMeasuring = false;
  int mSkipped = 0;
  std::vector<double> mTracedMs;
  bool mOver = false;
  std::string mReason;
};

}  // namespace specula
