// User-supplied text (a path, an option's value, a glTF name) made safe to echo in a one-line
// message: control characters escaped, long text cut; and numbers as messages show them. Depends
// on nothing but the standard library.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace specula {

// The most characters of one echoed value; a longer one is cut and ends in "...".
inline constexpr std::size_t kMaxEchoedChars = 200;

// `text` with every control character written as an escape ("\n", "\r", "\t", "\x1b",
// DEL as "\x7f"), so that a file name holding a newline or a terminal escape can neither
// break the one-line error nor drive the terminal; cut after `maxChars` characters of the
// escaped text, with "..." after the cut (a larger `maxChars`: a whole message holding a few
// echoed values). Bytes of 0x80 and above (UTF-8) pass unchanged.
std::string printableForMessage(std::string_view text, std::size_t maxChars = kMaxEchoedChars);

// A number as messages, tables and charts show it: printf's "%g" ("0.5", "64", "1e+06").
std::string numberText(double value);

}  // namespace specula
