// The implementations of tinygltf and stb_image, compiled with the fuzzer's instrumentation.
// tinygltf includes <stb_image.h> itself (it is not include-guarded for the implementation
// part, so it must be included exactly once). tinygltf never decodes images in Specula (the
// loader installs its own image callback) and never writes files, so stb_image_write is left out
// (TINYGLTF_NO_STB_IMAGE_WRITE, defined for the whole library in CMakeLists.txt).
#define STB_IMAGE_IMPLEMENTATION
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
