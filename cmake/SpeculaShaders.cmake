# Shaders are source files. specula_embed_shaders() checks every file with glslangValidator while
# building (a typo fails the build, not a run) and compiles them into the target as a table of
# gl::ShaderFile (core/gl/shader_file.h), so the binary needs no shader folder at run time.
find_program(SPECULA_GLSLANG_VALIDATOR glslangValidator)
if(NOT SPECULA_GLSLANG_VALIDATOR)
  message(FATAL_ERROR "glslangValidator not found: install Debian's glslang-tools "
                      "(scripts/install-deps.sh does)")
endif()

# specula_embed_shaders(<target> FUNCTION <name> DIRECTORY <dir> FILES <file>...
#                       [DEFINES <NAME=VALUE>...] [VARIANTS "<file>:<NAME=VALUE>,..."...])
# FUNCTION: the C++ function `std::span<const gl::ShaderFile> <name>()` (namespace specula) the
# table is reached through. FILES: names under DIRECTORY, `<name>.<stage>.glsl` with stage one of
# vert, tesc, tese, geom, frag, comp; each starts with its #version line. A file named
# `<name>.glsl` is include-only: no #version line, pasted in place of each `#include "<name>.glsl"`
# line (gl::shaderSource at run time, CheckShader.cmake here). DEFINES: macros that
# every check gets (values the program supplies at run time). VARIANTS: further checks of one
# file with these macros defined, one per compile-time variant worth compiling on its own.
function(specula_embed_shaders target)
  cmake_parse_arguments(ARG "" "FUNCTION;DIRECTORY" "FILES;DEFINES;VARIANTS" ${ARGN})
  set(stamps "")
  set(paths "")
  set(includes "")
  foreach(file IN LISTS ARG_FILES)
    list(APPEND paths "${ARG_DIRECTORY}/${file}")
    if(file MATCHES "^[a-z0-9_]+\\.glsl$")
      list(APPEND includes "${ARG_DIRECTORY}/${file}")
    endif()
  endforeach()
  foreach(file IN LISTS ARG_FILES)
    set(path "${ARG_DIRECTORY}/${file}")
    if(file MATCHES "^[a-z0-9_]+\\.glsl$")
      continue()  # include-only: checked inside each file that includes it
    endif()
    if(NOT file MATCHES "^[a-z0-9_]+\\.(vert|tesc|tese|geom|frag|comp)\\.glsl$")
      message(FATAL_ERROR "shader ${path}: the name must be <name>.<stage>.glsl, or "
                          "<name>.glsl for a file only included by others")
    endif()
    set(stage "${CMAKE_MATCH_1}")
    # Each set is one glslangValidator run: the common defines, then the variant's.
    list(JOIN ARG_DEFINES " " common)
    set(sets "${common}")
    foreach(variant IN LISTS ARG_VARIANTS)
      if(variant MATCHES "^${file}:(.*)$")
        string(REPLACE "," " " extra "${CMAKE_MATCH_1}")
        string(APPEND sets "|${common} ${extra}")
      endif()
    endforeach()
    set(stamp "${CMAKE_CURRENT_BINARY_DIR}/shader_checks/${file}.ok")
    add_custom_command(OUTPUT "${stamp}"
      COMMAND ${CMAKE_COMMAND} "-DVALIDATOR=${SPECULA_GLSLANG_VALIDATOR}" "-DFILE=${path}"
              "-DSTAGE=${stage}" "-DSETS=${sets}" "-DSTAMP=${stamp}"
              "-DINCLUDE_DIR=${ARG_DIRECTORY}"
              -P "${PROJECT_SOURCE_DIR}/cmake/CheckShader.cmake"
      DEPENDS "${path}" ${includes} "${PROJECT_SOURCE_DIR}/cmake/CheckShader.cmake"
      COMMENT "Checking shader ${file}"
      VERBATIM)
    list(APPEND stamps "${stamp}")
  endforeach()
  set(generated "${CMAKE_CURRENT_BINARY_DIR}/${ARG_FUNCTION}.cpp")
  add_custom_command(OUTPUT "${generated}"
    COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${generated}" "-DFUNCTION=${ARG_FUNCTION}"
            "-DFILES=${paths}" -P "${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake"
    DEPENDS ${paths} ${stamps} "${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake"
    COMMENT "Embedding shaders into ${ARG_FUNCTION}()"
    VERBATIM)
  target_sources(${target} PRIVATE "${generated}")
endfunction()
