// libFuzzer harness for the glTF loader (core/scene/gltf_loader.h), .gltf JSON and .glb alike.
// Each input is written to one private temporary folder and loaded from there: the loader's
// sandbox confines external URIs to that folder, so nothing outside it is ever read. The folder
// also holds two small fixed side files (side.bin, side.png) so mutated URIs can reach the
// external-file paths. Properties checked beyond "no crash, no sanitizer report": a failure is
// exactly one line that starts with the path, and a success has a consistent Scene.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/log.h"
#include "core/scene/gltf_loader.h"

namespace {

std::string gDir;

void removeDir() {
  std::error_code ec;
  if (!gDir.empty()) std::filesystem::remove_all(gDir, ec);
}

void writeFile(const std::string& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzzer: cannot write %s\n", path.c_str());
    std::abort();
  }
}

// A 1x1 RGBA PNG (the same bytes a data: URI in the seeds would carry).
constexpr unsigned char kPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1f,
    0x15, 0xc4, 0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8,
    0xcf, 0xc0, 0xf0, 0x1f, 0x00, 0x05, 0x00, 0x01, 0xff, 0x89, 0x99, 0x3d, 0x1d, 0x00, 0x00,
    0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

void setUp() {
  char templ[] = "/tmp/specula-fuzz-XXXXXX";
  if (!mkdtemp(templ)) {
    std::perror("fuzzer: mkdtemp");
    std::abort();
  }
  gDir = templ;
  std::atexit(removeDir);
  // side.bin: one triangle's positions (3 x vec3 float) then three uint16 indices, 42 bytes.
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[3] = {0, 1, 2};
  unsigned char bin[42];
  std::memcpy(bin, positions, 36);
  std::memcpy(bin + 36, indices, 6);
  writeFile(gDir + "/side.bin", bin, sizeof bin);
  writeFile(gDir + "/side.png", kPng, sizeof kPng);
  // Warnings are expected for most inputs; printing them would only slow the run down.
  specula::setLogSink([](specula::LogLevel, const std::string&) {});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (gDir.empty()) setUp();
  // The magic decides the name, so both the text and the binary paths get every input shape;
  // a leading 'B' byte also sends non-magic inputs down the .glb path (misnamed files).
  const bool glb = (size >= 4 && std::memcmp(data, "glTF", 4) == 0) || (size >= 1 && data[0] == 'B');
  const std::string path = gDir + (glb ? "/in.glb" : "/in.gltf");
  writeFile(path, data, size);

  // Limits small enough that no input can push the process past libFuzzer's 2 GiB RSS cap.
  specula::LoadOptions options;
  options.maxFileBytes = 8u << 20;
  options.maxTotalBytes = 64u << 20;
  options.maxImagePixels = 1u << 20;
  options.maxImageDimension = 4096;
  auto scene = specula::loadScene(path, options);
  if (!scene) {
    const std::string& m = scene.error().message;
    if (m.find('\n') != std::string::npos || m.rfind(path + ": ", 0) != 0) {
      std::fprintf(stderr, "fuzzer: error is not one line starting with the path: [%s]\n",
                   m.c_str());
      std::abort();
    }
  } else {
    if (scene->sourcePath != path) std::abort();
  }
  std::remove(path.c_str());
  return 0;
}
