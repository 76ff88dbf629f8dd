// `specula reference`: the Embree ground truth of a view, with its reflective-pixel mask.
#include <cstdio>
#include <filesystem>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "core/image/image_io.h"
#include "core/reference/reference_tracer.h"

namespace specula::app {
namespace {

struct ReferenceOptions {
  ViewOptions view;
  std::string out;
  std::string mask;
  RenderSettingOptions settings;  // --depth: the settings table's (`scene` = the scene's, else 2)
  int spp = 1;
  int glossSamples = 16;
  bool force = false;
};

int runReference(const ReferenceOptions& options) {
  const auto size = parseSize(options.view.size);
  if (!size) {
    std::fprintf(stderr, "specula: %s\n", size.error().message.c_str());
    return kExitBadInput;
  }
  for (const std::string& path : {options.out, options.mask}) {
    if (path.empty()) continue;
    if (!isWritableImagePath(path)) {
      std::fprintf(stderr, "specula: %s: unsupported output format (use .png or .exr)\n", path.c_str());
      return kExitBadInput;
    }
    if (std::filesystem::exists(path) && !options.force) {
      std::fprintf(stderr, "specula: %s: file exists; use --force to overwrite it\n", path.c_str());
      return kExitBadInput;
    }
  }
  if (options.spp < 1 || options.spp > 4096 || options.glossSamples < 1 ||
      options.glossSamples > 4096) {
    std::fprintf(stderr, "specula: --spp and --gloss-samples must be between 1 and 4096\n");
    return kExitBadInput;
  }
  auto scene = loadSceneFor(options.view);
  if (!scene) {
    std::fprintf(stderr, "specula: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  auto view = viewFor(*scene, options.view, *size);
  if (!view) {
    std::fprintf(stderr, "specula: %s\n", view.error().message.c_str());
    return kExitBadInput;
  }
  RenderSettings depthSetting;
  if (Status set = options.settings.apply(depthSetting); !set) {
    std::fprintf(stderr, "specula: %s\n", set.error().message.c_str());
    return kExitBadInput;
  }
  const int depth = depthSetting.effectiveDepth(scene->defaultDepth);
  if (depth > kMaxReflectionDepth) {
    std::fprintf(stderr, "specula: the scene's depth %d is over %d\n", depth, kMaxReflectionDepth);
    return kExitBadInput;
  }

  auto tracer = ReferenceTracer::create(*scene);
  if (!tracer) {
    std::fprintf(stderr, "specula: %s\n", tracer.error().message.c_str());
    return kExitFailure;
  }
  ProgressBar bar("reference");
  ReferenceSettings settings;
  settings.width = size->width;
  settings.height = size->height;
  settings.depth = depth;
  settings.samplesPerPixel = options.spp;
  settings.glossSamples = options.glossSamples;
  settings.progress = [&bar](float f) { bar.update(f); };
  auto result = (*tracer)->render(*view, settings);
  bar.finish();
  if (!result) {
    std::fprintf(stderr, "specula: %s\n", result.error().message.c_str());
    return kExitFailure;
  }
  WriteOptions write;
  write.overwrite = options.force;
  if (!options.out.empty()) {
    if (auto s = writeImage(options.out, result->image, write); !s) {
      std::fprintf(stderr, "specula: %s\n", s.error().message.c_str());
      return kExitFailure;
    }
  }
  if (!options.mask.empty()) {
    if (auto s = writeImage(options.mask, result->mask.toImage(), write); !s) {
      std::fprintf(stderr, "specula: %s\n", s.error().message.c_str());
      return kExitFailure;
    }
  }
  std::size_t reflective = 0;
  for (int r : result->mask.reflector) reflective += r > 0;
  std::printf("scene       %s\n", scene->sourcePath.c_str());
  std::printf("image       %dx%d, depth %d, %d spp, %zu reflective pixels\n", size->width,
              size->height, depth, options.spp, reflective);
  std::printf("time        %.1f ms trace + %.1f ms build\n", result->seconds * 1e3,
              result->buildSeconds * 1e3);
  std::printf("rays        %llu (%.2f per pixel), %.2f Mrays/s\n",
              static_cast<unsigned long long>(result->rays),
              static_cast<double>(result->rays) / (size->width * size->height),
              static_cast<double>(result->rays) / std::max(result->seconds, 1e-9) * 1e-6);
  if (!options.out.empty()) std::printf("wrote       %s\n", options.out.c_str());
  if (!options.mask.empty()) std::printf("mask        %s\n", options.mask.c_str());
  return kExitOk;
}

}  // namespace

Command addReferenceCommand(CLI::App& app) {
  auto options = std::make_shared<ReferenceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reference", "Ray-trace the ground truth of a view with Embree (core/SHADING.md)");
  addViewOptions(*cmd, options->view);
  cmd->add_option("-o,--out", options->out, "Output image (.exr linear or .png sRGB)");
  addRenderSettingOptions(*cmd, options->settings, {}, {"depth"});
  cmd->add_option("--spp", options->spp, "Samples per pixel (1 = pixel centres)")->default_str("1");
  cmd->add_option("--gloss-samples", options->glossSamples, "Lobe samples per glossy hit")
      ->default_str("16");
  cmd->add_option("--mask", options->mask,
                  "Also write the mask: R = reflector index + 1, G = path depth, B = reflective");
  cmd->add_flag("--force", options->force, "Overwrite output files");
  return [options] { return runReference(*options); };
}

}  // namespace specula::app
