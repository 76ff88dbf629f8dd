// The renderer and its choice of reflection method (see scene_renderer.h).
#include "core/render/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/gl/pipeline.h"
#include "core/render/render_plan.h"

namespace specula {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

Status checkSettings(const RenderSettings& settings, int depth) {
  if (depth < 0 || depth > kMaxReflectionDepth) {
    return makeError("reflection depth " + std::to_string(depth) + " is invalid: it must be 0.." +
                     std::to_string(kMaxReflectionDepth));
  }
  if (settings.mapSize < 0) {
    return makeError("reflection map size " + std::to_string(settings.mapSize) +
                     " is invalid: use 0 (the screen's) or a positive number of texels");
  }
  if (settings.maxReflections < 0) {
    return makeError("maximum reflections " + std::to_string(settings.maxReflections) +
                     " is invalid: it must be 0 or more");
  }
  if (!(settings.sphereFov >= 1.0f && settings.sphereFov <= 170.0f)) {
    return makeError("sphere map field of view " + std::to_string(settings.sphereFov) +
                     " is invalid: it must be 1..170 degrees");
  }
  if (!(settings.cutoff >= 0.0f && std::isfinite(settings.cutoff))) {
    return makeError("contribution cut-off " + std::to_string(settings.cutoff) +
                     " is invalid: use 0 (off) or a positive number of pixels");
  }
  if (!(settings.lodPixels > 0.0f) || !std::isfinite(settings.lodPixels)) {
    return makeError("LOD pixels " + std::to_string(settings.lodPixels) +
                     " is invalid: it must be a positive number of texels");
  }
  if (settings.envSize < 1) {
    return makeError("cube map size " + std::to_string(settings.envSize) +
                     " is invalid: use a positive number of texels");
  }
  return Ok{};
}

// The timeline's passes of the frame in milliseconds, named after their objects.
std::vector<PassStats> passStatsOf(const Scene& scene, const GpuTimeline& timeline) {
  std::vector<PassStats> passes;
  passes.reserve(timeline.passes().size());
  for (const TimedPass& t : timeline.passes()) {
    PassStats p;
    p.kind = t.kind;
    p.parent = t.parent;
    p.node = t.node;
    p.object = t.object;
    p.face = t.face;
    if (t.parent >= 0) {
      const PassStats& parent = passes[static_cast<std::size_t>(t.parent)];
      p.inEnvFace = parent.inEnvFace || parent.kind == PassKind::EnvFace;
    }
    p.name = t.object >= 0 ? statsObjectName(scene, t.object) : "main view";
    if (t.end >= 0) p.ms = timeline.milliseconds(t.start, t.end);
    passes.push_back(std::move(p));
  }
  return passes;
}

}  // namespace

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const Scene& scene) {
  std::unique_ptr<SceneRenderer> renderer(new SceneRenderer());
  Result<std::unique_ptr<GpuScene>> gpu = GpuScene::create(scene);
  if (!gpu) return gpu.error();
  renderer->mGpu = std::move(gpu).value();
  Result<ForwardPass> forward = ForwardPass::create();
  if (!forward) return forward.error();
  renderer->mForward = std::move(forward).value();
  return renderer;
}

void SceneRenderer::mapSizeFor(int width, int height, int mapSize, int& mapWidth, int& mapHeight) {
  const int larger = std::max(width, height);
  if (mapSize <= 0 || mapSize >= larger) {
    mapWidth = width;
    mapHeight = height;
    return;
  }
  const double scale = static_cast<double>(mapSize) / larger;
  mapWidth = std::max(1, static_cast<int>(std::lround(width * scale)));
  mapHeight = std::max(1, static_cast<int>(std::lround(height * scale)));
}

Status SceneRenderer::draw(const Scene& scene, const View& view, const RenderSettings& settings) {
  const auto frameStart = std::chrono::steady_clock::now();
  const int depth = settings.effectiveDepth(scene.defaultDepth);
  Status status = checkSettings(settings, depth);
  if (!status) return status;
  const bool stencil = settings.method == ReflectionMethod::Stencil;
  RenderTarget& screen = stencil ? mStencilTarget : mTarget;
  status = screen.resize(settings.width, settings.height);
  if (!status) return status;
  status = mGpu->checkMatches(scene);
  if (!status) return status;
  mGpu->updateLights(scene.placedLights());

  // The reflection tree, then the method that renders it.
  TreeSettings treeSettings;
  treeSettings.width = settings.width;
  treeSettings.height = settings.height;
  if (stencil) {  // no maps: every level draws into the screen's own pixels
    treeSettings.mapWidth = settings.width;
    treeSettings.mapHeight = settings.height;
  } else {
    mapSizeFor(settings.width, settings.height, settings.mapSize, treeSettings.mapWidth,
               treeSettings.mapHeight);
  }
  treeSettings.maxDepth = depth;
  treeSettings.culling = settings.culling;
  treeSettings.maxReflections = settings.maxReflections;
  // View-dependent curved maps live in the levels' maps: reflection tracing and traditional
  // (the stencil method has no maps; its curved reflectors keep R = 0).
  treeSettings.viewDependent = settings.curved == CurvedMethod::ViewDependent && !stencil;
  treeSettings.sphereProjection = settings.sphereProjection;
  treeSettings.sphereFov = settings.sphereFov;
  treeSettings.cutoff = settings.cutoff;
  // The traditional method keeps whole textures; the stencil method has no maps.
  treeSettings.areaScaling =
      settings.areaScaling && settings.method == ReflectionMethod::ReflectionTracing;
  treeSettings.scaleHistory = &mScaleHistory;
  treeSettings.gloss = settings.gloss;
  const auto treeStart = std::chrono::steady_clock::now();
  // The plan depends on the scene's state and the settings only: recomputed when either changed
  // (it tests every reflector's vertices against every planar reflector's plane).
  const std::uint64_t planKey = sceneStateHash(scene);
  if (!mPlan || planKey != mPlanKey || settings != mPlanSettings) {
    mPlan = planRender(scene, settings);
    mPlanKey = planKey;
    mPlanSettings = settings;
  }
  const RenderPlan& plan = *mPlan;
  const ReflectionTree tree = buildReflectionTree(scene, view, treeSettings);
  mScaleHistory = treeSettings.areaScaling ? scaleHistoryOf(tree) : ScaleHistory{};
  const double treeMs = millisecondsSince(treeStart);

  if (settings.method != ReflectionMethod::ReflectionTracing) {
    status = mTracer.prepare(0, 0, 0);
  } else {
    // The plan's levels (no more than any chain of reflectors reaches), grown if this frame's
    // tree goes deeper (it never should: the plan is conservative).
    int levels = plan.mapLevels;
    for (const ReflectionNode& n : tree.nodes) {
      if (n.status == NodeStatus::Rendered && !n.children.empty()) {
        for (int c : n.children)
          if (tree.nodes[static_cast<std::size_t>(c)].status == NodeStatus::Rendered)
            levels = std::max(levels, n.level + 1);
      }
    }
    status = mTracer.prepare(levels, treeSettings.mapWidth, treeSettings.mapHeight);
  }
  if (!status) return status;
  if (settings.method != ReflectionMethod::Traditional) mTraditional.release();
  if (stencil && !mStencil) {
    Result<StencilReflections> created = StencilReflections::create();
    if (!created) return created.error();
    mStencil = std::move(created).value();
  }

  // Glossy reflections: only when a traced reflector is glossy (perfect mirrors pay nothing).
  bool glossy = false;
  if (settings.gloss && !stencil) {
    for (const ReflectionNode& n : tree.nodes) {
      glossy |= n.status == NodeStatus::Rendered && n.reflector >= 0 &&
                scene.objects[static_cast<std::size_t>(n.reflector)].roughness > 0.0f;
    }
  }
  if (glossy) {
    if (!mGloss) {
      Result<GlossBlur> created = GlossBlur::create();
      if (!created) return created.error();
      mGloss = std::move(created).value();
    }
    status = mGloss->prepare(treeSettings.mapWidth, treeSettings.mapHeight);
    if (!status) return status;
    mGloss->resetStats();
  } else if (mGloss) {
    mGloss->release();
  }

  mForward.setLod(LodOptions{settings.lod, settings.lodPixels});
  mForward.resetCounts();
  std::vector<std::pair<int, int>> marks(tree.nodes.size(), {-1, -1});
  mTimeline.beginFrame();
  FrameContext ctx{scene, *mGpu, tree, mForward, mTimeline,
                   glm::vec4(scene.background, 1.0f), marks, nullptr};
  if (glossy) {
    ctx.gloss = &*mGloss;
    ctx.glossFilter = settings.glossFilter;
  }
  const int frameMark = mTimeline.mark();
  // Curved reflectors' cube maps, before the main view (paper Fig. 6).
  const bool cubes = settings.curved == CurvedMethod::ViewIndependent && !stencil;
  int cubeStart = -1, cubeEnd = -1;
  if (cubes) {
    cubeStart = mTimeline.mark();
    status = mCubes.update(scene, planKey, *mGpu, mForward, mTimeline,
                           CubeSettings{settings.envSize, depth, settings.culling,
                                        settings.maxReflections, settings.envCorrection,
                                        settings.envMap, settings.envUpdate, settings.envSlice,
                                        settings.gloss});
    if (!status) return status;
    cubeEnd = mTimeline.mark();
    ctx.curved = &mCubes.inputs();
  } else {
    mCubes.release();
  }
  const int mainPass = mTimeline.beginPass(PassKind::MainView, 0);
  switch (settings.method) {
    case ReflectionMethod::ReflectionTracing: mTracer.render(ctx, screen); break;
    case ReflectionMethod::Stencil: mStencil->render(ctx, screen); break;
    case ReflectionMethod::Traditional:
      status = mTraditional.render(ctx, screen);
      if (!status) return status;
      break;
  }
  mTimeline.endPass(mainPass);
  marks[0] = {frameMark, mTimeline.mark()};
  gl::applyPipelineState({});  // leave no scissor or stencil test behind for other passes
  gl::finish();
  mLastTarget = &screen;

  FrameStats stats = statsFromTree(scene, tree, settings.method);
  for (std::size_t i = 0; i < marks.size(); ++i) {
    if (marks[i].first >= 0) stats.nodes[i].gpuMs = mTimeline.milliseconds(marks[i].first, marks[i].second);
  }
  stats.gpuMs = stats.nodes[0].gpuMs;
  stats.passTiming = mTimeline.timing();
  stats.passes = passStatsOf(scene, mTimeline);
  stats.programsCompiled = mForward.counts().programsCompiled;
  stats.compileMs = mForward.counts().compileMs;
  switch (settings.method) {
    case ReflectionMethod::ReflectionTracing: stats.textureBytes = mTracer.bytes(); break;
    case ReflectionMethod::Stencil: stats.textureBytes = 0; break;
    case ReflectionMethod::Traditional: stats.textureBytes = mTraditional.bytes(); break;
  }
  if (cubes) {
    stats.curved = settings.curved;
    stats.curvedReflectors = mCubes.reflectors();
    stats.envMap = settings.envMap;
    stats.envUpdate = settings.envUpdate;
    stats.envSize = settings.envSize;
    stats.envFacesPerMap = mCubes.facesPerMap();
    stats.envMapsCompleted = mCubes.mapsCompleted();
    stats.cubeFacesRendered = mCubes.facesRendered();
    stats.cubeGenerations = mCubes.generations();
    stats.cubeBytes = mCubes.bytes();
    stats.cubeGpuMs = mTimeline.milliseconds(cubeStart, cubeEnd);
    stats.envMipsGenerated = mCubes.mipsGenerated();
    stats.envCorrection = settings.envCorrection;
    stats.proxyBoxReflectors = mCubes.boxReflectors();
  }
  if (glossy) {
    stats.gloss = true;
    stats.glossFilter = settings.glossFilter;
    stats.glossMaps = mGloss->stats().maps;
    stats.glossTexels = mGloss->stats().texels;
    stats.glossBytes = mGloss->bytes();
  }
  stats.lod = settings.lod;
  stats.lodPixels = settings.lodPixels;
  stats.trianglesDrawn = mForward.counts().triangles;
  stats.trianglesFull = mForward.counts().fullTriangles;
  stats.objectsDrawn = mForward.counts().objects;
  stats.lodReducedObjects = mForward.counts().reducedObjects;
  stats.plannedLevels = plan.mapLevels;
  // Reflection tracing holds the plan's levels, not the depth setting's.
  if (settings.method == ReflectionMethod::ReflectionTracing) stats.predictedTextureBytes = plan.mapBytes;
  stats.mapLevels = settings.method == ReflectionMethod::ReflectionTracing ? mTracer.levels() : 0;
  stats.treeMs = treeMs;
  stats.cpuMs = millisecondsSince(frameStart);
  mStats = std::move(stats);
  return Ok{};
}

Image SceneRenderer::readColor() const {
  return mLastTarget != nullptr ? mLastTarget->readColor() : Image();
}

Result<Image> SceneRenderer::render(const Scene& scene, const View& view, const RenderSettings& settings) {
  Status status = draw(scene, view, settings);
  if (!status) return status.error();
  return readColor();
}

}  // namespace specula
