// Every real model of the corpus (tests/data/corpus/models) loads, is described and renders
// headless with no NaN and no GL error; the Draco-compressed variant is refused with a clear
// message. A missing corpus fails.
#include <cmath>
#include <filesystem>
#include <system_error>

#include <gtest/gtest.h>

#include "core/render/scene_renderer.h"
#include "core/scene/gltf_loader.h"
#include "tests/support/gl_test_context.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string corpusDir() {
  if (const char* env = std::getenv("SPECULA_CORPUS"); env && *env) return env;
  return SPECULA_CORPUS_DIR;
}

std::vector<std::string> modelFiles() {
  std::vector<std::string> files;
  const fs::path root = fs::path(corpusDir()) / "models";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class CorpusRender : public test::GlTest {};

TEST_F(CorpusRender, EveryModelRendersWithoutNaNOrGlError) {
  const fs::path models = fs::path(corpusDir()) / "models";
  std::error_code ec;
  ASSERT_TRUE(fs::is_directory(models, ec))
      << "test corpus not found: " << models.string()
      << " is not a directory (it ships in tests/data/corpus; SPECULA_CORPUS overrides it)";
  const auto files = modelFiles();
  ASSERT_GE(files.size(), 12u) << "test corpus has too few models under " << models.string();
  int rendered = 0;
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    auto scene = loadScene(path);
    if (path.find("Draco") != std::string::npos) {
      ASSERT_FALSE(scene.ok());
      EXPECT_NE(scene.error().message.find("unsupported extension"), std::string::npos)
          << scene.error().message;
      continue;
    }
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    ASSERT_GT(scene->triangleCount(), 0u);
    auto renderer = SceneRenderer::create(*scene);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    RenderSettings settings;
    settings.width = 48;
    settings.height = 32;
    const View view = scene->cameras.empty() ? frameBounds(*scene, 1.5f) : scene->cameraView(0);
    auto image = (*renderer)->render(*scene, view, settings);
    ASSERT_TRUE(image.ok()) << image.error().message;
    int lit = 0;
    for (std::size_t i = 0; i < image->pixelCount(); ++i) {
      const glm::vec4 p = image->data()[i];
      ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
      lit += (p.r + p.g + p.b) > 0.0f;
    }
    EXPECT_GT(lit, 0) << "nothing drawn";
    ++rendered;
  }
  EXPECT_GE(rendered, 20);
}

}  // namespace
}  // namespace specula
