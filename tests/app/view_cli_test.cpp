// `specula view` without a window: no display is a one-line error and exit 1; a script with a
// mistake is refused with its line number (exit 2) before any window opens.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/process.h"

namespace specula {
namespace {

// Runs `specula view ARGS` with no X or Wayland display in its environment.
test::ProcessResult viewWithoutDisplay(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", SPECULA_BINARY, "view"};
  all.insert(all.end(), args.begin(), args.end());
  return test::runProcess("/usr/bin/env", all);
}

std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(ViewCli, NoDisplayIsOneLineAndExitOne) {
  const auto r = viewWithoutDisplay({});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line expected:\n" << r.err;
}

TEST(ViewCli, ScriptMistakesAreRefusedWithTheirLineBeforeAnyWindow) {
  const std::string dir = test::freshTestDir();
  struct Case {
    const char* script;
    const char* expected;
  };
  const Case cases[] = {
      {"# a comment\nset depth 1\n\njump 3\n", "bad.txt:4: unknown command 'jump'"},
      {"set depth 99\n", "bad.txt:1: depth: expected scene or an integer from 0 to 64, got '99'"},
      {"set depth -1\n", "bad.txt:1: depth: expected scene or an integer from 0 to 64, got '-1'"},
      {"set method mirrors\n", "bad.txt:1: method: expected reflection-tracing, stencil or traditional"},
      {"set colour red\n", "bad.txt:1: unknown setting 'colour'"},
      {"set width 100\n", "bad.txt:1: width: the viewer renders at its window's size"},
      {"wait\n", "bad.txt:1: usage: wait FRAMES"},
      {"wait -2\n", "bad.txt:1: usage: wait FRAMES"},
      {"key Hyper\n", "bad.txt:1: unknown key 'Hyper'"},
      {"screenshot-window\n", "bad.txt:1: usage: screenshot-window FILE"},
      {"quit now\n", "bad.txt:1: usage: quit"},
      {"set reference-view sideways\n", "bad.txt:1: reference-view: expected render or side-by-side or difference"},
      // --time's range (core/render/frame/settings_io.h); 1e300 once reached std::stof.
      {"set time 1e300\n", "bad.txt:1: time: 1e+300 is out of range [-100000, 100000]"},
      // The verbs that act as a user does: each argument checked, one line each.
      {"hold W\n", "bad.txt:1: usage: hold KEY FRAMES (1 to 1000000)"},
      {"hold W 0\n", "bad.txt:1: usage: hold KEY FRAMES (1 to 1000000)"},
      {"hold W 2.5\n", "bad.txt:1: usage: hold KEY FRAMES (1 to 1000000)"},
      {"hold Hyper 3\n", "bad.txt:1: unknown key 'Hyper'"},
      {"wheel\n", "bad.txt:1: usage: wheel NOTCHES (-1000 to 1000"},
      {"wheel up\n", "bad.txt:1: usage: wheel NOTCHES"},
      {"wheel 1e9\n", "bad.txt:1: usage: wheel NOTCHES"},
      {"select-node\n", "bad.txt:1: usage: select-node N"},
      {"select-node A\n", "bad.txt:1: usage: select-node N"},
      {"select-node -1\n", "bad.txt:1: usage: select-node N"},
      {"pan 10\n", "bad.txt:1: usage: pan DX DY (logical pixels, -1e6 to 1e6)"},
      {"pan 10 nan\n", "bad.txt:1: usage: pan DX DY"},
      {"orbit 1e300 0\n", "bad.txt:1: usage: orbit DX DY"},  // once reached std::stof
      {"click 10\n", "bad.txt:1: usage: click X Y (logical pixels, -1e6 to 1e6)"},
      {"click 10 20 30\n", "bad.txt:1: usage: click X Y"},
      {"resize 640\n", "bad.txt:1: usage: resize WIDTH HEIGHT (logical pixels, 1 to 16384)"},
      {"resize 0 480\n", "bad.txt:1: usage: resize WIDTH HEIGHT"},
      {"resize 640 99999\n", "bad.txt:1: usage: resize WIDTH HEIGHT"},
      {"resize 640.5 480\n", "bad.txt:1: usage: resize WIDTH HEIGHT"},
  };
  for (const Case& c : cases) {
    const std::string script = writeFile(dir + "/bad.txt", c.script);
    const auto r = viewWithoutDisplay({"--script", script});
    EXPECT_EQ(r.exitCode, 2) << c.script << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.script << "\n" << r.err;
    EXPECT_EQ(r.err.find("no display"), std::string::npos) << "checked before the window: " << r.err;
  }
  const auto missing = viewWithoutDisplay({"--script", dir + "/none.txt"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("none.txt: cannot open: no such file"), std::string::npos) << missing.err;
}

TEST(ViewCli, BadSceneAndSettingsAreExitTwo) {
  const std::string dir = test::freshTestDir();
  auto r = viewWithoutDisplay({dir + "/missing.gltf"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("missing.gltf"), std::string::npos) << r.err;

  const std::string settings = writeFile(dir + "/s.json", R"({"settings": {"maxDepht": 2}})");
  r = viewWithoutDisplay({"--settings", settings});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("unknown key 'maxDepht'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace specula
