// Benchmark sweeps: `--sweep KEY=V1,V2,...` parsed against the settings table
// (core/render/frame/settings_io.h) plus "size" (WxH) and "savings" (on|off, below), and the
// cartesian product of several sweeps as the list of configurations `specula bench` renders. No GL.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/bench/value_text.h"  // parseSizeText: the sweep key size
#include "core/render/frame/render_settings.h"

namespace specula::bench {

struct SweepAxis {
  std::string key;                  // a settings-table name ("depth", "culling", ...) or "size"
  std::vector<std::string> values;  // as given, each checked
};

// One configuration: a value for each axis, in the order the axes were given.
using Combination = std::vector<std::pair<std::string, std::string>>;

// Parses "KEY=V1,V2,...". Errors (one line, prefixed "--sweep"): no '=', an unknown key (the
// message lists the accepted ones), an empty value, a value the table rejects (its own text,
// e.g. "--sweep depth: expected scene or an integer from 0 to 64, got '99'"), a repeated value.
Result<SweepAxis> parseSweep(std::string_view text);

// The settings-table names a sweep takes besides size and savings: "method, depth, ...".
std::string sweepSettingKeys();

// Parses every sweep; a key given twice is an error, and so is a product of the value counts
// above kMaxSweepConfigurations (core/base/limits.h): "--sweep: 2600000 configurations
// (65 x 200 x 200) exceed the limit of 4096".
Result<std::vector<SweepAxis>> parseSweeps(const std::vector<std::string>& texts);

// The cartesian product, the first axis varying slowest. No axes: one empty combination.
std::vector<Combination> expandSweeps(const std::vector<SweepAxis>& axes);

// The sweep key "savings" (on|off) sets every saving together: culling, area-scaled
// maps, LOD and the contribution cut-off (at kSavingsCutoff pixels), or none of them. The render
// plan (what is allocated at all) is not a setting: it always applies.
inline constexpr float kSavingsCutoff = 1.0f;
void applySavings(bool on, RenderSettings& settings);

// Applies a combination to `settings` (size sets width and height). Errors as parseSweep's.
Status applyCombination(const Combination& combination, RenderSettings& settings);

// "method=traditional culling=off", or "default" for the empty combination.
std::string combinationLabel(const Combination& combination);

// Shorter, for legends: enum values alone ("traditional view-dependent culling=off").
std::string shortLabel(const Combination& combination);

}  // namespace specula::bench
