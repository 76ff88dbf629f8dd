# Specula: real-time recursive specular reflections (Nielsen & Christensen 2002) and the tools to
# measure them against a ray tracer. Top-level build: dependencies, warnings, targets.
cmake_minimum_required(VERSION 3.22)
project(Specula VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPECULA_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SPECULA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPECULA_BUILD_TESTS "Build the test executables" ON)
option(SPECULA_FUZZ "Build only the libFuzzer targets in tests/fuzz (clang; see docs/reliability.md)" OFF)

# ccache, when installed, makes rebuilds in several checkouts cheap; nothing depends on it.
find_program(SPECULA_CCACHE ccache)
if(SPECULA_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SPECULA_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${SPECULA_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(SpeculaDependencies)
include(SpeculaWarnings)
include(SpeculaShaders)
include(SpeculaLayers)
include(SpeculaImageModule)

if(SPECULA_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(assets)
add_subdirectory(app)
include(SpeculaInstall)  # cmake --install and cpack -G DEB (docs/install.md)
if(SPECULA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
