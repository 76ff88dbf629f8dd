// PassTiming and PassKind: how the pass times of a frame were measured (GPU timestamps or
// fenced CPU wall-clock) and what a timed pass is (environment-map face, mip generation, main
// view, reflection, gloss filter). Used by GpuTimeline and FrameStats. No GL; depends on nothing.
#pragma once

#include <optional>
#include <string_view>

namespace specula {

enum class PassTiming {
  // GL_TIMESTAMP queries: GPU time, the GPU never stalled. Drivers that execute commands
  // later than they queue them (Mesa llvmpipe, softpipe) stamp the queueing, so these read
  // near 0 there.
  GpuTimestamps,
  // Each mark waits for the GPU (glFinish) and then reads the CPU's steady clock: wall-clock
  // milliseconds of each pass, right on any driver, at the cost of serialising the frame.
  Fenced,
};
const char* toString(PassTiming timing);  // "gpu-timestamps", "fenced"
std::optional<PassTiming> parsePassTiming(std::string_view text);
// One line saying what the times are, for the statistics' text.
const char* describe(PassTiming timing);

// GL_RENDERER names a software rasteriser (Mesa "llvmpipe" or "softpipe"), whose timestamps
// do not measure execution: fenced timing is the one that means something there.
bool isSoftwareRenderer(std::string_view glRenderer);

enum class PassKind {
  EnvFace,     // one cube-map face (or paraboloid half) of a curved reflector's map
  EnvMips,     // the mipmap chain of a completed environment map (glossy curved reflectors)
  MainView,    // the main view with its reflections (environment maps excluded)
  Reflection,  // a rendered node of a reflection tree with its subtree
  Gloss,       // the gloss filter over one node's map (core/render/passes/gloss_blur.h)
  Trace,       // a curved reflector drawn with traced reflections (its rays' time)
};
const char* toString(PassKind kind);  // "env-face", "env-mips", "main-view", "reflection", "gloss", "trace"

}  // namespace specula
