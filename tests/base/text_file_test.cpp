// readTextFile (core/base/text_file.h): regular files only, capped, never blocking on a FIFO.
// Unit test: no GL.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/text_file.h"
#include "tests/support/process.h"

namespace specula {
namespace {

std::string errorOf(const Result<std::string>& read) {
  return read ? std::string("(read ") + std::to_string(read->size()) + " bytes)"
              : read.error().message;
}

TEST(TextFile, ReadsARegularFileUpToTheCap) {
  const std::string dir = test::freshTestDir();
  std::ofstream(dir + "/a.json") << "{\"a\": 1}";
  auto read = readTextFile(dir + "/a.json", 8);  // exactly the cap
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(*read, "{\"a\": 1}");
  read = readTextFile(dir + "/a.json", 7);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().message, dir + "/a.json: 8 bytes exceeds the 7-byte limit");
}

TEST(TextFile, RefusesDirectoriesFifosAndDevicesWithoutReading) {
  const std::string dir = test::freshTestDir();
  ASSERT_EQ(::mkfifo((dir + "/fifo").c_str(), 0600), 0);
  struct Case {
    std::string path;
    std::string expected;
  };
  const Case cases[] = {
      {dir, dir + ": is a directory"},
      // No writer: a blocking open would wait for ever.
      {dir + "/fifo", dir + "/fifo: is a FIFO (named pipe), not a regular file"},
      // Endless: read until memory runs out before.
      {"/dev/urandom", "/dev/urandom: is a device, not a regular file"},
      {dir + "/missing.json", dir + "/missing.json: cannot open: no such file"},
  };
  for (const Case& c : cases) {
    const auto read = readTextFile(c.path, 1 << 20);
    EXPECT_FALSE(read) << c.path;
    EXPECT_EQ(errorOf(read), c.expected);
  }
}

}  // namespace
}  // namespace specula
