// Bad input in the files the command line names: each is exit 2 with one line naming the file
// (a settings file that is a FIFO, a device or too large; a PNG header claiming 30000x30000).
// No GL: every case fails first.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/image/image_io.h"
#include "tests/support/png_header.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

// Runs specula under `timeout` (a regression blocks or loops instead of failing) and, where
// `memoryKiB` > 0 and the build allows it, an address-space limit (a regression allocates
// gigabytes instead of failing).
test::ProcessResult runGuarded(const std::vector<std::string>& args, long memoryKiB = 0) {
  std::string script = "exec timeout 120 \"$0\" \"$@\"";
#if !defined(__SANITIZE_ADDRESS__)  // ASan needs terabytes of address space
  if (memoryKiB > 0) script = "ulimit -v " + std::to_string(memoryKiB) + "; " + script;
#else
  (void)memoryKiB;
#endif
  std::vector<std::string> all = {"-c", script, SPECULA_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return test::runProcess("/bin/sh", all);
}

// Exit 2, one line "specula: ..." holding every one of `expected`.
void expectBadInput(const test::ProcessResult& r, const std::vector<std::string>& expected,
                    const std::string& what) {
  EXPECT_EQ(r.exitCode, 2) << what << ": " << r.err;
  EXPECT_EQ(r.err.rfind("specula: ", 0), 0u) << what << ": " << r.err;
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": one line expected:\n" << r.err;
  for (const std::string& text : expected)
    EXPECT_NE(r.err.find(text), std::string::npos) << what << ": '" << text << "' in " << r.err;
}

std::string writeQuad(const std::string& dir) {
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  return test::writeTestGltf(dir + "/quad.gltf", scene);
}

TEST(CliValues, SettingsFileMustBeASmallRegularFile) {
  const std::string dir = test::freshTestDir();
  const std::string scene = writeQuad(dir);
  ASSERT_EQ(::mkfifo((dir + "/fifo.json").c_str(), 0600), 0);
  fs::create_directory(dir + "/folder.json");
  std::ofstream(dir + "/big.json") << std::string(2 << 20, ' ');  // 2 MiB
  struct Case {
    std::string path;
    std::string expected;
  };
  const Case cases[] = {
      {dir + "/fifo.json", "fifo.json: is a FIFO (named pipe), not a regular file"},
      {dir + "/folder.json", "folder.json: is a directory"},
      {"/dev/urandom", "/dev/urandom: is a device, not a regular file"},
      {dir + "/big.json", "big.json: 2097152 bytes exceeds the 1048576-byte limit"},
  };
  for (const Case& c : cases) {
    expectBadInput(runGuarded({"render", scene, "--settings", c.path, "--out", dir + "/a.png"},
                              2000000),
                   {c.expected}, "render --settings " + c.path);
    // The viewer reads it before it opens a window.
    expectBadInput(runGuarded({"view", "--settings", c.path}, 2000000), {c.expected},
                   "view --settings " + c.path);
  }
  // The viewer's --script is read the same way.
  expectBadInput(runGuarded({"view", "--script", dir + "/fifo.json"}),
                 {"fifo.json: is a FIFO (named pipe), not a regular file"}, "view --script");
  EXPECT_FALSE(fs::exists(dir + "/a.png"));
}

// 30000x30000 RGBA would be 18 GB decoded: refused from the header, under a 2 GB limit.
TEST(CliValues, CompareRefusesAHugeHeaderBeforeAllocating) {
  const std::string dir = test::freshTestDir();
  const std::string bomb = test::writePngClaimingSize(dir + "/bomb.png", 30000, 30000);
  ASSERT_LT(fs::file_size(bomb), 1024u);  // a few hundred bytes
  const std::string small = test::writePngClaimingSize(dir + "/small.png", 2, 2);
  expectBadInput(runGuarded({"compare", bomb, small}, 2000000),
                 {"bomb.png: image is 30000x30000; at most 16384x16384 pixels are read"},
                 "compare bomb");
  expectBadInput(runGuarded({"compare", small, small, "--mask", bomb}, 2000000),
                 {"bomb.png: image is 30000x30000"}, "compare --mask bomb");
}

// Within the cap but more than memory allows: the error names the file, exit 2.
TEST(CliValues, OutOfMemoryReadingAnImageNamesTheFile) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "address-space limits do not work under AddressSanitizer";
#else
  const std::string dir = test::freshTestDir();
  const std::string claim = test::writePngClaimingSize(dir + "/claim.png", 16384, 16384);
  expectBadInput(runGuarded({"compare", claim, claim}, 1500000),
                 {"claim.png: out of memory reading a 16384x16384 image"}, "compare");
#endif
}

}  // namespace
}  // namespace specula
