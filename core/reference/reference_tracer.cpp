// The Embree reference ray tracer (see reference_tracer.h). Shading follows core/SHADING.md
// line by line; where this file and that document disagree, this file has a bug.
//
// Sections: geometry preparation · Embree scene · texture level of detail · shading · tracing ·
// the image loop · mask.
#include "core/reference/reference_tracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/base/check.h"
#include "core/base/limits.h"
#include "core/scene/mipmapped_images.h"
#include "core/trace/texture_sampling.h"

namespace specula {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// One object's triangles in world space, as Embree and the shader need them.
struct TracedObject {
  int object = -1;
  const Material* material = nullptr;
  const Mesh* mesh = nullptr;
  std::vector<glm::vec3> positions;  // world
  std::vector<glm::vec3> normals;    // world, normalised (normal matrix applied)
  ReflectorClass reflector = ReflectorClass::None;
  float reflectivity = 0.0f;
  float roughness = 0.0f;
  glm::vec3 tint{1.0f};
  glm::vec3 planeNormal{0.0f, 1.0f, 0.0f};
  bool cullBackFaces = true;
  // sign(det(mat3(world))): a mirroring world matrix flips the winding, and the front face
  // stays the one the local normals point to (core/SHADING.md "Visibility and faces").
  float winding = 1.0f;
  glm::mat3 baseColorTransform{1.0f};  // KHR_texture_transform matrices, computed once
  glm::mat3 emissiveTransform{1.0f};
};

// Small deterministic random numbers (PCG-style hash), so every run gives the same image.
struct Rng {
  std::uint32_t state;
  explicit Rng(std::uint32_t seed) : state(seed * 747796405u + 2891336453u) {}
  float next() {
    state = state * 747796405u + 2891336453u;
    std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    word = (word >> 22u) ^ word;
    return static_cast<float>(word >> 8) * (1.0f / 16777216.0f);
  }
};

std::uint32_t hashPixel(int x, int y, int sample) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 73856093u ^
                    static_cast<std::uint32_t>(y) * 19349663u ^
                    static_cast<std::uint32_t>(sample) * 83492791u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return h;
}

// A ray cone (Akenine-Moller et al., "Texture Level of Detail Strategies for Real-Time Ray
// Tracing", Ray Tracing Gems, 2019, ch. 20): the width of a pixel's footprint across the ray
// and how fast it grows with distance. It chooses texture mip levels as GL's derivatives do.
struct RayCone {
  float width = 0.0f;   // world units, at the ray's origin
  float spread = 0.0f;  // radians: width gained per unit of distance
  RayCone at(float distance) const { return {width + spread * distance, spread}; }
};

}  // namespace

struct ReferenceTracer::Impl {
  const Scene* scene = nullptr;
  RTCDevice device = nullptr;
  RTCScene rtcScene = nullptr;
  std::vector<TracedObject> objects;  // index = Embree geometry id
  std::vector<PlacedLight> lights;
  float sceneRadius = 1.0f;
  double buildSeconds = 0.0;
  std::vector<TracedTexture> images;  // Scene::images decoded, with mip chains where sampled so

  ~Impl() {
    if (rtcScene) rtcReleaseScene(rtcScene);
    if (device) rtcReleaseDevice(device);
  }

  glm::vec3 trace(const glm::vec3& origin, const glm::vec3& dir, RayCone cone, int depth,
                  Rng& rng, int glossSamples, std::uint64_t& rays, int& deepest, int bounce,
                  float tnear, float tfar, int* firstObject) const;
  // `cone` is the ray's cone at the hit point p.
  glm::vec3 shade(const TracedObject& o, unsigned prim, float u, float v, const glm::vec3& p,
                  const glm::vec3& dir, RayCone cone, int depth, Rng& rng, int glossSamples,
                  std::uint64_t& rays, int& deepest, int bounce) const;
  glm::vec4 texture(const TracedObject& o, const TextureRef& ref, const glm::mat3& transform,
                    unsigned prim, float u, float v, const glm::vec3& dir, float coneWidth) const;
};

// ---------------------------------------------------------------------------------------------
// Embree scene

namespace {

// Rejects hits on the back of single-sided triangles, as the rasterizer culls them.
void backFaceFilter(const RTCFilterFunctionNArguments* args) {
  const auto* o = static_cast<const TracedObject*>(args->geometryUserPtr);
  if (!o->cullBackFaces) return;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const auto& idx = o->mesh->indices;
    const glm::vec3& a = o->positions[idx[3 * prim]];
    const glm::vec3& b = o->positions[idx[3 * prim + 1]];
    const glm::vec3& c = o->positions[idx[3 * prim + 2]];
    const glm::vec3 face = o->winding * glm::cross(b - a, c - a);  // SHADING.md: g
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    if (glm::dot(face, d) >= 0.0f) args->valid[i] = 0;
  }
}

}  // namespace

ReferenceTracer::ReferenceTracer(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
ReferenceTracer::~ReferenceTracer() = default;

Result<std::unique_ptr<ReferenceTracer>> ReferenceTracer::create(const Scene& scene) {
  const auto buildStart = std::chrono::steady_clock::now();
  auto impl = std::make_unique<Impl>();
  impl->scene = &scene;
  impl->device = rtcNewDevice(nullptr);
  if (!impl->device) return makeError("Embree: cannot create a device");
  impl->rtcScene = rtcNewScene(impl->device);
  rtcSetSceneBuildQuality(impl->rtcScene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(impl->rtcScene, RTC_SCENE_FLAG_ROBUST);

  glm::vec3 lo, hi;
  scene.worldBounds(lo, hi);
  impl->sceneRadius = std::max(0.5f * glm::length(hi - lo), 1e-30f);
  impl->lights = scene.placedLights();
  const std::vector<bool> mipmapped = mipmappedImages(scene);
  impl->images.reserve(scene.images.size());
  for (std::size_t i = 0; i < scene.images.size(); ++i)
    impl->images.push_back(makeTracedTexture(scene.images[i], mipmapped[i]));

  impl->objects.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& obj = scene.objects[i];
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(obj.mesh)];
    TracedObject t;
    t.object = static_cast<int>(i);
    t.mesh = &mesh;
    t.material = &scene.materialOf(mesh);
    t.reflector = obj.reflector;
    t.reflectivity = obj.reflector == ReflectorClass::None ? 0.0f : obj.reflectivity;
    t.roughness = obj.roughness;
    t.tint = obj.tint;
    t.planeNormal = obj.planeNormal;
    t.cullBackFaces = !t.material->doubleSided;
    t.baseColorTransform = t.material->baseColorTexture.transform.matrix();
    t.emissiveTransform = t.material->emissiveTexture.transform.matrix();
    // Objects with a singular world matrix are not drawn (core/SHADING.md).
    const float det = glm::determinant(glm::mat3(obj.world));
    if (!std::isfinite(det) || det == 0.0f) continue;
    t.winding = det > 0.0f ? 1.0f : -1.0f;
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(obj.world)));
    t.positions.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions)
      t.positions.push_back(glm::vec3(obj.world * glm::vec4(p, 1.0f)));
    // Transformed but not normalised: SHADING.md interpolates first, then normalises.
    t.normals.reserve(mesh.normals.size());
    for (const glm::vec3& n : mesh.normals) t.normals.push_back(normalMatrix * n);
    impl->objects.push_back(std::move(t));
  }
  // Geometry buffers point into `objects`, which no longer grows.
  for (std::size_t i = 0; i < impl->objects.size(); ++i) {
    TracedObject& t = impl->objects[i];
    RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree reads vertices 16 bytes at a time: the shared buffer needs 4 bytes of padding
    // after the last vec3, so give it its own padded copy.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
        t.positions.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
        t.mesh->indices.size() / 3));
    if (!vertices || !indices) {
      rtcReleaseGeometry(geom);
      return makeError("Embree: cannot allocate geometry buffers for " + t.mesh->name);
    }
    std::memcpy(vertices, t.positions.data(), t.positions.size() * sizeof(glm::vec3));
    std::memcpy(indices, t.mesh->indices.data(), t.mesh->indices.size() * sizeof(unsigned));
    rtcSetGeometryUserData(geom, &t);
    rtcSetGeometryIntersectFilterFunction(geom, backFaceFilter);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl->rtcScene, geom, static_cast<unsigned>(i));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl->rtcScene);
  if (rtcGetDeviceError(impl->device) != RTC_ERROR_NONE)
    return makeError("Embree: building the scene failed");
  impl->buildSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - buildStart).count();
  return std::unique_ptr<ReferenceTracer>(new ReferenceTracer(std::move(impl)));
}

// ---------------------------------------------------------------------------------------------
// Texture level of detail: GL's lambda from the ray cone (texture_sampling.h samples).

namespace {

glm::vec2 uvFor(const Mesh& mesh, const TextureRef& ref, unsigned i0, unsigned i1, unsigned i2,
                float u, float v) {
  const int set = ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
  const auto& uvs = set == 1 ? mesh.uv1 : mesh.uv0;
  if (uvs.empty()) return glm::vec2(0.0f);
  return (1.0f - u - v) * uvs[i0] + u * uvs[i1] + v * uvs[i2];
}

// GL's lambda for a cone of `width` meeting the triangle's plane (unit normal `faceUnit`)
// along `dir` (Ray Tracing Gems ch. 20, eq. 34): log2 of the footprint's long axis,
// width / |n . d|, in level-0 texels, at the triangle's texel density sqrt(texel area / world
// area). -infinity (magnification) for a zero width or a triangle without texel area.
float textureLod(const Mesh& mesh, const glm::vec3 (&positions)[3], const TextureRef& ref,
                 const glm::mat3& transform, const unsigned (&idx)[3], const LinearImage& base,
                 const glm::vec3& faceUnit, const glm::vec3& dir, float width) {
  const int set = ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
  const auto& uvs = set == 1 ? mesh.uv1 : mesh.uv0;
  if (uvs.empty() || !(width > 0.0f)) return -std::numeric_limits<float>::infinity();
  glm::vec2 t[3];
  for (int k = 0; k < 3; ++k) t[k] = glm::vec2(transform * glm::vec3(uvs[idx[k]], 1.0f));
  const glm::vec2 e1 = t[1] - t[0], e2 = t[2] - t[0];
  const float texelArea = static_cast<float>(base.width) * static_cast<float>(base.height) *
                          std::abs(e1.x * e2.y - e1.y * e2.x);
  const float worldArea = glm::length(glm::cross(positions[1] - positions[0], positions[2] - positions[0]));
  if (!(texelArea > 0.0f) || !(worldArea > 0.0f)) return -std::numeric_limits<float>::infinity();
  const float cosine = std::max(std::abs(glm::dot(faceUnit, dir)), 1e-6f);
  return 0.5f * std::log2(texelArea / worldArea) + std::log2(width / cosine);
}

// The surface's signed curvature across a triangle from its vertex normals: the mean over the
// edges of (n_j - n_i) . (p_j - p_i) / |p_j - p_i|^2, which is exactly 1 / r on a sphere of
// radius r (> 0 convex, < 0 concave). An estimate: the tracer knows no curvature beyond these.
float curvature(const glm::vec3 (&p)[3], const glm::vec3 (&n)[3]) {
  float sum = 0.0f;
  int edges = 0;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const glm::vec3 dp = p[j] - p[i];
    const float len2 = glm::dot(dp, dp);
    const float ni = glm::length(n[i]), nj = glm::length(n[j]);
    if (!(len2 > 0.0f) || !(ni > 0.0f) || !(nj > 0.0f)) continue;
    sum += glm::dot(n[j] / nj - n[i] / ni, dp) / len2;
    ++edges;
  }
  return edges > 0 ? sum / static_cast<float>(edges) : 0.0f;
}

// A direction in the Phong lobe of core/SHADING.md "Glossy lobe" around `axis`.
glm::vec3 sampleLobe(const glm::vec3& axis, float roughness, Rng& rng) {
  const float alpha = std::max(roughness * roughness, 1e-4f);
  const float exponent = 2.0f / (alpha * alpha) - 2.0f;
  const float cosTheta = std::pow(std::max(rng.next(), 1e-12f), 1.0f / (exponent + 1.0f));
  const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  const float phi = 2.0f * kPi * rng.next();
  const glm::vec3 helper = std::abs(axis.x) > 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 t = glm::normalize(glm::cross(helper, axis));
  const glm::vec3 b = glm::cross(axis, t);
  return glm::normalize(sinTheta * std::cos(phi) * t + sinTheta * std::sin(phi) * b +
                        cosTheta * axis);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Shading

glm::vec4 ReferenceTracer::Impl::texture(const TracedObject& o, const TextureRef& ref,
                                         const glm::mat3& transform, unsigned prim, float u,
                                         float v, const glm::vec3& dir, float coneWidth) const {
  if (!ref.valid() || ref.image >= static_cast<int>(images.size())) return glm::vec4(1.0f);
  const TracedTexture& tex = images[static_cast<std::size_t>(ref.image)];
  if (tex.levels.empty()) return glm::vec4(1.0f);
  const Mesh& mesh = *o.mesh;
  const unsigned idx[3] = {mesh.indices[3 * prim], mesh.indices[3 * prim + 1],
                           mesh.indices[3 * prim + 2]};
  const glm::vec3 positions[3] = {o.positions[idx[0]], o.positions[idx[1]], o.positions[idx[2]]};
  const glm::vec3 face = glm::cross(positions[1] - positions[0], positions[2] - positions[0]);
  const float faceLength = glm::length(face);
  // Only minification needs the footprint: a sampler without one skips the arithmetic.
  const bool needsLod = ref.magFilter != ref.minFilter || ref.mipmap != MipmapFilter::None;
  const float lambda = needsLod && faceLength > 0.0f
                           ? textureLod(mesh, positions, ref, transform, idx, tex.levels[0],
                                        face / faceLength, dir, coneWidth)
                           : -std::numeric_limits<float>::infinity();
  const glm::vec2 uv = glm::vec2(transform * glm::vec3(uvFor(mesh, ref, idx[0], idx[1], idx[2], u, v), 1.0f));
  return sampleTexture(tex, ref, uv, lambda);
}

glm::vec3 ReferenceTracer::Impl::shade(const TracedObject& o, unsigned prim, float u, float v,
                                       const glm::vec3& p, const glm::vec3& dir, RayCone cone,
                                       int depth, Rng& rng, int glossSamples,
                                       std::uint64_t& rays, int& deepest, int bounce) const {
  const Mesh& mesh = *o.mesh;
  const Material& m = *o.material;
  const unsigned i0 = mesh.indices[3 * prim], i1 = mesh.indices[3 * prim + 1],
                 i2 = mesh.indices[3 * prim + 2];
  const float w = 1.0f - u - v;

  glm::vec4 albedo = m.baseColorFactor * texture(o, m.baseColorTexture, o.baseColorTransform,
                                                 prim, u, v, dir, std::abs(cone.width));
  if (!mesh.colors.empty()) albedo *= w * mesh.colors[i0] + u * mesh.colors[i1] + v * mesh.colors[i2];
  const glm::vec3 a = glm::vec3(albedo);
  if (m.unlit) return a;

  glm::vec3 emission = m.emissiveFactor * m.emissiveStrength;
  if (m.emissiveTexture.valid())
    emission *= glm::vec3(texture(o, m.emissiveTexture, o.emissiveTransform, prim, u, v, dir,
                                  std::abs(cone.width)));

  const glm::vec3& pa = o.positions[i0];
  const glm::vec3 face = o.winding * glm::cross(o.positions[i1] - pa, o.positions[i2] - pa);
  const bool backFacing = glm::dot(face, dir) > 0.0f;
  glm::vec3 n = w * o.normals[i0] + u * o.normals[i1] + v * o.normals[i2];
  const float len = glm::length(n);
  n = len > 0.0f ? n / len : glm::normalize(face);
  if (backFacing) n = -n;  // only double-sided faces get here: the filter culls the others

  glm::vec3 irradiance(0.0f);
  for (const PlacedLight& pl : lights) {
    const Light& l = pl.light;
    glm::vec3 toLight;
    float attenuation = 1.0f;
    if (l.type == LightType::Directional) {
      toLight = -pl.direction;
    } else {
      const glm::vec3 d = pl.position - p;
      const float dist2 = glm::dot(d, d);
      const float dist = std::sqrt(dist2);
      toLight = dist > 0.0f ? d / dist : glm::vec3(0.0f, 1.0f, 0.0f);
      attenuation = 1.0f / std::max(dist2, 1e-8f);
      if (l.range > 0.0f) {
        const float ratio = dist / l.range;
        const float window = std::clamp(1.0f - ratio * ratio * ratio * ratio, 0.0f, 1.0f);
        attenuation *= window * window;
      }
      if (l.type == LightType::Spot) {
        const float cosOuter = std::cos(l.outerConeAngle), cosInner = std::cos(l.innerConeAngle);
        const float t = std::clamp((glm::dot(pl.direction, -toLight) - cosOuter) /
                                       std::max(1e-4f, cosInner - cosOuter),
                                   0.0f, 1.0f);
        attenuation *= t * t;
      }
    }
    irradiance += l.color * l.intensity * attenuation * std::max(0.0f, glm::dot(n, toLight));
  }
  const glm::vec3 diffuse = scene->ambient + irradiance / kPi;
  glm::vec3 radiance = emission + (1.0f - o.reflectivity) * a * diffuse;

  if (o.reflectivity <= 0.0f || depth <= 0) return radiance;
  // Planar reflectors mirror in their fitted plane and only from the side they face;
  // curved ones mirror about the interpolated normal.
  glm::vec3 mirrorNormal = n;
  if (o.reflector == ReflectorClass::Planar) {
    if (glm::dot(dir, o.planeNormal) >= 0.0f) return radiance;
    mirrorNormal = o.planeNormal;
  }
  const glm::vec3 mirrored = glm::reflect(dir, mirrorNormal);
  // Offset along the geometric normal, on the side the reflected ray leaves, by an amount
  // relative to the coordinates' magnitude so that 1 mm and 10 km scenes behave alike.
  const float faceLength = glm::length(face);
  const glm::vec3 faceUnit = faceLength > 0.0f ? face / faceLength : n;
  const float magnitude = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1e-3f * sceneRadius});
  const float eps = 2e-5f * magnitude;
  // The reflected cone starts with the footprint here; a planar mirror keeps its spread (the
  // unfolded view goes on growing as the mirrored camera's), a curved one turns neighbouring
  // rays apart by twice the normal's turn across the footprint (Ray Tracing Gems ch. 20).
  RayCone reflectedCone{cone.width, cone.spread};
  if (o.reflector == ReflectorClass::Curved) {
    const glm::vec3 ps[3] = {o.positions[i0], o.positions[i1], o.positions[i2]};
    const glm::vec3 ns[3] = {o.normals[i0], o.normals[i1], o.normals[i2]};
    reflectedCone.spread += 2.0f * curvature(ps, ns) * std::abs(cone.width);
  }

  glm::vec3 reflected(0.0f);
  const bool glossy = o.roughness > 0.0f && glossSamples > 0;
  const int samples = glossy ? glossSamples : 1;
  for (int s = 0; s < samples; ++s) {
    glm::vec3 r = glossy ? sampleLobe(mirrored, o.roughness, rng) : mirrored;
    // A lobe sample under the surface falls back to the mirror direction.
    if (glm::dot(r, mirrorNormal) <= 0.0f) r = mirrored;
    const glm::vec3 origin = p + (glm::dot(faceUnit, r) >= 0.0f ? eps : -eps) * faceUnit;
    reflected += trace(origin, r, reflectedCone, depth - 1, rng, glossSamples, rays, deepest,
                       bounce + 1, 0.0f, std::numeric_limits<float>::infinity(), nullptr);
  }
  reflected /= static_cast<float>(samples);
  return radiance + o.reflectivity * o.tint * a * reflected;
}

// ---------------------------------------------------------------------------------------------
// Tracing

glm::vec3 ReferenceTracer::Impl::trace(const glm::vec3& origin, const glm::vec3& dir,
                                       RayCone cone, int depth, Rng& rng, int glossSamples,
                                       std::uint64_t& rays, int& deepest, int bounce, float tnear,
                                       float tfar, int* firstObject) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x;
  rh.ray.org_y = origin.y;
  rh.ray.org_z = origin.z;
  rh.ray.dir_x = dir.x;
  rh.ray.dir_y = dir.y;
  rh.ray.dir_z = dir.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(rtcScene, &context, &rh);
  ++rays;
  deepest = std::max(deepest, bounce);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return scene->background;
  const TracedObject& o = objects[rh.hit.geomID];
  if (firstObject) *firstObject = o.reflector != ReflectorClass::None ? o.object : -1;
  const glm::vec3 p = origin + rh.ray.tfar * dir;
  return shade(o, rh.hit.primID, rh.hit.u, rh.hit.v, p, dir, cone.at(rh.ray.tfar), depth, rng,
               glossSamples, rays, deepest, bounce);
}

glm::vec3 ReferenceTracer::trace(const glm::vec3& origin, const glm::vec3& direction,
                                 int depth) const {
  Rng rng(1u);
  std::uint64_t rays = 0;
  int deepest = 0;
  return mImpl->trace(origin, direction, RayCone{}, depth, rng, 16, rays, deepest, 0, 0.0f,
                      std::numeric_limits<float>::infinity(), nullptr);
}

namespace {

// The primary ray's cone: a pixel's angular size, atan(2 tan(yfov / 2) / height) on the view
// axis (Ray Tracing Gems ch. 20, eq. 30), times cos(theta) off it, where a pixel of the flat
// image plane subtends less; the width grows from the eye, so at the near-plane origin it is
// already spread * |origin - eye|. Orthographic: a constant width of one pixel.
RayCone primaryCone(const View& view, int height, const glm::vec3& origin, const glm::vec3& dir,
                    const glm::vec3& eye, const glm::vec3& forward) {
  const Camera& c = view.camera;
  const float h = static_cast<float>(height);
  if (!c.perspective) return {2.0f * c.ymag / h, 0.0f};
  const float spread = std::atan(2.0f * std::tan(0.5f * c.yfov) / h) * std::max(glm::dot(dir, forward), 0.0f);
  return {spread * glm::length(origin - eye), spread};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The image loop

void primaryRay(const View& view, int width, int height, float px, float py, glm::vec3& origin,
                glm::vec3& direction) {
  const Camera& c = view.camera;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float ndcX = 2.0f * px / static_cast<float>(width) - 1.0f;
  const float ndcY = 1.0f - 2.0f * py / static_cast<float>(height);
  const glm::mat4 toWorld = glm::inverse(view.viewMatrix);
  if (c.perspective) {
    const float tanY = std::tan(0.5f * c.yfov);
    // The point on the near plane: rays start there, as the rasterizer clips at znear.
    const glm::vec3 nearPoint(ndcX * tanY * aspect * c.znear, ndcY * tanY * c.znear, -c.znear);
    origin = glm::vec3(toWorld * glm::vec4(nearPoint, 1.0f));
    direction = glm::normalize(glm::vec3(toWorld * glm::vec4(nearPoint, 0.0f)));
  } else {
    const glm::vec3 nearPoint(ndcX * c.ymag * aspect, ndcY * c.ymag, -c.znear);
    origin = glm::vec3(toWorld * glm::vec4(nearPoint, 1.0f));
    direction = glm::normalize(glm::vec3(toWorld * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f)));
  }
}

Result<ReferenceResult> ReferenceTracer::render(const View& view,
                                                const ReferenceSettings& settings) const {
  if (settings.width < 1 || settings.height < 1 || settings.width > kMaxImageSize ||
      settings.height > kMaxImageSize)
    return makeError("reference: image size must be between 1x1 and " +
                     std::to_string(kMaxImageSize) + "x" + std::to_string(kMaxImageSize));
  if (settings.depth < 0 || settings.depth > kMaxReflectionDepth)
    return makeError("reference: depth must be between 0 and " +
                     std::to_string(kMaxReflectionDepth));
  if (settings.samplesPerPixel < 1 || settings.samplesPerPixel > 4096)
    return makeError("reference: samples per pixel must be between 1 and 4096");

  const int w = settings.width, h = settings.height;
  ReferenceResult result;
  result.image = Image(w, h);
  result.mask.width = w;
  result.mask.height = h;
  result.mask.reflector.assign(static_cast<std::size_t>(w) * h, 0);
  result.mask.pathDepth.assign(static_cast<std::size_t>(w) * h, 0);

  // Perspective depth limit: zfar is a view-space depth, so along a ray it is zfar / cos.
  const Camera& cam = view.camera;
  const glm::vec3 forward = -glm::vec3(glm::inverse(view.viewMatrix)[2]);
  const glm::vec3 eye = glm::vec3(glm::inverse(view.viewMatrix)[3]);
  std::atomic<std::uint64_t> rays{0};
  std::atomic<int> rowsDone{0};
  std::atomic<bool> cancelled{false};
  std::mutex progressMutex;
  const auto start = std::chrono::steady_clock::now();
  const int spp = settings.samplesPerPixel;
  const int strata = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(spp))));

  tbb::parallel_for(tbb::blocked_range<int>(0, h, 1), [&](const tbb::blocked_range<int>& rows) {
    std::uint64_t localRays = 0;
    for (int y = rows.begin(); y != rows.end(); ++y) {
      if (settings.cancel && settings.cancel->load()) {
        cancelled = true;
        return;
      }
      // Primary rays go to Embree 16 at a time (one packet per 16 pixels of a row and
      // sample): coherent packets trace about 3x faster than single rays on this CPU
      // (rtcIntersect16 against rtcIntersect1, measured on a mirror scene). Reflected rays are incoherent and go one by one.
      for (int x0 = 0; x0 < w; x0 += 16) {
        const int lanes = std::min(16, w - x0);
        glm::vec3 sum[16];
        int deepest[16] = {};
        int first[16];
        for (int lane = 0; lane < 16; ++lane) {
          sum[lane] = glm::vec3(0.0f);
          first[lane] = -1;
        }
        for (int s = 0; s < spp; ++s) {
          RTCRayHit16 packet;
          int valid[16];
          glm::vec3 origins[16], dirs[16];
          Rng rngs[16] = {Rng(0), Rng(0), Rng(0), Rng(0), Rng(0), Rng(0), Rng(0), Rng(0),
                          Rng(0), Rng(0), Rng(0), Rng(0), Rng(0), Rng(0), Rng(0), Rng(0)};
          for (int lane = 0; lane < 16; ++lane) {
            valid[lane] = lane < lanes ? -1 : 0;
            const int x = x0 + std::min(lane, lanes - 1);
            rngs[lane] = Rng(hashPixel(x, y, s));
            float jx = 0.5f, jy = 0.5f;
            if (spp > 1) {
              jx = (static_cast<float>(s % strata) + rngs[lane].next()) / static_cast<float>(strata);
              jy = (static_cast<float>((s / strata) % strata) + rngs[lane].next()) /
                   static_cast<float>(strata);
            }
            primaryRay(view, w, h, static_cast<float>(x) + jx, static_cast<float>(y) + jy,
                       origins[lane], dirs[lane]);
            // The far plane as the rasterizer's projection has it (core/render/frame/projection.h):
            // perspective zfar <= znear is infinite; orthographic falls back to 1e4.
            float tfar = std::numeric_limits<float>::infinity();
            if (cam.perspective && cam.zfar > cam.znear) {
              const float cosine = std::max(glm::dot(dirs[lane], forward), 1e-6f);
              tfar = (cam.zfar - cam.znear) / cosine;
            } else if (!cam.perspective) {
              tfar = (cam.zfar > cam.znear ? cam.zfar : 1.0e4f) - cam.znear;
            }
            packet.ray.org_x[lane] = origins[lane].x;
            packet.ray.org_y[lane] = origins[lane].y;
            packet.ray.org_z[lane] = origins[lane].z;
            packet.ray.dir_x[lane] = dirs[lane].x;
            packet.ray.dir_y[lane] = dirs[lane].y;
            packet.ray.dir_z[lane] = dirs[lane].z;
            packet.ray.tnear[lane] = 0.0f;
            packet.ray.tfar[lane] = tfar;
            packet.ray.time[lane] = 0.0f;
            packet.ray.mask[lane] = 0xFFFFFFFFu;
            packet.ray.id[lane] = static_cast<unsigned>(lane);
            packet.ray.flags[lane] = 0;
            packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
            packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
          }
          RTCIntersectContext context;
          rtcInitIntersectContext(&context);
          context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
          rtcIntersect16(valid, mImpl->rtcScene, &context, &packet);
          for (int lane = 0; lane < lanes; ++lane) {
            ++localRays;
            const unsigned geom = packet.hit.geomID[lane];
            if (geom == RTC_INVALID_GEOMETRY_ID) {
              sum[lane] += mImpl->scene->background;
              continue;
            }
            const TracedObject& o = mImpl->objects[geom];
            if (s == 0) first[lane] = o.reflector != ReflectorClass::None ? o.object : -1;
            const glm::vec3 p = origins[lane] + packet.ray.tfar[lane] * dirs[lane];
            const RayCone cone = primaryCone(view, h, origins[lane], dirs[lane], eye, forward);
            sum[lane] += mImpl->shade(o, packet.hit.primID[lane], packet.hit.u[lane],
                                      packet.hit.v[lane], p, dirs[lane],
                                      cone.at(packet.ray.tfar[lane]), settings.depth, rngs[lane],
                                      settings.glossSamples, localRays, deepest[lane], 0);
          }
        }
        for (int lane = 0; lane < lanes; ++lane) {
          const int x = x0 + lane;
          const std::size_t i = static_cast<std::size_t>(y) * w + x;
          result.image.at(x, y) = glm::vec4(sum[lane] / static_cast<float>(spp), 1.0f);
          result.mask.reflector[i] = first[lane] + 1;
          result.mask.pathDepth[i] = static_cast<std::uint8_t>(std::min(deepest[lane], 255));
        }
      }
      const int done = ++rowsDone;
      if (settings.progress && (done % 8 == 0 || done == h)) {
        std::lock_guard<std::mutex> lock(progressMutex);
        settings.progress(static_cast<float>(done) / static_cast<float>(h));
      }
    }
    rays += localRays;
  });
  if (cancelled) return makeError("reference: cancelled");
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.rays = rays.load();
  result.buildSeconds = mImpl->buildSeconds;
  return result;
}

// ---------------------------------------------------------------------------------------------
// Mask

Image ReferenceMask::toImage() const {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      image.at(x, y) = glm::vec4(static_cast<float>(reflector[i]), static_cast<float>(pathDepth[i]),
                                 reflector[i] > 0 ? 1.0f : 0.0f, 1.0f);
    }
  return image;
}

}  // namespace specula
