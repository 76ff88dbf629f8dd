// What of a RenderSettings can change a scene's frame: `specula bench` measures configurations
// whose effective settings are equal once, and reports the others as the same measurement. No GL.
#pragma once

#include <cstddef>
#include <vector>

#include "core/render/frame/render_settings.h"
#include "core/render/frame/settings_io.h"
#include "core/scene/scene.h"

namespace specula::bench {

// `settings` for `scene` reduced to what affects its frame: curved auto resolved as the plan
// resolves it (chooseCurved(scene, settings, canTrace); `canTrace`: the GL has the traced
// method's buffers, tracingSupported(), as SceneRenderer asks), the depth resolved
// against the scene's (maxDepth is never kSceneDepth), and every field that cannot change the
// frame reset to RenderSettings{}'s value, so that two settings give the same frame exactly when
// (as far as the render plan tells) their effective settings compare equal:
//   - nothing reflects (depth 0, or no reflector): everything but the size and depth;
//   - the stencil method: the curved method (it draws none) with its options, the gloss filter,
//     the map size and area scaling (no maps);
//   - no curved reflector: the curved method (none) and its options;
//   - env-*, distance-correction unless view-independent; env-slice unless time-sliced;
//   - sphere-* unless view-dependent; sphere-fov with the ball projection;
//   - trace-samples unless traced with gloss on in a scene with a glossy reflector;
//   - gloss and gloss-filter without a glossy reflector; gloss-filter with gloss off;
//   - area-scaling unless reflection tracing with culling; lod-pixels with lod off;
//   - frame-budget always (an image made once is not timed against it).
RenderSettings effectiveSettings(const Scene& scene, const RenderSettings& settings,
                                 bool canTrace = true);

// Whether the field can change `scene`'s frame under `settings`: some other value of it gives
// other effective settings (the viewer greys a setting that cannot).
bool settingHasEffect(const Scene& scene, const RenderSettings& settings, const SettingField& field,
                      bool canTrace = true);

// For each of `settings`, the index of the first one with equal effective settings (its own
// index where it is the first): the one measured for the group.
std::vector<std::size_t> sameAsFirst(const Scene& scene, const std::vector<RenderSettings>& settings,
                                     bool canTrace = true);

}  // namespace specula::bench
