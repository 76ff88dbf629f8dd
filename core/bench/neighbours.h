// The viewer's live bench (`specula view`, Bench panel): the current settings and their
// neighbours, each one step away in a single setting: depth one less and one more, culling
// flipped, half the map size, each saving (LOD, area-scaled maps, contribution cut-off) flipped
// where the settings table has it, and the other planar methods as baselines. Expressed as
// sweep combinations (core/bench/sweep.h) over the current settings, so labels and application
// are the bench's own. No GL.
#pragma once

#include <vector>

#include "core/bench/sweep.h"
#include "core/render/frame/render_settings.h"

namespace specula::bench {

// `current` first (the empty combination), then its neighbours. `effectiveDepth` is the depth
// the renderer uses (RenderSettings::effectiveDepth with the scene's default); `mapMax` the
// larger dimension of the maps it renders (SceneRenderer::mapSizeFor). Every combination
// applies cleanly to `current` with applyCombination() and changes exactly one field.
std::vector<Combination> neighbourCombinations(const RenderSettings& current, int effectiveDepth,
                                               int mapMax);

}  // namespace specula::bench
