// CubeReflections: the paper's view-independent method for curved reflectors (Fig. 6). Each
// curved reflector gets an environment map rendered from its bounding-sphere centre before the
// main view, with the reflector itself hidden and planar reflections traced inside every face
// (PlanarTracer, depth - 1 levels); it is then drawn looking its map up in the mirror
// direction, or along a corrected direction (distance impostors: each texel's alpha holds the
// inverse distance of what it shows, relative to the bounding radius; or a proxy box). The map
// is a cube (six 90-degree faces) or a dual paraboloid (two halves, each
// rendered through the forward pass's tessellated paraboloid variant; core/render/
// paraboloid.h); "face" below means either. Maps are double-buffered: a curved reflector seen
// in another's map shows its last complete map, so interreflections build up one bounce per
// generation. When maps are regenerated is EnvUpdate's choice; a static scene stops
// regenerating once they have settled (core/render/README.md, "Curved reflectors").
// Depends on core/render and core/gl; includes no GL header.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/gl/cube_texture.h"
#include "core/gl/texture.h"
#include "core/render/frame/render_plan.h"
#include "core/render/frame/render_settings.h"
#include "core/render/passes/forward_pass.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/gpu_timeline.h"
#include "core/render/passes/render_target.h"
#include "core/render/planar/planar_tracer.h"
#include "core/render/reflection_maps.h"
#include "core/scene/scene.h"

namespace specula {

struct CubeSettings {
  int envSize = 256;  // face (or paraboloid half) size in texels
  int maxDepth = 2;   // the frame's reflection depth; 0 = no curved reflections
  // Culling inside the faces' reflection trees. Paraboloid halves build their trees with
  // culling off (the tree's screen bounds assume a perspective or orthographic projection) and
  // then, when this is on, drop what is wholly outside the half by bounding spheres.
  bool culling = true;
  int maxReflections = 4096;  // per face tree
  // How the maps are looked up (ForwardPass EnvLookup), per reflector by chooseCorrection()
  // (core/render/curved/env_correction.h): `lookups` holds the choices (the render plan's), or,
  // when null or missing a reflector, they are made here. When any reflector's is not Off, the maps
  // store inverse distances in alpha.
  EnvCorrection correction = EnvCorrection::Off;
  const std::vector<CurvedLookup>* lookups = nullptr;
  EnvMap map = EnvMap::Cube;
  EnvUpdate update = EnvUpdate::OnChange;
  int slice = 2;  // faces per frame when time-sliced, >= 1
  // Glossy curved reflectors (roughness > 0): maps get a mipmap chain, regenerated each time a
  // map completes, and the lookup reads the level whose texels match the lobe. Perfect
  // mirrors: one level, no mipmaps.
  bool gloss = true;
  // What else the faces depend on that these fields do not say (the forward pass's LOD): the
  // caller's hash of it, envMapSettingsHash(RenderSettings) for SceneRenderer. A change
  // regenerates the maps like a change of the scene.
  std::uint64_t settingsHash = 0;
};

// The mipmap level of a prefiltered environment map whose base level spans `texelAngle`
// radians per texel, for a lobe of `sigma` radians (0 for sigma <= 0).
float envGlossLod(float sigma, float texelAngle);

class CubeReflections {
 public:
  // Brings the maps up to date for `scene` at its current time. A generation renders every
  // face of every map from the previous generation's complete maps; a map is complete (and its
  // double buffer swaps) when all its faces of a generation are done. When anything that can
  // be seen changed (objects, materials, lights, ambient, background, settings) the maps need
  // maxDepth generations (a curved chain of k bounces needs k), a partial generation starting
  // over. OnChange renders one whole generation per frame while some are needed; TimeSliced
  // renders `slice` faces per frame, round robin over the maps; both stop once settled.
  // EveryFrame renders a whole generation every frame. Preconditions: gpu.checkMatches(scene)
  // succeeded, gpu.updateLights(...) was called, `timeline` is in a frame. Leaves no
  // framebuffer bound that the caller relies on: bind the screen afterwards.
  // `sceneHash`: sceneStateHash(scene), which the caller has computed for this frame already.
  Status update(const Scene& scene, std::uint64_t sceneHash, const GpuScene& gpu,
                ForwardPass& forward, GpuTimeline& timeline, const CubeSettings& settings);

  // Per Scene::objects index: R for the views of the frame (CubeMap or Paraboloid for a curved
  // reflector with a complete map, else None). Valid until the next update() or release().
  const std::vector<ReflectionInput>& inputs() const { return mInputs; }

  int reflectors() const { return static_cast<int>(mEntries.size()); }
  int boxReflectors() const { return mBoxReflectors; }  // looked up through their proxy box
  int distanceReflectors() const { return mDistanceReflectors; }  // through distance impostors
  int facesRendered() const { return mFacesRendered; }
  int mipsGenerated() const { return mMipsGenerated; }  // maps prefiltered by the last update()
  int mapsCompleted() const { return mMapsCompleted; }  // maps swapped by the last update()
  int generations() const { return mGenerations; }      // completed since the last change
  // Every generation the last change needs is done: the maps hold every bounce of the depth
  // (EveryFrame goes on regenerating the same maps). True without maps.
  bool settled() const { return mPending == 0; }
  // Faces per map of the current parameterization: 6 (cube) or 2 (paraboloid halves).
  int facesPerMap() const { return mMap == EnvMap::Paraboloid ? 2 : gl::kCubeFaces; }
  // Two maps per curved reflector (cube: 6 N^2 texels; paraboloid: 2 N^2) plus the face
  // target and the face tracer's maps.
  std::size_t bytes() const;
  void release();
  // Both buffers of every reflector's map, by object index (SceneRenderer::reflectionMaps).
  void appendMaps(std::vector<ReflectionMap>& out) const;

 private:
  struct Entry {
    int object = -1;
    std::array<gl::CubeTexture, 2> maps;        // EnvMap::Cube
    std::array<gl::Texture, 2> paraboloids;     // EnvMap::Paraboloid: 2N x N, halves side by side
    int complete = -1;  // index of the last complete map (the frame's views see it); -1 = none
    int source = -1;    // the complete map when the current generation began (faces see it)
    int nextFace = 0;   // faces of the current generation done
    std::array<bool, 2> drawn{};  // per buffer: faces rendered into it this update()
    EnvLookup env;      // centre, radius and correction of its lookups
    bool enclosing = false;  // the reflector encloses the map's centre: drawn in its own map
  };
  // Renders face `face` of `e` into its building map, from the `previous` maps.
  Status renderFace(const Scene& scene, const GpuScene& gpu, ForwardPass& forward,
                    GpuTimeline& timeline, const CubeSettings& settings, Entry& e, int face,
                    const std::vector<ReflectionInput>& previous);
  // R per object from each entry's `complete` (useSource: `source`) map.
  std::vector<ReflectionInput> inputsFrom(std::size_t objects, bool useSource) const;
  void restartGeneration();

  std::vector<Entry> mEntries;
  EnvMap mMap = EnvMap::Cube;
  bool mMipmapped = false;  // maps hold mipmap chains (a glossy curved reflector)
  std::vector<float> mLods;  // per entry: the lookup's mip level (0 = sharp)
  PlanarTracer mFaceTracer;
  RenderTarget mFace{"cube face", gl::TextureFormat::RGBA16F, gl::TextureFormat::Depth32F};
  std::vector<ReflectionInput> mInputs;
  std::uint64_t mStateHash = 0;
  int mEnvSize = 0;
  int mPending = 0;  // generations still to render before the maps have settled
  int mGenerations = 0;
  int mFacesRendered = 0;
  int mBoxReflectors = 0;
  int mDistanceReflectors = 0;
  bool mDistances = false;  // the faces write inverse distances to alpha
  int mMapsCompleted = 0;
  int mMipsGenerated = 0;
};

// The view of cube face `face` (GL order +X, -X, +Y, -Y, +Z, -Z) from `centre`: 90 degrees,
// square, infinite far plane, near plane `znear`, oriented so that the rendered image (row 0 at
// the bottom) is the face as GL samples it.
View cubeFaceView(const glm::vec3& centre, int face, float znear);

// A hash of everything a render of `scene` at its current time depends on beyond the meshes:
// object transforms and reflector parameters, materials, placed lights, ambient, background.
std::uint64_t sceneStateHash(const Scene& scene);

}  // namespace specula
