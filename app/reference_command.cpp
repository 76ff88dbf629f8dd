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

// What a trace needs once its options are checked: the scene, the view and the tracer's
// settings (size, depth, samples).
struct ReferenceJob {
  Scene scene;
  View view;
  ReferenceSettings settings;
};

// Checks every option and output path, loads the scene and places the view. Returns kExitOk
// with `job` filled, or kExitBadInput after a one-line error.
int prepareReference(const ReferenceOptions& options, ReferenceJob& job) {
  const auto size = parseSize(options.view.size);
  if (!size) return fail(kExitBadInput, size.error().message);
  if (Status distinct = checkDistinctOutputs({{"--out", options.out}, {"--mask", options.mask}});
      !distinct)
    return fail(kExitBadInput, distinct.error().message);
  for (const std::string& path : {options.out, options.mask}) {
    if (path.empty()) continue;
    if (Status out = checkImageOutput(path, options.force); !out)
      return fail(kExitBadInput, out.error().message);
  }
  if (options.spp < 1 || options.spp > 4096 || options.glossSamples < 1 ||
      options.glossSamples > 4096)
    return fail(kExitBadInput, "--spp and --gloss-samples must be between 1 and 4096");
  auto scene = loadSceneFor(options.view);
  if (!scene) return fail(kExitBadInput, scene.error().message);
  auto view = viewFor(*scene, options.view, *size);
  if (!view) return fail(kExitBadInput, view.error().message);
  RenderSettings depthSetting;
  if (Status set = options.settings.apply(depthSetting); !set)
    return fail(kExitBadInput, set.error().message);
  const int depth = depthSetting.effectiveDepth(scene->defaultDepth);
  if (depth > kMaxReflectionDepth)
    return fail(kExitBadInput, "the scene's depth " + std::to_string(depth) + " is over " +
                                   std::to_string(kMaxReflectionDepth));
  job.settings.width = size->width;
  job.settings.height = size->height;
  job.settings.depth = depth;
  job.settings.samplesPerPixel = options.spp;
  job.settings.glossSamples = options.glossSamples;
  job.scene = std::move(scene).value();
  job.view = *view;
  return kExitOk;
}

// The image and the mask, those asked for, written first and then published together: both or
// neither. Returns kExitOk, or the exit code after an error (2: another run took a name).
int writeReferenceOutputs(const ReferenceOptions& options, const ReferenceResult& result) {
  OutputSet outputs;
  const auto add = [&](const std::string& path, const Image& image) {
    if (path.empty()) return true;
    auto written = writeImageTemporary(path, image);
    if (!written) {
      fail(kExitFailure, written.error().message);
      return false;
    }
    outputs.add(std::move(written).value());
    return true;
  };
  if (!options.out.empty())
    if (Status finite = checkFinitePixels(result.image, options.out); !finite)
      return fail(kExitFailure, finite.error().message);
  if (!add(options.out, result.image)) return kExitFailure;
  if (!options.mask.empty() && !add(options.mask, result.mask.toImage())) return kExitFailure;
  return publishOutputs(outputs, options.force);
}

void printReferenceSummary(const ReferenceOptions& options, const ReferenceJob& job,
                           const ReferenceResult& result) {
  const int width = job.settings.width, height = job.settings.height;
  std::size_t reflective = 0;
  for (int r : result.mask.reflector) reflective += r > 0;
  std::printf("scene       %s\n", job.scene.sourcePath.c_str());
  std::printf("image       %dx%d, depth %d, %d spp, %zu reflective pixels\n", width, height,
              job.settings.depth, options.spp, reflective);
  std::printf("time        %.1f ms trace + %.1f ms build\n", result.seconds * 1e3,
              result.buildSeconds * 1e3);
  std::printf("rays        %llu (%.2f per pixel), %.2f Mrays/s\n",
              static_cast<unsigned long long>(result.rays),
              static_cast<double>(result.rays) / (width * height),
              static_cast<double>(result.rays) / std::max(result.seconds, 1e-9) * 1e-6);
  if (!options.out.empty()) std::printf("wrote       %s\n", options.out.c_str());
  if (!options.mask.empty()) std::printf("mask        %s\n", options.mask.c_str());
}

int runReference(const ReferenceOptions& options) {
  ReferenceJob job;
  if (const int code = prepareReference(options, job); code != kExitOk) return code;
  auto tracer = ReferenceTracer::create(job.scene);
  if (!tracer) return fail(kExitFailure, tracer.error().message);
  ProgressBar bar("reference");
  ReferenceSettings settings = job.settings;
  settings.progress = [&bar](float f) { bar.update(f); };
  auto result = (*tracer)->render(job.view, settings);
  bar.finish();
  if (!result) return fail(kExitFailure, result.error().message);
  if (const int code = writeReferenceOutputs(options, *result); code != kExitOk) return code;
  printReferenceSummary(options, job, *result);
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
