// Sweep parsing and expansion (see sweep.h).
#include "core/bench/sweep.h"

#include <algorithm>

#include "core/base/limits.h"
#include "core/base/message_text.h"
#include "core/render/frame/settings_io.h"

namespace specula::bench {
namespace {

std::vector<std::string> splitCommas(std::string_view text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    items.emplace_back(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return items;
}

std::string acceptedKeys() { return "size, savings, " + sweepSettingKeys(); }

// The product of the axes' value counts, checked before anything is expanded. It saturates
// rather than overflows (a count is bounded by the command line's length, the product is not).
Status checkSweepSize(const std::vector<SweepAxis>& axes) {
  constexpr long long kSaturated = 1LL << 62;
  long long product = 1;
  std::string factors;
  for (const SweepAxis& axis : axes) {
    const long long count = static_cast<long long>(axis.values.size());
    product = count > 0 && product > kSaturated / count ? kSaturated : product * count;
    factors += (factors.empty() ? "" : " x ") + std::to_string(count);
  }
  if (product <= kMaxSweepConfigurations) return Ok{};
  const std::string total = product == kSaturated ? "more than 2^62" : std::to_string(product);
  return makeError("--sweep: " + total + " configurations (" + factors + ") exceed the limit of " +
                   std::to_string(kMaxSweepConfigurations));
}

// Applies one key=value; errors carry the table's text.
Status applyOne(const std::string& key, const std::string& value, RenderSettings& settings) {
  if (key == "size") {
    auto size = parseSizeText(value);
    if (!size) return size.error();
    settings.width = size->width;
    settings.height = size->height;
    return Ok{};
  }
  if (key == "savings") {
    if (value != "on" && value != "off")
      return makeError("savings: expected on or off, got '" + printableForMessage(value) + "'");
    applySavings(value == "on", settings);
    return Ok{};
  }
  const SettingField* field = findSettingField(key);
  if (!field) return makeError("unknown key '" + key + "'");
  return setSettingFromText(*field, settings, value);
}

}  // namespace

std::string sweepSettingKeys() {
  std::string keys;
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;
    if (!keys.empty()) keys += ", ";
    keys += field.name;
  }
  return keys;
}

void applySavings(bool on, RenderSettings& settings) {
  settings.culling = on;
  settings.areaScaling = on;
  settings.lod = on;
  settings.cutoff = on ? kSavingsCutoff : 0.0f;
}

Result<SweepAxis> parseSweep(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return makeError("--sweep: expected KEY=V1,V2,..., got '" + printableForMessage(text) + "'");
  SweepAxis axis;
  axis.key = std::string(text.substr(0, eq));
  const SettingField* field = findSettingField(axis.key);
  // Keys are the short names (the CLI's); "width"/"height" are covered by "size".
  if (axis.key != "size" && axis.key != "savings" &&
      (!field || field->name != axis.key || isSizeField(*field)))
    return makeError("--sweep: unknown key '" + axis.key + "' (expected one of " + acceptedKeys() + ")");
  for (std::string& value : splitCommas(text.substr(eq + 1))) {
    if (value.empty()) return makeError("--sweep " + axis.key + ": empty value in '" + std::string(text) + "'");
    RenderSettings scratch;
    if (auto applied = applyOne(axis.key, value, scratch); !applied)
      return makeError("--sweep " + applied.error().message);
    if (std::find(axis.values.begin(), axis.values.end(), value) != axis.values.end())
      return makeError("--sweep " + axis.key + ": value '" + value + "' given twice");
    axis.values.push_back(std::move(value));
  }
  return axis;
}

Result<std::vector<SweepAxis>> parseSweeps(const std::vector<std::string>& texts) {
  std::vector<SweepAxis> axes;
  for (const std::string& text : texts) {
    auto axis = parseSweep(text);
    if (!axis) return axis.error();
    for (const SweepAxis& earlier : axes)
      if (earlier.key == axis->key) return makeError("--sweep " + axis->key + ": key swept twice");
    axes.push_back(std::move(axis).value());
  }
  if (Status size = checkSweepSize(axes); !size) return size.error();
  return axes;
}

std::vector<Combination> expandSweeps(const std::vector<SweepAxis>& axes) {
  std::vector<Combination> combinations{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<Combination> next;
    next.reserve(combinations.size() * axis.values.size());
    for (const Combination& partial : combinations) {
      for (const std::string& value : axis.values) {
        Combination c = partial;
        c.emplace_back(axis.key, value);
        next.push_back(std::move(c));
      }
    }
    combinations = std::move(next);
  }
  return combinations;
}

Status applyCombination(const Combination& combination, RenderSettings& settings) {
  for (const auto& [key, value] : combination) {
    if (auto applied = applyOne(key, value, settings); !applied)
      return makeError("--sweep " + applied.error().message);
  }
  return Ok{};
}

std::string combinationLabel(const Combination& combination) {
  if (combination.empty()) return "default";
  std::string label;
  for (const auto& [key, value] : combination) {
    if (!label.empty()) label += ' ';
    label += key + "=" + value;
  }
  return label;
}

std::string shortLabel(const Combination& combination) {
  if (combination.empty()) return "default";
  std::string label;
  for (const auto& [key, value] : combination) {
    if (!label.empty()) label += ' ';
    const SettingField* field = findSettingField(key);
    label += field && field->kind == SettingKind::Enum ? value : key + "=" + value;
  }
  return label;
}

}  // namespace specula::bench
