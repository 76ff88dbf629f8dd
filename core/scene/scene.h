// Scene: Specula's own description of what is drawn, independent of glTF and of GL. Loaded by
// core/scene/gltf_loader.h, drawn by core/render, traced by core/reference. Depends on GLM only.
//
// Sections: images and textures · materials and reflection parameters · meshes · nodes ·
// cameras · lights · animation · the Scene itself.
//
// Conventions: right-handed world space, metres (whatever unit the glTF uses), +Y up as in glTF.
// Matrices are column-major glm::mat4 mapping local to parent (Node) or local to world (Object).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace specula {

// ---------------------------------------------------------------------------------------------
// Images and textures

// Decoded 8-bit RGBA pixels, rows top to bottom as stored in the file. Colour textures hold
// sRGB-encoded values; the renderers decode them to linear before filtering (core/SHADING.md).
struct ImageData {
  std::string name;  // the URI, or "images[i]"
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes
};

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

// A glTF sampler's filters (core/SHADING.md "Texture filtering"). glTF's minFilter splits into
// the filter within a level and the mipmap mode: LINEAR_MIPMAP_NEAREST is
// {minFilter = Linear, mipmap = Nearest}. A sampler that leaves a filter undefined gets
// Linear with no mipmaps.
enum class TextureFilter { Nearest, Linear };
enum class MipmapFilter { None, Nearest, Linear };  // None: the base level only

// KHR_texture_transform, applied as uv' = offset + R(rotation) * (scale * uv).
struct TextureTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  // radians, counter-clockwise in UV space
  glm::vec2 scale{1.0f};
  int texCoord = -1;      // overrides TextureRef::texCoord when >= 0
  bool isIdentity() const {
    return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f);
  }
  glm::mat3 matrix() const;  // the 3x3 UV matrix above (column-major, homogeneous 2D)
};

struct TextureRef {
  int image = -1;  // index into Scene::images, -1 = none
  int texCoord = 0;
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
  TextureFilter magFilter = TextureFilter::Linear;
  TextureFilter minFilter = TextureFilter::Linear;
  MipmapFilter mipmap = MipmapFilter::None;  // minification between levels
  TextureTransform transform;
  bool valid() const { return image >= 0; }
  bool usesMipmaps() const { return valid() && mipmap != MipmapFilter::None; }
};

// ---------------------------------------------------------------------------------------------
// Materials and reflection parameters

enum class ReflectorClass { None, Planar, Curved };
const char* toString(ReflectorClass c);

// An axis-aligned box in world space, min < max on every axis.
struct Aabb {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

// What the user may force through {"specula": {...}} in a material's or node's extras.
// Every field is optional; a node's override wins over its material's.
struct ReflectorOverride {
  std::optional<ReflectorClass> reflector;  // "planar" | "curved" | "none"
  std::optional<float> reflectivity;        // 0..1
  std::optional<float> roughness;           // 0..1
  std::optional<glm::vec3> tint;            // linear RGB
  // A curved reflector's proxy box for box-projected environment lookups (world units; node
  // extras only: a material's is ignored with a warning). See core/render/README.md.
  std::optional<Aabb> proxyBox;
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};  // linear RGBA
  TextureRef baseColorTexture;      // sRGB
  glm::vec3 emissiveFactor{0.0f};   // linear RGB
  TextureRef emissiveTexture;       // sRGB
  float emissiveStrength = 1.0f;    // KHR_materials_emissive_strength
  float metallic = 1.0f;
  float roughness = 1.0f;
  bool unlit = false;               // KHR_materials_unlit
  bool doubleSided = false;
  ReflectorOverride override_;      // from extras.specula

  // The reflection parameters of core/SHADING.md section "Reflectivity", before any node
  // override: reflectivity = metallic when roughness <= kMaxReflectorRoughness, else 0;
  // the tint is the base colour; overrides replace each field.
  float reflectivity() const;
  float glossRoughness() const;
};

// Surfaces rougher than this are not reflectors: they shade as diffuse (core/SHADING.md).
inline constexpr float kMaxReflectorRoughness = 0.5f;

// ---------------------------------------------------------------------------------------------
// Meshes: one Mesh per glTF triangle primitive (other primitive modes are skipped at load).

struct Mesh {
  std::string name;                 // "meshes[i].primitives[j]" or the glTF name
  std::vector<glm::vec3> positions; // local space
  std::vector<glm::vec3> normals;   // local space, unit length; computed when missing
  std::vector<glm::vec2> uv0;       // empty when absent
  std::vector<glm::vec2> uv1;       // empty when absent
  std::vector<glm::vec4> colors;    // COLOR_0 as linear RGBA; empty when absent
  std::vector<std::uint32_t> indices;  // always present: 3 per triangle, < positions.size()
  int material = -1;                // index into Scene::materials, -1 = the default material
  glm::vec3 boundsMin{0.0f};        // local-space bounds of positions
  glm::vec3 boundsMax{0.0f};

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// ---------------------------------------------------------------------------------------------
// Nodes

struct Node {
  std::string name;
  int parent = -1;                  // -1 = a root
  std::vector<int> children;
  // Local transform: T * R * S, or `matrix` when hasMatrix (then animations do not apply).
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};
  std::vector<int> meshes;          // indices into Scene::meshes (the glTF mesh's primitives)
  int camera = -1;                  // index into Scene::cameras
  int light = -1;                   // index into Scene::lights
  ReflectorOverride override_;      // from extras.specula

  glm::mat4 localMatrix() const;
};

// ---------------------------------------------------------------------------------------------
// Cameras

struct Camera {
  std::string name;
  bool perspective = true;
  float yfov = 0.8f;                // radians (perspective)
  float aspectRatio = 0.0f;         // 0 = follow the output size
  float xmag = 1.0f, ymag = 1.0f;   // half extents (orthographic)
  float znear = 0.05f;
  float zfar = 0.0f;                // 0 = infinite (perspective only)
  int node = -1;                    // the node that places it; -1 for synthesized cameras
  bool operator==(const Camera&) const = default;
};

// A camera placed in the world: what the renderers actually consume.
struct View {
  glm::vec3 eye{0.0f};
  glm::mat4 viewMatrix{1.0f};       // world -> view (looking down -Z, +Y up)
  Camera camera;
  bool operator==(const View&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Lights (KHR_lights_punctual). Light direction is the node's -Z axis.

enum class LightType { Directional, Point, Spot };

struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::vec3 color{1.0f};            // linear RGB
  float intensity = 1.0f;           // candela (point, spot) or lux (directional)
  float range = 0.0f;               // 0 = infinite
  float innerConeAngle = 0.0f;      // radians
  float outerConeAngle = 0.7853981634f;
  int node = -1;                    // -1 for the default light of a scene without lights
  glm::vec3 defaultDirection{0.0f, -1.0f, 0.0f};  // world space, used when node == -1
};

// A light placed in the world at some time.
struct PlacedLight {
  Light light;
  glm::vec3 position{0.0f};         // world space (point, spot)
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // world space, unit, the way the light travels
};

// ---------------------------------------------------------------------------------------------
// Animation (translation, rotation, scale channels; LINEAR, STEP and CUBICSPLINE samplers)

enum class AnimationPath { Translation, Rotation, Scale };
enum class Interpolation { Linear, Step, CubicSpline };

struct AnimationChannel {
  int node = -1;
  AnimationPath path = AnimationPath::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;         // seconds, strictly increasing
  std::vector<glm::vec4> values;    // xyz (translation, scale) or quaternion xyzw (rotation);
                                    // 3 per key for CUBICSPLINE (in-tangent, value, out-tangent)
};

struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;
  float duration = 0.0f;            // seconds: the last key time over all channels
};

// ---------------------------------------------------------------------------------------------
// Objects: one drawable (node, mesh) pair with its world transform and reflection parameters.

struct Object {
  int node = -1;
  int mesh = -1;
  glm::mat4 world{1.0f};            // local -> world at the scene's current time
  ReflectorClass reflector = ReflectorClass::None;
  float reflectivity = 0.0f;        // 0..1, after material and node overrides
  float roughness = 0.0f;           // gloss roughness, 0 = perfect mirror
  glm::vec3 tint{1.0f};             // multiplies the reflected radiance (linear RGB); the
                                    // base colour texture and vertex colours also apply
  // Planar reflectors: the best-fit plane in world space, n . x = d, with n pointing to the
  // side the mirror faces (the side its normals point to).
  glm::vec3 planeNormal{0.0f, 1.0f, 0.0f};
  float planeDistance = 0.0f;
  // Planar fit quality in the mesh's local space: max |distance| / size (see plane_fit.h).
  float planarity = 0.0f;
  bool animated = false;            // the node or an ancestor is animated
  // The plane in the mesh's local space, kept so that setTime() can move it with the node.
  glm::vec3 localPlanePoint{0.0f};
  glm::vec3 localPlaneNormal{0.0f, 1.0f, 0.0f};
  // The nearest proxy box of the node and its ancestors (extras.specula.proxyBox), world space.
  std::optional<Aabb> proxyBox;
};

// ---------------------------------------------------------------------------------------------
// The Scene

struct Scene {
  std::string sourcePath;           // file it was loaded from, "" when generated in memory
  std::vector<ImageData> images;
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Node> nodes;
  std::vector<int> roots;           // root nodes of the displayed glTF scene
  std::vector<Camera> cameras;
  std::vector<Light> lights;        // never empty after load: a default light is added
  bool hasDefaultLight = false;     // true when `lights` holds only the synthesized light
  std::vector<Animation> animations;
  std::vector<Object> objects;      // built by buildObjects(); world matrices by setTime()

  glm::vec3 background{0.0f};       // linear RGB where no geometry is hit
  glm::vec3 ambient{0.0f};          // linear RGB irradiance-free ambient term (SHADING.md)
  int defaultDepth = -1;            // extras.specula.depth, -1 = unset
  float time = 0.0f;                // seconds, as last passed to setTime

  // Fills `objects` from the node hierarchy (one per node and mesh), classifies reflectors
  // and applies overrides. Call once after loading or editing the hierarchy.
  void buildObjects();
  // Evaluates animations at `seconds` and updates node transforms, object world matrices and
  // planar reflector planes. Nodes reachable from `roots` only.
  void setTime(float seconds);

  // World matrices of every node at the current time (index = node).
  const std::vector<glm::mat4>& nodeWorld() const { return mNodeWorld; }
  // Lights placed in the world at the current time.
  std::vector<PlacedLight> placedLights() const;
  // The glTF camera `index` placed in the world; precondition: index < cameras.size().
  View cameraView(int index) const;
  // World-space bounds of every object at the current time.
  void worldBounds(glm::vec3& lo, glm::vec3& hi) const;
  std::size_t triangleCount() const;
  const Material& materialOf(const Mesh& mesh) const;

  // True for nodes reachable from `roots` (only those are drawn, lit or used as cameras).
  const std::vector<bool>& reachable() const { return mReachable; }

 private:
  std::vector<glm::mat4> mNodeWorld;
  std::vector<bool> mReachable;
  std::vector<Node> mRestNodes;     // node transforms as authored, before any animation
  void updateWorld();
};

// A camera that frames the scene's world bounds from the front-above, looking at the centre.
View frameBounds(const Scene& scene, float aspect);
// A view from eye towards target with +Y up (a different up when looking straight up/down).
View lookAt(const glm::vec3& eye, const glm::vec3& target, const Camera& lens);

}  // namespace specula
