// Cube maps for curved reflectors, view-independent (see cube_reflections.h).
#include "core/render/cube_reflections.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/check.h"
#include "core/gl/pipeline.h"
#include "core/render/frame_context.h"
#include "core/render/reflection_tree.h"

namespace specula {
namespace {

bool degenerate(const Object& o) {
  const float det = glm::determinant(glm::mat3(o.world));
  return det == 0.0f || !std::isfinite(det);
}

// A curved reflector that reflects something (lit, r > 0, drawable).
bool usesCubeMap(const Scene& scene, const Object& o) {
  if (o.reflector != ReflectorClass::Curved || !(o.reflectivity > 0.0f) || degenerate(o))
    return false;
  return !scene.materialOf(scene.meshes[static_cast<std::size_t>(o.mesh)]).unlit;
}

// World bounding sphere of an object (the centre the cube map is rendered from).
void boundingSphere(const Scene& scene, const Object& o, glm::vec3& centre, float& radius) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
  const glm::vec3 c = 0.5f * (mesh.boundsMin + mesh.boundsMax);
  const glm::mat3 m(o.world);
  const float scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  centre = glm::vec3(o.world * glm::vec4(c, 1.0f));
  radius = 0.5f * glm::length(mesh.boundsMax - mesh.boundsMin) * scale;
}

struct Hasher {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  template <typename T>
  void value(const T& v) {
    bytes(&v, sizeof(v));
  }
};

}  // namespace

View cubeFaceView(const glm::vec3& centre, int face, float znear) {
  SPECULA_CHECK(face >= 0 && face < gl::kCubeFaces);
  // GL's cube map conventions (spec table "selection of cube map images"): each face's s axis
  // and t axis are these views' window x and y.
  static const glm::vec3 kDirection[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 kUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                   {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  const auto f = static_cast<std::size_t>(face);
  View view;
  view.eye = centre;
  view.viewMatrix = glm::lookAt(centre, centre + kDirection[f], kUp[f]);
  view.camera.perspective = true;
  view.camera.yfov = 1.5707963267948966f;
  view.camera.znear = znear;
  view.camera.zfar = 0.0f;
  return view;
}

std::uint64_t sceneStateHash(const Scene& scene) {
  Hasher h;
  h.value(scene.objects.size());
  for (const Object& o : scene.objects) {
    h.value(o.world);
    h.value(o.mesh);
    h.value(o.reflector);
    h.value(o.reflectivity);
    h.value(o.tint);
  }
  h.value(scene.materials.size());
  for (const Material& m : scene.materials) {
    h.value(m.baseColorFactor);
    h.value(m.emissiveFactor);
    h.value(m.emissiveStrength);
    h.value(m.unlit);
    h.value(m.doubleSided);
  }
  const std::vector<PlacedLight> lights = scene.placedLights();
  h.value(lights.size());
  for (const PlacedLight& l : lights) {
    h.value(l.position);
    h.value(l.direction);
    h.value(l.light.type);
    h.value(l.light.color);
    h.value(l.light.intensity);
    h.value(l.light.range);
    h.value(l.light.innerConeAngle);
    h.value(l.light.outerConeAngle);
  }
  h.value(scene.ambient);
  h.value(scene.background);
  return h.h;
}

std::size_t CubeReflections::bytes() const {
  std::size_t total = mFace.bytes() + mFaceTracer.bytes();
  for (const Entry& e : mEntries) total += e.maps[0].bytes() + e.maps[1].bytes();
  return total;
}

void CubeReflections::release() {
  mEntries.clear();
  (void)mFaceTracer.prepare(0, 0, 0);
  mFace = RenderTarget{"cube face", gl::TextureFormat::RGBA16F, gl::TextureFormat::Depth32F};
  mInputs.clear();
  mEnvSize = 0;
  mPending = 0;
  mGenerations = 0;
  mFacesRendered = 0;
  mBoxReflectors = 0;
}

Status CubeReflections::update(const Scene& scene, const GpuScene& gpu, ForwardPass& forward,
                               GpuTimeline& timeline, const CubeSettings& settings) {
  mFacesRendered = 0;
  std::vector<int> curved;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (usesCubeMap(scene, scene.objects[i])) curved.push_back(static_cast<int>(i));
  if (settings.maxDepth <= 0 || curved.empty()) {
    release();
    mInputs.assign(scene.objects.size(), ReflectionInput{});
    return Ok{};
  }
  if (settings.envSize < 1) {
    return makeError("cube map size " + std::to_string(settings.envSize) +
                     " is invalid: use a positive number of texels");
  }

  // The set of curved reflectors or the face size changed: new maps, nothing complete yet.
  bool same = curved.size() == mEntries.size() && settings.envSize == mEnvSize;
  for (std::size_t i = 0; same && i < curved.size(); ++i) same = mEntries[i].object == curved[i];
  if (!same) {
    mEntries.clear();
    for (int object : curved) {
      Entry e;
      e.object = object;
      for (int k = 0; k < 2; ++k) {
        Result<gl::CubeTexture> map =
            gl::CubeTexture::create(settings.envSize, gl::TextureFormat::RGBA16F,
                                    "cube map " + std::to_string(object) + "/" + std::to_string(k));
        if (!map) return map.error();
        e.maps[static_cast<std::size_t>(k)] = std::move(map).value();
      }
      mEntries.push_back(std::move(e));
    }
    mEnvSize = settings.envSize;
    mStateHash = 0;
  }

  // Where each map is looked up from, and how (transforms may have changed since last frame).
  mBoxReflectors = 0;
  for (Entry& e : mEntries) {
    const Object& reflector = scene.objects[static_cast<std::size_t>(e.object)];
    boundingSphere(scene, reflector, e.env.centre, e.env.radius);
    e.env.correction = settings.correction;
    if (settings.correction == EnvCorrection::Box) {
      if (reflector.proxyBox) {
        e.env.box = *reflector.proxyBox;
        ++mBoxReflectors;
      } else {
        e.env.correction = EnvCorrection::Distance;
      }
    }
  }

  // Anything visible changed: regenerate for maxDepth generations from what is there.
  Hasher h;
  h.value(sceneStateHash(scene));
  h.value(settings.envSize);  // field by field: the struct's padding is not initialised
  h.value(settings.maxDepth);
  h.value(settings.culling);
  h.value(settings.maxReflections);
  // The faces look the other reflectors' maps up with these.
  for (const Entry& e : mEntries) {
    h.value(e.env.correction);
    if (e.env.correction == EnvCorrection::Box) h.value(e.env.box);
  }
  if (h.h != mStateHash || !same) {
    mStateHash = h.h;
    mPending = settings.maxDepth;
    mGenerations = 0;
  }

  if (mPending > 0) {
    Status status = mFace.resize(settings.envSize, settings.envSize);
    if (!status) return status;
    // What the faces see of the curved reflectors: their last complete maps (double buffering).
    std::vector<ReflectionInput> previous(scene.objects.size());
    for (const Entry& e : mEntries) {
      if (e.complete < 0) continue;
      ReflectionInput& in = previous[static_cast<std::size_t>(e.object)];
      in.lookup = ReflectionLookup::CubeMap;
      in.cube = &e.maps[static_cast<std::size_t>(e.complete)];
      in.env = e.env;
    }
    TreeSettings tree;
    tree.width = tree.height = tree.mapWidth = tree.mapHeight = settings.envSize;
    tree.maxDepth = settings.maxDepth - 1;  // the face itself is the first bounce
    tree.culling = settings.culling;
    tree.maxReflections = settings.maxReflections;
    // Corrected lookups need the distances: alpha = radius / distance, 0 for the background
    // (infinitely far). Off keeps the paper's maps as they were, alpha 1.
    const bool distances = settings.correction != EnvCorrection::Off;
    const glm::vec4 background(scene.background, distances ? 0.0f : 1.0f);
    // The main view and the stencil and traditional methods write alpha 1 again, however the
    // loop below ends.
    struct ResetDistanceOutput {
      ForwardPass& pass;
      ~ResetDistanceOutput() { pass.setDistanceOutput(std::nullopt); }
    } reset{forward};
    for (Entry& e : mEntries) {
      const glm::vec3 centre = e.env.centre;
      const float radius = e.env.radius;
      // Every pass of the faces writes its inverse distance from the centre into alpha.
      if (distances)
        forward.setDistanceOutput(EnvLookup{EnvCorrection::Off, centre, std::max(radius, 1e-30f), {}});
      // Inside the bounding sphere only the reflector itself could be seen (hidden anyway).
      const float znear = std::max(0.01f * radius, 1e-30f);
      const int building = e.complete == 0 ? 1 : 0;
      for (int face = 0; face < gl::kCubeFaces; ++face) {
        ReflectionTree faceTree = buildReflectionTree(scene, cubeFaceView(centre, face, znear), tree);
        // The reflector is hidden in its own map (its mirror views may see it again, deeper).
        std::vector<int>& plain = faceTree.views[0].plain;
        plain.erase(std::remove(plain.begin(), plain.end(), e.object), plain.end());
        status = mFaceTracer.prepare(faceTree.planarReflectors.empty() ? 0 : tree.maxDepth,
                                     settings.envSize, settings.envSize);
        if (!status) return status;
        std::vector<std::pair<int, int>> marks(faceTree.nodes.size(), {-1, -1});
        FrameContext ctx{scene, gpu, faceTree, forward, timeline, background, marks, &previous};
        mFaceTracer.render(ctx, mFace);
        e.maps[static_cast<std::size_t>(building)].copyFace(face, mFace.color());
        ++mFacesRendered;
      }
    }
    gl::applyPipelineState({});  // no scissor left behind for the main view
    for (Entry& e : mEntries) e.complete = e.complete == 0 ? 1 : 0;
    --mPending;
    ++mGenerations;
  }

  mInputs.assign(scene.objects.size(), ReflectionInput{});
  for (const Entry& e : mEntries) {
    if (e.complete < 0) continue;
    ReflectionInput& in = mInputs[static_cast<std::size_t>(e.object)];
    in.lookup = ReflectionLookup::CubeMap;
    in.cube = &e.maps[static_cast<std::size_t>(e.complete)];
    in.env = e.env;
  }
  return Ok{};
}

}  // namespace specula
