// Publishing without replacing (every fallback of the no-replace move), output sets that are
// all new or none, and the signal cleanup of temporaries (death tests: the handler exits).
#include "core/base/output_file.h"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/base/text_file.h"
#include "tests/support/process.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string contentsOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(OutputFile, NoReplaceMoveKeepsAnExistingFileWithEveryFallback) {
  const fs::path dir = test::freshTestDir();
  for (const auto how : {detail::NoReplaceMove::Auto, detail::NoReplaceMove::Link,
                         detail::NoReplaceMove::Placeholder}) {
    const fs::path from = dir / "from", to = dir / "to", free = dir / "free";
    fs::remove(free);
    writeText(from, "new");
    writeText(to, "theirs");
    EXPECT_EQ(detail::moveWithoutReplacing(from.c_str(), to.c_str(), how), EEXIST);
    EXPECT_EQ(contentsOf(to), "theirs");
    EXPECT_EQ(contentsOf(from), "new");  // left for the caller to remove or retarget
    EXPECT_EQ(detail::moveWithoutReplacing(from.c_str(), free.c_str(), how), 0);
    EXPECT_EQ(contentsOf(free), "new");
    EXPECT_FALSE(fs::exists(from));
  }
}

TEST(OutputFile, PublishNeverReplacesUnlessAskedAndLeavesNoTemporary) {
  const std::string dir = test::freshTestDir();
  const std::string path = dir + "/out.txt";
  writeText(path, "theirs");
  Status refused = writeFileAtomically(path, "mine", /*replace=*/false);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message.rfind(path + ": file exists", 0), 0u) << refused.error().message;
  EXPECT_EQ(contentsOf(path), "theirs");
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
  ASSERT_TRUE(writeFileAtomically(path, "mine", /*replace=*/true));
  EXPECT_EQ(contentsOf(path), "mine");
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

TEST(OutputFile, SetIsAllNewOrNone) {
  const std::string dir = test::freshTestDir();
  writeText(dir + "/c.txt", "theirs");  // another run published the set's last file first
  OutputSet set;
  for (const char* name : {"a.txt", "b.txt", "c.txt"}) {
    auto file = writeTemporaryFile(dir + "/" + name, name);
    ASSERT_TRUE(file) << file.error().message;
    set.add(std::move(file).value());
  }
  EXPECT_EQ(test::temporaryFilesIn(dir).size(), 3u);
  Status published = set.publish(/*replace=*/false);
  ASSERT_FALSE(published);
  EXPECT_TRUE(set.targetExists());
  EXPECT_EQ(set.failedIndex(), 2u);
  EXPECT_FALSE(fs::exists(dir + "/a.txt"));
  EXPECT_FALSE(fs::exists(dir + "/b.txt"));
  EXPECT_EQ(contentsOf(dir + "/c.txt"), "theirs");
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

TEST(OutputFile, NextNameTakesTheNextFreeOne) {
  const std::string dir = test::freshTestDir();
  writeText(dir + "/x.txt", "theirs");
  OutputSet set;
  auto file = writeTemporaryFile(dir + "/x.txt", "mine");
  ASSERT_TRUE(file);
  set.add(std::move(file).value());
  ASSERT_TRUE(set.publish(false, [&](PendingFile& f) {
    f.setTarget(dir + "/x-1.txt");
    return true;
  }));
  EXPECT_EQ(contentsOf(dir + "/x.txt"), "theirs");
  EXPECT_EQ(contentsOf(dir + "/x-1.txt"), "mine");
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

// The handler exits the process: in a death test's child.
TEST(OutputFileDeathTest, SigtermRemovesLiveTemporariesAndExitsWith143) {
  const std::string dir = test::freshTestDir();
  EXPECT_EXIT(
      {
        installTemporaryCleanup();
        auto file = writeTemporaryFile(dir + "/out.txt", "half");
        if (!file || !fs::exists(file->temporary())) std::_Exit(1);
        std::raise(SIGTERM);
        std::_Exit(2);  // not reached
      },
      ::testing::ExitedWithCode(128 + SIGTERM), "");
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
  EXPECT_FALSE(fs::exists(dir + "/out.txt"));
}

TEST(OutputFileDeathTest, SignalWhileDeferredActsAtTheEnd) {
  const std::string dir = test::freshTestDir();
  EXPECT_EXIT(
      {
        installTemporaryCleanup();
        auto file = writeTemporaryFile(dir + "/out.txt", "half");
        if (!file) std::_Exit(1);
        {
          SignalsDeferred deferred;
          std::raise(SIGINT);
          writeText(dir + "/after-signal", "");  // still running: the signal waits
        }
        std::_Exit(2);  // not reached: the deferred signal exits
      },
      ::testing::ExitedWithCode(128 + SIGINT), "");
  EXPECT_TRUE(fs::exists(dir + "/after-signal"));
  EXPECT_TRUE(test::temporaryFilesIn(dir).empty());
}

}  // namespace
}  // namespace specula
