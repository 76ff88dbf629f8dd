// The option values the commands share, parsed once: image sizes ("WxH") and depth lists
// ("1,2,4"). The app's options (--size, --depths) and the sweeps (`--sweep size=`) use these.
// No GL, no CLI library.
#pragma once

#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace specula::bench {

// An image size in pixels.
struct ImageSize {
  int width = 0;
  int height = 0;
};

// "WxH" (or "WXH") with 1 <= W, H <= kMaxImageSize (core/render/frame/render_settings.h), digits
// only. Error: "size: expected WxH with 1 <= W, H <= <kMaxImageSize>, got 'TEXT'" (the CLI prefixes
// "--").
Result<ImageSize> parseSizeText(std::string_view text);

// Whether a depth list may name a depth twice.
enum class DepthRepeats { Allowed, Refused };

// "1,2,4,8" -> {1, 2, 4, 8}, each 0..kMaxReflectionDepth, in the order given; at least one.
// Error: "depths: expected comma-separated depths 0..<kMaxReflectionDepth>, got 'TEXT'" (the CLI
// prefixes "--").
Result<std::vector<int>> parseDepthList(std::string_view text, DepthRepeats repeats);

}  // namespace specula::bench
