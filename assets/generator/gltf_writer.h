// GltfDocument: an in-memory glTF 2.0 scene that serialises to one self-contained .gltf (buffers
// and PNG images as base64 data: URIs) with deterministic bytes. Depends on GLM and nlohmann_json
// only; it knows Specula's conventions (extras.specula, KHR_lights_punctual) but not its code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "assets/generator/geometry.h"
#include "assets/generator/textures.h"

namespace specula::scenegen {

// What Specula should make of a primitive, as the generator intends it (see SceneStats).
enum class Intended { None, Planar, Curved };

struct MaterialDesc {
  std::string name;
  glm::vec4 baseColor{1.0f};  // linear RGBA
  int texture = -1;           // GltfDocument::addTexture index, -1 = none
  float metallic = 0.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};   // linear RGB
  bool doubleSided = false;
  // extras.specula overrides; unset fields are not written.
  std::optional<Intended> reflector;
  std::optional<float> reflectivity;
  std::optional<float> glossRoughness;
  std::optional<glm::vec3> tint;
};

struct PrimitiveDesc {
  MeshData mesh;
  int material = -1;
  bool wideIndices = false;  // uint32 indices even when uint16 would do
};

struct NodeDesc {
  std::string name;
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};
  int mesh = -1;
  int camera = -1;
  int light = -1;
  std::vector<int> children;
  // extras.specula.proxyBox {min, max} (world units) for box-projected environment lookups.
  std::optional<std::pair<glm::vec3, glm::vec3>> proxyBox;
};

struct CameraDesc {
  std::string name;
  float yfov = 0.9f;         // radians
  float znear = 0.05f;
  float zfar = 0.0f;         // 0 = infinite (not written)
  float aspectRatio = 0.0f;  // 0 = not written (follow the output size)
};

enum class LightKind { Point, Directional, Spot };

struct LightDesc {
  std::string name;
  LightKind kind = LightKind::Point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;  // candela (point, spot) or lux (directional)
  float range = 0.0f;      // 0 = not written (infinite)
  float innerConeAngle = 0.0f;
  float outerConeAngle = 0.7853982f;
};

enum class ChannelPath { Translation, Rotation };

// LINEAR channel; values are xyz (translation) or quaternion xyzw (rotation).
struct ChannelDesc {
  int node = -1;
  ChannelPath path = ChannelPath::Translation;
  std::vector<float> times;
  std::vector<glm::vec4> values;
};

struct SceneSettings {
  int depth = -1;                     // extras.specula.depth, -1 = not written
  glm::vec3 background{0.0f};
  glm::vec3 ambient{0.0f};
  std::string checks;                 // what a stiff scene checks; "" = not written
};

// Counts over every (node, primitive) drawn by the scene, by the generator's own description:
// a primitive reflects when its material's override says so or when metallic > 0 and
// roughness <= 0.5 (Specula's rule); a reflector is planar when its mesh is flat by construction.
struct SceneStats {
  int planar = 0;
  int curved = 0;
  std::size_t triangles = 0;
  int objects = 0;   // drawn (node, primitive) pairs
  int depth = -1;
  int lights = 0;
  bool animated = false;
};

// One (node, primitive) pair the scene draws, with what the generator intends Specula to make of it.
struct DrawnPrimitive {
  std::string nodeName;
  const PrimitiveDesc* primitive = nullptr;  // owned by the document
  Intended intended = Intended::None;
};

class GltfDocument {
 public:
  explicit GltfDocument(std::string name) : mName(std::move(name)) {}

  int addTexture(const Texture& texture);  // PNG-encoded, repeat wrap, linear, no mipmaps
  int addMaterial(const MaterialDesc& material);
  int addMesh(const std::string& name, std::vector<PrimitiveDesc> primitives);
  int addCamera(const CameraDesc& camera);
  int addLight(const LightDesc& light);
  int addNode(const NodeDesc& node);  // children must already exist
  void addChannel(const ChannelDesc& channel);  // all channels form one animation
  void setSettings(const SceneSettings& settings) { mSettings = settings; }

  NodeDesc& node(int index) { return mNodes[static_cast<std::size_t>(index)]; }
  const std::string& name() const { return mName; }

  SceneStats stats() const;
  // Every drawn (node, primitive) pair, depth first from the roots in node order.
  std::vector<DrawnPrimitive> drawnPrimitives() const;
  // The whole .gltf text. Same document, same bytes.
  std::string serialize() const;

 private:
  struct MeshEntry {
    std::string name;
    std::vector<PrimitiveDesc> primitives;
  };
  std::string mName;
  std::vector<std::vector<std::uint8_t>> mImages;
  std::vector<std::string> mImageNames;
  std::vector<MaterialDesc> mMaterials;
  std::vector<MeshEntry> mMeshes;
  std::vector<CameraDesc> mCameras;
  std::vector<LightDesc> mLights;
  std::vector<NodeDesc> mNodes;
  std::vector<ChannelDesc> mChannels;
  SceneSettings mSettings;

  std::vector<int> roots() const;
  Intended classify(const PrimitiveDesc& primitive) const;
};

// The rotation that turns a camera or light (looking down its local -Z, +Y up) from `eye`
// towards `target`. Up falls back to +Z when looking straight up or down.
glm::quat lookRotation(const glm::vec3& eye, const glm::vec3& target);
// Rotation about +Y by `degrees` (counter-clockwise seen from above: +Z turns towards +X).
glm::quat yawRotation(float degrees);
// Rotation about an arbitrary unit axis.
glm::quat axisRotation(const glm::vec3& axis, float degrees);

// Standard base64 (RFC 4648) with padding.
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace specula::scenegen
