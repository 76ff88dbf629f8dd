// Replays every fuzzer finding in tests/fuzz/regressions through loadScene: each must load or
// fail with one line "<path>: ...", never crash (the sanitizer build of this test is the real
// check for memory errors). Unit test: no GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/log.h"
#include "core/scene/gltf_loader.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> regressionFiles() {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(SPECULA_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() != ".md") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, EachInputLoadsOrFailsWithOneLine) {
  const LogSink previous = setLogSink([](LogLevel, const std::string&) {});
  const std::vector<fs::path> files = regressionFiles();
  for (const fs::path& file : files) {
    const std::string path = file.string();
    // The fuzzer's limits (tests/fuzz/gltf_load_fuzzer.cpp) and the defaults must both hold.
    LoadOptions small;
    small.maxFileBytes = 8u << 20;
    small.maxTotalBytes = 64u << 20;
    small.maxImagePixels = 1u << 20;
    small.maxImageDimension = 4096;
    for (const LoadOptions& options : {LoadOptions{}, small}) {
      auto scene = loadScene(path, options);
      if (scene) continue;
      const std::string& message = scene.error().message;
      EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  setLogSink(previous);
  RecordProperty("files", static_cast<int>(files.size()));
}

}  // namespace
}  // namespace specula
