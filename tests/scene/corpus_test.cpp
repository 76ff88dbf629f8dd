// Walks every .gltf/.glb of the test corpus, tests/data/corpus (SPECULA_CORPUS overrides
// SPECULA_CORPUS_DIR), through loadScene and checks each outcome against the corpus's stated
// expectations (corpus/README.md, glTF-Validator/EXPECTED.tsv). A missing or empty corpus fails
// every test here; it never skips. Unit test: no GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/base/log.h"
#include "core/scene/gltf_loader.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

std::string corpusDir() {
  if (const char* env = std::getenv("SPECULA_CORPUS"); env && *env) return env;
  return SPECULA_CORPUS_DIR;
}

// Empty when the corpus is there; otherwise what is wrong with it.
std::string corpusProblem() {
  const fs::path root = corpusDir();
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    return "test corpus not found: " + root.string() +
           " is not a directory (it ships in tests/data/corpus; SPECULA_CORPUS overrides it)";
  if (fs::is_empty(root, ec)) return "test corpus is empty: " + root.string();
  return "";
}

struct Outcome {
  std::string relative;  // path inside the corpus, '/'-separated
  std::string path;      // as given to loadScene
  bool loaded = false;
  bool threw = false;
  std::string error;
  std::size_t triangles = 0;
  std::size_t warnings = 0;
};

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// Loads every file once, silencing warnings, and keeps the outcomes for all tests below.
const std::vector<Outcome>& outcomes() {
  static const std::vector<Outcome> all = [] {
    std::vector<Outcome> out;
    if (!corpusProblem().empty()) return out;
    const fs::path root = corpusDir();
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file()) continue;
      std::string ext = entry.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (ext == ".gltf" || ext == ".glb") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    std::size_t warnings = 0;
    const LogSink previous = setLogSink(
        [&](LogLevel level, const std::string&) { warnings += level == LogLevel::Warning; });
    for (const fs::path& file : files) {
      Outcome o;
      o.path = file.string();
      o.relative = file.lexically_relative(root).generic_string();
      warnings = 0;
      try {
        auto scene = loadScene(o.path);
        o.loaded = scene.ok();
        if (scene) {
          for (const Mesh& m : scene->meshes) o.triangles += m.triangleCount();
        } else {
          o.error = scene.error().message;
        }
      } catch (...) {
        o.threw = true;
      }
      o.warnings = warnings;
      out.push_back(std::move(o));
    }
    setLogSink(previous);
    return out;
  }();
  return all;
}

const Outcome* find(const std::string& relative) {
  for (const Outcome& o : outcomes())
    if (o.relative == relative) return &o;
  return nullptr;
}

std::string describe(const Outcome& o) {
  return o.relative + (o.loaded ? " loaded" : " failed: " + o.error);
}

// Every test starts by requiring the corpus: a missing, empty or file-less corpus is a failure
// with the reason, not a pass over zero files.
class Corpus : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string problem = corpusProblem();
    ASSERT_TRUE(problem.empty()) << problem;
    ASSERT_FALSE(outcomes().empty()) << "test corpus has no .gltf/.glb files: " << corpusDir();
  }
};

void expectLoads(const std::string& relative) {
  const Outcome* o = find(relative);
  ASSERT_NE(o, nullptr) << relative << " is not in the corpus";
  EXPECT_TRUE(o->loaded) << describe(*o);
}

void expectFails(const std::string& relative, const std::string& containing = "") {
  const Outcome* o = find(relative);
  ASSERT_NE(o, nullptr) << relative << " is not in the corpus";
  EXPECT_FALSE(o->loaded) << describe(*o);
  if (!containing.empty()) {
    EXPECT_NE(o->error.find(containing), std::string::npos) << describe(*o);
  }
}

TEST_F(Corpus, EveryFileLoadsOrFailsWithAOneLineElementMessage) {
  ASSERT_GT(outcomes().size(), 400u) << "corpus not found at " << corpusDir();
  std::size_t loaded = 0, rejected = 0;
  for (const Outcome& o : outcomes()) {
    EXPECT_FALSE(o.threw) << o.relative << ": an exception escaped loadScene";
    if (o.loaded) {
      ++loaded;
      continue;
    }
    ++rejected;
    // "<path as given>: <element>: <what was wrong>", on one line.
    ASSERT_TRUE(startsWith(o.error, o.path + ": ")) << o.relative << ": " << o.error;
    const std::string rest = o.error.substr(o.path.size() + 2);
    const std::size_t colon = rest.find(": ");
    EXPECT_TRUE(colon != std::string::npos && colon > 0 && colon + 2 < rest.size())
        << o.relative << ": no element in '" << rest << "'";
    EXPECT_EQ(o.error.find('\n'), std::string::npos) << o.relative << ": " << o.error;
  }
  std::printf("[ corpus   ] %zu files: %zu loaded, %zu rejected\n", outcomes().size(), loaded,
              rejected);
  if (std::getenv("SPECULA_CORPUS_VERBOSE")) {
    for (const Outcome& o : outcomes()) std::printf("  %s\n", describe(o).c_str());
  }
}

TEST_F(Corpus, SampleModelsLoadWithTriangles) {
  std::size_t count = 0;
  for (const Outcome& o : outcomes()) {
    if (!startsWith(o.relative, "models/")) continue;
    ++count;
    if (o.relative == "models/Box/glTF-Draco/Box.gltf") {
      EXPECT_FALSE(o.loaded) << describe(o);
      EXPECT_NE(
          o.error.find("extensionsRequired: unsupported extension KHR_draco_mesh_compression"),
          std::string::npos)
          << o.error;
      continue;
    }
    EXPECT_TRUE(o.loaded) << describe(o);
    EXPECT_GT(o.triangles, 0u) << o.relative;
  }
  EXPECT_GE(count, 20u);
}

TEST_F(Corpus, AssetGeneratorCompatibility) {
  const std::string dir = "invalid/glTF-Asset-Generator/Output/Compatibility/";
  for (const char* n : {"00", "01", "02", "03"}) expectLoads(dir + "Compatibility_" + n + ".gltf");
  expectFails(dir + "Compatibility_04.gltf", "asset.minVersion");
  expectFails(dir + "Compatibility_05.gltf",
              "extensionsRequired: unsupported extension FAKE_materials_quantumRendering");
}

TEST_F(Corpus, ProbesFailSafely) {
  const std::string p = "invalid/probes/";
  expectFails(p + "traversal/scene/buffer_uri_dotdot.gltf", "outside the scene's folder");
  expectFails(p + "traversal/scene/buffer_uri_percent_encoded_dotdot.gltf",
              "outside the scene's folder");
  expectFails(p + "traversal/scene/image_uri_dotdot.gltf", "outside the scene's folder");
  expectFails(p + "buffer_uri_is_directory.gltf", "buffers[0]");
  expectFails(p + "image_uri_is_directory.gltf", "images[0]");
  expectFails(p + "image_bufferview_offset_beyond_buffer.gltf", "images[0]");
  expectFails(p + "image_bufferview_exceeds_buffer.gltf", "images[0]");
  expectFails(p + "extras_deep_nesting.gltf", "JSON: nesting deeper than");
  expectFails(p + "accessor_huge_count.gltf", "accessors[");
  expectFails(p + "accessor_count_wraps_size_t.gltf", "accessors[");
  expectFails(p + "bufferview_exceeds_buffer.gltf", "bufferViews[");
  expectFails(p + "index_value_out_of_range.gltf", "indices");
  expectFails(p + "node_self_child.gltf", "lists itself as a child");
  expectFails(p + "negative_indices.gltf");
  expectFails(p + "huge_index_refs.gltf");
  // The wordexp payload may load or fail, but must never run: it would create "poc" in the
  // working directory.
  ASSERT_NE(find(p + "cve-2022-3008_wordexp_payload_from_issue368.gltf"), nullptr);
  EXPECT_FALSE(fs::exists("poc"));
  EXPECT_FALSE(fs::exists(fs::path(corpusDir()) / "invalid/probes/poc"));
}

TEST_F(Corpus, TinygltfAndCgltfInputs) {
  const std::string t = "invalid/tinygltf/models/";
  expectFails(t + "BoundsChecking/invalid-primitive-indices.gltf");
  expectFails(t + "BoundsChecking/invalid-buffer-view-index.gltf");
  expectFails(t + "BoundsChecking/invalid-buffer-index.gltf");
  expectFails(t + "BoundsChecking/integer-out-of-bounds.gltf");
  expectLoads(t + "CubeImageUriSpaces/CubeImageUriSpaces.gltf");
  expectLoads(t + "regression/zero-sized-bin-chunk-issue-440.glb");
  expectLoads(t + "SparseMorphTargets-issue280/singleBlendshapeCube_sparse.glb");
  // A fuzzer's input (an empty asset.version and an image URI naming no file).
  expectFails("invalid/tinygltf/tests/issue-416.gltf", "asset.version");
  expectFails("invalid/cgltf/fuzz/data/BadBasisU.gltf", "JSON: ");
  expectFails("invalid/cgltf/fuzz/data/WaterBottle.gltf", "cannot read");
  expectLoads("invalid/cgltf/fuzz/data/Box.glb");
  expectLoads("invalid/cgltf/fuzz/data/TriangleWithoutIndices.gltf");
}

// ---------------------------------------------------------------------------------------------
// glTF-Validator assets

// Error codes that describe data a renderer would read out of range, misread or choke on: an
// asset reported with any of them must be rejected.
const std::set<std::string>& mustRejectCodes() {
  static const std::set<std::string> codes = {
      // data ranges and layout
      "ACCESSOR_TOO_LONG", "BUFFER_VIEW_TOO_LONG", "ACCESSOR_INDEX_OOB",
      "ACCESSOR_SMALL_BYTESTRIDE", "BUFFER_VIEW_TOO_BIG_BYTE_STRIDE", "VALUE_MULTIPLE_OF",
      "ACCESSOR_SPARSE_COUNT_OUT_OF_RANGE", "BUFFER_BYTE_LENGTH_MISMATCH",
      "BUFFER_MISSING_GLB_DATA", "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT",
      "ACCESSOR_NORMALIZED_INVALID", "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT",
      "MESH_PRIMITIVE_INDICES_ACCESSOR_INVALID_FORMAT",
      // references and the node graph
      "UNRESOLVED_REFERENCE", "NODE_LOOP", "NODE_PARENT_OVERRIDE",
      // non-finite numbers and degenerate parameters
      "ACCESSOR_INVALID_FLOAT", "CAMERA_XMAG_YMAG_ZERO", "CAMERA_ZFAR_LEQUAL_ZNEAR",
      "KHR_LIGHTS_PUNCTUAL_LIGHT_SPOT_ANGLES",
      // animation samplers that would be sampled out of range or in the wrong order
      "ACCESSOR_ANIMATION_INPUT_NON_INCREASING", "ANIMATION_SAMPLER_OUTPUT_ACCESSOR_INVALID_COUNT",
      "ANIMATION_SAMPLER_INPUT_ACCESSOR_INVALID_FORMAT",
      "ANIMATION_SAMPLER_OUTPUT_ACCESSOR_INVALID_FORMAT",
      // files, URIs, JSON, images
      "INVALID_JSON", "IO_ERROR", "INVALID_URI", "BUFFER_DATA_URI_MIME_TYPE_INVALID",
      "IMAGE_DATA_INVALID", "IMAGE_UNEXPECTED_EOS", "UNKNOWN_ASSET_MAJOR_VERSION",
      "ASSET_MIN_VERSION_GREATER_THAN_VERSION"};
  return codes;
}

bool mustReject(const std::string& code) {
  return startsWith(code, "GLB_") || mustRejectCodes().count(code) != 0;
}

// Assets where the loader deliberately disagrees with the validator, and why.
const std::map<std::string, std::string>& validatorExceptions() {
  static const std::map<std::string, std::string> exceptions = {
      {"test/base/data/buffer/non_relative_uri.gltf",
       "valid, but its buffer is an http:// URI: the loader reads local files only"},
      {"test/base/data/asset/min_version_valid.gltf",
       "valid glTF 2.1 with minVersion 2.1: a 2.0 loader must refuse it (as Compatibility_04)"},
      {"test/base/data/accessor/unknown_type.gltf",
       "unused accessors whose type is not a glTF type (a validator warning only): tinygltf "
       "2.7.0 cannot parse them, and such a file is broken anyway"},
      {"test/ext/EXT_texture_webp/data/texture/unresolved_source.gltf",
       "the dangling index sits inside EXT_texture_webp, which the loader ignores"},
      {"test/ext/KHR_materials_variants/data/primitive/unresolved_references.gltf",
       "the dangling indices sit inside KHR_materials_variants, which the loader ignores"},
  };
  return exceptions;
}

struct ValidatorRow {
  std::string asset;
  int errors = 0;
  std::vector<std::string> codes;
};

std::vector<ValidatorRow> validatorRows() {
  std::vector<ValidatorRow> rows;
  std::ifstream in(fs::path(corpusDir()) / "invalid/glTF-Validator/EXPECTED.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '\t')) cols.push_back(col);
    if (cols.size() < 2) continue;
    ValidatorRow r;
    r.asset = cols[0];
    r.errors = std::atoi(cols[1].c_str());
    if (cols.size() > 3) {
      std::stringstream cs(cols[3]);
      while (std::getline(cs, col, ','))
        if (!col.empty()) r.codes.push_back(col);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

TEST_F(Corpus, ValidatorAssetsAgreeWithTheValidator) {
  const std::vector<ValidatorRow> rows = validatorRows();
  ASSERT_GT(rows.size(), 300u);
  std::size_t clean = 0, cleanLoaded = 0, rejectable = 0, rejectableRejected = 0;
  std::size_t otherErrors = 0, otherErrorsRejected = 0;
  for (const ValidatorRow& r : rows) {
    const Outcome* o = find("invalid/glTF-Validator/" + r.asset);
    ASSERT_NE(o, nullptr) << r.asset;
    const auto exception = validatorExceptions().find(r.asset);
    const bool excepted = exception != validatorExceptions().end();
    std::string rejectCode;
    for (const std::string& c : r.codes)
      if (mustReject(c)) rejectCode = c;
    if (!rejectCode.empty()) {
      ++rejectable;
      rejectableRejected += !o->loaded;
      if (!excepted) {
        EXPECT_FALSE(o->loaded) << r.asset << " (" << rejectCode << ") loaded";
      }
    } else if (r.errors == 0) {
      ++clean;
      cleanLoaded += o->loaded;
      if (!excepted) {
        EXPECT_TRUE(o->loaded) << describe(*o);
      }
    } else {
      ++otherErrors;
      otherErrorsRejected += !o->loaded;
    }
    if (excepted) {
      EXPECT_NE(o->loaded, r.errors == 0 && rejectCode.empty())
          << r.asset << ": listed as an exception (" << exception->second
          << ") but agrees with the validator now; remove it from the list";
    }
  }
  std::printf(
      "[ corpus   ] validator: %zu clean assets, %zu loaded; %zu with must-reject codes, "
      "%zu rejected; %zu with other errors, %zu rejected; %zu exceptions\n",
      clean, cleanLoaded, rejectable, rejectableRejected, otherErrors, otherErrorsRejected,
      validatorExceptions().size());
}

}  // namespace
}  // namespace specula
