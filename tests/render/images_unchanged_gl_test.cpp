// Images unchanged: every case of tests/data/golden/cases.txt (every committed scene with
// default settings, and the default and paper scenes through the other lookups, methods and
// filters) rendered by `specula render` with the same command line as make_golden.sh must stay
// within 60 dB PSNR (on displayed values, core/metrics) of its committed golden image. One test
// per case, so a failure names it; a missing golden image fails, never skips. On failure the
// render, the golden image and a difference image go to SPECULA_TEST_OUTPUT_DIR.
//
// When a change is meant to alter images, regenerate the golden set with
// tests/data/golden/make_golden.sh build/app/specula and commit it with the change.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/image/image_io.h"
#include "core/metrics/metrics.h"
#include "tests/support/gl_test_images.h"
#include "tests/support/process.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

constexpr double kMinPsnr = 60.0;
// Difference images: bright yellow at 1 % of the displayed range (2.5 8-bit steps), so that
// differences near the 60 dB floor are visible.
constexpr float kDiffScale = 0.01f;

const fs::path kGoldenDir = fs::path(SPECULA_SOURCE_DIR) / "tests" / "data" / "golden";

struct GoldenCase {
  std::string name;               // NAME: the test's name and NAME.exr
  std::vector<std::string> args;  // render SCENE <common options> OPTION...
  std::size_t ownOptions = 0;     // how many of args are the case's OPTIONs
  std::string error;              // set when cases.txt could not be read: the case fails
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool isTestName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// The cases of cases.txt, parsed as make_golden.sh does. A file that cannot be read or holds
// a bad line gives one case carrying the error, so that the suite fails instead of running
// nothing.
std::vector<GoldenCase> readCases() {
  const fs::path path = kGoldenDir / "cases.txt";
  const auto failed = [&](const std::string& why) {
    return std::vector<GoldenCase>{{"cases_txt", {}, 0, path.string() + ": " + why}};
  };
  std::ifstream in(path);
  if (!in) return failed("cannot be read");
  std::vector<std::string> common;
  std::vector<GoldenCase> cases;
  std::set<std::string> names;
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    std::vector<std::string> words = splitWords(line);
    if (words.empty() || words[0][0] == '#') continue;
    const std::string where = "line " + std::to_string(lineNumber) + ": ";
    if (words[0] == "common:") {
      common.assign(words.begin() + 1, words.end());
      continue;
    }
    if (words.size() < 2) return failed(where + "NAME SCENE [OPTION...] expected");
    if (!isTestName(words[0])) return failed(where + "NAME must be letters, digits and _");
    if (!names.insert(words[0]).second) return failed(where + words[0] + " repeats a name");
    GoldenCase c;
    c.name = words[0];
    c.args = {"render", words[1]};
    c.args.insert(c.args.end(), common.begin(), common.end());
    c.args.insert(c.args.end(), words.begin() + 2, words.end());
    c.ownOptions = words.size() - 2;
    cases.push_back(std::move(c));
  }
  if (cases.empty()) return failed("no cases");
  return cases;
}

const std::vector<GoldenCase>& allCases() {
  static const std::vector<GoldenCase> cases = readCases();
  return cases;
}

// The renderer `specula render` reports ("gl  llvmpipe (...)"): the golden images are llvmpipe's,
// another driver may round, filter and rasterize differently.
std::string glLine(const std::string& out) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("gl ", 0) == 0) return line;
  return "gl (not reported)";
}

std::string commandLine(const std::vector<std::string>& args) {
  std::string text = "specula";
  for (const std::string& a : args) text += " " + a;
  return text;
}

class ImagesUnchanged : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(ImagesUnchanged, MatchesGoldenImage) {
  const GoldenCase& c = GetParam();
  ASSERT_TRUE(c.error.empty()) << c.error;
  const fs::path goldenPath = kGoldenDir / (c.name + ".exr");
  const std::string regenerate =
      "(if the change is meant to alter images: tests/data/golden/make_golden.sh "
      "build/app/specula, and commit the new images)";
  ASSERT_TRUE(fs::is_regular_file(goldenPath))
      << "missing golden image " << goldenPath.string() << " for " << commandLine(c.args) << "\n"
      << regenerate;

  // The command of make_golden.sh, from the repository root, into this test's folder.
  const std::string out = test::freshTestDir() + "/" + c.name + ".exr";
  std::vector<std::string> args = c.args;
  args.insert(args.end(), {"--out", out, "--force"});
  // Pixels are what this test checks. Under AddressSanitizer the children skip the leak check
  // at exit (the CLI tests keep it): LeakSanitizer's tracer crashes there on some cases with
  // llvmpipe's threads (scripts/sanitize.sh). ASAN_OPTIONS is read at a process's start, so
  // this changes the children's only.
  if (const char* asan = std::getenv("ASAN_OPTIONS"); asan != nullptr) {
    const std::string options(asan);
    if (options.find("detect_leaks=0") == std::string::npos)
      setenv("ASAN_OPTIONS", (options + ":detect_leaks=0").c_str(), 1);
  }
  const auto run = test::runSpecula(args, SPECULA_SOURCE_DIR);
  ASSERT_EQ(run.exitCode, 0) << commandLine(args) << "\n" << run.err;

  auto actual = readImage(out);
  ASSERT_TRUE(actual.ok()) << out << ": " << actual.error().message;
  auto expected = readImage(goldenPath.string());
  ASSERT_TRUE(expected.ok()) << goldenPath.string() << ": " << expected.error().message;
  ASSERT_EQ(actual->width(), expected->width()) << c.name << ": size differs from the golden image";
  ASSERT_EQ(actual->height(), expected->height())
      << c.name << ": size differs from the golden image";
  EXPECT_EQ(countNonFinitePixels(*expected), 0)
      << "the golden image " << goldenPath.string() << " holds NaN or Inf pixels";
  const std::int64_t nonFinite = countNonFinitePixels(*actual);
  EXPECT_EQ(nonFinite, 0) << c.name << ": NaN or Inf pixels in the render";

  auto cmp = compareImages(*actual, *expected);
  ASSERT_TRUE(cmp.ok()) << cmp.error().message;
  std::printf("[ golden   ] %-36s %7.2f dB  max %.3g\n", c.name.c_str(), cmp->all.psnr,
              cmp->all.max);
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "PSNR %.2f dB (at least %.0f), RMSE %.3g, max %.3g",
                cmp->all.psnr, kMinPsnr, cmp->all.rmse, cmp->all.max);
  EXPECT_GE(cmp->all.psnr, kMinPsnr)
      << c.name << ": " << commandLine(c.args) << "\n  " << numbers
      << " (displayed values) against " << goldenPath.string() << "\n  " << glLine(run.out);
  if (cmp->all.psnr < kMinPsnr || nonFinite != 0) {
    const std::string base = "images_unchanged_" + c.name;
    std::string written = test::writeTestImage(*actual, base + "_actual") + "\n  " +
                          test::writeTestImage(*expected, base + "_expected");
    if (auto diff = differenceImage(*actual, *expected, kDiffScale); diff.ok())
      written += "\n  " + test::writeTestImage(*diff, base + "_diff");
    ADD_FAILURE() << "images written:\n  " << written << "\n" << regenerate;
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, ImagesUnchanged, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                           return param.param.name;
                         });

// The golden set stays whole: every committed scene has a case with default settings, and every
// image in tests/data/golden belongs to a case.
TEST(GoldenSet, EveryCommittedSceneHasADefaultCase) {
  std::set<std::string> defaults;
  for (const GoldenCase& c : allCases()) {
    if (c.ownOptions == 0 && c.args.size() >= 2 && c.name == fs::path(c.args[1]).stem().string())
      defaults.insert(c.args[1]);
  }
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SPECULA_SOURCE_DIR) / "assets" / "scenes")) {
    if (e.path().extension() != ".gltf") continue;
    ++scenes;
    const std::string scene = "assets/scenes/" + e.path().filename().string();
    EXPECT_TRUE(defaults.count(scene)) << scene << " has no case named " << e.path().stem().string()
                                       << " in tests/data/golden/cases.txt";
  }
  EXPECT_GT(scenes, 0);
}

TEST(GoldenSet, EveryImageBelongsToACase) {
  std::set<std::string> names;
  for (const GoldenCase& c : allCases()) names.insert(c.name);
  for (const auto& e : fs::directory_iterator(kGoldenDir)) {
    if (e.path().extension() != ".exr") continue;
    EXPECT_TRUE(names.count(e.path().stem().string()))
        << e.path().string() << " belongs to no case in cases.txt";
  }
}

}  // namespace
}  // namespace specula
