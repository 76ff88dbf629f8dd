// The renderer and its choice of reflection method (see scene_renderer.h).
#include "core/render/scene_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/gl/pipeline.h"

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
  if (settings.envSize < 1) {
    return makeError("cube map size " + std::to_string(settings.envSize) +
                     " is invalid: use a positive number of texels");
  }
  return Ok{};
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
  const auto treeStart = std::chrono::steady_clock::now();
  const ReflectionTree tree = buildReflectionTree(scene, view, treeSettings);
  const double treeMs = millisecondsSince(treeStart);

  if (settings.method != ReflectionMethod::ReflectionTracing) {
    status = mTracer.prepare(0, 0, 0);
  } else {
    const int levels = tree.planarReflectors.empty() ? 0 : depth;
    status = mTracer.prepare(levels, treeSettings.mapWidth, treeSettings.mapHeight);
  }
  if (!status) return status;
  if (settings.method != ReflectionMethod::Traditional) mTraditional.release();
  if (stencil && !mStencil) {
    Result<StencilReflections> created = StencilReflections::create();
    if (!created) return created.error();
    mStencil = std::move(created).value();
  }

  std::vector<std::pair<int, int>> marks(tree.nodes.size(), {-1, -1});
  mTimeline.beginFrame();
  FrameContext ctx{scene, *mGpu, tree, mForward, mTimeline,
                   glm::vec4(scene.background, 1.0f), marks, nullptr};
  const int frameMark = mTimeline.mark();
  // Curved reflectors' cube maps, before the main view (paper Fig. 6).
  const bool cubes = settings.curved == CurvedMethod::ViewIndependent &&
                     settings.method == ReflectionMethod::ReflectionTracing;
  int cubeStart = -1, cubeEnd = -1;
  if (cubes) {
    cubeStart = mTimeline.mark();
    status = mCubes.update(scene, *mGpu, mForward, mTimeline,
                           CubeSettings{settings.envSize, depth, settings.culling,
                                        settings.maxReflections, settings.envMap,
                                        settings.envUpdate, settings.envSlice});
    if (!status) return status;
    cubeEnd = mTimeline.mark();
    ctx.curved = &mCubes.inputs();
  } else {
    mCubes.release();
  }
  switch (settings.method) {
    case ReflectionMethod::ReflectionTracing: mTracer.render(ctx, screen); break;
    case ReflectionMethod::Stencil: mStencil->render(ctx, screen); break;
    case ReflectionMethod::Traditional:
      status = mTraditional.render(ctx, screen);
      if (!status) return status;
      break;
  }
  marks[0] = {frameMark, mTimeline.mark()};
  gl::applyPipelineState({});  // leave no scissor or stencil test behind for other passes
  gl::finish();
  mLastTarget = &screen;

  FrameStats stats = statsFromTree(scene, tree, settings.method);
  for (std::size_t i = 0; i < marks.size(); ++i) {
    if (marks[i].first >= 0) stats.nodes[i].gpuMs = mTimeline.milliseconds(marks[i].first, marks[i].second);
  }
  stats.gpuMs = stats.nodes[0].gpuMs;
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
  }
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
