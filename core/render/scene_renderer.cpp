// The renderer and its choice of reflection method (see scene_renderer.h).
#include "core/render/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/gl/pipeline.h"
#include "core/render/frame/render_plan.h"
#include "core/render/frame/settings_io.h"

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

namespace {

// The reflection tree's settings for a frame of `settings` at `depth`.
TreeSettings treeSettingsFor(const RenderSettings& settings, int depth) {
  TreeSettings t;
  t.width = settings.width;
  t.height = settings.height;
  const bool stencil = settings.method == ReflectionMethod::Stencil;
  if (stencil) {  // no maps: every level draws into the screen's own pixels
    t.mapWidth = settings.width;
    t.mapHeight = settings.height;
  } else {
    SceneRenderer::mapSizeFor(settings.width, settings.height, settings.mapSize, t.mapWidth,
                              t.mapHeight);
  }
  t.maxDepth = depth;
  t.culling = settings.culling;
  t.maxReflections = settings.maxReflections;
  // View-dependent curved maps live in the levels' maps: reflection tracing and traditional
  // (the stencil method has no maps; its curved reflectors keep R = 0).
  t.viewDependent = settings.curved == CurvedMethod::ViewDependent && !stencil;
  t.sphereProjection = settings.sphereProjection;
  t.sphereFov = settings.sphereFov;
  t.cutoff = settings.cutoff;
  // The traditional method keeps whole textures; the stencil method has no maps.
  t.areaScaling = settings.areaScaling && settings.method == ReflectionMethod::ReflectionTracing;
  t.gloss = settings.gloss;
  return t;
}

// Whether a reflector the frame traces is glossy (perfect mirrors pay nothing for the filter).
bool tracesGlossy(const Scene& scene, const ReflectionTree& tree, const RenderSettings& settings) {
  if (!settings.gloss || settings.method == ReflectionMethod::Stencil) return false;
  return std::any_of(tree.nodes.begin(), tree.nodes.end(), [&](const ReflectionNode& n) {
    return n.status == NodeStatus::Rendered && n.reflector >= 0 &&
           scene.objects[static_cast<std::size_t>(n.reflector)].roughness > 0.0f;
  });
}

}  // namespace

const RenderPlan& SceneRenderer::planFor(const Scene& scene, std::uint64_t sceneHash,
                                         const RenderSettings& settings) {
  // The plan depends on the scene's state and the settings only: recomputed when either changed
  // (it tests every reflector's vertices against every planar reflector's plane).
  if (!mPlan || sceneHash != mPlanKey || settings != mPlanSettings) {
    mPlan = planRender(scene, settings, tracingSupported());
    mPlanKey = sceneHash;
    mPlanSettings = settings;
  }
  return *mPlan;
}

Status SceneRenderer::prepareMethod(const ReflectionTree& tree, const RenderSettings& settings) {
  // One map per level this frame's tree renders into: the render plan only bounds them (two
  // facing mirrors "reach" any depth, but the budget, the cut-off or culling may stop the tree
  // after a few levels), and what a level costs is a whole map.
  const int levels =
      settings.method == ReflectionMethod::ReflectionTracing ? tree.deepestLevel() : 0;
  Status status = mTracer.prepare(levels, tree.settings.mapWidth, tree.settings.mapHeight);
  if (!status) return status;
  if (settings.method != ReflectionMethod::Traditional) mTraditional.release();
  if (settings.method == ReflectionMethod::Stencil && !mStencil) {
    Result<StencilReflections> created = StencilReflections::create();
    if (!created) return created.error();
    mStencil = std::move(created).value();
  }
  return Ok{};
}

Status SceneRenderer::prepareGloss(bool glossy, int mapWidth, int mapHeight) {
  if (!glossy) {
    if (mGloss) mGloss->release();
    return Ok{};
  }
  if (!mGloss) {
    Result<GlossBlur> created = GlossBlur::create();
    if (!created) return created.error();
    mGloss = std::move(created).value();
  }
  Status status = mGloss->prepare(mapWidth, mapHeight);
  if (!status) return status;
  mGloss->resetStats();
  return Ok{};
}

Status SceneRenderer::updateCurved(const Scene& scene, std::uint64_t sceneHash,
                                   const RenderPlan& plan, const RenderSettings& settings,
                                   FrameContext& ctx, int& cubeStart, int& cubeEnd) {
  const bool stencil = settings.method == ReflectionMethod::Stencil;
  const bool cubes = settings.curved == CurvedMethod::ViewIndependent && !stencil;
  if (!cubes) mCubes.release();
  // The traced method needs its buffers only where a curved reflector can reflect (the plan).
  if (!plan.traced) mTraced.release();
  if (plan.traced) {
    cubeStart = mTimeline.mark();
    Status status =
        mTraced.update(scene, sceneHash, settings.gloss ? settings.traceSamples : 0);
    if (!status) return status;
    mTraced.clearCounters();
    cubeEnd = mTimeline.mark();
    ctx.curved = &mTraced.inputs();
    return Ok{};
  }
  if (!cubes) return Ok{};
  cubeStart = mTimeline.mark();
  const CubeSettings cubeSettings{.envSize = settings.envSize,
                                  .maxDepth = plan.depth,
                                  .culling = settings.culling,
                                  .maxReflections = settings.maxReflections,
                                  .correction = settings.envCorrection,
                                  .lookups = &plan.lookups,
                                  .map = settings.envMap,
                                  .update = settings.envUpdate,
                                  .slice = settings.envSlice,
                                  .gloss = settings.gloss,
                                  .settingsHash = envMapSettingsHash(settings)};
  Status status = mCubes.update(scene, sceneHash, *mGpu, mForward, mTimeline, cubeSettings);
  if (!status) return status;
  cubeEnd = mTimeline.mark();
  ctx.curved = &mCubes.inputs();
  return Ok{};
}

Status SceneRenderer::draw(const Scene& scene, const View& view, const RenderSettings& requested) {
  const auto frameStart = std::chrono::steady_clock::now();
  const int depth = requested.effectiveDepth(scene.defaultDepth);
  Status status = checkSettings(requested, depth);
  if (!status) return status;
  const std::uint64_t sceneHash = sceneStateHash(scene);
  const RenderPlan& plan = planFor(scene, sceneHash, requested);
  RenderSettings settings = requested;  // with the plan's curved method in place of auto
  settings.curved = plan.curved.method;
  const bool stencil = settings.method == ReflectionMethod::Stencil;
  RenderTarget& screen = stencil ? mStencilTarget : mTarget;
  status = screen.resize(settings.width, settings.height);
  if (!status) return status;
  status = mGpu->checkMatches(scene);
  if (!status) return status;
  if (settings.lod) mGpu->buildLod(scene);  // the first frame that asks for it pays for it
  mGpu->updateLights(scene.placedLights());

  // The reflection tree, then the method that renders it.
  TreeSettings treeSettings = treeSettingsFor(settings, depth);
  treeSettings.scaleHistory = &mScaleHistory;
  treeSettings.measureVisibility = mInspected;
  const auto treeStart = std::chrono::steady_clock::now();
  const ReflectionTree tree = buildReflectionTree(scene, view, treeSettings);
  mScaleHistory = treeSettings.areaScaling ? scaleHistoryOf(tree) : ScaleHistory{};
  const double treeMs = millisecondsSince(treeStart);
  if (status = prepareMethod(tree, settings); !status) return status;
  mSelectedNode = -1;
  for (std::size_t i = 1; i < tree.nodes.size() && !mSelectedPath.empty(); ++i) {
    if (tree.nodes[i].status == NodeStatus::Rendered &&
        tree.pathOf(static_cast<int>(i)) == mSelectedPath) {
      mSelectedNode = static_cast<int>(i);
      break;
    }
  }
  // Only reflection tracing reuses a level's map; the traditional method keeps every texture.
  mTracer.keepNode(settings.method == ReflectionMethod::ReflectionTracing ? mSelectedNode : -1);
  mTracer.setInspected(mInspected);
  const bool glossy = tracesGlossy(scene, tree, settings);
  if (status = prepareGloss(glossy, treeSettings.mapWidth, treeSettings.mapHeight); !status)
    return status;

  mForward.setLod(LodOptions{settings.lod, settings.lodPixels});
  const Camera& camera = view.camera;
  const float rows = static_cast<float>(settings.height);
  mForward.setTraceCone(camera.perspective ? std::atan(2.0f * std::tan(0.5f * camera.yfov) / rows) : 0.0f,
                        camera.perspective ? 0.0f : 2.0f * camera.ymag / rows);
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
  // Curved reflectors' environment maps, before the main view (paper Fig. 6).
  int cubeStart = -1, cubeEnd = -1;
  status = updateCurved(scene, sceneHash, plan, settings, ctx, cubeStart, cubeEnd);
  if (!status) return status;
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
  stats.treeMs = treeMs;
  stats.treeBytes = tree.bytes();
  fillStats(scene, plan, settings, ctx.curved != nullptr, glossy, cubeStart, cubeEnd, stats);
  stats.cpuMs = millisecondsSince(frameStart);
  mStats = std::move(stats);
  return Ok{};
}

void SceneRenderer::fillTraceStats(const RenderPlan& plan, FrameStats& stats) const {
  stats.curved = CurvedMethod::Traced;
  stats.curvedReflectors = plan.curvedReflectors;
  const std::array<std::uint64_t, kTraceCountedLevels> rays = mTraced.readCounters();
  std::size_t levels = rays.size();
  while (levels > 0 && rays[levels - 1] == 0) --levels;
  stats.tracedRaysPerLevel.assign(rays.begin(), rays.begin() + static_cast<std::ptrdiff_t>(levels));
  stats.tracedRays = 0;
  for (std::uint64_t r : rays) stats.tracedRays += r;
  const TraceCounts& counts = mTraced.counts();
  stats.traceInstances = counts.instances;
  stats.traceTriangles = counts.triangles;
  stats.traceTopNodes = counts.topNodes;
  stats.traceMeshNodes = counts.meshNodes;
  stats.traceBytes = counts.bytes;
  stats.traceMs = 0.0;
  for (const PassStats& p : stats.passes)
    if (p.kind == PassKind::Trace) stats.traceMs += p.ms;
}

void SceneRenderer::fillStats(const Scene& scene, const RenderPlan& plan,
                              const RenderSettings& settings, bool cubes, bool glossy,
                              int cubeStart, int cubeEnd, FrameStats& stats) const {
  stats.gpuMs = stats.nodes[0].gpuMs;
  stats.curvedChoice = plan.curved.reason;
  stats.passTiming = mTimeline.timing();
  stats.passes = passStatsOf(scene, mTimeline);
  stats.programsCompiled = mForward.counts().programsCompiled;
  stats.compileMs = mForward.counts().compileMs;
  switch (settings.method) {
    case ReflectionMethod::ReflectionTracing: stats.textureBytes = mTracer.bytes(); break;
    case ReflectionMethod::Stencil: stats.textureBytes = 0; break;
    case ReflectionMethod::Traditional: stats.textureBytes = mTraditional.bytes(); break;
  }
  if (cubes && settings.curved == CurvedMethod::Traced) {
    fillTraceStats(plan, stats);
  } else if (cubes) {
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
    stats.distanceReflectors = mCubes.distanceReflectors();
    stats.directionReflectors =
        mCubes.reflectors() - mCubes.boxReflectors() - mCubes.distanceReflectors();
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
  stats.mapLevels = settings.method == ReflectionMethod::ReflectionTracing ? mTracer.levels() : 0;
}

Image SceneRenderer::readColor() const {
  return mLastTarget != nullptr ? mLastTarget->readColor() : Image();
}

int SceneRenderer::framesToSettle(const Scene& scene, const RenderSettings& settings) {
  const long long depth = std::max(settings.effectiveDepth(scene.defaultDepth), 0);
  const long long faces = 6LL * static_cast<long long>(scene.objects.size());
  const long long slice = std::max(settings.envSlice, 1);
  const long long perGeneration =
      settings.envUpdate == EnvUpdate::TimeSliced ? (faces + slice - 1) / slice : 1;
  return static_cast<int>(std::min<long long>(2 + (depth + 1) * perGeneration, 1 << 30));
}

Result<int> SceneRenderer::drawSettled(const Scene& scene, const View& view,
                                       const RenderSettings& settings) {
  const int bound = framesToSettle(scene, settings);
  for (int frame = 1;; ++frame) {
    if (Status drawn = draw(scene, view, settings); !drawn) return drawn.error();
    if (settled()) return frame;
    if (frame >= bound) {
      return makeError("internal error: environment maps not settled after " +
                       std::to_string(frame) + " frames");
    }
  }
}

Result<Image> SceneRenderer::render(const Scene& scene, const View& view, const RenderSettings& settings) {
  Status status = draw(scene, view, settings);
  if (!status) return status.error();
  return readColor();
}

ReflectionMaps SceneRenderer::reflectionMaps() const {
  ReflectionMaps out;
  if (mLastTarget == nullptr || !mPlan) return out;
  out.frameColor = &mLastTarget->color();
  for (int level = 0; level < mTracer.levels(); ++level) {
    ReflectionMap m;
    m.kind = ReflectionMapKind::PlanarLevel;
    m.texture = mInspected ? &mTracer.shownMap(level) : &mTracer.map(level).color();
    m.width = mTracer.map(level).width();
    m.height = mTracer.map(level).height();
    m.level = level;
    m.lastNode = mTracer.lastNode(level);
    m.node = mInspected ? mTracer.shownNode(level) : m.lastNode;
    m.sphereMap = m.node >= 0 && m.node < static_cast<int>(mStats.nodes.size()) &&
                  mStats.nodes[static_cast<std::size_t>(m.node)].curved;
    out.planar.push_back(m);
  }
  for (int i = 0; i < mTraditional.textures(); ++i) {
    ReflectionMap m;
    m.kind = ReflectionMapKind::Traditional;
    m.texture = &mTraditional.texture(i);
    m.width = m.texture->width();
    m.height = m.texture->height();
    m.node = mTraditional.nodeOf(i);
    out.planar.push_back(m);
  }
  out.selectedNode = mSelectedNode;
  for (const ReflectionMap& m : out.planar) {
    if (m.kind == ReflectionMapKind::Traditional && m.node == mSelectedNode && m.node >= 0)
      out.selected = m;
  }
  if (mTracer.keptNode() >= 0 && mTracer.keptNode() == mSelectedNode) {
    ReflectionMap& m = out.selected;
    m.kind = ReflectionMapKind::PlanarLevel;
    m.texture = &mTracer.keptMap();
    m.width = m.texture->width();
    m.height = m.texture->height();
    m.node = mSelectedNode;
    const NodeStats& n = mStats.nodes[static_cast<std::size_t>(m.node)];
    m.level = n.level - 1;  // the level of the view it is seen in, as PlanarLevel's
    m.sphereMap = n.curved;
  }
  mCubes.appendMaps(out.environment);
  std::stable_sort(out.environment.begin(), out.environment.end(),
                   [](const ReflectionMap& a, const ReflectionMap& b) { return a.object < b.object; });
  return out;
}

}  // namespace specula
