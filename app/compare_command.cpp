// `specula compare`: error metrics between two images, optionally on a mask's pixels only.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/image/image_io.h"
#include "core/metrics/metrics.h"

namespace specula::app {
namespace {

static_assert(kMaxReadImageSize == kMaxImageSize,
              "readImage reads every image Specula renders, and no larger");

struct CompareOptions {
  std::string a, b, mask, diff;
  float diffScale = 0.1f;
  bool json = false;
  bool force = false;
};

nlohmann::json toJson(const ErrorStats& s) {
  return {{"pixels", s.pixels}, {"rmse", s.rmse}, {"psnr", s.psnr}, {"mean", s.mean},
          {"max", s.max}};
}

std::size_t nonFinitePixels(const Image& image) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < image.pixelCount(); ++i) {
    const glm::vec4& p = image.data()[i];
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) || !std::isfinite(p.a))
      ++count;
  }
  return count;
}

int runCompare(const CompareOptions& o) {
  // Before reading anything: a --diff that cannot be written is a bad option (exit 2).
  if (!o.diff.empty())
    if (Status diff = checkImageOutput(o.diff, o.force); !diff) {
      std::fprintf(stderr, "specula: %s\n", diff.error().message.c_str());
      return kExitBadInput;
    }
  auto a = readImage(o.a);
  if (!a) {
    std::fprintf(stderr, "specula: %s\n", a.error().message.c_str());
    return kExitBadInput;
  }
  auto b = readImage(o.b);
  if (!b) {
    std::fprintf(stderr, "specula: %s\n", b.error().message.c_str());
    return kExitBadInput;
  }
  std::optional<Image> mask;
  if (!o.mask.empty()) {
    auto m = readImage(o.mask);
    if (!m) {
      std::fprintf(stderr, "specula: %s\n", m.error().message.c_str());
      return kExitBadInput;
    }
    // NaN > 0.5 is false: a NaN pixel would quietly leave the mask instead of being refused.
    const std::size_t nonFinite = nonFinitePixels(*m);
    if (nonFinite > 0) {
      std::fprintf(stderr, "specula: %s: the mask has %zu pixels with NaN or Inf values\n",
                   o.mask.c_str(), nonFinite);
      return kExitBadInput;
    }
    mask = std::move(*m);
  }
  auto comparison = compareImages(*a, *b, mask ? &*mask : nullptr);
  if (!comparison) {
    std::fprintf(stderr, "specula: %s and %s: %s\n", o.a.c_str(), o.b.c_str(),
                 comparison.error().message.c_str());
    return kExitBadInput;
  }
  if (!o.diff.empty()) {
    auto diff = differenceImage(*a, *b, o.diffScale);
    auto written = diff ? writeImageTemporary(o.diff, *diff) : Result<PendingFile>(diff.error());
    if (!written) {
      std::fprintf(stderr, "specula: %s\n", written.error().message.c_str());
      return kExitFailure;
    }
    OutputSet outputs;
    outputs.add(std::move(written).value());
    if (const int code = publishOutputs(outputs, o.force); code != kExitOk) return code;
  }
  const Comparison& c = *comparison;
  if (o.json) {
    nlohmann::json j = toJson(c.all);
    j["non_finite"] = c.nonFinite;
    if (c.masked) j["mask"] = toJson(*c.masked);
    std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  auto line = [](const char* name, const ErrorStats& s) {
    std::printf("%-10s %8zu px  PSNR %7.2f dB  RMSE %.5f  mean %.5f  max %.5f\n", name,
                s.pixels, s.psnr, s.rmse, s.mean, s.max);
  };
  line("all", c.all);
  if (c.masked) line("mask", *c.masked);
  if (c.nonFinite) std::printf("non-finite %zu pixels (NaN or Inf)\n", c.nonFinite);
  if (!o.diff.empty()) std::printf("diff       %s\n", o.diff.c_str());
  return kExitOk;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Error between two images (on sRGB-encoded values): RMSE, PSNR, mean, max");
  cmd->add_option("a", options->a, "First image (e.g. a render)")->required();
  cmd->add_option("b", options->b, "Second image (e.g. the reference)")->required();
  cmd->add_option("--mask", options->mask,
                  "Mask image (from `specula reference --mask`): also measure its pixels alone");
  cmd->add_option("--diff", options->diff, "Write a false-colour difference image");
  cmd->add_option("--diff-scale", options->diffScale,
                  "Error shown at full brightness in --diff")
      ->default_str("0.1")
      ->check(positiveNumberValidator());
  cmd->add_flag("--json", options->json,
                "One JSON object: rmse, psnr, mean, max, pixels, and the same under \"mask\"");
  cmd->add_flag("--force", options->force, "Overwrite the --diff file");
  return [options] { return runCompare(*options); };
}

}  // namespace specula::app
