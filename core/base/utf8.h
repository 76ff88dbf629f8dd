// UTF-8 decoding, one code point at a time, for text that is drawn (the overlay's font, the
// charts' SVG). Depends on nothing but the standard library.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace specula {

// Decodes one UTF-8 sequence of `text` starting at `*pos` and advances `*pos` past it;
// malformed bytes decode to U+FFFD one byte at a time. Precondition: *pos < text.size().
char32_t decodeUtf8(std::string_view text, std::size_t* pos);

// Appends code point `c` to `out` as UTF-8 (1 to 4 bytes); a surrogate or a value above
// U+10FFFF is written as U+FFFD.
void appendUtf8(std::string& out, char32_t c);

}  // namespace specula
