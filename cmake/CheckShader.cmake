# Checks one shader file with glslangValidator once per define set (cmake -P; see
# SpeculaShaders.cmake): FILE, STAGE, SETS ("|"-separated sets of space-separated NAME=VALUE),
# VALIDATOR, STAMP (touched when every set compiles).
string(REPLACE "|" ";" sets "${SETS}")
foreach(set IN LISTS sets)
  separate_arguments(defines UNIX_COMMAND "${set}")
  set(args "")
  foreach(define IN LISTS defines)
    list(APPEND args "-D${define}")
  endforeach()
  execute_process(COMMAND "${VALIDATOR}" -l -S "${STAGE}" ${args} "${FILE}"
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(STRIP "${output}" output)
    message(FATAL_ERROR "${FILE} (with ${set}):\n${output}")
  endif()
endforeach()
file(TOUCH "${STAMP}")
