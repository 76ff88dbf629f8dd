// Font: a TrueType face (DejaVu Sans by default) rasterised with stb_truetype into an alpha
// atlas, plus the metrics text layout needs. No GL: the backend uploads FontAtlas::alpha and
// writes the texture id it made into FontAtlas::textureId.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/font_path.h"  // defaultFontPath(): where Ui::create looks unless told
#include "core/base/result.h"
#include "core/base/utf8.h"  // decodeUtf8, for text layout
#include "ui/types.h"

namespace specula::ui {

// The baked glyph image of every character the overlay can draw.
struct FontAtlas {
  int width = 0;
  int height = 0;
  // width * height coverage values, row 0 at the top (v = 0). The 3x3 block at the top-left
  // corner is fully covered, so solid shapes sample it and share the text's draw commands.
  std::vector<std::uint8_t> alpha;
  glm::vec2 whiteUv{0.0f};  // the centre of that solid block
  // Incremented whenever the pixels change (a new framebuffer scale rebakes the atlas), so the
  // backend knows to upload again.
  std::uint64_t revision = 0;
  // Filled by the backend (GlRenderer::create); draw commands reference the atlas through it.
  TextureId textureId;
};

// One character's quad, in framebuffer pixels relative to the pen (x right, y down from the
// baseline); integral, so text placed on whole framebuffer pixels samples texels exactly.
struct Glyph {
  char32_t codepoint = 0;
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  glm::vec2 uv0{0.0f};   // atlas coordinates of (x0, y0)
  glm::vec2 uv1{0.0f};   // and of (x1, y1)
  float advance = 0.0f;  // framebuffer pixels to the next pen position
};

class Font {
 public:
  // Loads a .ttf and bakes printable ASCII (32..126) and extraCodepoints() at `pixelSize`
  // logical pixels times `framebufferScale`, so text is crisp at 1x and 2x. A missing or
  // unreadable file is an error naming the path, e.g. "font '/x.ttf': cannot open file".
  static Result<Font> load(const std::string& path, float pixelSize, float framebufferScale = 1.0f);
  // The same from bytes already in memory; `name` identifies them in errors.
  static Result<Font> fromMemory(std::vector<unsigned char> ttf, const std::string& name,
                                 float pixelSize, float framebufferScale = 1.0f);

  Font();
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Rebakes the atlas for another framebuffer scale (a window moved to a HiDPI monitor);
  // keeps the texture id and bumps the atlas revision. Precondition: scale > 0.
  void setFramebufferScale(float scale);

  float pixelSize() const { return mPixelSize; }  // logical pixels (the em height asked for)
  float framebufferScale() const { return mScale; }
  // Logical pixels from one line's top to the next line's top, and from a line's top to its
  // baseline; both whole framebuffer pixels.
  float lineHeight() const { return mLineHeight; }
  float ascent() const { return mAscent; }

  // The glyph of `c`, or of '?' when the atlas has none for it.
  const Glyph& glyph(char32_t c) const;
  bool hasGlyph(char32_t c) const;
  // Width of the widest line and height of all lines of UTF-8 `text`, in logical pixels.
  glm::vec2 measure(std::string_view text) const;

  FontAtlas& atlas() { return mAtlas; }
  const FontAtlas& atlas() const { return mAtlas; }

  // Symbols baked besides ASCII: arrows, triangles, check mark, degree, plus-minus, times,
  // micro, ellipsis (those the font has).
  static std::span<const char32_t> extraCodepoints();

 private:
  struct Face;  // the stb_truetype state, kept out of this header
  void bake();

  std::unique_ptr<Face> mFace;
  float mPixelSize = 0.0f;
  float mScale = 1.0f;
  float mLineHeight = 0.0f;
  float mAscent = 0.0f;
  std::vector<Glyph> mGlyphs;  // printable ASCII first (index c - 32), then the extras found
  FontAtlas mAtlas;
};

}  // namespace specula::ui
