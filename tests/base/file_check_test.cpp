// checkInputFile and checkOutputFile: every odd path is a one-line error naming it, never an
// exception (a symlink loop, a name over the file system's limit, a directory, a FIFO).
#include "core/base/file_check.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/process.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

void expectError(const Status& s, const std::string& expected) {
  ASSERT_FALSE(s.ok()) << expected;
  EXPECT_NE(s.error().message.find(expected), std::string::npos) << s.error().message;
  EXPECT_EQ(s.error().message.find('\n'), std::string::npos) << s.error().message;
}

TEST(FileCheck, InputMustBeARegularFile) {
  const std::string dir = test::freshTestDir();
  std::ofstream(dir + "/file.png") << "x";
  fs::create_directory(dir + "/folder.png");
  ASSERT_EQ(::mkfifo((dir + "/fifo.png").c_str(), 0600), 0);
  fs::create_symlink("loop", dir + "/loop");
  EXPECT_TRUE(checkInputFile(dir + "/file.png").ok());
  expectError(checkInputFile(dir + "/folder.png"), "folder.png: is a directory, not a file");
  expectError(checkInputFile(dir + "/fifo.png"), "fifo.png: is a FIFO (named pipe), not a file");
  expectError(checkInputFile("/dev/null"), "/dev/null: is a device, not a file");
  expectError(checkInputFile(dir + "/missing.png"), "missing.png: no such file");
  expectError(checkInputFile(dir + "/file.png/x.png"), "x.png: no such file");
  expectError(checkInputFile(dir + "/loop/x.png"), "loop/x.png: Too many levels of symbolic links");
}

TEST(FileCheck, OutputIsRefusedBeforeAnyWork) {
  const std::string dir = test::freshTestDir();
  std::ofstream(dir + "/file.png") << "x";
  fs::create_directory(dir + "/folder.png");
  ASSERT_EQ(::mkfifo((dir + "/fifo.png").c_str(), 0600), 0);
  fs::create_symlink("loop", dir + "/loop");
  EXPECT_TRUE(checkOutputFile(dir + "/new.png", false).ok());
  EXPECT_TRUE(checkOutputFile(dir + "/file.png", true).ok());
  expectError(checkOutputFile(dir + "/file.png", false), "file exists; use --force");
  expectError(checkOutputFile(dir + "/folder.png", true), "folder.png: is a directory, not a file");
  expectError(checkOutputFile(dir + "/fifo.png", true),
              "fifo.png: is a FIFO (named pipe), not a file");
  expectError(checkOutputFile(dir + "/file.png/x.png", true), "is not a folder");
  expectError(checkOutputFile(dir + "/loop/x.png", true), "Too many levels of symbolic links");
  const std::string longName = dir + "/" + std::string(300, 'n') + ".png";
  const Status tooLong = checkOutputFile(longName, true);
  expectError(tooLong, "File name too long");
  EXPECT_NE(tooLong.error().message.find("..."), std::string::npos) << "the path is cut";
  EXPECT_LT(tooLong.error().message.size(), 300u);
}

}  // namespace
}  // namespace specula
