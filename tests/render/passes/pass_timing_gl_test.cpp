// Pass times (core/render/passes/pass_timing.h, gpu_timeline.h): every rendered node,
// environment-map face, mip chain and gloss filter of a frame has a timed pass, in fenced timing
// and with GPU timestamps, for the three methods; the statistics say which timing they hold; the
// first frame reports the shader programs it compiled and an identical second frame none. Structure
// and counts only, never time values (they are the benchmarks' business).
//
// Sections: helpers · every pass timed · timing kinds · shader compilation.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/render/scene_renderer.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/scene_builder.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

class PassTimingGlTest : public test::GlTest {};

// Paper (a) with every reflector glossy: planar maps are filtered and the curved reflector's
// cube map gets a mipmap chain, so every kind of pass occurs in its first frame.
Scene glossyPaperA() {
  Scene scene = test::committedScene("paper_a");
  for (Object& o : scene.objects)
    if (o.reflector != ReflectorClass::None) o.roughness = 0.2f;
  return scene;
}

RenderSettings smallSettings(ReflectionMethod method) {
  RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.maxDepth = 2;
  s.method = method;
  s.curved = CurvedMethod::ViewIndependent;  // the stencil method ignores it
  s.envSize = 16;
  s.gloss = true;
  return s;
}

int countPasses(const FrameStats& stats, PassKind kind, bool inEnvFace) {
  int n = 0;
  for (const PassStats& p : stats.passes) n += p.kind == kind && p.inEnvFace == inEnvFace;
  return n;
}

// Every pass closed with a time >= 0, nested in an earlier one; every rendered reflection node
// of the main tree has exactly one Reflection pass, with its reflector; the counts of faces,
// mip chains and gloss filters match the statistics'.
void expectEveryPassTimed(const FrameStats& stats) {
  for (std::size_t i = 0; i < stats.passes.size(); ++i) {
    const PassStats& p = stats.passes[i];
    SCOPED_TRACE(std::string(toString(p.kind)) + " pass " + std::to_string(i));
    EXPECT_GE(p.ms, 0.0);
    EXPECT_LT(p.parent, static_cast<int>(i));
    if (p.kind == PassKind::EnvFace) {
      EXPECT_EQ(p.parent, -1);
      EXPECT_GE(p.face, 0);
      EXPECT_LT(p.face, stats.envFacesPerMap);
    }
  }
  EXPECT_EQ(countPasses(stats, PassKind::MainView, false), 1);
  EXPECT_EQ(countPasses(stats, PassKind::Reflection, false), stats.reflections);
  EXPECT_EQ(countPasses(stats, PassKind::EnvFace, false), stats.cubeFacesRendered);
  EXPECT_EQ(countPasses(stats, PassKind::EnvMips, false), stats.envMipsGenerated);
  EXPECT_EQ(countPasses(stats, PassKind::Gloss, false) + countPasses(stats, PassKind::Gloss, true),
            stats.glossMaps);
  for (std::size_t n = 0; n < stats.nodes.size(); ++n) {
    const NodeStats& node = stats.nodes[n];
    EXPECT_GE(node.gpuMs, 0.0);
    if (n == 0 || node.status != NodeStatus::Rendered) continue;
    int found = 0;
    for (const PassStats& p : stats.passes) {
      if (p.kind == PassKind::Reflection && !p.inEnvFace && p.node == static_cast<int>(n)) {
        ++found;
        EXPECT_EQ(p.object, node.reflector);
        EXPECT_EQ(p.name, node.name);
      }
    }
    EXPECT_EQ(found, 1) << "node " << n << " " << node.name;
  }
}

// ---------------------------------------------------------------------------------------------
// Every pass timed

TEST_F(PassTimingGlTest, FencedTimingGivesEveryRenderedNodeFaceMipChainAndGlossFilterATime) {
  const Scene scene = glossyPaperA();
  const View view = scene.cameraView(0);
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  (*renderer)->setPassTiming(PassTiming::Fenced);
  ASSERT_TRUE((*renderer)->draw(scene, view, smallSettings(ReflectionMethod::ReflectionTracing)));
  const FrameStats& stats = (*renderer)->lastStats();
  EXPECT_EQ(stats.passTiming, PassTiming::Fenced);
  // The first frame renders a whole generation: six faces, one completed (prefiltered) map.
  ASSERT_EQ(stats.cubeFacesRendered, 6) << stats.curvedReflectors << " curved reflectors";
  ASSERT_EQ(stats.envMipsGenerated, 1);
  ASSERT_GT(stats.reflections, 0);
  ASSERT_GT(stats.glossMaps, 0);
  expectEveryPassTimed(stats);
  std::vector<int> faces(6, 0);
  for (const PassStats& p : stats.passes)
    if (p.kind == PassKind::EnvFace) ++faces[static_cast<std::size_t>(p.face)];
  EXPECT_EQ(faces, std::vector<int>(6, 1));
  // The faces trace the planar mirrors they see: reflections nested in them.
  EXPECT_GT(countPasses(stats, PassKind::Reflection, true), 0);

  const nlohmann::json json = nlohmann::json::parse(formatStatsJson(stats));
  EXPECT_EQ(json["passTiming"], "fenced");
  ASSERT_EQ(json["passes"].size(), stats.passes.size());
  for (const nlohmann::json& p : json["passes"]) EXPECT_GE(p["ms"].get<double>(), 0.0);
  EXPECT_NE(formatStatsText(stats).find("passes      fenced CPU wall-clock"), std::string::npos)
      << formatStatsText(stats);
  EXPECT_EQ(newGlErrors(), 0u);
}

TEST_F(PassTimingGlTest, StencilAndTraditionalTimeEveryRenderedNode) {
  const Scene scene = glossyPaperA();
  const View view = scene.cameraView(0);
  for (ReflectionMethod method : {ReflectionMethod::Stencil, ReflectionMethod::Traditional}) {
    SCOPED_TRACE(toString(method));
    auto renderer = SceneRenderer::create(scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    (*renderer)->setPassTiming(PassTiming::Fenced);
    ASSERT_TRUE((*renderer)->draw(scene, view, smallSettings(method)));
    const FrameStats& stats = (*renderer)->lastStats();
    ASSERT_GT(stats.reflections, 0);
    expectEveryPassTimed(stats);
  }
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Timing kinds

TEST_F(PassTimingGlTest, GpuTimestampsByDefaultWithTheSamePasses) {
  const Scene scene = glossyPaperA();
  const View view = scene.cameraView(0);
  const RenderSettings settings = smallSettings(ReflectionMethod::ReflectionTracing);
  auto timestamps = SceneRenderer::create(scene);
  auto fenced = SceneRenderer::create(scene);
  ASSERT_TRUE(timestamps.ok() && fenced.ok());
  (*fenced)->setPassTiming(PassTiming::Fenced);
  ASSERT_TRUE((*timestamps)->draw(scene, view, settings));
  ASSERT_TRUE((*fenced)->draw(scene, view, settings));
  const FrameStats& a = (*timestamps)->lastStats();
  const FrameStats& b = (*fenced)->lastStats();
  EXPECT_EQ(a.passTiming, PassTiming::GpuTimestamps);
  expectEveryPassTimed(a);
  ASSERT_EQ(a.passes.size(), b.passes.size());
  for (std::size_t i = 0; i < a.passes.size(); ++i) {
    EXPECT_EQ(a.passes[i].kind, b.passes[i].kind) << i;
    EXPECT_EQ(a.passes[i].parent, b.passes[i].parent) << i;
    EXPECT_EQ(a.passes[i].node, b.passes[i].node) << i;
  }
  EXPECT_EQ(nlohmann::json::parse(formatStatsJson(a))["passTiming"], "gpu-timestamps");
  // Switching takes effect at the next frame.
  (*timestamps)->setPassTiming(PassTiming::Fenced);
  ASSERT_TRUE((*timestamps)->draw(scene, view, settings));
  EXPECT_EQ((*timestamps)->lastStats().passTiming, PassTiming::Fenced);
  EXPECT_EQ(newGlErrors(), 0u);
}

// ---------------------------------------------------------------------------------------------
// Shader compilation

TEST_F(PassTimingGlTest, FirstFrameCompilesProgramsAndAnIdenticalSecondFrameNone) {
  const Scene scene = glossyPaperA();
  const View view = scene.cameraView(0);
  // Every frame the same: the environment map regenerated each time, so the second frame draws
  // exactly the variants of the first.
  RenderSettings settings = smallSettings(ReflectionMethod::ReflectionTracing);
  settings.envUpdate = EnvUpdate::EveryFrame;
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  ASSERT_TRUE((*renderer)->draw(scene, view, settings));
  const FrameStats first = (*renderer)->lastStats();
  EXPECT_GT(first.programsCompiled, 0);
  EXPECT_GE(first.compileMs, 0.0);
  ASSERT_TRUE((*renderer)->draw(scene, view, settings));
  const FrameStats& second = (*renderer)->lastStats();
  EXPECT_EQ(second.programsCompiled, 0);
  EXPECT_EQ(second.compileMs, 0.0);
  EXPECT_EQ(second.passes.size(), first.passes.size());
  const nlohmann::json json = nlohmann::json::parse(formatStatsJson(first));
  EXPECT_EQ(json["programsCompiled"], first.programsCompiled);
  EXPECT_TRUE(json.contains("compileMs"));
  EXPECT_EQ(newGlErrors(), 0u);
}

}  // namespace
}  // namespace specula
