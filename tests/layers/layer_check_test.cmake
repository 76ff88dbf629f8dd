# The include check of cmake/CheckLayerIncludes.cmake can fail (cmake -P; tests/CMakeLists.txt):
# in a scratch tree under WORK_DIR, a render file that includes the reference tracer fails the
# check, naming the file, its line and the include; without that file the same check passes.
# CHECK: the path of CheckLayerIncludes.cmake.
set(root "${WORK_DIR}/tree")
file(REMOVE_RECURSE "${root}")
file(WRITE "${root}/core/render/fine.h" "#pragma once\n#include <vector>\n#include \"core/gl/texture.h\"\n")
file(WRITE "${root}/core/render/wrong.cpp"
  "// A layer that reaches up.\n#include \"core/render/fine.h\"\n#include \"core/reference/reference_tracer.h\"\n")

function(run_check result output)
  execute_process(COMMAND ${CMAKE_COMMAND} "-DROOT=${root}" "-DDIR=core/render"
                          "-DALLOWED=core/render|core/gl" "-DSTAMP=${WORK_DIR}/stamp"
                          -P "${CHECK}"
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(${result} "${code}" PARENT_SCOPE)
  set(${output} "${out}" PARENT_SCOPE)
endfunction()

run_check(code out)
if(code EQUAL 0)
  message(FATAL_ERROR "the check passed a forbidden include:\n${out}")
endif()
if(NOT out MATCHES "core/render/wrong.cpp:3: includes core/reference/reference_tracer.h")
  message(FATAL_ERROR "the check failed without naming file, line and include:\n${out}")
endif()
if(out MATCHES "fine.h")
  message(FATAL_ERROR "the check refused an allowed include:\n${out}")
endif()

file(REMOVE "${root}/core/render/wrong.cpp")
run_check(code out)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the check failed a tree of allowed includes:\n${out}")
endif()
