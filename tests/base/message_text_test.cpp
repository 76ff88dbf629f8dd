// printableForMessage: control characters escaped, long text cut whole escapes at a time.
#include "core/base/message_text.h"

#include <gtest/gtest.h>

#include <string>

namespace specula {
namespace {

TEST(MessageText, EscapesControlCharacters) {
  EXPECT_EQ(printableForMessage("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(printableForMessage("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(printableForMessage(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(printableForMessage("del\x7f"), "del\\x7f");
  EXPECT_EQ(printableForMessage("caf\xc3\xa9 plain"), "caf\xc3\xa9 plain");  // UTF-8 kept
}

TEST(MessageText, CutsLongTextWithAnEllipsis) {
  const std::string shown = printableForMessage(std::string(1000, 'x'));
  EXPECT_EQ(shown, std::string(kMaxEchoedChars, 'x') + "...");
  EXPECT_EQ(printableForMessage(std::string(kMaxEchoedChars, 'y')),
            std::string(kMaxEchoedChars, 'y'));
  // An escape is never cut in half: 199 characters and a "\n" do not fit 200.
  const std::string edge = printableForMessage(std::string(kMaxEchoedChars - 1, 'z') + "\n");
  EXPECT_EQ(edge, std::string(kMaxEchoedChars - 1, 'z') + "...");
  EXPECT_EQ(printableForMessage("abcdef", 3), "abc...");
}

TEST(MessageText, NumbersAreShownShortest) {
  EXPECT_EQ(numberText(0.5), "0.5");
  EXPECT_EQ(numberText(64.0), "64");
  EXPECT_EQ(numberText(1e6), "1e+06");
  EXPECT_EQ(numberText(-0.001), "-0.001");
}

}  // namespace
}  // namespace specula
