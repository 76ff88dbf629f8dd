# ctest install.render_default_scene (tests/CMakeLists.txt): `cmake --install` into a fresh prefix,
# then the installed specula renders with no scene argument from a folder outside the build and
# source trees, and the default scene it uses is the installed one (exe-relative lookup,
# app/cli_common.cpp), not the source tree's: a damaged installed default.gltf must make it fail.
# Arguments: -DBUILD_DIR= -DWORK_DIR= (emptied first).
cmake_minimum_required(VERSION 3.22)
foreach(var BUILD_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "install_test: -D${var}= is required")
  endif()
endforeach()
set(prefix "${WORK_DIR}/prefix")
set(elsewhere "${WORK_DIR}/elsewhere")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${elsewhere}")

function(fail message)
  message(FATAL_ERROR "install_test: ${message}")
endfunction()

execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT (rc EQUAL 0))
  fail("cmake --install failed (${rc}): ${out}${err}")
endif()
set(exe "${prefix}/bin/specula")
set(scene "${prefix}/share/specula/scenes/default.gltf")
if(NOT (EXISTS "${exe}"))
  fail("${exe} was not installed")
endif()
if(NOT (EXISTS "${scene}"))
  fail("${scene} was not installed")
endif()
if(NOT (EXISTS "${prefix}/share/specula/scenes/README.md"))
  fail("the scenes' README was not installed")
endif()
# OpenImageIO's module, which the render below loads to write its PNG (core/image/image_library.h).
file(GLOB_RECURSE module "${prefix}/*/specula/libspecula_image_oiio.so")
if(NOT module)
  fail("the image module libspecula_image_oiio.so was not installed under <libdir>/specula")
endif()
file(GLOB_RECURSE installed RELATIVE "${prefix}" "${prefix}/*")
foreach(f ${installed})
  if(f MATCHES "test|scenegen|\\.a$")
    fail("${f} should not be installed")
  endif()
endforeach()

# Render with no scene argument from another folder; SPECULA_ASSETS would override the lookup.
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=SPECULA_ASSETS
    "${exe}" render --size 64x48 --out "${elsewhere}/default.png"
  WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT (rc EQUAL 0))
  fail("installed specula render failed (${rc}): ${out}${err}")
endif()
if(NOT (EXISTS "${elsewhere}/default.png"))
  fail("installed specula render wrote no image")
endif()
file(SIZE "${elsewhere}/default.png" size)
if(NOT (size GREATER 100))
  fail("the rendered image is ${size} bytes")
endif()

# The scene it rendered was the installed one: damaged, the render fails and names it.
file(WRITE "${scene}" "not a glTF file\n")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=SPECULA_ASSETS
    "${exe}" render --size 64x48 --out "${elsewhere}/damaged.png"
  WORKING_DIRECTORY "${elsewhere}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  fail("a damaged installed default.gltf was not used (the source tree's was?)")
endif()
string(FIND "${err}" "${scene}" at)
if(NOT (at GREATER -1))
  fail("the error does not name ${scene}: ${err}")
endif()
message(STATUS "install_test: installed to ${prefix}, rendered ${elsewhere}/default.png")
