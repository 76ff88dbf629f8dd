// Shared option values (see value_text.h).
#include "core/bench/value_text.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <string>

#include "core/base/message_text.h"
#include "core/render/frame/render_settings.h"

namespace specula::bench {

Result<ImageSize> parseSizeText(std::string_view text) {
  const auto fail = [&] {
    return makeError("size: expected WxH with 1 <= W, H <= " + std::to_string(kMaxImageSize) +
                     ", got '" + printableForMessage(text) + "'");
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) return fail();
  int w = 0, h = 0;
  const std::string_view ws = text.substr(0, x), hs = text.substr(x + 1);
  const auto a = std::from_chars(ws.data(), ws.data() + ws.size(), w);
  const auto b = std::from_chars(hs.data(), hs.data() + hs.size(), h);
  if (ws.empty() || hs.empty() || a.ec != std::errc() || a.ptr != ws.data() + ws.size() ||
      b.ec != std::errc() || b.ptr != hs.data() + hs.size())
    return fail();
  if (w < 1 || h < 1 || w > kMaxImageSize || h > kMaxImageSize) return fail();
  return ImageSize{w, h};
}

Result<std::vector<int>> parseDepthList(std::string_view text, DepthRepeats repeats) {
  const auto fail = [&] {
    return makeError("depths: expected comma-separated depths 0.." +
                     std::to_string(kMaxReflectionDepth) + ", got '" + printableForMessage(text) +
                     "'");
  };
  std::vector<int> depths;
  std::stringstream stream{std::string(text)};
  for (std::string item; std::getline(stream, item, ',');) {
    try {
      std::size_t used = 0;
      const int depth = std::stoi(item, &used);
      if (used != item.size() || depth < 0 || depth > kMaxReflectionDepth) return fail();
      if (repeats == DepthRepeats::Refused &&
          std::find(depths.begin(), depths.end(), depth) != depths.end())
        return fail();
      depths.push_back(depth);
    } catch (const std::exception&) {
      return fail();
    }
  }
  if (depths.empty()) return fail();
  return depths;
}

}  // namespace specula::bench
