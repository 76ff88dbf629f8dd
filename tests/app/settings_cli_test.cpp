// The settings table (core/render/frame/settings_io.h) is the one source of every render setting:
// the CLI options of every command (app/cli_common.h, addRenderSettingOptions), settings files,
// the viewer script's `set` and bench's `--sweep` take the same names and accept and refuse the
// same values; `specula render --help` shows RenderSettings{}'s defaults.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli_common.h"
#include "core/bench/sweep.h"
#include "core/render/frame/settings_io.h"
#include "tests/support/process.h"
#include "tests/support/test_gltf.h"

namespace specula {
namespace {

std::string number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

struct Probe {
  std::string text;
  bool ok = false;  // accepted as text (the CLI, `set`, `--sweep`)
};

// Values at and just past the ends of a field's range, its words, and a word it does not know.
std::vector<Probe> probesOf(const SettingField& field) {
  std::vector<Probe> probes;
  switch (field.kind) {
    case SettingKind::Int: {
      double below = field.min - 1;
      if (field.specialName != nullptr && below == field.specialValue) below -= 1;
      probes = {{number(field.min), true},
                {number(field.max), true},
                {number(field.max + 1), false},
                {number(below), false},
                {"2x", false}};
      if (field.specialName != nullptr) {
        probes.push_back({field.specialName, true});
        probes.push_back({number(field.specialValue), false});  // -1 is never a depth as text
      }
      break;
    }
    case SettingKind::Float:
      probes = {{number(field.min), true},
                {number(field.max), true},
                {number(field.max + 1), false},
                {number(field.min - 1), false},
                {"nan", false}};
      break;
    case SettingKind::Bool:
    case SettingKind::Enum:
      for (std::string_view word : settingWords(field)) probes.push_back({std::string(word), true});
      probes.push_back({"bogus", false});
      break;
  }
  return probes;
}

// The JSON value a settings file would hold for `text`, or "" where a file has no spelling of
// it (booleans are JSON true and false).
std::string fileValue(const SettingField& field, const std::string& text) {
  switch (field.kind) {
    case SettingKind::Int:
    case SettingKind::Float:
      if (field.specialName != nullptr && text == field.specialName) return "\"" + text + "\"";
      return text == "2x" || text == "nan" ? "\"" + text + "\"" : text;
    case SettingKind::Bool: return text == "true" || text == "false" ? text : "";
    case SettingKind::Enum: return "\"" + text + "\"";
  }
  return "";
}

// The render-setting options as `specula render` adds them, parsed from `args`.
struct ParsedCli {
  bool ok = false;
  bool parseError = false;  // refused by the option's validator, before anything runs
  std::string error;
  RenderSettings settings;
};
ParsedCli parseCli(const std::vector<std::string>& args) {
  CLI::App app{"test"};
  CLI::App* render = app.add_subcommand("render");
  app::RenderSettingOptions options;
  app::addRenderSettingOptions(*render, options);
  std::vector<std::string> all = {"specula", "render"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  ParsedCli parsed;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    parsed.parseError = true;
    parsed.error = e.what();
    return parsed;
  }
  const Status applied = options.apply(parsed.settings);
  parsed.ok = static_cast<bool>(applied);
  if (!applied) parsed.error = applied.error().message;
  return parsed;
}

TEST(SettingsCli, EveryFieldAcceptsAndRefusesTheSameValuesEverywhere) {
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;  // --size WxH, `--sweep size=`: SettingsCli.SizeLimit...
    const std::string option = std::string("--") + field.name;
    for (const Probe& probe : probesOf(field)) {
      SCOPED_TRACE(option + " " + probe.text);
      // The viewer script's `set` and the CLI's apply: setSettingFromText.
      RenderSettings byText;
      EXPECT_EQ(static_cast<bool>(setSettingFromText(field, byText, probe.text)), probe.ok);
      // The CLI: a validator from the table, a parse error naming the option.
      const ParsedCli cli = parseCli({option, probe.text});
      EXPECT_EQ(cli.ok, probe.ok) << cli.error;
      if (cli.ok) {
        EXPECT_TRUE(cli.settings == byText);
      } else {
        EXPECT_TRUE(cli.parseError) << cli.error;
        EXPECT_EQ(cli.error.rfind(option + ": ", 0), 0u) << cli.error;
      }
      // --sweep.
      auto sweep = bench::parseSweep(std::string(field.name) + "=" + probe.text);
      EXPECT_EQ(static_cast<bool>(sweep), probe.ok) << (sweep ? "" : sweep.error().message);
      if (sweep) {
        RenderSettings swept;
        ASSERT_TRUE(bench::applyCombination({{field.name, probe.text}}, swept));
        EXPECT_TRUE(swept == byText);
      }
      // Settings files: the same, except that they still read depth's -1 (earlier versions).
      const std::string value = fileValue(field, probe.text);
      if (value.empty()) continue;
      const bool fileOk =
          probe.ok || (field.specialName != nullptr && probe.text == number(field.specialValue));
      auto file = parseSettingsJson(
          "{\"settings\": {\"" + std::string(field.key) + "\": " + value + "}}", "s.json");
      EXPECT_EQ(static_cast<bool>(file), fileOk)
          << value << ": " << (file ? "" : file.error().message);
      if (file && probe.ok) {
        EXPECT_TRUE(file->settings == byText);
      }
    }
  }
}

TEST(SettingsCli, CliShowsTheTablesDefaultsAndNames) {
  // The option of each field, with RenderSettings{}'s value as its default.
  CLI::App app{"test"};
  app::RenderSettingOptions options;
  app::addRenderSettingOptions(app, options);
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;
    const CLI::Option* option = app.get_option_no_throw(std::string("--") + field.name);
    ASSERT_NE(option, nullptr) << field.name;
    EXPECT_EQ(option->get_default_str(), settingText(field, RenderSettings{})) << field.name;
  }
  EXPECT_EQ(app.get_option("--depth")->get_default_str(), "scene");
  EXPECT_EQ(app.get_option("--curved")->get_default_str(), "auto");
  // A command's own starting point shows as its default (soak's small environment maps).
  CLI::App soak{"soak"};
  app::RenderSettingOptions soakOptions;
  RenderSettings small;
  small.envSize = 16;
  app::addRenderSettingOptions(soak, soakOptions, small, {"env-size"});
  EXPECT_EQ(soak.get_option("--env-size")->get_default_str(), "16");
  EXPECT_EQ(soak.get_option_no_throw("--depth"), nullptr);
}

TEST(SettingsCli, ShortcutsAndNegationsApplyAsBefore) {
  // --method view-dependent: reflection tracing with that curved method, over --curved.
  ParsedCli cli = parseCli({"--method", "view-dependent", "--curved", "none"});
  ASSERT_TRUE(cli.ok) << cli.error;
  EXPECT_EQ(cli.settings.method, ReflectionMethod::ReflectionTracing);
  EXPECT_EQ(cli.settings.curved, CurvedMethod::ViewDependent);
  cli = parseCli({"--no-culling", "--depth", "scene", "--curved", "cube"});
  ASSERT_TRUE(cli.ok) << cli.error;
  EXPECT_FALSE(cli.settings.culling);
  EXPECT_EQ(cli.settings.maxDepth, RenderSettings::kSceneDepth);
  EXPECT_EQ(cli.settings.curved, CurvedMethod::ViewIndependent);
  EXPECT_FALSE(parseCli({"--no-culling", "--culling", "on"}).ok);
  // Nothing given: nothing changes.
  cli = parseCli({});
  ASSERT_TRUE(cli.ok);
  EXPECT_TRUE(cli.settings == RenderSettings{});
}

TEST(SettingsCli, SizeLimitIsOneConstant) {
  for (const char* name : {"width", "height", "env-size", "map-size"})
    EXPECT_EQ(findSettingField(name)->max, kMaxImageSize) << name;
  const std::string largest = std::to_string(kMaxImageSize) + "x" + std::to_string(kMaxImageSize);
  const std::string tooWide = std::to_string(kMaxImageSize + 1) + "x1";
  EXPECT_TRUE(app::parseSize(largest));
  EXPECT_FALSE(app::parseSize(tooWide));
  EXPECT_TRUE(bench::parseSizeText(largest));
  EXPECT_FALSE(bench::parseSizeText(tooWide));
  EXPECT_TRUE(parseSettingsJson(
      "{\"settings\": {\"width\": " + std::to_string(kMaxImageSize) + "}}", "s.json"));
  EXPECT_FALSE(parseSettingsJson(
      "{\"settings\": {\"width\": " + std::to_string(kMaxImageSize + 1) + "}}", "s.json"));
  std::string size = tooWide;
  EXPECT_NE(app::sizeValidator()(size), "");
  size = largest;
  EXPECT_EQ(app::sizeValidator()(size), "");
}

// ---- The specula executable ------------------------------------------------------------------

// The option's line of `--help` ("  --depth TEXT:...=scene"), or "".
std::string helpLine(const std::string& help, const std::string& option) {
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find_first_not_of(' ');
    if (at != std::string::npos && line.compare(at, option.size() + 1, option + " ") == 0)
      return line;
  }
  return "";
}

TEST(SettingsCli, RenderHelpShowsTheRealDefaults) {
  const auto r = test::runSpecula({"render", "--help"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;
    const std::string line = helpLine(r.out, std::string("--") + field.name);
    ASSERT_FALSE(line.empty()) << field.name << "\n" << r.out;
    // "...=DEFAULT", then the end of the line or the help.
    const std::string shown = "=" + settingText(field, RenderSettings{});
    const auto at = line.find(shown);
    ASSERT_NE(at, std::string::npos) << line;
    EXPECT_TRUE(at + shown.size() == line.size() || line[at + shown.size()] == ' ') << line;
  }
  const std::string curved = helpLine(r.out, "--curved");
  EXPECT_NE(curved.find("=auto"), std::string::npos) << curved;
  const std::string depth = helpLine(r.out, "--depth");
  EXPECT_NE(depth.find("=scene"), std::string::npos) << depth;
  EXPECT_EQ(depth.find("-1"), std::string::npos) << depth;
}

TEST(SettingsCli, RenderRefusesEveryOutOfRangeValueWithExitTwo) {
  const std::string dir = test::freshTestDir();
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  const std::string path = test::writeTestGltf(dir + "/quad.gltf", scene);
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;
    const std::string option = std::string("--") + field.name;
    const std::string bad = field.kind == SettingKind::Int || field.kind == SettingKind::Float
                                ? number(field.max + 1)
                                : "bogus";
    const auto r = test::runSpecula({"render", path, option, bad, "--out", dir + "/a.png"});
    EXPECT_EQ(r.exitCode, 2) << option << " " << bad << ": " << r.err;
    EXPECT_EQ(r.err.rfind("specula: " + option + ":", 0), 0u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/a.png"));
  }
  const auto minusOne =
      test::runSpecula({"render", path, "--depth", "-1", "--out", dir + "/a.png"});
  EXPECT_EQ(minusOne.exitCode, 2) << minusOne.err;
}

TEST(SettingsCli, InfoScriptAndReferenceTakeTheScenesDepth) {
  const std::string dir = test::freshTestDir();
  test::TestScene scene;
  scene.meshes = {test::quadFacingZ(1.0f, glm::vec4(1.0f))};
  const std::string path = test::writeTestGltf(dir + "/quad.gltf", scene);
  auto r = test::runSpecula({"info", path, "--json", "--depth", "scene"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["plan"]["depth"], RenderSettings::kDefaultDepth);
  r = test::runSpecula({"info", path, "--json", "--depth", "3", "--curved", "none"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["plan"]["depth"], 3);
  r = test::runSpecula({"reference", path, "--depth", "-1"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--depth"), std::string::npos) << r.err;

  // Every value the table accepts is a valid `set` line: the script is checked in full before
  // the window, which cannot open here (exit 1, "no display").
  std::ofstream script(dir + "/all.txt");
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field)) continue;
    for (const Probe& probe : probesOf(field))
      if (probe.ok) script << "set " << field.name << " " << probe.text << "\n";
  }
  script.close();
  r = test::runProcess("/usr/bin/env", {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", SPECULA_BINARY,
                                        "view", "--script", dir + "/all.txt", "--depth", "scene"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("no display"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace specula
