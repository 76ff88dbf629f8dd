// Image error metrics (see metrics.h). The false-colour map comes from OpenImageIO, loaded on
// first use (core/image/image_library.h).
#include "core/metrics/metrics.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/image/image_library.h"

namespace specula {
namespace {

float displayed(float linear) { return std::isfinite(linear) ? linearToSrgb(linear) : -1.0f; }

struct Accumulator {
  std::size_t pixels = 0;
  double sumSq = 0.0, sumAbs = 0.0, max = 0.0;
  void add(const glm::vec4& a, const glm::vec4& b) {
    ++pixels;
    for (int c = 0; c < 3; ++c) {
      const float x = displayed(a[c]), y = displayed(b[c]);
      const double d = (x < 0.0f || y < 0.0f) ? 1.0 : std::abs(static_cast<double>(x) - y);
      sumSq += d * d;
      sumAbs += d;
      max = std::max(max, d);
    }
  }
  ErrorStats stats() const {
    ErrorStats s;
    s.pixels = pixels;
    if (pixels == 0) return s;
    const double n = 3.0 * static_cast<double>(pixels);
    s.rmse = std::sqrt(sumSq / n);
    s.psnr = psnrFromRmse(s.rmse);
    s.mean = sumAbs / n;
    s.max = max;
    return s;
  }
};

bool finite(const glm::vec4& v) {
  return std::isfinite(v.r) && std::isfinite(v.g) && std::isfinite(v.b) && std::isfinite(v.a);
}

}  // namespace

double psnrFromRmse(double rmse) {
  if (rmse <= 0.0) return kMaxPsnr;
  return std::min(kMaxPsnr, 20.0 * std::log10(1.0 / rmse));
}

Result<Comparison> compareImages(const Image& a, const Image& b, const Image* mask) {
  if (a.width() != b.width() || a.height() != b.height())
    return makeError("images differ in size: " + std::to_string(a.width()) + "x" +
                     std::to_string(a.height()) + " and " + std::to_string(b.width()) + "x" +
                     std::to_string(b.height()));
  if (mask && (mask->width() != a.width() || mask->height() != a.height()))
    return makeError("mask is " + std::to_string(mask->width()) + "x" +
                     std::to_string(mask->height()) + ", images are " +
                     std::to_string(a.width()) + "x" + std::to_string(a.height()));
  Comparison result;
  Accumulator all, masked;
  for (std::size_t i = 0; i < a.pixelCount(); ++i) {
    const glm::vec4& pa = a.data()[i];
    const glm::vec4& pb = b.data()[i];
    if (!finite(pa) || !finite(pb)) ++result.nonFinite;
    all.add(pa, pb);
    if (mask && mask->data()[i].b > 0.5f) masked.add(pa, pb);
  }
  result.all = all.stats();
  if (mask) result.masked = masked.stats();
  return result;
}

Result<Image> differenceImage(const Image& a, const Image& b, float scale) {
  if (a.width() != b.width() || a.height() != b.height())
    return makeError("images differ in size");
  const int w = a.width(), h = a.height();
  Result<const imagelib::Library*> library = imageLibrary();
  if (!library) return makeError("difference image: " + library.error().message);
  const auto index = [w](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
  };
  std::vector<float> error(a.pixelCount());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float e = 0.0f;
      for (int c = 0; c < 3; ++c) {
        const float u = displayed(a.at(x, y)[c]), v = displayed(b.at(x, y)[c]);
        e = std::max(e, (u < 0.0f || v < 0.0f) ? 1.0f : std::abs(u - v));
      }
      const float value = std::clamp(e / std::max(scale, 1e-6f), 0.0f, 1.0f);
      error[index(x, y)] = value;
    }
  }
  std::vector<float> coloured(error.size() * 3);
  if (std::string failed = (*library)->colorMap(error.data(), w, h, "inferno", coloured.data());
      !failed.empty())
    return makeError("difference image: " + failed);
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* rgb = &coloured[index(x, y) * 3];
      // The colour map gives display values; store them linear so PNG output shows the map.
      out.at(x, y) = glm::vec4(srgbToLinear(rgb[0]), srgbToLinear(rgb[1]), srgbToLinear(rgb[2]), 1.0f);
    }
  }
  return out;
}

long long reflectedSamples(const Image& mask) {
  long long total = 0;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x)
      total += std::max(0L, std::lround(mask.at(x, y).g));
  return total;
}

std::vector<long long> reflectedSamplesPerLevel(const Image& mask, int depth) {
  std::vector<long long> counts(static_cast<std::size_t>(std::max(depth, 0)), 0);
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) {
      const long reached = std::min<long>(std::lround(mask.at(x, y).g), depth);
      for (long level = 1; level <= reached; ++level) ++counts[static_cast<std::size_t>(level - 1)];
    }
  return counts;
}

double texelEfficiency(long long texels, long long samples) {
  return samples > 0 ? static_cast<double>(texels) / static_cast<double>(samples) : 0.0;
}

}  // namespace specula
