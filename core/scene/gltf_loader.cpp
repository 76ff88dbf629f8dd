// loadScene(): the glTF loading pipeline (see gltf_loader.h). Stages, in order:
//   1. read the file (capped)            gltf_files.h
//   2. GLB container, if binary          gltf_glb.h
//   3. raw JSON checks (BOM, depth)      json_guard.h
//   4. JSON parse + preflight            gltf_preflight.h (asset, extensions, buffers, images)
//   5. tinygltf on the rewritten JSON (structure only; stand-ins for all data)
//   6. validation of the Model           gltf_validate.h
//   7. conversion into Scene             gltf_convert.h
// Every stage returns "<element>: <what>"; this file adds "<path>: " and catches everything.
#include "core/scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <limits>
#include <new>
#include <nlohmann/json.hpp>

#include "core/base/message_text.h"
#include "core/scene/gltf_accessor.h"
#include "core/scene/gltf_common.h"
#include "core/scene/gltf_convert.h"
#include "core/scene/gltf_files.h"
#include "core/scene/gltf_glb.h"
#include "core/scene/gltf_preflight.h"
#include "core/scene/gltf_validate.h"
#include "core/scene/json_guard.h"

namespace specula {
namespace {

using gltf::Diagnostics;

// ---------------------------------------------------------------------------------------------
// tinygltf callbacks

bool fsFileExists(const std::string& absolutePath, void* user) {
  return static_cast<SceneFiles*>(user)->fileExists(absolutePath);
}

std::string fsExpandFilePath(const std::string& path, void*) {
  // No shell expansion of any kind (CVE-2022-3008 was wordexp here).
  return path;
}

bool fsReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
  std::string error;
  if (static_cast<SceneFiles*>(user)->readForTinygltf(path, *out, error)) return true;
  if (err) *err += error;
  return false;
}

bool fsWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "the loader never writes files";
  return false;
}

// Images reach tinygltf as stand-ins (preflight holds every image's bytes, or the bufferView to
// take them from once validated); this loader ignores what tinygltf hands it. tinygltf 2.7.0
// would otherwise pass `&buffer.data[bufferView.byteOffset]` with no range check.
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;
}

// ---------------------------------------------------------------------------------------------
// Helpers

bool endsWithGlb(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".glb";
}

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
std::string jsonMessage(const char* what) {
  std::string m = what;
  if (!m.empty() && m[0] == '[') {
    const std::size_t close = m.find("] ");
    if (close != std::string::npos) m = m.substr(close + 2);
  }
  return m;
}

std::string firstLine(const std::string& text) {
  std::size_t start = 0;
  while (start < text.size() && (text[start] == '\n' || text[start] == ' ')) ++start;
  const std::size_t end = text.find('\n', start);
  std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  return line.empty() ? "rejected the file without saying why" : line;
}

Result<Scene> load(const std::string& path, const LoadOptions& options) {
  const Diagnostics diag{path};
  auto fail = [&](const std::string& message) {
    return makeError(printableForMessage(path) + ": " + message);
  };

  SceneFiles files(path, options.maxFileBytes, options.maxTotalBytes);
  auto bytes = files.readSceneFile(path);
  if (!bytes) return fail("file: " + bytes.error().message);
  if (bytes->size() > std::numeric_limits<unsigned int>::max()) {
    return fail("file: over 4 GiB, which tinygltf cannot take");
  }

  // Binary or text: the extension, or the magic for misnamed files.
  const bool binary =
      endsWithGlb(path) ||
      (bytes->size() >= 4 && std::equal(bytes->begin(), bytes->begin() + 4,
                                        reinterpret_cast<const unsigned char*>("glTF")));
  GlbChunks chunks;
  std::string_view jsonText;
  if (binary) {
    auto parsed = parseGlb(bytes->data(), bytes->size());
    if (!parsed) return fail(parsed.error().message);
    chunks = *parsed;
    if (chunks.trailingBytes > 0) {
      diag.warn("GLB header",
                std::to_string(chunks.trailingBytes) + " bytes after the declared length ignored");
    }
    jsonText = chunks.json;
  } else {
    jsonText = std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  }
  if (auto s = checkJsonText(jsonText, options.maxJsonDepth); !s) return fail(s.error().message);

  nlohmann::json root;
  try {
    root = nlohmann::json::parse(jsonText.begin(), jsonText.end());
  } catch (const nlohmann::json::exception& e) {
    return fail("JSON: " + jsonMessage(e.what()));
  }
  auto plan = gltf::preflight(root, files, binary ? &chunks : nullptr, diag);
  if (!plan) return fail(plan.error().message);

  // tinygltf parses the JSON again, as rewritten by preflight: every buffer and image is a
  // one-byte stand-in, so it reads no file, decodes no URI and forms no pointer into data. A
  // GLB's JSON goes the same way (its BIN chunk is ours), so tinygltf's own GLB code never runs.
  std::string rewritten;
  if (plan->rewritten) {
    rewritten = root.dump();
    jsonText = rewritten;
  }
  root = nlohmann::json();  // free our parse before tinygltf makes its own

  tinygltf::Model model;
  {
    tinygltf::TinyGLTF loader;
    // Defence in depth: should tinygltf ask for a file after all, it gets the same sandbox.
    loader.SetFsCallbacks(tinygltf::FsCallbacks{&fsFileExists, &fsExpandFilePath, &fsReadWholeFile,
                                                &fsWriteWholeFile, &files});
    loader.SetImageLoader(&ignoreImage, nullptr);
    std::string err, warn;
    const bool ok =
        loader.LoadASCIIFromString(&model, &err, &warn, jsonText.data(),
                                   static_cast<unsigned int>(jsonText.size()), files.root());
    if (!ok) return fail("glTF: tinygltf: " + firstLine(err));
    if (!err.empty()) logDebug(path + ": tinygltf: " + firstLine(err));
    if (!warn.empty()) logDebug(path + ": tinygltf: " + firstLine(warn));
  }
  if (model.buffers.size() != plan->buffers.size()) {
    return fail("buffers: tinygltf read " + std::to_string(model.buffers.size()) +
                " buffers, the JSON declares " + std::to_string(plan->buffers.size()));
  }

  // The real bytes, checked by preflight: exactly byteLength of them (none for placeholders).
  for (std::size_t i = 0; i < model.buffers.size(); ++i) {
    gltf::BufferPlan& b = plan->buffers[i];
    std::vector<unsigned char>& data = model.buffers[i].data;
    const std::size_t length = static_cast<std::size_t>(b.byteLength);
    switch (b.source) {
      case gltf::BufferPlan::Source::Placeholder: data.clear(); break;
      case gltf::BufferPlan::Source::Glb: data.assign(b.glb, b.glb + length); break;
      case gltf::BufferPlan::Source::DataUri: data = std::move(b.data); break;
      case gltf::BufferPlan::Source::File: data.assign(b.file->begin(), b.file->end()); break;
    }
  }

  // Accessors without a bufferView (zeros plus sparse values) have no data bounding their
  // count: a few bytes of JSON could ask for gigabytes. Allow what the buffers could hold.
  std::uint64_t bufferBytes = 0;
  for (const tinygltf::Buffer& b : model.buffers) bufferBytes += b.data.size();
  const std::uint64_t maxUnbacked = std::min<std::uint64_t>(
      options.maxFileBytes, std::max<std::uint64_t>(bufferBytes, 16u << 20));
  const gltf::AccessorReader reader(model, plan->buffers, maxUnbacked);
  auto validated = gltf::validateModel(model, *plan, reader, maxUnbacked);
  if (!validated) return fail(validated.error().message);
  auto scene = gltf::convertModel(model, *validated, *plan, reader, files, options, diag);
  if (!scene) return fail(scene.error().message);

  scene->sourcePath = path;
  scene->buildObjects();
  scene->setTime(0.0f);
  return scene;
}

}  // namespace

Result<Scene> loadScene(const std::string& path, const LoadOptions& options) {
  // tinygltf 2.7.0 throws (std::bad_alloc, std::out_of_range from vector::at, nlohmann
  // exceptions); none may escape.
  try {
    return load(path, options);
  } catch (const std::bad_alloc&) {
    return makeError(printableForMessage(path) + ": file: out of memory while loading");
  } catch (const std::exception& e) {
    return makeError(printableForMessage(path) +
                     ": glTF: loading failed: " + printableForMessage(e.what()));
  } catch (...) {
    return makeError(printableForMessage(path) +
                     ": glTF: loading failed with an unknown exception");
  }
}

}  // namespace specula
