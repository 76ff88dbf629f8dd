// Settings files (core/render/frame/settings_io.h): round trips of every field and of the camera,
// fields missing from a file, and the errors for unknown keys, wrong types and bad ranges.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/render/frame/settings_io.h"
#include "tests/support/process.h"

namespace specula {
namespace {

// A settings value different from the default for every field of the table, so a round trip
// proves each row is both written and read.
RenderSettings changedEverywhere() {
  RenderSettings s;
  for (const SettingField& field : settingFields()) {
    switch (field.kind) {
      case SettingKind::Int: s.*field.intMember = static_cast<int>(field.max) - 1; break;
      case SettingKind::Float: s.*field.floatMember = static_cast<float>(field.max) * 0.37f; break;
      case SettingKind::Bool: s.*field.boolMember = !(s.*field.boolMember); break;
      case SettingKind::Enum:
        field.setIndex(s, (field.getIndex(s) + 1) % static_cast<int>(field.choices.size()));
        break;
    }
  }
  return s;
}

View someView() {
  Camera lens;
  lens.name = "shot camera";
  lens.yfov = 0.7312345f;
  lens.znear = 0.0123456f;
  lens.zfar = 123.456f;
  return lookAt(glm::vec3(1.1f, 2.2f, 3.3f), glm::vec3(-0.3f, 0.4f, 0.1f), lens);
}

TEST(SettingsIo, TableCoversTheKnownFieldsWithUniqueKeysAndNames) {
  for (const char* key : {"width", "height", "method", "maxDepth", "mapSize", "culling", "maxReflections",
                          "curved", "sphereProjection", "sphereFov", "envMap", "envSize", "envCorrection", "envUpdate",
                          "envSlice", "gloss", "glossFilter", "cutoff", "areaScaling", "lod", "lodPixels"})
    EXPECT_NE(findSettingField(key), nullptr) << key;
  EXPECT_EQ(findSettingField("depth"), findSettingField("maxDepth"));
  EXPECT_EQ(findSettingField("map-size"), findSettingField("mapSize"));
  EXPECT_EQ(findSettingField("nonsense"), nullptr);
  const auto fields = settingFields();
  for (std::size_t i = 0; i < fields.size(); ++i)
    for (std::size_t j = i + 1; j < fields.size(); ++j) {
      EXPECT_STRNE(fields[i].key, fields[j].key);
      EXPECT_STRNE(fields[i].name, fields[j].name);
    }
}

TEST(SettingsIo, EveryViewerSliderDragsOverAFewDozenValuesAtMost) {
  // The viewer's sliders are Style::itemWidth (180 px) wide: at most 64 dragged values keeps
  // each at about 2.5 pixels or more; wider ranges are reached by typing.
  for (const SettingField& field : settingFields()) {
    if (isSizeField(field) || (field.kind != SettingKind::Int && field.kind != SettingKind::Float))
      continue;
    SCOPED_TRACE(field.name);
    const double top = field.sliderMax > 0.0 ? field.sliderMax : field.max;
    EXPECT_LE(top, field.max);
    EXPECT_GT(top, field.min);
    if (field.kind != SettingKind::Int) continue;
    const double step = field.sliderStep > 0.0 ? field.sliderStep : 1.0;
    const double bottom = field.specialName != nullptr ? std::min<double>(field.min, field.specialValue) : field.min;
    EXPECT_LE((top - bottom) / step + 1.0, 64.0);
  }
}

TEST(SettingsIo, ViewerPanelsRoundTripAndBadOnesAreOneLineErrors) {
  SettingsFile file;
  file.panelsCollapsed = {{"Settings", false}, {"Graphs", true}};
  auto back = parseSettingsJson(formatSettingsJson(file), "shot.json");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->panelsCollapsed, file.panelsCollapsed);
  EXPECT_EQ(formatSettingsJson(SettingsFile{}).find("panels"), std::string::npos);
  const std::pair<const char*, const char*> bad[] = {
      {R"({"panels": []})", "shot.json: panels: expected an object of panel titles"},
      {R"({"panels": {"Graphs": true}})", "shot.json: panels.Graphs: expected {\"collapsed\""},
      {R"({"panels": {"Graphs": {"collapsed": 1}}})",
       "shot.json: panels.Graphs.collapsed: expected true or false"},
      {R"({"panels": {"Graphs": {"open": true}}})", "shot.json: panels.Graphs: unknown key 'open'"},
      {R"({"panels": {"": {"collapsed": true}}})", "shot.json: panels: expected a panel title"},
  };
  for (const auto& [text, message] : bad) {
    auto parsed = parseSettingsJson(text, "shot.json");
    ASSERT_FALSE(parsed) << text;
    EXPECT_EQ(parsed.error().message.rfind(message, 0), 0u) << parsed.error().message;
    EXPECT_EQ(parsed.error().message.find('\n'), std::string::npos);
  }
}

TEST(SettingsIo, EnumAliasesReadAsTheirValue) {
  // Files written before view-dependent maps existed say "cube" for view-independent.
  RenderSettings s;
  const SettingField& curved = *findSettingField("curved");
  ASSERT_TRUE(setSettingFromText(curved, s, "cube"));
  EXPECT_EQ(s.curved, CurvedMethod::ViewIndependent);
  ASSERT_TRUE(setSettingFromText(curved, s, "view-dependent"));
  EXPECT_EQ(s.curved, CurvedMethod::ViewDependent);
  EXPECT_FALSE(setSettingFromText(curved, s, "sphere"));
  EXPECT_EQ(settingText(curved, s), "view-dependent");
}

TEST(SettingsIo, RoundTripKeepsEverySettingAndTheCameraExactly) {
  SettingsFile file;
  file.settings = changedEverywhere();
  ASSERT_NE(file.settings, RenderSettings{});
  file.scene = "/somewhere/scene.gltf";
  file.time = 1.2345678f;
  file.view = someView();
  const std::string text = formatSettingsJson(file);
  auto back = parseSettingsJson(text, "mem.json");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->settings, file.settings);
  EXPECT_EQ(back->scene, file.scene);
  EXPECT_EQ(back->time, file.time);
  ASSERT_TRUE(back->view);
  EXPECT_EQ(back->view->eye, file.view->eye);
  EXPECT_EQ(back->view->viewMatrix, file.view->viewMatrix);  // bit for bit
  EXPECT_EQ(back->view->camera.yfov, file.view->camera.yfov);
  EXPECT_EQ(back->view->camera.znear, file.view->camera.znear);
  EXPECT_EQ(back->view->camera.zfar, file.view->camera.zfar);
  EXPECT_EQ(back->view->camera.name, "shot camera");
  // Writing what was read gives the same text.
  EXPECT_EQ(formatSettingsJson(*back), text);
}

TEST(SettingsIo, OrthographicCameraRoundTrips) {
  SettingsFile file;
  Camera lens;
  lens.perspective = false;
  lens.ymag = 2.5f;
  lens.zfar = 50.0f;
  file.view = lookAt(glm::vec3(0, 5, 5), glm::vec3(0), lens);
  auto back = parseSettingsJson(formatSettingsJson(file), "mem.json");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_FALSE(back->view->camera.perspective);
  EXPECT_EQ(back->view->camera.ymag, 2.5f);
}

TEST(SettingsIo, EveryFieldIsOptionalAndMissingOnesKeepTheDefaults) {
  RenderSettings defaults;
  defaults.maxDepth = 5;
  defaults.width = 77;
  auto empty = parseSettingsJson("{}", "empty.json", defaults);
  ASSERT_TRUE(empty) << empty.error().message;
  EXPECT_EQ(empty->settings, defaults);
  EXPECT_FALSE(empty->scene);
  EXPECT_FALSE(empty->time);
  EXPECT_FALSE(empty->view);

  auto some = parseSettingsJson(R"({"settings": {"method": "stencil", "culling": false}})", "s.json", defaults);
  ASSERT_TRUE(some) << some.error().message;
  EXPECT_EQ(some->settings.method, ReflectionMethod::Stencil);
  EXPECT_FALSE(some->settings.culling);
  EXPECT_EQ(some->settings.maxDepth, 5);
  EXPECT_EQ(some->settings.width, 77);
}

TEST(SettingsIo, CameraFromEyeAndTargetOrFromTheMatrixAlone) {
  auto a = parseSettingsJson(R"({"camera": {"eye": [0, 1, 5], "target": [0, 1, 0], "yfov": 0.5}})", "a.json");
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->view->eye, glm::vec3(0, 1, 5));
  EXPECT_FLOAT_EQ(a->view->camera.yfov, 0.5f);
  // The view matrix maps the eye to the origin and the target onto -Z.
  const glm::vec4 target = a->view->viewMatrix * glm::vec4(0, 1, 0, 1);
  EXPECT_NEAR(target.x, 0.0f, 1e-5f);
  EXPECT_NEAR(target.z, -5.0f, 1e-5f);

  auto up = parseSettingsJson(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [1, 0, 0]}})", "u.json");
  ASSERT_TRUE(up) << up.error().message;
  const glm::vec4 x = up->view->viewMatrix * glm::vec4(1, 0, 5, 1);  // one unit along +X: view +Y
  EXPECT_NEAR(x.y, 1.0f, 1e-5f);

  SettingsFile file;
  file.view = someView();
  std::string text = formatSettingsJson(file);
  const auto eyeAt = text.find("\"eye\"");
  const auto eyeEnd = text.find(']', eyeAt);
  text.erase(eyeAt, eyeEnd - eyeAt + 2);  // drop "eye": [...],
  auto derived = parseSettingsJson(text, "m.json");
  ASSERT_TRUE(derived) << derived.error().message << "\n" << text;
  EXPECT_NEAR(glm::distance(derived->view->eye, file.view->eye), 0.0f, 1e-5f);
}

struct BadCase {
  const char* json;
  const char* expected;  // a part of the message
};

TEST(SettingsIo, ErrorsNameTheFileTheKeyAndWhatWasExpected) {
  const BadCase cases[] = {
      {R"({"settngs": {}})", "bad.json: unknown key 'settngs'"},
      {R"({"settings": {"maxDepht": 2}})", "bad.json: settings: unknown key 'maxDepht'"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "fov": 1}})", "camera: unknown key 'fov'"},
      {R"({"settings": {"maxDepth": 99}})", "settings.maxDepth: expected \"scene\" or an integer from 0 to 64, got 99"},
      {R"({"settings": {"maxDepth": -2}})", "settings.maxDepth: expected \"scene\" or an integer"},
      {R"({"settings": {"maxDepth": "deep"}})", "settings.maxDepth: expected \"scene\" or an integer"},
      {R"({"settings": {"maxDepth": 1.5}})", "settings.maxDepth: expected \"scene\" or an integer"},
      {R"({"settings": {"width": "wide"}})", "settings.width: expected an integer from 1 to 16384"},
      {R"({"settings": {"culling": 1}})", "settings.culling: expected true or false"},
      {R"({"settings": {"method": "mirrors"}})",
       "settings.method: expected reflection-tracing, stencil or traditional, got \"mirrors\""},
      {R"({"settings": []})", "settings: expected an object"},
      {R"({"time": "noon"})", "time: expected a number"},
      {R"({"scene": 3})", "scene: expected a file path"},
      {R"({"version": 2})", "version: expected 1"},
      {R"({"format": "other"})", "format: expected \"specula-settings\""},
      {R"({"camera": {"yfov": 0.5}})", "camera: place the camera with"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "viewMatrix": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}})",
       "not both"},
      {R"({"camera": {"viewMatrix": [0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0]}})", "camera.viewMatrix: the matrix is singular"},
      {R"({"camera": {"viewMatrix": [1,2,3]}})", "camera.viewMatrix: expected an array of 16 numbers"},
      {R"({"camera": {"eye": [0,0], "target": [0,0,0]}})", "camera.eye: expected an array of 3 numbers"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,1]}})", "camera.target: the target equals the eye"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "znear": -1}})",
       "bad.json: camera.znear: -1 is out of range [1e-18, 1e+18]"},
      // The ranges beside the settings (settings_io.h), those of the CLI's --time and --look-at.
      {R"({"time": 1e300})", "bad.json: time: 1e+300 is out of range [-100000, 100000]"},
      {R"({"camera": {"eye": [1e300,0,1], "target": [0,0,0]}})",
       "bad.json: camera.eye[0]: 1e+300 is out of range [-1e+18, 1e+18]"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,-1e19,0]}})", "bad.json: camera.target[1]: -1e+19 is out of range"},
      {R"({"camera": {"viewMatrix": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,1e30,1]}})",
       "bad.json: camera.viewMatrix[14]: 1e+30 is out of range"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "znear": 10, "zfar": 1}})",
       "bad.json: camera.zfar: 1 must be greater than znear 10 (or 0 = infinite)"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "zfar": 1e300}})", "bad.json: camera.zfar: 1e+300 is out of range"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "yfov": 1e-46}})",
       "bad.json: camera.yfov: 1e-46 is out of range [1e-06, 3.1]"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "yfov": 3.14}})", "bad.json: camera.yfov: 3.14 is out of range"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "perspective": false, "ymag": 0}})",
       "bad.json: camera.ymag: 0 is out of range"},
      // get<int>() wraps 2^32 + 1 to 1.
      {R"({"version": 4294967297})", "bad.json: version: expected 1 (this version of specula), got 4294967297"},
      {R"({"version": 1.0})", "bad.json: version: expected 1"},
      {R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "up": [0,0,1]}})", "camera.up: must not be zero or parallel"},
      {R"([1, 2])", "expected a JSON object at the top level"},
      {R"({"settings": {)", "bad.json: invalid JSON: parse error"},
  };
  for (const BadCase& c : cases) {
    auto r = parseSettingsJson(c.json, "bad.json");
    ASSERT_FALSE(r) << c.json;
    EXPECT_NE(r.error().message.find(c.expected), std::string::npos)
        << c.json << "\n  message: " << r.error().message << "\n  expected: " << c.expected;
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
  }
}

TEST(SettingsIo, RangesBesideTheSettingsTakeTheirEndsAndTheirZeros) {
  for (const char* text :
       {R"({"time": 100000, "camera": {"eye": [1e18,0,1], "target": [0,0,0], "yfov": 3.1, "zfar": 0}})",
        R"({"time": -100000, "camera": {"eye": [0,0,1], "target": [0,0,0], "yfov": 1e-6, "znear": 1, "zfar": 2}})",
        R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "perspective": false, "ymag": 2, "znear": 0, "zfar": 5}})"}) {
    auto r = parseSettingsJson(text, "ok.json");
    EXPECT_TRUE(r) << text << ": " << r.error().message;
  }
  EXPECT_TRUE(checkRange(kTimeRange, 0.0, "--time"));
  const Status nan = checkRange(kTimeRange, std::nan(""), "--time");
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().message, "--time: nan is out of range [-100000, 100000]");
  // A perspective camera's znear is never 0 (its projection divides by it).
  EXPECT_FALSE(parseSettingsJson(R"({"camera": {"eye": [0,0,1], "target": [0,0,0], "znear": 0}})", "z.json"));
}

TEST(SettingsIo, TextValuesForTheViewerScript) {
  RenderSettings s;
  const SettingField& depth = *findSettingField("depth");
  ASSERT_TRUE(setSettingFromText(depth, s, "3"));
  EXPECT_EQ(s.maxDepth, 3);
  EXPECT_EQ(settingText(depth, s), "3");
  auto bad = setSettingFromText(depth, s, "65");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "depth: expected scene or an integer from 0 to 64, got '65'");
  EXPECT_FALSE(setSettingFromText(depth, s, "2x"));
  EXPECT_EQ(s.maxDepth, 3);

  const SettingField& culling = *findSettingField("culling");
  ASSERT_TRUE(setSettingFromText(culling, s, "off"));
  EXPECT_FALSE(s.culling);
  EXPECT_EQ(settingText(culling, s), "false");
  ASSERT_TRUE(setSettingFromText(culling, s, "true"));
  EXPECT_TRUE(s.culling);
  EXPECT_FALSE(setSettingFromText(culling, s, "maybe"));

  const SettingField& method = *findSettingField("method");
  ASSERT_TRUE(setSettingFromText(method, s, "traditional"));
  EXPECT_EQ(s.method, ReflectionMethod::Traditional);
  EXPECT_EQ(settingText(method, s), "traditional");
  auto badMethod = setSettingFromText(method, s, "magic");
  ASSERT_FALSE(badMethod);
  EXPECT_NE(badMethod.error().message.find("reflection-tracing, stencil or traditional"), std::string::npos);
}

TEST(SettingsIo, DefaultsAreTheCommandsDefaults) {
  // One place for the defaults: what `specula render`, the viewer and bench start from.
  const RenderSettings defaults;
  EXPECT_EQ(defaults.curved, CurvedMethod::Auto);
  EXPECT_EQ(defaults.maxDepth, RenderSettings::kSceneDepth);
  EXPECT_EQ(settingText(*findSettingField("curved"), defaults), "auto");
  EXPECT_EQ(settingText(*findSettingField("depth"), defaults), "scene");
}

TEST(SettingsIo, TheScenesDepthIsSpelledSceneNeverMinusOne) {
  const SettingField& depth = *findSettingField("depth");
  RenderSettings s;
  s.maxDepth = 3;
  ASSERT_TRUE(setSettingFromText(depth, s, "scene"));
  EXPECT_EQ(s.maxDepth, RenderSettings::kSceneDepth);
  EXPECT_EQ(settingText(depth, s), "scene");
  // As text (the CLI, scripts, sweeps) -1 is not a depth.
  auto minusOne = setSettingFromText(depth, s, "-1");
  ASSERT_FALSE(minusOne);
  EXPECT_EQ(minusOne.error().message, "depth: expected scene or an integer from 0 to 64, got '-1'");
  EXPECT_EQ(settingWords(depth), std::vector<std::string_view>{"scene"});

  // Files write the name and read it back; files of earlier versions said -1, still read.
  SettingsFile file;
  const std::string text = formatSettingsJson(file);
  EXPECT_NE(text.find("\"maxDepth\": \"scene\""), std::string::npos) << text;
  EXPECT_EQ(text.find("-1"), std::string::npos) << text;
  file.settings.maxDepth = 5;
  auto read = parseSettingsJson(text, "new.json", file.settings);
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(read->settings.maxDepth, RenderSettings::kSceneDepth);
  auto old = parseSettingsJson(R"({"settings": {"maxDepth": -1}})", "old.json", file.settings);
  ASSERT_TRUE(old) << old.error().message;
  EXPECT_EQ(old->settings.maxDepth, RenderSettings::kSceneDepth);
  EXPECT_NE(formatSettingsJson(*old).find("\"maxDepth\": \"scene\""), std::string::npos);
}

TEST(SettingsIo, FilesResolveRelativeScenesAndNeverOverwriteUnlessAsked) {
  const std::string dir = test::freshTestDir();
  const std::string path = dir + "/shot.json";
  SettingsFile file;
  file.scene = "scenes/room.gltf";
  file.settings.maxDepth = 4;
  ASSERT_TRUE(writeSettingsFile(path, file));
  auto again = writeSettingsFile(path, file);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("file exists"), std::string::npos);
  EXPECT_TRUE(writeSettingsFile(path, file, true));

  auto back = readSettingsFile(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back->scene, (std::filesystem::path(dir) / "scenes/room.gltf").string());
  EXPECT_EQ(back->settings.maxDepth, 4);

  auto missing = readSettingsFile(dir + "/missing.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("missing.json: cannot open"), std::string::npos);
}

}  // namespace
}  // namespace specula
