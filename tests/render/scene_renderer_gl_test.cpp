// Analytic tests of the base renderer: small scenes built in code whose pixels follow in closed
// form from core/SHADING.md (lights, ambient, emission, unlit, reflectivity, textures, faces,
// depth, projection). Failing image comparisons write actual/expected EXRs to the test output.
//
// Most tests use an orthographic camera that frames the unit quad exactly, so the world
// position and uv of every pixel centre are known: x = ndc.x, y = ndc.y, uv = ((x+.5)/W, (y+.5)/H).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/image/image.h"
#include "core/render/passes/forward_pass.h"
#include "core/render/passes/gpu_scene.h"
#include "core/render/passes/render_target.h"
#include "core/render/scene_renderer.h"
#include "core/scene/scene.h"
#include "tests/support/gl_test_context.h"
#include "tests/support/gl_test_images.h"

namespace specula {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kTolerance = 1e-3f;
// Where bilinear filtering mixes texels: llvmpipe quantises filter weights (measured worst
// 1.19e-3 on texel steps near 1), so filtered pixels get a looser bound than shading.
constexpr float kFilterTolerance = 2e-3f;

// ---------------------------------------------------------------------------------------------
// Building scenes

// A square of side 2 * half in the z = 0 plane facing +Z (counter-clockwise seen from +Z), with
// glTF uvs: (0, 0) at the top-left corner (-half, +half).
Mesh quadMesh(float half = 1.0f) {
  Mesh mesh;
  mesh.name = "quad";
  mesh.positions = {{-half, half, 0}, {half, half, 0}, {half, -half, 0}, {-half, -half, 0}};
  mesh.normals.assign(4, glm::vec3(0, 0, 1));
  mesh.uv0 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.indices = {0, 3, 2, 0, 2, 1};  // counter-clockwise from +Z
  mesh.boundsMin = {-half, -half, 0};
  mesh.boundsMax = {half, half, 0};
  return mesh;
}

Material diffuse(glm::vec3 colour) {
  Material m;
  m.name = "diffuse";
  m.baseColorFactor = glm::vec4(colour, 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  return m;
}

struct SceneBuilder {
  Scene scene;

  int addMaterial(const Material& material) {
    scene.materials.push_back(material);
    return static_cast<int>(scene.materials.size()) - 1;
  }
  int addNode(Node node) {
    scene.nodes.push_back(std::move(node));
    const int index = static_cast<int>(scene.nodes.size()) - 1;
    scene.roots.push_back(index);
    return index;
  }
  // A mesh drawn with `transform` (local -> world).
  int addMesh(Mesh mesh, int material, const glm::mat4& transform = glm::mat4(1.0f)) {
    mesh.material = material;
    scene.meshes.push_back(std::move(mesh));
    Node node;
    node.name = "mesh node";
    node.hasMatrix = true;
    node.matrix = transform;
    node.meshes = {static_cast<int>(scene.meshes.size()) - 1};
    return addNode(node);
  }
  // A light on its own node; directional and spot lights travel along `direction`.
  void addLight(Light light, const glm::vec3& position, const glm::vec3& direction) {
    Node node;
    node.name = light.name;
    node.hasMatrix = true;
    // The node's -Z is the light direction.
    const glm::vec3 z = -glm::normalize(direction);
    const glm::vec3 helper = std::abs(z.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 x = glm::normalize(glm::cross(helper, z));
    const glm::vec3 y = glm::cross(z, x);
    node.matrix = glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(position, 1));
    scene.lights.push_back(light);
    node.light = static_cast<int>(scene.lights.size()) - 1;
    scene.lights.back().node = addNode(node);
  }
  void addDirectional(glm::vec3 colour, float lux, glm::vec3 direction) {
    Light light;
    light.name = "sun";
    light.type = LightType::Directional;
    light.color = colour;
    light.intensity = lux;
    addLight(light, glm::vec3(0.0f), direction);
  }
  Scene& finish() {
    scene.buildObjects();
    scene.setTime(0.0f);
    return scene;
  }
};

// Orthographic view down -Z from z = 5 that frames [-1, 1]^2 exactly when the aspect is 1.
View orthoFront(float ymag = 1.0f) {
  View view;
  view.camera.perspective = false;
  view.camera.xmag = ymag;
  view.camera.ymag = ymag;
  view.camera.znear = 0.1f;
  view.camera.zfar = 100.0f;
  view.eye = {0, 0, 5};
  view.viewMatrix = glm::lookAt(view.eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  return view;
}

View perspectiveFrom(glm::vec3 eye, glm::vec3 target, float yfov) {
  View view;
  view.camera.perspective = true;
  view.camera.yfov = yfov;
  view.camera.znear = 0.05f;
  view.camera.zfar = 0.0f;  // infinite
  view.eye = eye;
  view.viewMatrix = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  return view;
}

// ---------------------------------------------------------------------------------------------
// Rendering and comparing

class SceneRendererGlTest : public test::GlTest {
 protected:
  // The base shading: depth 0 (R = 0) unless a test asks for reflections.
  Image render(const Scene& scene, const View& view, int width = 16, int height = 16, int depth = 0) {
    auto renderer = SceneRenderer::create(scene);
    EXPECT_TRUE(renderer) << renderer.error().message;
    if (!renderer) return Image();
    RenderSettings settings{width, height};
    settings.maxDepth = depth;
    auto image = (*renderer)->render(scene, view, settings);
    EXPECT_TRUE(image) << image.error().message;
    return image ? std::move(image).value() : Image();
  }

  // Every pixel's rgb within `tolerance` of expected(x, y) (alpha must be 1); on failure both
  // images go to SPECULA_TEST_OUTPUT_DIR as <test name>_actual/expected.exr.
  ::testing::AssertionResult matches(const Image& actual,
                                     const std::function<glm::vec3(int, int)>& expected,
                                     float tolerance = kTolerance) {
    if (actual.empty()) return ::testing::AssertionFailure() << "no image";
    Image want(actual.width(), actual.height());
    int bad = 0;
    float worst = 0.0f;
    std::ostringstream first;
    for (int y = 0; y < actual.height(); ++y) {
      for (int x = 0; x < actual.width(); ++x) {
        want.at(x, y) = glm::vec4(expected(x, y), 1.0f);
        const glm::vec4 diff = glm::abs(actual.at(x, y) - want.at(x, y));
        const float error = std::max({diff.r, diff.g, diff.b, diff.a});
        worst = std::max(worst, error);
        if (error > tolerance && bad++ < 4) {
          const glm::vec4 a = actual.at(x, y);
          const glm::vec4 w = want.at(x, y);
          first << "\n  (" << x << ", " << y << "): got (" << a.r << ", " << a.g << ", " << a.b
                << ", " << a.a << "), want (" << w.r << ", " << w.g << ", " << w.b << ", " << w.a << ")";
        }
      }
    }
    if (bad == 0) return ::testing::AssertionSuccess();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    return ::testing::AssertionFailure()
           << bad << " pixels differ by more than " << tolerance << " (worst " << worst << ")"
           << first.str() << "\n  wrote " << test::writeTestImage(actual, name + "_actual") << " and "
           << test::writeTestImage(want, name + "_expected");
  }
};

// (i + 0.5) / n: the texture or screen coordinate of pixel i's centre.
float centre(int i, int n) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(n); }

// World position of pixel (x, y)'s centre on the z = 0 plane under orthoFront(ymag), W = H.
glm::vec3 orthoPoint(int x, int y, int size, float ymag = 1.0f) {
  const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
  const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
  return {(2.0f * u - 1.0f) * ymag, (1.0f - 2.0f * v) * ymag, 0.0f};
}

// sRGB texels decoded, then bilinear at uv with GL's wrap rules (the reference of SHADING.md).
struct TestTexture {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;

  static int wrap(int i, int size, Wrap mode) {
    switch (mode) {
      case Wrap::ClampToEdge: return std::clamp(i, 0, size - 1);
      case Wrap::Repeat: return ((i % size) + size) % size;
      case Wrap::MirroredRepeat: {
        const int period = ((i % (2 * size)) + 2 * size) % (2 * size);
        return period < size ? period : 2 * size - 1 - period;
      }
    }
    return 0;
  }
  glm::vec3 texel(int i, int j) const {
    const std::size_t at = (static_cast<std::size_t>(wrap(j, height, wrapT)) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(wrap(i, width, wrapS))) * 4;
    return {srgbToLinear(rgba[at] / 255.0f), srgbToLinear(rgba[at + 1] / 255.0f),
            srgbToLinear(rgba[at + 2] / 255.0f)};
  }
  glm::vec3 sample(glm::vec2 uv) const {
    const float s = uv.x * static_cast<float>(width) - 0.5f;
    const float t = uv.y * static_cast<float>(height) - 0.5f;
    const int i = static_cast<int>(std::floor(s));
    const int j = static_cast<int>(std::floor(t));
    const float a = s - std::floor(s);
    const float b = t - std::floor(t);
    return (1 - a) * (1 - b) * texel(i, j) + a * (1 - b) * texel(i + 1, j) +
           (1 - a) * b * texel(i, j + 1) + a * b * texel(i + 1, j + 1);
  }
  ImageData imageData() const {
    ImageData data;
    data.name = "test texture";
    data.width = width;
    data.height = height;
    data.rgba = rgba;
    return data;
  }
};

// ---------------------------------------------------------------------------------------------
// Lighting

TEST_F(SceneRendererGlTest, DirectionalLightAndAmbientFollowTheFormula) {
  SceneBuilder b;
  const glm::vec3 albedo(0.8f, 0.6f, 0.4f);
  b.addMesh(quadMesh(0.5f), b.addMaterial(diffuse(albedo)));
  const glm::vec3 direction = glm::normalize(glm::vec3(0.0f, -0.5f, -1.0f));
  b.addDirectional({1.0f, 0.9f, 0.8f}, 3.0f, direction);
  b.scene.ambient = {0.05f, 0.1f, 0.02f};
  b.scene.background = {0.1f, 0.2f, 0.3f};
  const Scene& scene = b.finish();

  const float cosine = glm::dot(glm::vec3(0, 0, 1), -direction);
  const glm::vec3 lit = albedo * (scene.ambient + glm::vec3(1.0f, 0.9f, 0.8f) * 3.0f * cosine / kPi);
  const Image image = render(scene, orthoFront());
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const glm::vec3 p = orthoPoint(x, y, 16);
    return std::abs(p.x) < 0.5f && std::abs(p.y) < 0.5f ? lit : scene.background;
  }));
}

TEST_F(SceneRendererGlTest, LightsFromBelowTheSurfaceAddNothing) {
  SceneBuilder b;
  const glm::vec3 albedo(0.5f);
  b.addMesh(quadMesh(), b.addMaterial(diffuse(albedo)));
  b.addDirectional(glm::vec3(1.0f), 10.0f, {0, 0, 1});  // travels +Z: lights the back side
  b.scene.ambient = glm::vec3(0.2f);
  const Image image = render(b.finish(), orthoFront());
  EXPECT_TRUE(matches(image, [&](int, int) { return albedo * 0.2f; }));
}

TEST_F(SceneRendererGlTest, PointLightFallsOffWithTheSquareOfDistance) {
  for (float height : {1.0f, 2.0f}) {
    SCOPED_TRACE("light height " + std::to_string(height));
    SceneBuilder b;
    const glm::vec3 albedo(0.9f, 0.7f, 0.5f);
    b.addMesh(quadMesh(), b.addMaterial(diffuse(albedo)));
    Light point;
    point.type = LightType::Point;
    point.color = {1.0f, 0.5f, 0.25f};
    point.intensity = 4.0f;  // candela
    const glm::vec3 position(0.25f, 0.0f, height);
    b.addLight(point, position, {0, 0, -1});
    const Image image = render(b.finish(), orthoFront(), 33, 33);
    EXPECT_TRUE(matches(image, [&](int x, int y) {
      const glm::vec3 p = orthoPoint(x, y, 33);
      const glm::vec3 toLight = position - p;
      const float d2 = glm::dot(toLight, toLight);
      const float cosine = toLight.z / std::sqrt(d2);
      return albedo * point.color * point.intensity * (1.0f / d2) * cosine / kPi;
    }));
    // Straight below the light: intensity / d^2 exactly (pixel 20 of 33 is at x = 0.2424...).
    const glm::vec3 below = orthoPoint(20, 16, 33);
    const float d2 = glm::dot(position - below, position - below);
    EXPECT_NEAR(image.at(20, 16).r, 0.9f * 4.0f * height / (d2 * std::sqrt(d2)) / kPi, kTolerance);
  }
}

TEST_F(SceneRendererGlTest, PointLightRangeWindowsTheFalloff) {
  SceneBuilder b;
  b.addMesh(quadMesh(), b.addMaterial(diffuse(glm::vec3(1.0f))));
  Light point;
  point.type = LightType::Point;
  point.intensity = 2.0f;
  point.range = 1.5f;
  const glm::vec3 position(-0.5f, 0.5f, 0.5f);
  b.addLight(point, position, {0, 0, -1});
  const Image image = render(b.finish(), orthoFront(), 24, 24);
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const glm::vec3 toLight = position - orthoPoint(x, y, 24);
    const float d = glm::length(toLight);
    const float window = std::pow(std::clamp(1.0f - std::pow(d / point.range, 4.0f), 0.0f, 1.0f), 2.0f);
    return glm::vec3(2.0f / (d * d) * window * (toLight.z / d) / kPi);
  }));
}

TEST_F(SceneRendererGlTest, SpotLightConeFollowsTheFormula) {
  SceneBuilder b;
  b.addMesh(quadMesh(), b.addMaterial(diffuse(glm::vec3(1.0f))));
  Light spot;
  spot.type = LightType::Spot;
  spot.intensity = 3.0f;
  spot.innerConeAngle = 0.3f;
  spot.outerConeAngle = 0.6f;
  const glm::vec3 position(0.0f, 0.0f, 1.0f);
  const glm::vec3 direction = glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f));
  b.addLight(spot, position, direction);
  const Image image = render(b.finish(), orthoFront(), 32, 32);
  const float cosOuter = std::cos(0.6f);
  const float cosInner = std::cos(0.3f);
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const glm::vec3 toLight = position - orthoPoint(x, y, 32);
    const float d = glm::length(toLight);
    const glm::vec3 l = toLight / d;
    const float t = std::clamp((glm::dot(direction, -l) - cosOuter) / std::max(1e-4f, cosInner - cosOuter), 0.0f, 1.0f);
    return glm::vec3(3.0f / (d * d) * t * t * l.z / kPi);
  }));
}

// ---------------------------------------------------------------------------------------------
// Materials

TEST_F(SceneRendererGlTest, UnlitMaterialShowsItsColour) {
  SceneBuilder b;
  Material unlit = diffuse({0.3f, 0.7f, 0.2f});
  unlit.unlit = true;
  unlit.emissiveFactor = glm::vec3(5.0f);  // unlit ignores emission, lights and ambient
  b.addMesh(quadMesh(), b.addMaterial(unlit));
  b.addDirectional(glm::vec3(1.0f), 100.0f, {0, 0, -1});
  b.scene.ambient = glm::vec3(0.5f);
  const Image image = render(b.finish(), orthoFront());
  EXPECT_TRUE(matches(image, [](int, int) { return glm::vec3(0.3f, 0.7f, 0.2f); }));
}

TEST_F(SceneRendererGlTest, VertexColoursMultiplyTheBaseColour) {
  SceneBuilder b;
  Mesh mesh = quadMesh();
  mesh.colors.assign(4, glm::vec4(0.5f, 1.0f, 0.25f, 0.5f));  // alpha is ignored: opaque
  Material unlit = diffuse({0.8f, 0.4f, 1.0f});
  unlit.unlit = true;
  b.addMesh(mesh, b.addMaterial(unlit));
  const Image image = render(b.finish(), orthoFront());
  EXPECT_TRUE(matches(image, [](int, int) { return glm::vec3(0.4f, 0.4f, 0.25f); }));
}

TEST_F(SceneRendererGlTest, EmissionAdds) {
  SceneBuilder b;
  Material glowing = diffuse({0.5f, 0.5f, 0.5f});
  glowing.emissiveFactor = {0.2f, 0.1f, 0.05f};
  glowing.emissiveStrength = 2.0f;
  b.addMesh(quadMesh(), b.addMaterial(glowing));
  b.addDirectional(glm::vec3(1.0f), kPi, {0, 0, -1});  // D = 1
  b.scene.ambient = glm::vec3(0.0f);
  const Image image = render(b.finish(), orthoFront());
  EXPECT_TRUE(matches(image, [](int, int) { return glm::vec3(0.4f, 0.2f, 0.1f) + 0.5f; }));
}

TEST_F(SceneRendererGlTest, EmissiveTextureIsDecodedFromSrgb) {
  SceneBuilder b;
  TestTexture texture{1, 1, {128, 64, 255, 255}, Wrap::Repeat, Wrap::Repeat};
  b.scene.images.push_back(texture.imageData());
  Material glowing = diffuse(glm::vec3(0.0f));
  glowing.emissiveFactor = {1.0f, 0.5f, 2.0f};
  glowing.emissiveTexture.image = 0;
  b.addMesh(quadMesh(), b.addMaterial(glowing));
  const Image image = render(b.finish(), orthoFront());
  const glm::vec3 e = glm::vec3(1.0f, 0.5f, 2.0f) * texture.texel(0, 0);
  EXPECT_TRUE(matches(image, [&](int, int) { return e; }));
}

TEST_F(SceneRendererGlTest, PerfectMirrorAtTheDepthLimitIsBlack) {
  SceneBuilder b;
  Material mirror = diffuse(glm::vec3(0.9f));
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  b.addMesh(quadMesh(0.5f), b.addMaterial(mirror));
  b.addDirectional(glm::vec3(1.0f), 5.0f, {0, 0, -1});
  b.scene.ambient = glm::vec3(0.3f);
  b.scene.background = {0.2f, 0.4f, 0.6f};
  const Scene& scene = b.finish();
  ASSERT_EQ(scene.objects.size(), 1u);
  ASSERT_EQ(scene.objects[0].reflectivity, 1.0f);
  const Image image = render(scene, orthoFront());
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const glm::vec3 p = orthoPoint(x, y, 16);
    return std::abs(p.x) < 0.5f && std::abs(p.y) < 0.5f ? glm::vec3(0.0f) : scene.background;
  }));
}

TEST_F(SceneRendererGlTest, PerfectMirrorAtDepthOneReflectsTheBackgroundThroughItsTint) {
  // Orthographic, facing the camera: the mirrored view sees nothing but the background, and the
  // mirror shows tint * A * R = 0.9 * background (E = 0, r = 1).
  SceneBuilder b;
  Material mirror = diffuse(glm::vec3(0.9f));
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  b.addMesh(quadMesh(0.5f), b.addMaterial(mirror));
  b.addDirectional(glm::vec3(1.0f), 5.0f, {0, 0, -1});
  b.scene.background = {0.2f, 0.4f, 0.6f};
  const Scene& scene = b.finish();
  const Image image = render(scene, orthoFront(), 16, 16, 1);
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const glm::vec3 p = orthoPoint(x, y, 16);
    return std::abs(p.x) < 0.5f && std::abs(p.y) < 0.5f ? 0.9f * scene.background : scene.background;
  }));
}

TEST_F(SceneRendererGlTest, PartialReflectivityScalesTheDiffuseTerm) {
  SceneBuilder b;
  b.addMesh(quadMesh(), b.addMaterial(diffuse({1.0f, 0.5f, 0.25f})));
  b.addDirectional(glm::vec3(1.0f), kPi, {0, 0, -1});
  Scene& scene = b.finish();
  scene.objects[0].reflectivity = 0.25f;  // R = 0, so L = 0.75 * A * D
  scene.objects[0].tint = glm::vec3(3.0f);
  const Image image = render(scene, orthoFront());
  EXPECT_TRUE(matches(image, [](int, int) { return 0.75f * glm::vec3(1.0f, 0.5f, 0.25f); }));
}

// ---------------------------------------------------------------------------------------------
// Textures

TEST_F(SceneRendererGlTest, TextureRowZeroIsTheTopOfTheQuad) {
  // File order: row 0 = [red, green], row 1 = [blue, white]; uv (0, 0) = top-left.
  SceneBuilder b;
  TestTexture texture{2, 2, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255},
                      Wrap::ClampToEdge, Wrap::ClampToEdge};
  b.scene.images.push_back(texture.imageData());
  Material unlit = diffuse(glm::vec3(1.0f));
  unlit.unlit = true;
  unlit.baseColorTexture.image = 0;
  unlit.baseColorTexture.wrapS = Wrap::ClampToEdge;
  unlit.baseColorTexture.wrapT = Wrap::ClampToEdge;
  b.addMesh(quadMesh(), b.addMaterial(unlit));
  const Image image = render(b.finish(), orthoFront(), 8, 8);
  // Pixels 0 and 1 of each axis sample uv < 0.25: a single texel under clamping.
  EXPECT_EQ(image.at(0, 0), glm::vec4(1, 0, 0, 1));  // top-left red
  EXPECT_EQ(image.at(7, 0), glm::vec4(0, 1, 0, 1));  // top-right green
  EXPECT_EQ(image.at(0, 7), glm::vec4(0, 0, 1, 1));  // bottom-left blue
  EXPECT_EQ(image.at(7, 7), glm::vec4(1, 1, 1, 1));  // bottom-right white
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    return texture.sample({centre(x, 8), centre(y, 8)});
  }, kFilterTolerance));
}

TEST_F(SceneRendererGlTest, TexturesAreDecodedBeforeBilinearFiltering) {
  // Black and white columns: half way between them, decode-then-filter gives 0.5 (filtering
  // the encoded values first would give srgbToLinear(0.5) = 0.214).
  SceneBuilder b;
  TestTexture texture{2, 1, {0, 0, 0, 255, 255, 255, 255, 255}, Wrap::ClampToEdge, Wrap::ClampToEdge};
  b.scene.images.push_back(texture.imageData());
  Material unlit = diffuse(glm::vec3(1.0f));
  unlit.unlit = true;
  unlit.baseColorTexture.image = 0;
  unlit.baseColorTexture.wrapS = Wrap::ClampToEdge;
  b.addMesh(quadMesh(), b.addMaterial(unlit));
  const Image image = render(b.finish(), orthoFront(), 16, 16);
  // Pixel 7's centre is at u = 7.5 / 16, s = 0.4375: weight 0.4375 of white.
  EXPECT_NEAR(image.at(7, 3).r, 0.4375f, kFilterTolerance);
  EXPECT_NEAR(image.at(8, 3).r, 0.5625f, kFilterTolerance);
}

TEST_F(SceneRendererGlTest, TextureTransformTexCoordAndWrapModesApply) {
  struct Case {
    Wrap wrapS, wrapT;
  };
  for (const Case c : {Case{Wrap::Repeat, Wrap::MirroredRepeat}, Case{Wrap::ClampToEdge, Wrap::Repeat},
                       Case{Wrap::MirroredRepeat, Wrap::ClampToEdge}}) {
    SCOPED_TRACE("wrap " + std::to_string(static_cast<int>(c.wrapS)) + "/" +
                 std::to_string(static_cast<int>(c.wrapT)));
    SceneBuilder b;
    TestTexture texture{3, 2, {}, c.wrapS, c.wrapT};
    for (int i = 0; i < 6; ++i) {
      const auto v = static_cast<std::uint8_t>(40 * i + 15);
      texture.rgba.insert(texture.rgba.end(), {v, static_cast<std::uint8_t>(255 - v),
                                               static_cast<std::uint8_t>((v * 7) % 256), 255});
    }
    b.scene.images.push_back(texture.imageData());
    Mesh mesh = quadMesh();
    mesh.uv1 = {{0.0f, 1.0f}, {1.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}};  // flipped vertically
    Material unlit = diffuse(glm::vec3(1.0f));
    unlit.unlit = true;
    unlit.baseColorTexture.image = 0;
    unlit.baseColorTexture.texCoord = 0;
    unlit.baseColorTexture.wrapS = c.wrapS;
    unlit.baseColorTexture.wrapT = c.wrapT;
    unlit.baseColorTexture.transform.texCoord = 1;  // overrides texCoord
    unlit.baseColorTexture.transform.offset = {0.3f, -0.2f};
    unlit.baseColorTexture.transform.scale = {2.0f, 1.5f};
    unlit.baseColorTexture.transform.rotation = 0.4f;
    const glm::mat3 uvMatrix = unlit.baseColorTexture.transform.matrix();
    b.addMesh(mesh, b.addMaterial(unlit));
    const Image image = render(b.finish(), orthoFront(), 24, 24);
    EXPECT_TRUE(matches(image, [&](int x, int y) {
      const glm::vec2 uv1(centre(x, 24), 1.0f - centre(y, 24));
      return texture.sample(glm::vec2(uvMatrix * glm::vec3(uv1, 1.0f)));
    }, kFilterTolerance));
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry, faces, depth and projection

TEST_F(SceneRendererGlTest, EmptySceneShowsTheBackground) {
  Scene scene;
  scene.background = {0.25f, 0.5f, 1.5f};  // not clamped
  scene.buildObjects();
  scene.setTime(0.0f);
  const Image image = render(scene, orthoFront(), 5, 3);
  EXPECT_TRUE(matches(image, [&](int, int) { return scene.background; }));
}

TEST_F(SceneRendererGlTest, SingleSidedBackFacesAreCulledDoubleSidedAreLitFromBehind) {
  for (bool doubleSided : {false, true}) {
    SCOPED_TRACE(doubleSided ? "double-sided" : "single-sided");
    SceneBuilder b;
    Material m = diffuse({0.6f, 0.6f, 0.6f});
    m.doubleSided = doubleSided;
    b.addMesh(quadMesh(), b.addMaterial(m));
    b.addDirectional(glm::vec3(1.0f), kPi, {0, 0, 1});  // travels +Z: lights the back side
    b.scene.background = {0.1f, 0.0f, 0.2f};
    View behind = orthoFront();
    behind.eye = {0, 0, -5};
    behind.viewMatrix = glm::lookAt(behind.eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    const Scene& scene = b.finish();
    const Image image = render(scene, behind);
    // Double-sided: the normal flips to face the viewer (and the light): L = A * 1.
    const glm::vec3 want = doubleSided ? glm::vec3(0.6f) : scene.background;
    EXPECT_TRUE(matches(image, [&](int, int) { return want; }));
  }
}

TEST_F(SceneRendererGlTest, MirroringWorldMatrixKeepsTheFrontFace) {
  // glTF: a negative determinant flips the winding, so the front face stays the one the
  // (transformed) normals point to.
  SceneBuilder b;
  b.addMesh(quadMesh(0.5f), b.addMaterial(diffuse(glm::vec3(0.5f))),
            glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)));
  b.addDirectional(glm::vec3(1.0f), kPi, {0, 0, -1});
  const Scene& scene = b.finish();
  const Image image = render(scene, orthoFront());
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const glm::vec3 p = orthoPoint(x, y, 16);
    return std::abs(p.x) < 0.5f && std::abs(p.y) < 0.5f ? glm::vec3(0.5f) : scene.background;
  }));
}

TEST_F(SceneRendererGlTest, NormalsUseTheInverseTransposeOfTheWorldMatrix) {
  // A quad tilted 45 degrees about Y and squashed along X: the world normal of the tilted quad
  // is inverse-transpose(M) * (0, 0, 1), not M * (0, 0, 1).
  SceneBuilder b;
  const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 1.0f, 1.0f)) *
                          glm::rotate(glm::mat4(1.0f), 0.7853982f, glm::vec3(0, 1, 0));
  b.addMesh(quadMesh(), b.addMaterial(diffuse(glm::vec3(1.0f))), world);
  b.addDirectional(glm::vec3(1.0f), kPi, {0, 0, -1});
  const Image image = render(b.finish(), orthoFront(), 16, 16);
  const glm::vec3 n = glm::normalize(glm::transpose(glm::inverse(glm::mat3(world))) * glm::vec3(0, 0, 1));
  EXPECT_NEAR(image.at(8, 8).r, n.z, kTolerance);  // D = cos
  EXPECT_GT(std::abs(n.z - glm::normalize(glm::mat3(world) * glm::vec3(0, 0, 1)).z), 0.05f);
}

TEST_F(SceneRendererGlTest, DepthTestKeepsTheNearestSurfaceInEitherDrawOrder) {
  for (bool nearFirst : {true, false}) {
    SCOPED_TRACE(nearFirst ? "near drawn first" : "far drawn first");
    SceneBuilder b;
    Material nearMaterial = diffuse({1, 0, 0});
    nearMaterial.unlit = true;
    Material farMaterial = diffuse({0, 1, 0});
    farMaterial.unlit = true;
    const int nearId = b.addMaterial(nearMaterial);
    const int farId = b.addMaterial(farMaterial);
    const glm::mat4 nearWorld = glm::translate(glm::mat4(1.0f), {0, 0, 0.001f});
    const glm::mat4 farWorld = glm::translate(glm::mat4(1.0f), {0.5f, 0, -40.0f});
    if (nearFirst) {
      b.addMesh(quadMesh(0.5f), nearId, nearWorld);
      b.addMesh(quadMesh(0.5f), farId, farWorld);
    } else {
      b.addMesh(quadMesh(0.5f), farId, farWorld);
      b.addMesh(quadMesh(0.5f), nearId, nearWorld);
    }
    const Scene& scene = b.finish();
    // Perspective with an infinite far plane: the far quad is 45 units away.
    const Image image = render(scene, perspectiveFrom({0, 0, 5}, {0, 0, 0}, 0.5f), 32, 32);
    // Perspective-correct interpolation of the white vertex colour gives 1 - 1 ulp.
    EXPECT_NEAR(image.at(16, 16).r, 1.0f, kTolerance);
    EXPECT_EQ(image.at(16, 16).g, 0.0f);
  }
}

TEST_F(SceneRendererGlTest, PerspectiveKeepsTheVerticalFieldOfViewAtAnyAspect) {
  // yfov 90 degrees from distance 2: the unit quad (half size 1) spans half the height; the
  // horizontal extent follows the aspect, so it spans 1 / aspect of the width... at 48x32,
  // |ndc.x| < 1 / 3.
  SceneBuilder b;
  Material white = diffuse(glm::vec3(1.0f));
  white.unlit = true;
  b.addMesh(quadMesh(), b.addMaterial(white));
  const Scene& scene = b.finish();
  View view = perspectiveFrom({0, 0, 2}, {0, 0, 0}, kPi / 2.0f);
  view.camera.aspectRatio = 4.0f;  // ignored: the output decides
  const Image image = render(scene, view, 48, 32);
  EXPECT_TRUE(matches(image, [&](int x, int y) {
    const float nx = centre(x, 48) * 2.0f - 1.0f;
    const float ny = 1.0f - centre(y, 32) * 2.0f;
    return std::abs(nx) < 1.0f / 3.0f && std::abs(ny) < 0.5f ? glm::vec3(1.0f) : glm::vec3(0.0f);
  }));
}

TEST_F(SceneRendererGlTest, ClipPlaneRemovesTheNegativeSide) {
  SceneBuilder b;
  Material white = diffuse(glm::vec3(1.0f));
  white.unlit = true;
  b.addMesh(quadMesh(), b.addMaterial(white));
  Scene& scene = b.finish();
  auto gpu = GpuScene::create(scene);
  ASSERT_TRUE(gpu) << gpu.error().message;
  auto pass = ForwardPass::create();
  ASSERT_TRUE(pass) << pass.error().message;
  RenderTarget target("clip test");
  ASSERT_TRUE(target.resize(16, 16));
  (*gpu)->updateLights(scene.placedLights());
  target.bindAndClear(glm::vec4(0, 0, 0, 1));
  const View view = orthoFront();
  PassView passView;
  passView.viewMatrix = view.viewMatrix;
  passView.projection = projectionMatrix(view.camera, 1.0f);
  passView.eye = view.eye;
  passView.clipPlane = glm::vec4(1.0f, 0.0f, 0.0f, -0.25f);  // keep x >= 0.25
  pass->draw(**gpu, scene, passView);
  EXPECT_TRUE(matches(target.readColor(), [](int x, int y) {
    return orthoPoint(x, y, 16).x >= 0.25f ? glm::vec3(1.0f) : glm::vec3(0.0f);
  }));
}

// ---------------------------------------------------------------------------------------------
// Errors

TEST_F(SceneRendererGlTest, InvalidSizeIsAnError) {
  SceneBuilder b;
  const Scene& scene = b.finish();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer) << renderer.error().message;
  auto image = (*renderer)->render(scene, orthoFront(), RenderSettings{0, 16});
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message.find("render size 0x16 is invalid"), std::string::npos)
      << image.error().message;
  auto fine = (*renderer)->render(scene, orthoFront(), RenderSettings{4, 4});
  EXPECT_TRUE(fine) << fine.error().message;
}

TEST_F(SceneRendererGlTest, ChangedSceneIsAnError) {
  SceneBuilder b;
  b.addMesh(quadMesh(), b.addMaterial(diffuse(glm::vec3(1.0f))));
  Scene& scene = b.finish();
  auto renderer = SceneRenderer::create(scene);
  ASSERT_TRUE(renderer) << renderer.error().message;
  scene.meshes.push_back(quadMesh());
  auto image = (*renderer)->render(scene, orthoFront(), RenderSettings{4, 4});
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message.find("the scene changed since its upload"), std::string::npos)
      << image.error().message;
}

TEST_F(SceneRendererGlTest, BrokenMeshesAndImagesAreErrors) {
  {
    SceneBuilder b;
    Mesh mesh = quadMesh();
    mesh.indices.push_back(0);
    mesh.indices.push_back(1);
    mesh.indices.push_back(9);
    b.addMesh(mesh, -1);
    auto renderer = SceneRenderer::create(b.scene);
    ASSERT_FALSE(renderer);
    EXPECT_EQ(renderer.error().message, "mesh 'quad': index 9 out of range (4 positions)");
  }
  {
    SceneBuilder b;
    b.scene.images.push_back({"broken.png", 2, 2, std::vector<std::uint8_t>(15)});
    auto renderer = SceneRenderer::create(b.scene);
    ASSERT_FALSE(renderer);
    EXPECT_EQ(renderer.error().message, "image 'broken.png': 15 bytes for 2x2 RGBA pixels");
  }
  {
    SceneBuilder b;
    Material m = diffuse(glm::vec3(1.0f));
    m.name = "painted";
    m.baseColorTexture.image = 3;
    b.addMaterial(m);
    auto renderer = SceneRenderer::create(b.scene);
    ASSERT_FALSE(renderer);
    EXPECT_EQ(renderer.error().message,
              "material 'painted': baseColorTexture refers to image 3 but the scene has 0 images");
  }
}

}  // namespace
}  // namespace specula
