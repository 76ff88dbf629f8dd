// Escaping echoed text (see message_text.h).
#include "core/base/message_text.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace specula {

std::string printableForMessage(std::string_view text, std::size_t maxChars) {
  std::string out;
  out.reserve(std::min(text.size(), maxChars) + 3);
  for (const char c : text) {
    char piece[8] = {c, '\0'};
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n')
      std::snprintf(piece, sizeof piece, "\\n");
    else if (c == '\r')
      std::snprintf(piece, sizeof piece, "\\r");
    else if (c == '\t')
      std::snprintf(piece, sizeof piece, "\\t");
    else if (byte < 0x20 || byte == 0x7f)
      std::snprintf(piece, sizeof piece, "\\x%02x", byte);
    // Whole escapes only: a cut never leaves half of one.
    const std::size_t length = std::strlen(piece);
    if (out.size() + length > maxChars) return out + "...";
    out.append(piece, length);
  }
  return out;
}

std::string numberText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace specula
