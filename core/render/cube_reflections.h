// CubeReflections: the paper's view-independent method for curved reflectors (Fig. 6). Each
// curved reflector gets a cube map rendered from its bounding-sphere centre before the main
// view, with the reflector itself hidden and planar reflections traced inside every face
// (PlanarTracer, depth - 1 levels); it is then drawn looking its cube map up in the mirror
// direction, or along a corrected direction (distance impostors: each texel's alpha holds the
// inverse distance of what it shows, relative to the bounding radius; or a proxy box). Maps are double-buffered: a curved reflector seen in another's map shows its last
// complete map, so interreflections build up one bounce per frame. A static scene stops
// regenerating once they have settled (core/render/README.md, "Curved reflectors").
// Depends on core/render and core/gl; includes no GL header.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/base/result.h"
#include "core/gl/cube_texture.h"
#include "core/render/forward_pass.h"
#include "core/render/gpu_scene.h"
#include "core/render/gpu_timeline.h"
#include "core/render/planar_tracer.h"
#include "core/render/render_target.h"
#include "core/scene/scene.h"

namespace specula {

struct CubeSettings {
  int envSize = 256;  // face size in texels
  int maxDepth = 2;   // the frame's reflection depth; 0 = no curved reflections
  bool culling = true;
  int maxReflections = 4096;  // per face tree
  // How the maps are looked up (ForwardPass EnvLookup); Box falls back to Distance for a
  // reflector without a proxy box. When not Off, the maps store inverse distances in alpha.
  EnvCorrection correction = EnvCorrection::Off;
};

class CubeReflections {
 public:
  // Brings the cube maps up to date for `scene` at its current time: when anything that can
  // be seen changed (objects, materials, lights, ambient, background, settings), every map is
  // regenerated for maxDepth frames (a curved chain of k bounces needs k generations), then
  // not at all until the next change. Preconditions: gpu.checkMatches(scene) succeeded,
  // gpu.updateLights(...) was called, `timeline` is in a frame. Leaves no framebuffer bound
  // that the caller relies on: bind the screen afterwards.
  Status update(const Scene& scene, const GpuScene& gpu, ForwardPass& forward,
                GpuTimeline& timeline, const CubeSettings& settings);

  // Per Scene::objects index: R for the views of the frame (CubeMap for a curved reflector
  // with a complete map, else None). Valid until the next update() or release().
  const std::vector<ReflectionInput>& inputs() const { return mInputs; }

  int reflectors() const { return static_cast<int>(mEntries.size()); }
  int boxReflectors() const { return mBoxReflectors; }  // looked up through their proxy box
  int facesRendered() const { return mFacesRendered; }  // by the last update()
  int generations() const { return mGenerations; }      // since the last change
  // Two cube maps per curved reflector plus the face target and the face tracer's maps.
  std::size_t bytes() const;
  void release();

 private:
  struct Entry {
    int object = -1;
    std::array<gl::CubeTexture, 2> maps;
    int complete = -1;  // index into maps of the last complete map; -1 = none yet
    EnvLookup env;      // centre, radius and correction of its lookups
  };
  std::vector<Entry> mEntries;
  PlanarTracer mFaceTracer;
  RenderTarget mFace{"cube face", gl::TextureFormat::RGBA16F, gl::TextureFormat::Depth32F};
  std::vector<ReflectionInput> mInputs;
  std::uint64_t mStateHash = 0;
  int mEnvSize = 0;
  int mPending = 0;  // generations still to render before the maps have settled
  int mGenerations = 0;
  int mFacesRendered = 0;
  int mBoxReflectors = 0;
};

// The view of cube face `face` (GL order +X, -X, +Y, -Y, +Z, -Z) from `centre`: 90 degrees,
// square, infinite far plane, near plane `znear`, oriented so that the rendered image (row 0 at
// the bottom) is the face as GL samples it.
View cubeFaceView(const glm::vec3& centre, int face, float znear);

// A hash of everything a render of `scene` at its current time depends on beyond the meshes:
// object transforms and reflector parameters, materials, placed lights, ambient, background.
std::uint64_t sceneStateHash(const Scene& scene);

}  // namespace specula
