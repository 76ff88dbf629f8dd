// Cube maps for curved reflectors, view-independent (see cube_reflections.h).
#include "core/render/curved/cube_reflections.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/base/check.h"
#include "core/base/hash.h"
#include "core/gl/pipeline.h"
#include "core/render/curved/env_correction.h"
#include "core/render/curved/paraboloid.h"
#include "core/render/passes/gloss_blur.h"
#include "core/render/planar/frame_context.h"
#include "core/render/planar/reflection_tree.h"

namespace specula {
namespace {

// Whether the reflector encloses its map's centre like the inside of a mirror sphere: the
// centre lies in front of (on the normal side of) at least 90% of its triangles by area. Such a
// concave reflector sees itself from the centre, so its own map must show it (with the
// previous generation's map on it); a convex one cannot see itself and stays hidden, as in the
// paper. Reflectors that see only parts of themselves (a torus from its hole, a bent sheet)
// stay hidden too: from the centre their self-reflections land at the wrong parallax, which
// measured worse than leaving them out (docs/stability.md).
bool enclosesCentre(const Scene& scene, const Object& o, const glm::vec3& centre) {
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)];
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(o.world)));
  double front = 0.0, total = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::vec3 p[3], n(0.0f);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[t + static_cast<std::size_t>(k)];
      p[k] = glm::vec3(o.world * glm::vec4(mesh.positions[i], 1.0f));
      if (i < mesh.normals.size()) n += normalMatrix * mesh.normals[i];
    }
    const double area = 0.5 * static_cast<double>(glm::length(glm::cross(p[1] - p[0], p[2] - p[0])));
    if (!(area > 0.0) || !std::isfinite(area)) continue;  // degenerate triangles say nothing
    total += area;
    if (glm::dot(n, centre - (p[0] + p[1] + p[2]) / 3.0f) > 0.0f) front += area;
  }
  return total > 0.0 && front >= 0.9 * total;
}

// The pixels of view `v` of a paraboloid half that the sphere can cover: its image in the
// half within the view's scissor; empty when it lies wholly in the clipped cone around the
// back axis or (mirror views) behind the mirror.
PixelRect boundsInHalf(const TreeView& v, const glm::vec3& centre, float radius, int size,
                       float cosWidest) {
  if (v.mirror && glm::dot(glm::vec3(v.mirrorPlane), centre) + v.mirrorPlane.w < -radius) return {};
  const glm::vec3 c(v.pass.viewMatrix * glm::vec4(centre, 1.0f));  // rigid: lengths kept
  const float dist = glm::length(c);
  if (dist > radius) {
    const float fromAxis = std::acos(std::clamp(-c.z / dist, -1.0f, 1.0f));
    if (fromAxis - std::asin(radius / dist) > std::acos(cosWidest)) return {};
  }
  return paraboloidSphereBounds(c, radius, size).intersect(v.scissor);
}

// The culling a paraboloid half's tree does without (its builder assumes a linear projection),
// by bounding spheres: each traced reflector's view is narrowed to the reflector's image in
// its parent (scissor), reflections with no image there are dropped with their subtrees, and
// so are objects with none in the view that would draw them.
void cullOutsideHalf(const Scene& scene, ReflectionTree& tree, int size, float cosWidest) {
  std::vector<glm::vec3> centres(scene.objects.size());
  std::vector<float> radii(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    objectBoundingSphere(scene, scene.objects[i], centres[i], radii[i]);
    radii[i] = radii[i] * 1.001f + 1e-30f;  // never cull what rasterisation would still draw
  }
  for (std::size_t n = 1; n < tree.nodes.size(); ++n) {  // parents before children
    ReflectionNode& node = tree.nodes[n];
    if (node.status != NodeStatus::Rendered) continue;
    const ReflectionNode& parent = tree.nodes[static_cast<std::size_t>(node.parent)];
    const auto j = static_cast<std::size_t>(node.reflector);
    const PixelRect bounds =
        parent.status == NodeStatus::Rendered
            ? boundsInHalf(tree.viewOf(node.parent), centres[j], radii[j], size, cosWidest)
            : PixelRect{};
    if (bounds.empty()) {
      node.status = NodeStatus::Culled;  // with its subtree: PlanarTracer skips culled children
      node.reason = CullReason::OutsideFrustum;
      ++tree.nodes[static_cast<std::size_t>(node.parent)]
            .culled[static_cast<std::size_t>(CullReason::OutsideFrustum)];
      continue;
    }
    node.bounds = bounds;
    tree.views[static_cast<std::size_t>(node.view)].scissor = bounds;  // same grid, same texels
  }
  for (std::size_t n = 0; n < tree.nodes.size(); ++n) {
    if (tree.nodes[n].status != NodeStatus::Rendered) continue;
    TreeView& v = tree.views[static_cast<std::size_t>(tree.nodes[n].view)];
    std::erase_if(v.plain, [&](int object) {
      const auto i = static_cast<std::size_t>(object);
      return boundsInHalf(v, centres[i], radii[i], size, cosWidest).empty();
    });
  }
}

// The lookup of curved reflector `object`: the given choice, else chosen now.
CorrectionChoice correctionOf(const Scene& scene, int object, const CubeSettings& settings) {
  if (settings.lookups) {
    for (const CurvedLookup& l : *settings.lookups)
      if (l.object == object) return l.choice;
  }
  return chooseCorrection(scene, object, settings.correction, settings.envSize, settings.map);
}

}  // namespace

float envGlossLod(float sigma, float texelAngle) {
  // A box-filtered level L averages 2^L base texels: its blur is about half that width, so the
  // lobe's sigma matches the level where 2^L texels span 2 sigma.
  if (!(sigma > 0.0f) || !(texelAngle > 0.0f)) return 0.0f;
  return std::max(0.0f, std::log2(2.0f * sigma / texelAngle));
}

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
  Fnv1a h;
  h.value(scene.objects.size());
  for (const Object& o : scene.objects) {
    h.value(o.world);
    h.value(o.mesh);
    h.value(o.reflector);
    h.value(o.reflectivity);
    h.value(o.tint);
    h.value(o.roughness);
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

void CubeReflections::appendMaps(std::vector<ReflectionMap>& out) const {
  for (const Entry& e : mEntries) {
    for (int k = 0; k < 2; ++k) {
      ReflectionMap m;
      m.object = e.object;
      m.buffer = k;
      m.looked = e.complete == k;
      m.drawnThisFrame = e.drawn[static_cast<std::size_t>(k)];
      const auto slot = static_cast<std::size_t>(k);
      if (e.maps[slot].valid()) {
        m.kind = ReflectionMapKind::EnvCube;
        m.cube = &e.maps[slot];
        m.width = m.height = e.maps[slot].size();
      } else if (e.paraboloids[slot].valid()) {
        m.kind = ReflectionMapKind::EnvParaboloid;
        m.texture = &e.paraboloids[slot];
        m.width = e.paraboloids[slot].width();
        m.height = e.paraboloids[slot].height();
      } else {
        continue;  // not allocated (a failed update)
      }
      out.push_back(m);
    }
  }
}

std::size_t CubeReflections::bytes() const {
  std::size_t total = mFace.bytes() + mFaceTracer.bytes();
  for (const Entry& e : mEntries) {
    total += e.maps[0].bytes() + e.maps[1].bytes();
    for (const gl::Texture& t : e.paraboloids) {
      if (t.valid()) {
        total += static_cast<std::size_t>(t.width()) * static_cast<std::size_t>(t.height()) *
                 static_cast<std::size_t>(gl::bytesPerTexel(t.format()));
      }
    }
  }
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
  mDistanceReflectors = 0;
  mDistances = false;
  mMapsCompleted = 0;
}

std::vector<ReflectionInput> CubeReflections::inputsFrom(std::size_t objects, bool useSource) const {
  std::vector<ReflectionInput> inputs(objects);
  for (const Entry& e : mEntries) {
    const int index = useSource ? e.source : e.complete;
    if (index < 0) continue;
    ReflectionInput& in = inputs[static_cast<std::size_t>(e.object)];
    if (mMap == EnvMap::Paraboloid) {
      in.lookup = ReflectionLookup::Paraboloid;
      in.map = &e.paraboloids[static_cast<std::size_t>(index)];
    } else {
      in.lookup = ReflectionLookup::CubeMap;
      in.cube = &e.maps[static_cast<std::size_t>(index)];
    }
    in.env = e.env;
  }
  return inputs;
}

void CubeReflections::restartGeneration() {
  for (Entry& e : mEntries) {
    e.source = e.complete;
    e.nextFace = 0;
  }
}

Status CubeReflections::renderFace(const Scene& scene, const GpuScene& gpu, ForwardPass& forward,
                                   GpuTimeline& timeline, const CubeSettings& settings, Entry& e,
                                   int face, const std::vector<ReflectionInput>& previous) {
  const Object& reflector = scene.objects[static_cast<std::size_t>(e.object)];
  glm::vec3 centre;
  float radius = 0.0f;
  objectBoundingSphere(scene, reflector, centre, radius);
  // Inside the bounding sphere only the reflector itself could be seen (hidden, or around the
  // centre when it encloses it).
  const float znear = std::max(0.01f * radius, 1e-30f);
  const bool paraboloid = mMap == EnvMap::Paraboloid;
  TreeSettings tree;
  tree.width = tree.height = tree.mapWidth = tree.mapHeight = settings.envSize;
  tree.maxDepth = settings.maxDepth - 1;  // the face itself is the first bounce
  // Paraboloid halves: the tree's screen bounds and frusta assume a linear projection, so it
  // culls nothing there; cullOutsideHalf below does a coarser culling by bounding spheres.
  tree.culling = settings.culling && !paraboloid;
  tree.maxReflections = settings.maxReflections;
  View view = cubeFaceView(centre, paraboloid ? 4 : face, znear);
  if (paraboloid) view.viewMatrix = paraboloidViewMatrix(centre, face);
  ReflectionTree faceTree = buildReflectionTree(scene, view, tree);
  // The face is what the curved reflector reflects: a reflection view of level 1 for LOD, and
  // its tree's mirrored views one level deeper than their nodes say.
  for (TreeView& v : faceTree.views) v.pass.level += 1;
  if (paraboloid) {
    // Every view of the tree is projected onto the half's paraboloid after its (mirrored) view
    // matrix, texel for texel like the perspective views; a mirror's near plane becomes a clip
    // plane (no oblique paraboloid exists).
    const ParaboloidProjection projection = paraboloidProjection(settings.envSize, znear);
    for (TreeView& v : faceTree.views) {
      v.pass.paraboloid = projection;
      if (v.mirror) {
        v.pass.clipPlane = v.mirrorPlane;
        v.oblique = false;
      }
    }
    if (settings.culling) cullOutsideHalf(scene, faceTree, settings.envSize, projection.cosWidest);
  }
  // The reflector is hidden in its own map (its mirror views may see it again, deeper), unless
  // it encloses the map's centre (enclosesCentre).
  if (!e.enclosing) {
    std::vector<int>& plain = faceTree.views[0].plain;
    plain.erase(std::remove(plain.begin(), plain.end(), e.object), plain.end());
  }
  Status status = mFaceTracer.prepare(faceTree.planarReflectors.empty() ? 0 : tree.maxDepth,
                                      settings.envSize, settings.envSize);
  if (!status) return status;
  // Corrected lookups need the distances: every pass of the face writes alpha = radius /
  // distance from its eye, 0 for the background (infinitely far). The eye of the face's own
  // view is the centre; that of a mirrored view is the centre mirrored on its path, so the
  // mirrors seen in the face store what they show at its unfolded distance
  // (ForwardPass::setDistanceOutput). Off keeps the paper's maps as they were, alpha 1. The
  // main view and the other methods write alpha 1 again, however this ends.
  const bool distances = mDistances;
  struct ResetDistanceOutput {
    ForwardPass& pass;
    ~ResetDistanceOutput() { pass.setDistanceOutput(std::nullopt); }
  } reset{forward};
  if (distances) forward.setDistanceOutput(std::max(e.env.radius, 1e-30f));
  std::vector<std::pair<int, int>> marks(faceTree.nodes.size(), {-1, -1});
  FrameContext ctx{scene, gpu, faceTree, forward, timeline,
                   glm::vec4(scene.background, distances ? 0.0f : 1.0f), marks, &previous};
  mFaceTracer.render(ctx, mFace);
  const auto building = static_cast<std::size_t>(e.source == 0 ? 1 : 0);
  if (paraboloid) {
    e.paraboloids[building].copyFrom(mFace.color(), face * settings.envSize, 0);
  } else {
    e.maps[building].copyFace(face, mFace.color());
  }
  return Ok{};
}

Status CubeReflections::update(const Scene& scene, std::uint64_t sceneHash, const GpuScene& gpu,
                               ForwardPass& forward, GpuTimeline& timeline,
                               const CubeSettings& settings) {
  mFacesRendered = 0;
  mMapsCompleted = 0;
  mMipsGenerated = 0;
  std::vector<int> curved;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (traceableCurved(scene, scene.objects[i])) curved.push_back(static_cast<int>(i));
  if (settings.maxDepth <= 0 || curved.empty()) {
    release();
    mInputs.assign(scene.objects.size(), ReflectionInput{});
    return Ok{};
  }
  const bool paraboloid = settings.map == EnvMap::Paraboloid;
  if (settings.envSize < 1) {
    return makeError("cube map size " + std::to_string(settings.envSize) +
                     " is invalid: use a positive number of texels");
  }
  if (paraboloid && settings.envSize < kMinParaboloidSize) {
    return makeError("paraboloid map size " + std::to_string(settings.envSize) +
                     " is too small: use at least " + std::to_string(kMinParaboloidSize) +
                     " texels");
  }
  if (settings.update == EnvUpdate::TimeSliced && settings.slice < 1) {
    return makeError("environment map slice " + std::to_string(settings.slice) +
                     " is invalid: render at least 1 face per frame");
  }

  // The set of curved reflectors, the parameterization or the size changed: new maps, nothing
  // complete yet.
  // Glossy curved reflectors need prefiltered maps (a mipmap chain); perfect mirrors do not.
  bool mipmapped = false;
  if (settings.gloss) {
    for (int object : curved)
      mipmapped |= scene.objects[static_cast<std::size_t>(object)].roughness > 0.0f;
  }
  int levels = 1;
  while (mipmapped && (settings.envSize >> levels) > 0) ++levels;
  bool same = curved.size() == mEntries.size() && settings.envSize == mEnvSize &&
              settings.map == mMap && mipmapped == mMipmapped;
  for (std::size_t i = 0; same && i < curved.size(); ++i) same = mEntries[i].object == curved[i];
  if (!same) {
    mEntries.clear();
    mMap = settings.map;
    mMipmapped = mipmapped;
    for (int object : curved) {
      Entry e;
      e.object = object;
      for (int k = 0; k < 2; ++k) {
        const std::string label = std::to_string(object) + "/" + std::to_string(k);
        if (paraboloid) {
          gl::TextureDesc desc;
          desc.width = 2 * settings.envSize;
          desc.height = settings.envSize;
          desc.format = gl::TextureFormat::RGBA16F;
          desc.levels = mipmapped ? levels + 1 : 1;  // 2N x N: one level more than N x N
          desc.label = "paraboloid map " + label;
          Result<gl::Texture> map = gl::Texture::create2D(desc);
          if (!map) return map.error();
          e.paraboloids[static_cast<std::size_t>(k)] = std::move(map).value();
        } else {
          Result<gl::CubeTexture> map = gl::CubeTexture::create(
              settings.envSize, gl::TextureFormat::RGBA16F, "cube map " + label, levels);
          if (!map) return map.error();
          e.maps[static_cast<std::size_t>(k)] = std::move(map).value();
        }
      }
      mEntries.push_back(std::move(e));
    }
    mEnvSize = settings.envSize;
    mStateHash = 0;
  }

  // Where each map is looked up from, and how (transforms may have changed since last frame).
  mBoxReflectors = 0;
  mDistanceReflectors = 0;
  for (Entry& e : mEntries) {
    const Object& reflector = scene.objects[static_cast<std::size_t>(e.object)];
    objectBoundingSphere(scene, reflector, e.env.centre, e.env.radius);
    e.enclosing = enclosesCentre(scene, reflector, e.env.centre);
    const CorrectionChoice choice = correctionOf(scene, e.object, settings);
    e.env.correction = choice.correction;
    if (choice.correction == EnvCorrection::Box) {
      e.env.box = *reflector.proxyBox;
      ++mBoxReflectors;
    }
    mDistanceReflectors += choice.correction == EnvCorrection::Distance;
    e.env.lod = 0.0f;
    if (mMipmapped)
      e.env.lod = envGlossLod(glossLobeSigma(reflector.roughness), envTexelAngle(mEnvSize, mMap));
  }
  // Corrected lookups need every map's distances (a face looks the others up too).
  mDistances = mBoxReflectors + mDistanceReflectors > 0;

  // Anything visible changed: regenerate for maxDepth generations from what is there.
  Fnv1a h;
  h.value(sceneHash);
  h.value(settings.envSize);  // field by field: the struct's padding is not initialised
  h.value(settings.maxDepth);
  h.value(settings.culling);
  h.value(settings.maxReflections);
  h.value(settings.settingsHash);
  // The faces look the other reflectors' maps up with these.
  for (const Entry& e : mEntries) {
    h.value(e.env.correction);
    if (e.env.correction == EnvCorrection::Box) h.value(e.env.box);
  }
  h.value(settings.map);
  h.value(mDistances);
  if (h.h != mStateHash || !same) {
    mStateHash = h.h;
    mPending = settings.maxDepth;
    mGenerations = 0;
    restartGeneration();
  }

  for (Entry& e : mEntries) e.drawn = {};  // appendMaps tells this frame's from reused ones
  // This frame's faces: a whole generation (what is left of one) or a slice of it.
  const int perMap = facesPerMap();
  const int perGeneration = perMap * static_cast<int>(mEntries.size());
  int budget = 0;
  if (settings.update == EnvUpdate::EveryFrame) {
    restartGeneration();  // a whole generation every frame, even after a partial one
    budget = perGeneration;
  } else if (mPending > 0) {
    int done = 0;
    for (const Entry& e : mEntries) done += e.nextFace;
    budget = settings.update == EnvUpdate::TimeSliced ? settings.slice : perGeneration - done;
  }

  if (budget > 0) {
    Status status = mFace.resize(settings.envSize, settings.envSize);
    if (!status) return status;
  }
  // What the faces see of the curved reflectors: the maps complete when the generation began
  // (double buffering), so every face of a generation sees the same maps however it is sliced.
  std::vector<ReflectionInput> previous = inputsFrom(scene.objects.size(), true);
  while (budget > 0) {
    auto it = std::find_if(mEntries.begin(), mEntries.end(),
                           [&](const Entry& e) { return e.nextFace < perMap; });
    SPECULA_CHECK(it != mEntries.end());
    const int facePass = timeline.beginPass(PassKind::EnvFace, -1, it->object, it->nextFace);
    it->drawn[it->source == 0 ? 1 : 0] = true;  // renderFace's building map
    Status status = renderFace(scene, gpu, forward, timeline, settings, *it, it->nextFace, previous);
    if (!status) return status;
    timeline.endPass(facePass);
    ++mFacesRendered;
    --budget;
    if (++it->nextFace == perMap) {  // this map is complete: the frame's views see it now
      it->complete = it->source == 0 ? 1 : 0;
      if (mMipmapped) {  // prefilter the completed map for the glossy lookups
        const int mipPass = timeline.beginPass(PassKind::EnvMips, -1, it->object);
        if (mMap == EnvMap::Paraboloid) {
          it->paraboloids[static_cast<std::size_t>(it->complete)].generateMipmaps();
        } else {
          it->maps[static_cast<std::size_t>(it->complete)].generateMipmaps();
        }
        timeline.endPass(mipPass);
        ++mMipsGenerated;
      }
      ++mMapsCompleted;
    }
    if (std::all_of(mEntries.begin(), mEntries.end(),
                    [&](const Entry& e) { return e.nextFace == perMap; })) {
      restartGeneration();
      mPending = std::max(mPending - 1, 0);
      ++mGenerations;
      if (mPending == 0 && settings.update != EnvUpdate::EveryFrame) break;
      previous = inputsFrom(scene.objects.size(), true);
    }
  }
  gl::applyPipelineState({});  // no scissor or clip distance left behind for the main view

  mInputs = inputsFrom(scene.objects.size(), false);
  return Ok{};
}

}  // namespace specula
