// Failure paths of the image writer (core/image/image_io.h): a full disk mid-write and a
// target that is not a regular file must each give one line naming the file, keep whatever
// file the user had byte for byte, and leave no temporary file behind. And of the reader: a
// header claiming more than it may decode. Unit test: no GL.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/image/image_io.h"
#include "tests/support/png_header.h"
#include "tests/support/process.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> namesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Noise does not compress, so the PNG is far larger than the file-size limit below.
Image noise(int size) {
  Image image(size, size);
  unsigned state = 12345u;
  for (std::size_t i = 0; i < image.pixelCount(); ++i) {
    auto next = [&] { state = state * 1664525u + 1013904223u; return static_cast<float>(state >> 8) / 16777216.0f; };
    image.data()[i] = glm::vec4(next(), next(), next(), 1.0f);
  }
  return image;
}

// RLIMIT_FSIZE makes every write past the limit fail with EFBIG, exactly like a full disk
// (ENOSPC) does for the writer, but only for this process and only while the guard lives.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &mSaved);
    mHandler = std::signal(SIGXFSZ, SIG_IGN);  // else the kernel kills us instead of EFBIG
    rlimit limit = mSaved;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &mSaved);
    std::signal(SIGXFSZ, mHandler);
  }

 private:
  rlimit mSaved{};
  void (*mHandler)(int) = SIG_DFL;
};

TEST(ImageIo, FullDiskKeepsTheOldFileAndLeavesNoTemporary) {
  for (const char* name : {"out.png", "out.exr"}) {
    const std::string dir = test::freshTestDir();
    const std::string path = dir + "/" + name;
    ASSERT_TRUE(writeImage(path, Image(2, 2)).ok());
    const std::string before = readBytes(path);
    ASSERT_FALSE(before.empty());
    Status written = Ok{};
    {
      FileSizeLimit full(4096);
      written = writeImage(path, noise(256), WriteOptions{true});
    }
    ASSERT_FALSE(written) << name;
    const std::string& message = written.error().message;
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(readBytes(path), before) << name;
    EXPECT_EQ(namesIn(dir), std::vector<std::string>{name});
  }
}

TEST(ImageIo, RefusesToReplaceAFifoOrADevice) {
  const std::string dir = test::freshTestDir();
  const std::string fifo = dir + "/pipe.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // A link to /dev/full: a rename would replace the link, and writing through it reports ENOSPC;
  // both are refused before anything is written.
  const std::string full = dir + "/full.png";
  fs::create_symlink("/dev/full", full);
  for (const std::string& path : {fifo, full}) {
    const Status written = writeImage(path, Image(2, 2), WriteOptions{true});
    ASSERT_FALSE(written) << path;
    EXPECT_EQ(written.error().message, path + ": not a regular file; refusing to replace it");
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_symlink(full));
  EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"full.png", "pipe.png"}));
}

TEST(ImageIo, UnwritableFolderIsOneLine) {
  const std::string path = test::freshTestDir() + "/missing/out.png";
  const Status written = writeImage(path, Image(2, 2));
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message.rfind(path + ": ", 0), 0u) << written.error().message;
  EXPECT_EQ(written.error().message.find('\n'), std::string::npos) << written.error().message;
}

// A header's size is checked before any pixel memory: a side one over the cap (16385x1, a few
// hundred bytes of file) is refused by its size, not by decoding. Larger claims (30000x30000,
// 18 GB decoded) take the same path: tests/app/cli_values_test.cpp runs them in a child with
// a memory limit.
TEST(ImageIo, ReadRefusesAHeaderOverTheSizeCap) {
  const std::string dir = test::freshTestDir();
  for (const auto& [w, h] : {std::pair{16385u, 1u}, std::pair{1u, 16385u}}) {
    const std::string path = test::writePngClaimingSize(dir + "/claim.png", w, h);
    const auto read = readImage(path);
    ASSERT_FALSE(read);
    EXPECT_EQ(read.error().message, path + ": image is " + std::to_string(w) + "x" +
                                        std::to_string(h) +
                                        "; at most 16384x16384 pixels are read");
  }
  // The patched header is otherwise valid: at its real size it reads.
  const std::string path = test::writePngClaimingSize(dir + "/real.png", 2, 2);
  const auto read = readImage(path);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->width(), 2);
}

}  // namespace
}  // namespace specula
