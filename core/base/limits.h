// Limits that the renderer (core/render) and the reference tracer (core/reference) both
// enforce, so that neither has to include the other, and the bounds on what one command may
// ask for. Depends on nothing.
#pragma once

namespace specula {

// Upper bound of maxDepth (the stencil method keeps recursion levels in 8 stencil bits).
inline constexpr int kMaxReflectionDepth = 64;

// The largest image, reflection map and environment map dimension in pixels (the GL texture
// limit assumed here): --size's maximum, the settings table's and the settings files' limit.
inline constexpr int kMaxImageSize = 16384;

// The most configurations one `specula bench` run may sweep (the product of its --sweep lists):
// every configuration is rendered and kept in memory with its rows, so a product in the
// millions is refused up front instead of growing until the machine runs out.
inline constexpr long long kMaxSweepConfigurations = 4096;

// The largest radiance a pixel can hold: the maximum of a half float, the format of the render
// targets and reflection maps (RGBA16F). A colour that is itself a radiance (a background, an
// ambient term, an emitted radiance) above it would be stored as Inf.
inline constexpr double kMaxRadiance = 65504.0;

}  // namespace specula
