# The layers of core/ (and ui/, app/) as targets of their own, and the check that keeps their
# #includes to the layers they link (docs/layout.md, "Layers"). A wrong include fails the build
# before anything compiles: CheckLayerIncludes.cmake runs whenever a layer's files change.

# specula_check_includes(<target> DIRECTORY <dir> [EXCLUDE <subdir>...] ALLOWED <prefix>...)
# Every `#include "core/..."`, `"ui/..."`, `"app/..."` or `"tests/..."` in <dir>'s .h and .cpp
# files (not under an EXCLUDE subfolder) must start with one of the ALLOWED prefixes (paths
# relative to the source root, e.g. core/base); <target> builds only after the check passed.
function(specula_check_includes target)
  cmake_parse_arguments(ARG "" "DIRECTORY" "EXCLUDE;ALLOWED" ${ARGN})
  file(GLOB_RECURSE files CONFIGURE_DEPENDS "${ARG_DIRECTORY}/*.h" "${ARG_DIRECTORY}/*.cpp")
  file(RELATIVE_PATH dir "${PROJECT_SOURCE_DIR}" "${ARG_DIRECTORY}")
  string(REPLACE "/" "_" name "${dir}")
  set(stamp "${PROJECT_BINARY_DIR}/layer_checks/${name}.ok")
  list(JOIN ARG_ALLOWED "|" allowed)
  list(JOIN ARG_EXCLUDE "|" exclude)
  add_custom_command(OUTPUT "${stamp}"
    COMMAND ${CMAKE_COMMAND} "-DROOT=${PROJECT_SOURCE_DIR}" "-DDIR=${dir}" "-DALLOWED=${allowed}"
            "-DEXCLUDE=${exclude}" "-DSTAMP=${stamp}"
            -P "${PROJECT_SOURCE_DIR}/cmake/CheckLayerIncludes.cmake"
    DEPENDS ${files} "${PROJECT_SOURCE_DIR}/cmake/CheckLayerIncludes.cmake"
    COMMENT "Checking the includes of ${dir}/"
    VERBATIM)
  add_custom_target(${target}_includes_${name} DEPENDS "${stamp}")
  add_dependencies(${target} ${target}_includes_${name})
endfunction()

# specula_layer(<name> [DEPENDS <layer>...] [LIBRARIES <third-party target>...] [EXCLUDE <subdir>...])
# The static library specula_<name> of core/<name>/**/*.cpp. DEPENDS: the layers it may include
# and links publicly (their headers are part of its own); those are also the only core/ folders
# its files may include. LIBRARIES: third-party targets linked privately. EXCLUDE: subfolders
# built into targets of their own (a module); their includes are checked like the layer's.
function(specula_layer name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;LIBRARIES;EXCLUDE" ${ARGN})
  set(dir "${PROJECT_SOURCE_DIR}/core/${name}")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${dir}/*.cpp")
  foreach(subdir IN LISTS ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "^${dir}/${subdir}/")
  endforeach()
  if(sources)
    add_library(specula_${name} STATIC ${sources})
  else()
    add_library(specula_${name} INTERFACE)
  endif()
  set(allowed "core/${name}")
  set(links specula_core_options)
  foreach(dep IN LISTS ARG_DEPENDS)
    list(APPEND allowed "core/${dep}")
    list(APPEND links specula_${dep})
  endforeach()
  target_link_libraries(specula_${name} PUBLIC ${links} PRIVATE specula_warnings ${ARG_LIBRARIES})
  specula_check_includes(specula_${name} DIRECTORY "${dir}" ALLOWED ${allowed})
  set_property(GLOBAL APPEND PROPERTY SPECULA_LAYERS specula_${name})
endfunction()
