# specula_ui: the immediate-mode overlay (no GL) and its GL backend in ui/gl.
file(GLOB_RECURSE SPECULA_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SPECULA_UI_SOURCES)
  add_library(specula_ui STATIC ${SPECULA_UI_SOURCES})
else()
  add_library(specula_ui INTERFACE)
endif()
if(SPECULA_UI_SOURCES)
  # The overlay needs core/base; only its GL backend (ui/gl) needs core/gl.
  target_link_libraries(specula_ui PUBLIC specula_base specula_gl
    PRIVATE specula_warnings PkgConfig::EPOXY PkgConfig::STB)
else()
  target_link_libraries(specula_ui INTERFACE specula_base specula_gl)
endif()
if(SPECULA_UI_SOURCES)
  specula_check_includes(specula_ui DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} EXCLUDE gl
    ALLOWED ui core/base)
  specula_check_includes(specula_ui DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/gl
    ALLOWED ui core/base core/gl)
endif()
if(SPECULA_UI_SOURCES)
  specula_embed_shaders(specula_ui FUNCTION uiShaderFiles
    DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders
    FILES ui.vert.glsl ui.frag.glsl
    VARIANTS "ui.frag.glsl:CUBE_FACE=1" "ui.frag.glsl:CUBE_FACE=0")
endif()
