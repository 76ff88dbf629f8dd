// Image error metrics: RMSE, PSNR, mean and maximum error over a whole image and over a mask
// (the reflective pixels of the reference), and a false-colour difference image.
// Depends on core/image and core/base only.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/base/result.h"
#include "core/image/image.h"

namespace specula {

// Errors are measured on what a viewer sees: each RGB channel sRGB-encoded and clamped to
// [0, 1] (alpha ignored), so a PSNR here is comparable with 8-bit image metrics.
struct ErrorStats {
  std::size_t pixels = 0;  // pixels measured
  double rmse = 0.0;       // sqrt(mean of squared channel differences)
  double psnr = 0.0;       // 20 log10(1 / rmse) dB; capped at kMaxPsnr when identical
  double mean = 0.0;       // mean absolute channel difference
  double max = 0.0;        // largest absolute channel difference
};

inline constexpr double kMaxPsnr = 200.0;

struct Comparison {
  ErrorStats all;
  std::optional<ErrorStats> masked;  // present when a mask was given
  std::size_t nonFinite = 0;         // NaN or Inf pixels in either image (counted as error 1)
};

// A mask is an image whose pixels with B > 0.5 are selected (ReferenceMask::toImage()).
// Errors: size mismatch; a mask selecting no pixels is allowed (masked->pixels == 0).
Result<Comparison> compareImages(const Image& a, const Image& b, const Image* mask = nullptr);

// Per-pixel error (max channel difference, displayed values) mapped through a perceptual
// colour map: black = 0, bright yellow >= `scale`. Through OpenImageIO's colour maps.
Result<Image> differenceImage(const Image& a, const Image& b, float scale = 0.1f);

// PSNR of an RMSE as defined above.
double psnrFromRmse(double rmse);

// The reflected rays a ray tracer needs for one sample per pixel, from a reference mask
// (ReferenceMask::toImage(): G = the reflected rays on the pixel's path, each bounce one ray
// whether it hits or not): the sum of G, and per level L = 1..depth the pixels whose path
// reaches level L ([L - 1]). The denominator of the texel efficiency (texels rendered into
// reflection maps / reflected samples; core/render/README.md, "Area-scaled maps").
long long reflectedSamples(const Image& mask);
std::vector<long long> reflectedSamplesPerLevel(const Image& mask, int depth);
// texels / samples; 0 when there are no samples.
double texelEfficiency(long long texels, long long samples);

}  // namespace specula
