// Font loading and atlas baking with stb_truetype (see font.h). Debian's libstb exports the
// stbtt_* functions, so only the header is included here (no STB_TRUETYPE_IMPLEMENTATION).
#include "ui/font.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "core/base/check.h"

namespace specula::ui {

namespace {

constexpr char32_t kFirstAscii = 32;
constexpr char32_t kLastAscii = 126;
constexpr char32_t kExtras[] = {
    U'\u2190', U'\u2191', U'\u2192', U'\u2193',  // arrows: left, up, right, down
    U'\u25B2', U'\u25B6', U'\u25BC', U'\u25C0',  // triangles: up, right, down, left
    U'\u2713', U'\u00B0', U'\u00B1', U'\u00D7',  // check mark, degree, plus-minus, times
    U'\u00B5', U'\u2026',                        // micro, ellipsis
};
constexpr int kPadding = 1;     // empty texels around each glyph, so linear filtering never bleeds
constexpr int kWhiteBlock = 3;  // side of the solid block at the atlas's top-left

}  // namespace

struct Font::Face {
  std::vector<unsigned char> ttf;  // stbtt_fontinfo points into this buffer
  stbtt_fontinfo info{};
  std::string name;
};

Font::Font() = default;
Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

std::span<const char32_t> Font::extraCodepoints() { return kExtras; }

Result<Font> Font::load(const std::string& path, float pixelSize, float framebufferScale) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return makeError("font '" + path +
                     "': cannot open file (install fonts-dejavu-core or pass another .ttf)");
  }
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)),
                                   std::istreambuf_iterator<char>());
  if (file.bad()) return makeError("font '" + path + "': read failed");
  return fromMemory(std::move(bytes), path, pixelSize, framebufferScale);
}

Result<Font> Font::fromMemory(std::vector<unsigned char> ttf, const std::string& name,
                              float pixelSize, float framebufferScale) {
  if (!(pixelSize >= 4.0f && pixelSize <= 256.0f)) {
    return makeError("font '" + name + "': pixel size " + std::to_string(pixelSize) +
                     " is outside 4..256");
  }
  if (!(framebufferScale > 0.0f && framebufferScale <= 8.0f)) {
    return makeError("font '" + name + "': framebuffer scale " + std::to_string(framebufferScale) +
                     " is outside (0, 8]");
  }
  Font font;
  font.mFace = std::make_unique<Face>();
  font.mFace->ttf = std::move(ttf);
  font.mFace->name = name;
  const unsigned char* data = font.mFace->ttf.data();
  const int offset = font.mFace->ttf.size() < 12 ? -1 : stbtt_GetFontOffsetForIndex(data, 0);
  if (offset < 0 || stbtt_InitFont(&font.mFace->info, data, offset) == 0) {
    return makeError("font '" + name + "': not a TrueType font");
  }
  for (char32_t c = kFirstAscii; c <= kLastAscii; ++c) {
    if (stbtt_FindGlyphIndex(&font.mFace->info, static_cast<int>(c)) == 0 && c != U' ') {
      return makeError("font '" + name + "': has no glyph for '" +
                       std::string(1, static_cast<char>(c)) + "' (printable ASCII is required)");
    }
  }
  font.mPixelSize = pixelSize;
  font.mScale = framebufferScale;
  font.bake();
  return font;
}

void Font::setFramebufferScale(float scale) {
  SPECULA_CHECK(scale > 0.0f && mFace != nullptr);
  if (scale == mScale) return;
  mScale = scale;
  bake();
}

void Font::bake() {
  const stbtt_fontinfo& info = mFace->info;
  const float pixels = mPixelSize * mScale;  // em height in framebuffer pixels
  const float s = stbtt_ScaleForPixelHeight(&info, pixels);
  int ascent = 0;
  int descent = 0;
  int lineGap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &lineGap);
  // Whole framebuffer pixels, so baselines land on pixel rows.
  const float ascentPx = std::ceil(static_cast<float>(ascent) * s);
  const float linePx = std::ceil(static_cast<float>(ascent - descent) * s);
  mAscent = ascentPx / mScale;
  mLineHeight = linePx / mScale;

  std::vector<char32_t> codepoints;
  for (char32_t c = kFirstAscii; c <= kLastAscii; ++c) codepoints.push_back(c);
  for (char32_t c : kExtras) {
    if (stbtt_FindGlyphIndex(&info, static_cast<int>(c)) != 0) codepoints.push_back(c);
  }

  // Shelf packing, in codepoint order: rows of glyphs left to right, the solid block first.
  const int atlasWidth = pixels > 48.0f ? 1024 : 512;
  struct Placed {
    int glyphIndex, x, y, w, h, x0, y0;
  };
  std::vector<Placed> placed;
  mGlyphs.clear();
  int penX = kWhiteBlock + kPadding;
  int penY = 0;
  int shelfHeight = kWhiteBlock;
  for (char32_t c : codepoints) {
    const int g = stbtt_FindGlyphIndex(&info, static_cast<int>(c));
    int x0 = 0;
    int y0 = 0;
    int x1 = 0;
    int y1 = 0;
    stbtt_GetGlyphBitmapBox(&info, g, s, s, &x0, &y0, &x1, &y1);
    int advance = 0;
    int bearing = 0;
    stbtt_GetGlyphHMetrics(&info, g, &advance, &bearing);
    const int w = x1 - x0;
    const int h = y1 - y0;
    if (penX + w + kPadding > atlasWidth) {
      penX = 0;
      penY += shelfHeight + kPadding;
      shelfHeight = 0;
    }
    Glyph glyph;
    glyph.codepoint = c;
    glyph.x0 = x0;
    glyph.y0 = y0;
    glyph.x1 = x1;
    glyph.y1 = y1;
    glyph.advance = static_cast<float>(advance) * s;
    placed.push_back({static_cast<int>(mGlyphs.size()), penX, penY, w, h, x0, y0});
    mGlyphs.push_back(glyph);
    penX += w + kPadding;
    shelfHeight = std::max(shelfHeight, h);
  }
  const int atlasHeight = penY + shelfHeight + kPadding;

  mAtlas.width = atlasWidth;
  mAtlas.height = atlasHeight;
  mAtlas.alpha.assign(static_cast<std::size_t>(atlasWidth) * static_cast<std::size_t>(atlasHeight),
                      0);
  for (int y = 0; y < kWhiteBlock; ++y) {
    for (int x = 0; x < kWhiteBlock; ++x) {
      mAtlas.alpha[static_cast<std::size_t>(y * atlasWidth + x)] = 255;
    }
  }
  const glm::vec2 texel(1.0f / static_cast<float>(atlasWidth),
                        1.0f / static_cast<float>(atlasHeight));
  mAtlas.whiteUv = glm::vec2(0.5f * kWhiteBlock) * texel;
  for (const Placed& p : placed) {
    Glyph& glyph = mGlyphs[static_cast<std::size_t>(p.glyphIndex)];
    if (p.w > 0 && p.h > 0) {
      unsigned char* dst = mAtlas.alpha.data() + static_cast<std::size_t>(p.y * atlasWidth + p.x);
      stbtt_MakeGlyphBitmap(&info, dst, p.w, p.h, atlasWidth, s, s,
                            stbtt_FindGlyphIndex(&info, static_cast<int>(glyph.codepoint)));
    }
    glyph.uv0 = glm::vec2(static_cast<float>(p.x), static_cast<float>(p.y)) * texel;
    glyph.uv1 = glm::vec2(static_cast<float>(p.x + p.w), static_cast<float>(p.y + p.h)) * texel;
  }
  ++mAtlas.revision;
}

bool Font::hasGlyph(char32_t c) const {
  if (c >= kFirstAscii && c <= kLastAscii) return true;
  return std::any_of(mGlyphs.begin() + static_cast<std::ptrdiff_t>(kLastAscii - kFirstAscii + 1),
                     mGlyphs.end(), [c](const Glyph& g) { return g.codepoint == c; });
}

const Glyph& Font::glyph(char32_t c) const {
  SPECULA_CHECK(!mGlyphs.empty());
  if (c >= kFirstAscii && c <= kLastAscii) return mGlyphs[c - kFirstAscii];
  for (std::size_t i = kLastAscii - kFirstAscii + 1; i < mGlyphs.size(); ++i) {
    if (mGlyphs[i].codepoint == c) return mGlyphs[i];
  }
  return mGlyphs[U'?' - kFirstAscii];
}

glm::vec2 Font::measure(std::string_view text) const {
  float widest = 0.0f;
  float line = 0.0f;
  int lines = 1;
  for (std::size_t pos = 0; pos < text.size();) {
    const char32_t c = decodeUtf8(text, &pos);
    if (c == U'\n') {
      widest = std::max(widest, line);
      line = 0.0f;
      ++lines;
      continue;
    }
    line += glyph(c).advance;
  }
  widest = std::max(widest, line);
  // Advances are fractional framebuffer pixels; the drawn width rounds up to a whole one.
  return {std::ceil(widest) / mScale, static_cast<float>(lines) * mLineHeight};
}

}  // namespace specula::ui
