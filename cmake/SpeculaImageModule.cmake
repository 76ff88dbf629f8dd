# OpenImageIO as a module of its own, libspecula_image_oiio.so, which the image layer opens with
# dlopen on first use (core/image/image_library.h says why: Debian's OpenImageIO costs a process
# half a second to load). It is built into <build>/lib/specula and installed into
# <libdir>/specula; the image layer looks for it beside the running executable, at either place
# relative to the executable's folder (core/image/image_library.cpp). No run path is involved.
set(SPECULA_IMAGE_MODULE_DIR "${PROJECT_BINARY_DIR}/lib/specula")
set(SPECULA_IMAGE_MODULE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/specula")

# specula_add_image_module(LAYER <target> SOURCES <file>...): the module target,
# specula_image_oiio, which links OpenImageIO and no Specula library and exports its entry point
# alone; <target> (the image layer) learns where to look for it.
function(specula_add_image_module)
  cmake_parse_arguments(ARG "" "LAYER" "SOURCES" ${ARGN})
  add_library(specula_image_oiio MODULE ${ARG_SOURCES})
  target_link_libraries(specula_image_oiio PRIVATE specula_core_options specula_warnings
    OpenImageIO::OpenImageIO)
  set_target_properties(specula_image_oiio PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${SPECULA_IMAGE_MODULE_DIR}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS specula_image_oiio LIBRARY DESTINATION "${SPECULA_IMAGE_MODULE_INSTALL_DIR}")
  # Where to look, relative to the executable's folder (or absolute): the build tree's place
  # (every executable is one folder below the build's root), then the installed one.
  file(RELATIVE_PATH built "${PROJECT_BINARY_DIR}/app" "${SPECULA_IMAGE_MODULE_DIR}")
  if(IS_ABSOLUTE "${SPECULA_IMAGE_MODULE_INSTALL_DIR}")
    set(installed "${SPECULA_IMAGE_MODULE_INSTALL_DIR}")
  elseif(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}")
    set(installed "${CMAKE_INSTALL_PREFIX}/${SPECULA_IMAGE_MODULE_INSTALL_DIR}")
  else()
    file(RELATIVE_PATH installed "/prefix/${CMAKE_INSTALL_BINDIR}"
      "/prefix/${SPECULA_IMAGE_MODULE_INSTALL_DIR}")
  endif()
  target_compile_definitions(${ARG_LAYER} PRIVATE
    SPECULA_IMAGE_MODULE_BUILT="${built}" SPECULA_IMAGE_MODULE_INSTALLED="${installed}")
endfunction()

# specula_use_image_module(<executable>): building <executable> builds the module it may load.
function(specula_use_image_module target)
  add_dependencies(${target} specula_image_oiio)
endfunction()
