# Two test executables: unit (no GL) and gl (needs a headless context). Files named
# *_gl_test.cpp go to the gl one. In CI a gl test that cannot get a context fails.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE SPECULA_ALL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB_RECURSE SPECULA_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_gl_test.cpp)
set(SPECULA_UNIT_TESTS ${SPECULA_ALL_TESTS})
if(SPECULA_GL_TESTS)
  list(REMOVE_ITEM SPECULA_UNIT_TESTS ${SPECULA_GL_TESTS})
endif()
file(GLOB SPECULA_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER SPECULA_TEST_SUPPORT EXCLUDE REGEX "_test\\.cpp$")

# The tests' own files are compiled without optimisation, in every build: in the Release build
# -O0 takes 40-50 % less compiler time than -O3 (gltf_loader_test.cpp 21.6 s to 11.3 s here), and
# what the tests run is mostly the layers' code, still optimised (under the sanitizers, -O1). The
# sanitizers check -O0 code as well as -O1.
set(SPECULA_TEST_COMPILE_OPTIONS -O0)

# What both test executables share, compiled once, and optimised: it compares images and builds
# meshes for the tests.
add_library(specula_test_support STATIC ${SPECULA_TEST_SUPPORT})
target_link_libraries(specula_test_support PUBLIC specula_core specula_ui specula_scenegen_lib
  specula_warnings GTest::gtest PkgConfig::EPOXY nlohmann_json::nlohmann_json)
target_compile_definitions(specula_test_support PUBLIC
  SPECULA_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/data/corpus"
  SPECULA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  SPECULA_BINARY="$<TARGET_FILE:specula>")

foreach(kind unit gl)
  string(TOUPPER ${kind} KIND)
  if(NOT SPECULA_${KIND}_TESTS)
    continue()
  endif()
  add_executable(specula_${kind}_tests ${SPECULA_${KIND}_TESTS})
  target_link_libraries(specula_${kind}_tests PRIVATE specula_test_support GTest::gtest_main)
  # OpenImageIO's headers only, for the header-only pugixml it ships (the SVG tests); its
  # libraries come through the image module, in the tests that read, write or draw images.
  target_include_directories(specula_${kind}_tests SYSTEM PRIVATE
    $<TARGET_PROPERTY:OpenImageIO::OpenImageIO,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_options(specula_${kind}_tests PRIVATE ${SPECULA_TEST_COMPILE_OPTIONS})
  add_dependencies(specula_${kind}_tests specula)
  specula_use_image_module(specula_${kind}_tests)
  if(kind STREQUAL "gl")
    specula_keep_modules_loaded(specula_gl_tests)
  endif()
  # GoogleTest, GLM and the standard headers most test files include, parsed once per executable.
  target_precompile_headers(specula_${kind}_tests PRIVATE <gtest/gtest.h> <glm/glm.hpp>
    <algorithm> <cmath> <filesystem> <fstream> <string> <vector>)
  gtest_discover_tests(specula_${kind}_tests
    # A hung test (a display that never starts) fails in 10 minutes instead of holding CI.
    PROPERTIES LABELS ${kind} TIMEOUT 600
    DISCOVERY_TIMEOUT 60)
endforeach()

# `cmake --install` into a temporary prefix, and the installed specula renders its default scene
# from another folder (tests/install/install_test.cmake). Needs a GL context like the gl tests.
add_test(NAME install.render_default_scene
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.render_default_scene PROPERTIES LABELS "gl;install" TIMEOUT 120)
# The render-setting options (app/cli_common.cpp, generated from the settings table) are
# checked in-process by the unit tests, every field and value, beside the executable's runs.
target_link_libraries(specula_unit_tests PRIVATE specula_cli)
# The viewer's panel layout is pure geometry, tested in-process.
target_sources(specula_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/view_layout.cpp)

# The layers' include check (cmake/CheckLayerIncludes.cmake, run by every build) refuses an
# include of a layer that is not linked, in a scratch tree (tests/layers/layer_check_test.cmake).
add_test(NAME layers.include_check_fails_on_forbidden_include
  COMMAND ${CMAKE_COMMAND} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/layer_check_test
          -DCHECK=${PROJECT_SOURCE_DIR}/cmake/CheckLayerIncludes.cmake
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/layer_check_test.cmake)
set_tests_properties(layers.include_check_fails_on_forbidden_include PROPERTIES LABELS unit)
