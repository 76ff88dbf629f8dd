# libFuzzer targets (SPECULA_FUZZ=ON, clang only; see docs/reliability.md). The loader's sources
# are compiled here again with the fuzzer's instrumentation, together with tinygltf's and
# stb_image's implementations, so coverage and ASan/UBSan reach the third-party parsers too
# (the normal build links Debian's uninstrumented libtinygltf.so and libstb.so).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPECULA_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

file(GLOB SPECULA_FUZZ_SCENE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/scene/*.cpp)
set(SPECULA_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)

add_library(specula_fuzz_loader STATIC
  ${SPECULA_FUZZ_SCENE_SOURCES}
  ${PROJECT_SOURCE_DIR}/core/base/log.cpp
  ${PROJECT_SOURCE_DIR}/core/base/message_text.cpp
  third_party_impl.cpp)
target_include_directories(specula_fuzz_loader PUBLIC ${PROJECT_SOURCE_DIR})
# Every file that includes tiny_gltf.h must agree on its configuration (one definition rule).
target_compile_definitions(specula_fuzz_loader PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL
  TINYGLTF_NO_STB_IMAGE_WRITE)
target_compile_options(specula_fuzz_loader PRIVATE ${SPECULA_FUZZ_FLAGS})
target_link_libraries(specula_fuzz_loader
  PUBLIC glm::glm Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
# tinygltf's header only: its implementation is third_party_impl.cpp.
get_target_property(SPECULA_TINYGLTF_INCLUDES TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
if(SPECULA_TINYGLTF_INCLUDES)
  target_include_directories(specula_fuzz_loader SYSTEM PRIVATE ${SPECULA_TINYGLTF_INCLUDES})
endif()
# Warnings as in the rest of the project, for Specula's own files.
set_source_files_properties(${SPECULA_FUZZ_SCENE_SOURCES} PROPERTIES COMPILE_OPTIONS
  "-Wall;-Wextra;-Wshadow;-Wno-sign-conversion")

add_executable(specula_gltf_fuzzer gltf_load_fuzzer.cpp)
target_compile_options(specula_gltf_fuzzer PRIVATE ${SPECULA_FUZZ_FLAGS})
target_link_options(specula_gltf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(specula_gltf_fuzzer PRIVATE specula_fuzz_loader)
