// Names of the pass timing kinds and the software-renderer test (see pass_timing.h).
#include "core/render/passes/pass_timing.h"

namespace specula {

const char* toString(PassTiming timing) {
  switch (timing) {
    case PassTiming::GpuTimestamps: return "gpu-timestamps";
    case PassTiming::Fenced: return "fenced";
  }
  return "unknown";
}

std::optional<PassTiming> parsePassTiming(std::string_view text) {
  if (text == "gpu-timestamps") return PassTiming::GpuTimestamps;
  if (text == "fenced") return PassTiming::Fenced;
  return std::nullopt;
}

const char* describe(PassTiming timing) {
  switch (timing) {
    case PassTiming::GpuTimestamps: return "GPU timestamps";
    case PassTiming::Fenced:
      return "fenced CPU wall-clock (each pass waits for the GPU; software GL queues commands, "
             "so GPU timestamps do not measure them)";
  }
  return "unknown";
}

bool isSoftwareRenderer(std::string_view glRenderer) {
  return glRenderer.find("llvmpipe") != std::string_view::npos ||
         glRenderer.find("softpipe") != std::string_view::npos;
}

const char* toString(PassKind kind) {
  switch (kind) {
    case PassKind::EnvFace: return "env-face";
    case PassKind::EnvMips: return "env-mips";
    case PassKind::MainView: return "main-view";
    case PassKind::Reflection: return "reflection";
    case PassKind::Gloss: return "gloss";
    case PassKind::Trace: return "trace";
  }
  return "unknown";
}

}  // namespace specula
