// Tests of the overlay's GL backend on the headless context: a known panel drawn into an FBO
// and checked on pixels (background, button, text inside its rect and nowhere else), at 1x and
// 2x framebuffer scale; 2D and cube-face images; GL state restored.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/gl/framebuffer.h"
#include "core/gl/pipeline.h"
#include "core/gl/texture.h"
#include "tests/support/gl_test_context.h"
#include "ui/gl/gl_renderer.h"
#include "ui/ui.h"

namespace specula::ui {
namespace {

constexpr Color kBlue = rgba(0, 0, 255);
constexpr Color kRed = rgba(255, 0, 0);
constexpr Color kWhite = rgba(255, 255, 255);

struct Pixel {
  int r, g, b, a;
};

// An RGBA8 colour target of the framebuffer size a DrawList asks for.
class Target {
 public:
  Target(int width, int height) : mWidth(width), mHeight(height) {
    gl::TextureDesc desc;
    desc.width = width;
    desc.height = height;
    desc.format = gl::TextureFormat::RGBA8;
    desc.label = "ui test target";
    mColor = std::move(gl::Texture::create2D(desc)).value();
    mFramebuffer = gl::Framebuffer::create("ui test target");
    mFramebuffer.attachColor(0, mColor);
    EXPECT_TRUE(mFramebuffer.checkComplete());
    mFramebuffer.clearColor(0, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    gl::bindFramebuffer(mFramebuffer, width, height);
  }

  void read() {
    mPixels.assign(static_cast<std::size_t>(mWidth * mHeight * 4), 0);
    gl::finish();
    mColor.download(0, gl::PixelType::RGBA8, mPixels.data(), mPixels.size());
  }

  // (x, y) in framebuffer pixels from the top-left, as the overlay lays out.
  Pixel at(int x, int y) const {
    const std::size_t i = static_cast<std::size_t>(((mHeight - 1 - y) * mWidth + x) * 4);
    return {mPixels[i], mPixels[i + 1], mPixels[i + 2], mPixels[i + 3]};
  }
  // The pixel under a logical position at `scale`.
  Pixel atLogical(glm::vec2 p, float scale) const {
    return at(static_cast<int>(p.x * scale), static_cast<int>(p.y * scale));
  }
  int width() const { return mWidth; }
  int height() const { return mHeight; }

 private:
  int mWidth;
  int mHeight;
  gl::Texture mColor;
  gl::Framebuffer mFramebuffer;
  std::vector<std::uint8_t> mPixels;
};

class UiGlTest : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (HasFatalFailure()) return;
    Result<Ui> created = Ui::create();
    ASSERT_TRUE(created) << created.error().message;
    ui = std::make_unique<Ui>(std::move(created).value());
    Result<std::unique_ptr<GlRenderer>> backend = GlRenderer::create(ui->fontAtlas());
    ASSERT_TRUE(backend) << backend.error().message;
    renderer = std::move(backend).value();
    EXPECT_TRUE(ui->fontAtlas().textureId.valid());
  }
  void TearDown() override {
    renderer.reset();
    test::GlTest::TearDown();
  }

  std::unique_ptr<Ui> ui;
  std::unique_ptr<GlRenderer> renderer;
};

TEST_F(UiGlTest, DrawsAKnownPanelAt1xAnd2x) {
  Style& style = ui->style();
  style.panelBackground = kBlue;
  style.button = style.buttonHovered = style.buttonActive = kRed;
  style.text = kWhite;
  for (float scale : {1.0f, 2.0f}) {
    SCOPED_TRACE("framebuffer scale " + std::to_string(scale));
    Input input;
    input.displaySize = {160.0f, 100.0f};
    input.framebufferScale = scale;
    Rect button;
    ui->beginFrame(input);
    PanelDesc desc;
    desc.position = {10.0f, 10.0f};
    desc.size = {140.0f, 80.0f};
    ui->beginPanel("Known", desc);
    ui->button("OK", {60.0f, 30.0f});
    button = ui->lastItemRect();
    ui->endPanel();
    const DrawList& list = ui->endFrame();

    Target target(static_cast<int>(160.0f * scale), static_cast<int>(100.0f * scale));
    renderer->render(list);
    EXPECT_EQ(renderer->skippedCommands(), 0);
    EXPECT_GT(renderer->drawCalls(), 0);
    target.read();

    // Outside the panel: the clear colour. Inside, away from widgets: the background.
    const Pixel outside = target.atLogical({5.0f, 5.0f}, scale);
    EXPECT_EQ(outside.r + outside.g + outside.b, 0);
    const Pixel background = target.atLogical({140.0f, 84.0f}, scale);
    EXPECT_EQ(background.r, 0);
    EXPECT_EQ(background.g, 0);
    EXPECT_EQ(background.b, 255);
    const Pixel buttonPixel = target.atLogical(button.min + glm::vec2(2.0f), scale);
    EXPECT_EQ(buttonPixel.r, 255);
    EXPECT_EQ(buttonPixel.g, 0);
    EXPECT_EQ(buttonPixel.b, 0);

    // White text on red: green marks text. It lies inside the label's rectangle only.
    const glm::vec2 textSize = ui->font().measure("OK");
    const glm::vec2 textMin = glm::floor(button.center() - textSize * 0.5f + 0.5f);
    const Rect textRect{textMin, textMin + textSize};
    const Rect textPixels = textRect.expand(1.0f);
    int inside = 0;
    int strayOutside = 0;
    for (int y = static_cast<int>(button.min.y * scale); y < static_cast<int>(button.max.y * scale);
         ++y) {
      for (int x = static_cast<int>(button.min.x * scale);
           x < static_cast<int>(button.max.x * scale); ++x) {
        const Pixel p = target.at(x, y);
        const glm::vec2 logical =
            (glm::vec2(static_cast<float>(x), static_cast<float>(y)) + 0.5f) / scale;
        if (textPixels.contains(logical)) {
          inside += p.g > 128 ? 1 : 0;
        } else {
          strayOutside += p.g > 8 ? 1 : 0;
          if (p.g > 8) {
            ADD_FAILURE() << "text pixel outside the label at " << x << ", " << y;
            break;
          }
        }
      }
    }
    // "OK" at 15 px covers a few dozen pixels at 1x, four times as many at 2x.
    EXPECT_GT(inside, static_cast<int>(20.0f * scale * scale));
    EXPECT_EQ(strayOutside, 0);
    // Crisp at 2x: some text pixels are fully covered (a blurry upscale would have none).
    if (scale == 2.0f) {
      int solid = 0;
      for (int y = 0; y < target.height(); ++y) {
        for (int x = 0; x < target.width(); ++x) {
          const Pixel p = target.at(x, y);
          solid += (p.r == 255 && p.g == 255 && p.b == 255) ? 1 : 0;
        }
      }
      EXPECT_GT(solid, 20);
    }
  }
}

// A cube map whose faces are six distinct colours, shown face by face.
TEST_F(UiGlTest, ShowsCubeMapFacesAnd2DTextures) {
  const std::array<Color, 6> faces = {rgba(255, 0, 0),   rgba(0, 255, 0),   rgba(0, 0, 255),
                                      rgba(255, 255, 0), rgba(0, 255, 255), rgba(255, 0, 255)};
  GLuint cube = 0;
  glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &cube);
  glTextureStorage2D(cube, 1, GL_RGBA8, 4, 4);
  for (int face = 0; face < 6; ++face) {
    const std::vector<Color> texels(16, faces[static_cast<std::size_t>(face)]);
    glTextureSubImage3D(cube, 0, 0, 0, face, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  const TextureId cubeId = renderer->registerCubeMap(cube);

  // 2D: row 0 (t = 0) red, row 1 green, alpha 0 (shown opaque by default). Read near the top
  // and bottom edges, where clamp-to-edge filtering gives the pure texel.
  gl::TextureDesc desc;
  desc.width = 2;
  desc.height = 2;
  Result<gl::Texture> texture = gl::Texture::create2D(desc);
  ASSERT_TRUE(texture) << texture.error().message;
  const std::array<Color, 4> texels = {rgba(255, 0, 0, 0), rgba(255, 0, 0, 0), rgba(0, 255, 0, 0),
                                       rgba(0, 255, 0, 0)};
  texture->upload(0, 0, 0, 2, 2, gl::PixelType::RGBA8, texels.data());
  const TextureId opaqueId = renderer->registerTexture(*texture);
  const TextureId alphaId = renderer->registerTexture(*texture, ImageOptions{false, false, false});
  EXPECT_NE(opaqueId, alphaId);
  // A red texel of alpha 128 shown as its alpha alone: mid grey.
  gl::TextureDesc halfDesc;
  halfDesc.width = 1;
  halfDesc.height = 1;
  Result<gl::Texture> half = gl::Texture::create2D(halfDesc);
  ASSERT_TRUE(half) << half.error().message;
  const Color halfTexel = rgba(255, 0, 0, 128);
  half->upload(0, 0, 0, 1, 1, gl::PixelType::RGBA8, &halfTexel);
  ImageOptions greyOptions;
  greyOptions.alphaAsGrey = true;
  const TextureId greyId = renderer->registerTexture(*half, greyOptions);

  ui->style().panelBackground = rgba(0, 0, 0);
  Input input;
  input.displaySize = {200.0f, 100.0f};
  std::array<Rect, 6> faceRects;
  Rect opaqueRect;
  Rect alphaRect;
  Rect greyRect;
  ui->beginFrame(input);
  PanelDesc panel;
  panel.position = {0.0f, 0.0f};
  ui->beginPanel("Maps", panel);
  for (int face = 0; face < 6; ++face) {
    if (face > 0) ui->sameLine(2.0f);
    ui->image({cubeId, face}, {24.0f, 24.0f});
    faceRects[static_cast<std::size_t>(face)] = ui->lastItemRect();
  }
  ui->image({opaqueId, 0}, {32.0f, 32.0f});
  opaqueRect = ui->lastItemRect();
  ui->sameLine();
  ui->image({alphaId, 0}, {32.0f, 32.0f});
  alphaRect = ui->lastItemRect();
  ui->sameLine();
  ui->image({greyId, 0}, {32.0f, 32.0f});
  greyRect = ui->lastItemRect();
  ui->endPanel();
  const DrawList& list = ui->endFrame();

  Target target(200, 100);
  renderer->render(list);
  EXPECT_EQ(renderer->skippedCommands(), 0);
  target.read();
  for (int face = 0; face < 6; ++face) {
    SCOPED_TRACE("face " + std::to_string(face));
    const Pixel p = target.atLogical(faceRects[static_cast<std::size_t>(face)].center(), 1.0f);
    const Color want = faces[static_cast<std::size_t>(face)];
    EXPECT_EQ(p.r, red(want));
    EXPECT_EQ(p.g, green(want));
    EXPECT_EQ(p.b, blue(want));
  }
  const Pixel top = target.atLogical(opaqueRect.min + glm::vec2(16.0f, 2.0f), 1.0f);
  const Pixel bottom = target.atLogical(opaqueRect.min + glm::vec2(16.0f, 29.0f), 1.0f);
  EXPECT_EQ(top.r, 255);
  EXPECT_EQ(top.g, 0);
  EXPECT_EQ(bottom.r, 0);
  EXPECT_EQ(bottom.g, 255);
  // With its alpha respected, the transparent texture leaves the black background.
  const Pixel transparent = target.atLogical(alphaRect.center(), 1.0f);
  EXPECT_EQ(transparent.r + transparent.g + transparent.b, 0);
  const Pixel grey = target.atLogical(greyRect.center(), 1.0f);
  EXPECT_NEAR(grey.r, 128, 1);
  EXPECT_NEAR(grey.g, 128, 1);
  EXPECT_NEAR(grey.b, 128, 1);

  // Unregistered textures are skipped, not drawn with whatever is bound.
  renderer->unregisterTexture(alphaId);
  renderer->render(list);
  EXPECT_EQ(renderer->skippedCommands(), 1);
  glDeleteTextures(1, &cube);
}

TEST_F(UiGlTest, RestoresTheGlStateItChanges) {
  Input input;
  input.displaySize = {64.0f, 64.0f};
  ui->beginFrame(input);
  ui->beginPanel("State");
  ui->text("x");
  ui->endPanel();
  const DrawList& list = ui->endFrame();
  Target target(64, 64);

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glScissor(1, 2, 3, 4);
  glViewport(5, 6, 7, 8);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glActiveTexture(GL_TEXTURE3);
  glUseProgram(0);
  renderer->render(list);
  EXPECT_GT(renderer->drawCalls(), 0);

  EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
  EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
  GLint box[4] = {};
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(box[0], 1);
  EXPECT_EQ(box[3], 4);
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], 5);
  EXPECT_EQ(viewport[2], 7);
  GLint value = 0;
  glGetIntegerv(GL_CLIP_DEPTH_MODE, &value);
  EXPECT_EQ(value, GL_ZERO_TO_ONE);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &value);
  EXPECT_EQ(value, GL_TEXTURE3);
  glGetIntegerv(GL_CURRENT_PROGRAM, &value);
  EXPECT_EQ(value, 0);

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glActiveTexture(GL_TEXTURE0);
  glViewport(0, 0, 64, 64);
}

}  // namespace
}  // namespace specula::ui
