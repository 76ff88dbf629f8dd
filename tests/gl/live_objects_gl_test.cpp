// Live GL object accounting (core/gl/live_objects.h) on a real context: every wrapper counts
// its object with the bytes it knows, and destroying what was created returns every counter
// to where it started, for the wrappers one by one and for a whole SceneRenderer.
#include <gtest/gtest.h>

#include "core/gl/buffer.h"
#include "core/gl/buffer_texture.h"
#include "core/gl/cube_texture.h"
#include "core/gl/framebuffer.h"
#include "core/gl/live_objects.h"
#include "core/gl/program.h"
#include "core/gl/query.h"
#include "core/gl/texture.h"
#include "core/gl/vertex_array.h"
#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/gl_test_context.h"

namespace specula {
namespace {

using LiveObjectsGlTest = test::GlTest;
using gl::ObjectKind;

constexpr const char* kVertex = R"(#version 450 core
void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
)";

TEST_F(LiveObjectsGlTest, EveryWrapperCountsItsObjectAndBytes) {
  const gl::LiveObjects start = gl::liveObjects();
  {
    auto texture = gl::Texture::create2D({64, 32, 3, gl::TextureFormat::RGBA16F, "counted"});
    ASSERT_TRUE(texture) << texture.error().message;
    auto cube = gl::CubeTexture::create(8, gl::TextureFormat::RGBA8, "counted cube");
    ASSERT_TRUE(cube) << cube.error().message;
    auto renderbuffer = gl::Renderbuffer::create(gl::TextureFormat::Depth32F, 10, 20, "counted");
    ASSERT_TRUE(renderbuffer) << renderbuffer.error().message;
    gl::Framebuffer framebuffer = gl::Framebuffer::create("counted");
    gl::Buffer buffer = gl::Buffer::create(1000, nullptr, gl::BufferUsage::Static, "counted");
    gl::Buffer empty = gl::Buffer::create(0, nullptr, gl::BufferUsage::Static, "counted empty");
    auto shader = gl::Shader::compile(gl::ShaderStage::Vertex, kVertex, "counted.vert");
    ASSERT_TRUE(shader) << shader.error().message;
    auto program = gl::Program::link("counted", {&*shader});
    ASSERT_TRUE(program) << program.error().message;
    gl::Sampler sampler = gl::Sampler::create({}, "counted");
    gl::VertexArray vertexArray = gl::VertexArray::create("counted");
    gl::TimestampQuery query = gl::TimestampQuery::create();
    auto view = gl::BufferTexture::create(buffer, gl::BufferTexelFormat::RGBA32UI, "counted view");
    ASSERT_TRUE(view) << view.error().message;
    EXPECT_EQ(view->texels(), 1000u / 16u);

    const gl::LiveObjects d = gl::liveObjects() - start;
    for (ObjectKind kind : {ObjectKind::Texture, ObjectKind::CubeTexture, ObjectKind::Renderbuffer,
                            ObjectKind::Framebuffer, ObjectKind::Program, ObjectKind::Shader,
                            ObjectKind::Sampler, ObjectKind::VertexArray, ObjectKind::Query,
                            ObjectKind::BufferTexture}) {
      EXPECT_EQ(d.countOf(kind), 1) << gl::toString(kind);
    }
    EXPECT_EQ(d.countOf(ObjectKind::Buffer), 2);
    // 64x32 + 32x16 + 16x8 texels of 8 bytes; 6 faces of 8x8 RGBA8; 10x20 floats; the buffer
    // store (an empty buffer still allocates its minimal 16 bytes).
    EXPECT_EQ(d.bytesOf(ObjectKind::Texture), (64 * 32 + 32 * 16 + 16 * 8) * 8);
    EXPECT_EQ(texture->bytes(), static_cast<std::size_t>(d.bytesOf(ObjectKind::Texture)));
    EXPECT_EQ(d.bytesOf(ObjectKind::CubeTexture), 6 * 8 * 8 * 4);
    EXPECT_EQ(d.bytesOf(ObjectKind::Renderbuffer), 10 * 20 * 4);
    EXPECT_EQ(d.bytesOf(ObjectKind::Buffer), 1000 + 16);
    EXPECT_EQ(d.bytesOf(ObjectKind::Framebuffer), 0);
    EXPECT_EQ(d.bytesOf(ObjectKind::BufferTexture), 0);  // a view: the buffer counts the store
    EXPECT_EQ(d.textureBytes(), d.bytesOf(ObjectKind::Texture) + 6 * 8 * 8 * 4);

    // Moving a wrapper neither creates nor destroys.
    gl::Texture moved = std::move(texture).value();
    gl::Texture movedAgain;
    movedAgain = std::move(moved);
    EXPECT_EQ(gl::liveObjects() - start, d);
  }
  EXPECT_EQ(gl::liveObjects(), start) << gl::formatLiveObjects(gl::liveObjects() - start);
}

TEST_F(LiveObjectsGlTest, FailedShaderCompileLeavesNothingBehind) {
  const gl::LiveObjects start = gl::liveObjects();
  auto shader =
      gl::Shader::compile(gl::ShaderStage::Vertex, "#version 450 core\nnot glsl;\n", "broken.vert");
  EXPECT_FALSE(shader);
  EXPECT_EQ(gl::liveObjects(), start) << gl::formatLiveObjects(gl::liveObjects() - start);
}

TEST_F(LiveObjectsGlTest, SceneRendererReleasesEverythingItCreated) {
  auto scene = loadScene(std::string(SPECULA_SOURCE_DIR) + "/assets/scenes/paper_b_animated.gltf");
  ASSERT_TRUE(scene) << scene.error().message;
  const gl::LiveObjects start = gl::liveObjects();
  {
    auto renderer = SceneRenderer::create(*scene);
    ASSERT_TRUE(renderer) << renderer.error().message;
    const View view = scene->cameraView(0);
    RenderSettings settings;
    settings.width = 32;
    settings.height = 24;
    settings.envSize = 8;
    for (ReflectionMethod method : {ReflectionMethod::Traditional, ReflectionMethod::Stencil,
                                    ReflectionMethod::ReflectionTracing}) {
      settings.method = method;
      settings.curved = method == ReflectionMethod::ReflectionTracing
                            ? CurvedMethod::ViewIndependent
                            : CurvedMethod::None;
      ASSERT_TRUE((*renderer)->draw(*scene, view, settings));
    }
    const gl::LiveObjects during = gl::liveObjects() - start;
    EXPECT_GT(during.countOf(ObjectKind::Program), 0);
    EXPECT_GT(during.countOf(ObjectKind::CubeTexture), 0);  // 3 curved reflectors
    EXPECT_GT(during.textureBytes(), 0);
  }
  EXPECT_EQ(gl::liveObjects(), start) << gl::formatLiveObjects(gl::liveObjects() - start);
}

}  // namespace
}  // namespace specula
