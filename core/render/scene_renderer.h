// SceneRenderer: renders a Scene with the shading of core/SHADING.md and recursive planar
// reflections by the method RenderSettings asks for (core/render/README.md): one sample per
// pixel at the pixel centre into an RGBA32F target read back as a linear Image, with the
// frame's reflection statistics. Curved reflectors use cube or dual-paraboloid maps
// (CubeReflections, RenderSettings::envMap, envUpdate) when RenderSettings::curved asks for the
// view-independent method with reflection tracing, else R = 0.
// Depends on core/gl, core/scene, core/image and core/trace; includes no GL header.
#pragma once

#include <memory>
#include <cstdint>
#include <optional>

#include "core/base/result.h"
#include "core/image/image.h"
#include "core/render/curved/cube_reflections.h"
#include "core/render/curved/traced_reflections.h"
#include "core/render/frame/frame_stats.h"
#include "core/render/frame/projection.h"
#include "core/render/frame/render_plan.h"
#include "core/render/frame/render_settings.h"
#include "core/render/passes/forward_pass.h"
#include "core/render/passes/gloss_blur.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/gpu_timeline.h"
#include "core/render/passes/render_target.h"
#include "core/render/planar/planar_tracer.h"
#include "core/render/planar/stencil_reflections.h"
#include "core/render/planar/traditional_reflections.h"
#include "core/render/reflection_maps.h"
#include "core/scene/scene.h"

namespace specula {

class SceneRenderer {
 public:
  // Uploads `scene`'s meshes, images and samplers (core/render/passes/gpu_scene.h) and builds the
  // shaders. Precondition: a current OpenGL 4.5 context (core/gl/context.h) that outlives the
  // renderer.
  static Result<std::unique_ptr<SceneRenderer>> create(const Scene& scene);

  // Renders `scene` at its current time (Scene::setTime: object world matrices, placed lights)
  // from `view` at settings.width x settings.height; projection from projectionMatrix() with
  // aspect = width / height. Returns linear RGBA (alpha 1, not clamped), row 0 at the top.
  // `scene` must be the one given to create() (same meshes and images; materials, objects,
  // lights, ambient and background may change). Fails on invalid settings (size, depth, map
  // size) or a changed scene.
  Result<Image> render(const Scene& scene, const View& view, const RenderSettings& settings);

  // render() in two steps, for timing frames without the read-back: draw() renders and waits
  // for the GPU (the statistics need its timestamps); readColor() reads the last frame.
  Status draw(const Scene& scene, const View& view, const RenderSettings& requested);
  Image readColor() const;

  // Whether the next draw() of the same scene, view and settings gives the last one's image:
  // nothing that builds up over frames (the environment maps' interreflections, one bounce
  // per generation) is still pending.
  bool settled() const { return mCubes.settled(); }
  // draw() until settled(): the converged frame, as a viewer shows it after a moment. Returns
  // the frames drawn (at least 1). Fails as draw() does, or when the maps do not settle within
  // the frames their generations need (an internal error).
  Result<int> drawSettled(const Scene& scene, const View& view, const RenderSettings& settings);
  // The most frames draw() needs from a change until settled(): the first, which may finish a
  // partial generation, and then each generation the depth needs, at most every face of every
  // map (settings.envSlice faces per frame when time-sliced).
  static int framesToSettle(const Scene& scene, const RenderSettings& settings);

  // The statistics of the last successful draw() or render().
  const FrameStats& lastStats() const { return mStats; }
  // How the statistics' times are measured from the next draw() on (core/render/
  // core/render/passes/pass_timing.h): GPU timestamps by default; Fenced serialises every pass.
  void setPassTiming(PassTiming timing) { mTimeline.setTiming(timing); }
  // The render plan (core/render/frame/render_plan.h) the last draw() allocated by; empty before
  // one.
  const std::optional<RenderPlan>& lastPlan() const { return mPlan; }

  // The reflection map size for a screen and RenderSettings::mapSize: the screen's when
  // mapSize is 0 or at least the larger screen dimension, else scaled so that the larger
  // dimension is mapSize (at least 1 texel each way).
  static void mapSizeFor(int width, int height, int mapSize, int& mapWidth, int& mapHeight);

  const GpuScene& gpuScene() const { return *mGpu; }

  // The textures of the last successful draw() or render(): the frame's colour, the planar
  // method's maps and the curved reflectors' environment maps, each with what it holds
  // (core/render/reflection_maps.h). Empty before a draw. Valid until the next draw().
  ReflectionMaps reflectionMaps() const;
  // The reflection whose map reflectionMaps().selected holds from the next draw() on: the
  // tree node reached from the main view through these reflectors (Scene::objects indices,
  // ReflectionTree::pathOf; empty: none). A path, not a node index, so that the selection
  // survives a camera move that renumbers the tree. With reflection tracing it costs one
  // map-sized copy per frame.
  void selectNode(NodePath path) { mSelectedPath = std::move(path); }
  // For a viewer showing reflectionMaps(): from the next draw() on, the level maps hold only
  // that frame's reflections and each lists its last reflection that shows on the screen
  // (PlanarTracer::setInspected). Costs a clear per level map per frame, and without culling
  // the clipping culling does and a map copy per level.
  void setMapsInspected(bool on) { mInspected = on; }

 private:
  SceneRenderer() = default;
  // The steps of draw(): the plan (cached), the planar method's maps, the gloss filter, the
  // curved reflectors' environment maps (before the main view), and the statistics.
  const RenderPlan& planFor(const Scene& scene, std::uint64_t sceneHash,
                            const RenderSettings& settings);
  Status prepareMethod(const ReflectionTree& tree, const RenderSettings& settings);
  Status prepareGloss(bool glossy, int mapWidth, int mapHeight);
  Status updateCurved(const Scene& scene, std::uint64_t sceneHash, const RenderPlan& plan,
                      const RenderSettings& settings, FrameContext& ctx, int& cubeStart,
                      int& cubeEnd);
  void fillStats(const Scene& scene, const RenderPlan& plan, const RenderSettings& settings,
                 bool cubes, bool glossy, int cubeStart, int cubeEnd, FrameStats& stats) const;
  void fillTraceStats(const RenderPlan& plan, FrameStats& stats) const;

  std::unique_ptr<GpuScene> mGpu;
  ForwardPass mForward;
  std::optional<StencilReflections> mStencil;  // built on first use
  PlanarTracer mTracer;
  TraditionalReflections mTraditional;
  CubeReflections mCubes;
  TracedReflections mTraced;
  std::optional<GlossBlur> mGloss;  // built when a glossy reflector is first traced
  GpuTimeline mTimeline;
  RenderTarget mTarget{"scene renderer"};
  RenderTarget mStencilTarget{"scene renderer (stencil)", gl::TextureFormat::RGBA32F,
                              gl::TextureFormat::Depth32FStencil8};
  const RenderTarget* mLastTarget = nullptr;
  FrameStats mStats;
  std::optional<RenderPlan> mPlan;  // cached on the scene's state hash and the settings
  std::uint64_t mPlanKey = 0;
  RenderSettings mPlanSettings;
  // Area-scaled maps: the last frame's scale steps, for the hysteresis
  // (core/render/planar/reflection_tree.h).
  ScaleHistory mScaleHistory;
  NodePath mSelectedPath;
  int mSelectedNode = -1;  // mSelectedPath in the last frame's tree
  bool mInspected = false;
};

}  // namespace specula
