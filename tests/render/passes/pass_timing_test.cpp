// Pass timing without GL (core/render/passes/pass_timing.h, frame_stats.h): names, the software
// renderer test, and the passes and compile counts in the statistics' text and JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/render/frame/frame_stats.h"
#include "core/render/passes/pass_timing.h"

namespace specula {
namespace {

TEST(PassTiming, NamesRoundTrip) {
  for (PassTiming t : {PassTiming::GpuTimestamps, PassTiming::Fenced})
    EXPECT_EQ(parsePassTiming(toString(t)), t);
  EXPECT_EQ(parsePassTiming("queries"), std::nullopt);
  EXPECT_STREQ(toString(PassKind::EnvFace), "env-face");
  EXPECT_STREQ(toString(PassKind::Gloss), "gloss");
}

TEST(PassTiming, SoftwareRenderersAreLlvmpipeAndSoftpipe) {
  EXPECT_TRUE(isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(isSoftwareRenderer("softpipe"));
  EXPECT_FALSE(isSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(isSoftwareRenderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7)"));
}

// A frame with a main view, one reflection with a gloss filter, and a cube face holding a
// reflection of its own.
FrameStats sampleStats(PassTiming timing) {
  FrameStats s;
  s.passTiming = timing;
  s.curved = CurvedMethod::ViewIndependent;
  s.envMap = EnvMap::Cube;
  s.nodes.resize(2);
  s.nodes[0].name = "main view";
  s.nodes[1].name = "floor";
  s.nodes[1].level = 1;
  s.nodes[1].parent = 0;
  s.nodes[1].reflector = 3;
  s.reflections = 1;
  s.programsCompiled = 4;
  s.compileMs = 12.5;
  const auto pass = [&](PassKind kind, int parent, int node, int object, int face, bool inFace,
                        const std::string& name) {
    PassStats p;
    p.kind = kind;
    p.parent = parent;
    p.node = node;
    p.object = object;
    p.face = face;
    p.inEnvFace = inFace;
    p.name = name;
    p.ms = 1.0;
    s.passes.push_back(p);
  };
  pass(PassKind::EnvFace, -1, -1, 7, 2, false, "ball");
  pass(PassKind::Reflection, 0, 1, 3, -1, true, "floor");
  pass(PassKind::EnvMips, -1, -1, 7, -1, false, "ball");
  pass(PassKind::MainView, -1, 0, -1, -1, false, "main view");
  pass(PassKind::Reflection, 3, 1, 3, -1, false, "floor");
  pass(PassKind::Gloss, 4, 1, 3, -1, false, "floor");
  return s;
}

TEST(PassTiming, TextSaysWhichTimingAndListsFacesMipsAndGloss) {
  const std::string fenced = formatStatsText(sampleStats(PassTiming::Fenced));
  EXPECT_NE(fenced.find("passes      fenced CPU wall-clock"), std::string::npos) << fenced;
  EXPECT_NE(fenced.find("main view 1.000 ms: own 0.000, 1 L1 reflections"), std::string::npos)
      << fenced;
  EXPECT_NE(fenced.find("env map ball (object 7): +Y 1.000 ms; mips 1.000 ms"), std::string::npos)
      << fenced;
  EXPECT_NE(fenced.find("gloss filters (1): L1 floor 1.000 ms"), std::string::npos) << fenced;
  EXPECT_NE(fenced.find("time        fenced "), std::string::npos) << fenced;
  EXPECT_NE(fenced.find("shaders     4 programs compiled"), std::string::npos) << fenced;
  const std::string gpu = formatStatsText(sampleStats(PassTiming::GpuTimestamps));
  EXPECT_NE(gpu.find("passes      GPU timestamps\n"), std::string::npos) << gpu;
  EXPECT_NE(gpu.find("time        gpu "), std::string::npos) << gpu;
}

TEST(PassTiming, JsonHasTheTimingKindCompileCountsAndEveryPass) {
  const nlohmann::json j = nlohmann::json::parse(formatStatsJson(sampleStats(PassTiming::Fenced)));
  EXPECT_EQ(j["passTiming"], "fenced");
  EXPECT_EQ(j["programsCompiled"], 4);
  EXPECT_DOUBLE_EQ(j["compileMs"].get<double>(), 12.5);
  ASSERT_EQ(j["passes"].size(), 6u);
  EXPECT_EQ(j["passes"][0]["kind"], "env-face");
  EXPECT_EQ(j["passes"][0]["face"], 2);
  EXPECT_EQ(j["passes"][1]["inEnvFace"], true);
  EXPECT_EQ(j["passes"][5]["kind"], "gloss");
  EXPECT_EQ(j["passes"][5]["parent"], 4);
  EXPECT_EQ(nlohmann::json::parse(formatStatsJson(sampleStats(PassTiming::GpuTimestamps)))
                ["passTiming"],
            "gpu-timestamps");
}

}  // namespace
}  // namespace specula
