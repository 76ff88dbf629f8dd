// Opens the OpenImageIO module on first use (see image_library.h). It is looked for beside the
// running executable: SPECULA_IMAGE_MODULE_BUILT (the build tree's lib/specula, one folder up
// from every executable there), then SPECULA_IMAGE_MODULE_INSTALLED (<libdir>/specula seen from
// <bindir>); cmake/SpeculaImageModule.cmake sets both.
#include "core/image/image_library.h"

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <vector>

namespace specula {
namespace {

namespace fs = std::filesystem;
using EntryPoint = const imagelib::Library* (*)();

// The module's candidate paths, in the order they are tried.
std::vector<fs::path> candidates() {
  std::error_code ec;
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  const fs::path folder = ec ? fs::path(".") : executable.parent_path();
  std::vector<fs::path> paths;
  for (const fs::path& dir : {fs::path(SPECULA_IMAGE_MODULE_BUILT),
                             fs::path(SPECULA_IMAGE_MODULE_INSTALLED)})
    paths.push_back((dir.is_absolute() ? dir : folder / dir).lexically_normal() /
                    imagelib::kModuleFile);
  return paths;
}

Result<const imagelib::Library*> load() {
  const std::string name = imagelib::kModuleFile;
  // RTLD_LOCAL: OpenImageIO's symbols stay the module's. It is never closed: the libraries it
  // brought live until the process ends.
  void* module = nullptr;
  std::string tried, why;
  for (const fs::path& path : candidates()) {
    std::error_code ec;
    tried += (tried.empty() ? "" : ", ") + path.string();
    if (!fs::exists(path, ec)) continue;
    module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module != nullptr) break;
    const char* error = ::dlerror();
    why = error ? error : "cannot be opened";
  }
  if (module == nullptr) {
    return makeError("image module " + name + ": " +
                     (why.empty() ? "not found (looked for " + tried + ")" : why) +
                     "; reinstall specula, or build its target specula_image_oiio");
  }
  auto entry = reinterpret_cast<EntryPoint>(::dlsym(module, imagelib::kEntryPoint));
  const imagelib::Library* library = entry ? entry() : nullptr;
  if (library == nullptr)
    return makeError("image module " + name + ": no " + imagelib::kEntryPoint + " in it");
  if (library->version != imagelib::kVersion)
    return makeError("image module " + name + ": version " + std::to_string(library->version) +
                     ", this specula needs " + std::to_string(imagelib::kVersion) +
                     " (a module from another build)");
  return library;
}

}  // namespace

Result<const imagelib::Library*> imageLibrary() {
  static const Result<const imagelib::Library*> loaded = load();  // thread-safe once
  return loaded;
}

}  // namespace specula
