# specula_core: the renderer library. Never opens a window and never includes GLFW.
# Sources are gathered per folder; *_test.cpp files live under tests/, not here.
file(GLOB_RECURSE SPECULA_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(specula_core STATIC ${SPECULA_CORE_SOURCES})
target_include_directories(specula_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(specula_core PUBLIC
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL
  SPECULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(specula_core
  PUBLIC glm::glm Threads::Threads
  PRIVATE specula_warnings TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
          OpenImageIO::OpenImageIO embree TBB::tbb meshoptimizer::meshoptimizer
          PkgConfig::EPOXY PkgConfig::STB)
# The shaders (core/render/shaders), checked and embedded at build time. VARIANTS: one check per
# branch of each file's compile-time variants (core/render/forward_pass.h, ForwardVariant).
specula_embed_shaders(specula_core FUNCTION renderShaderFiles
  DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/render/shaders
  FILES forward.vert.glsl forward.tesc.glsl forward.tese.glsl forward.geom.glsl forward.frag.glsl
        fullscreen.vert.glsl fill.frag.glsl gloss_blur.frag.glsl plain.vert.glsl plain.frag.glsl
        trace.glsl
  DEFINES PARABOLOID_BORDER=2.0 TOLERANCE=0.25 COS_FINITE=-0.866 DROP_TEXELS=2.0
  VARIANTS
    "forward.vert.glsl:PARABOLOID=0" "forward.vert.glsl:PARABOLOID=1" "forward.vert.glsl:BALL=1"
    "forward.tesc.glsl:BALL=1" "forward.tese.glsl:BALL=1"
    "forward.frag.glsl:LOOKUP=0"
    "forward.frag.glsl:LOOKUP=1,BASE_COLOR_TEXTURE=1,EMISSIVE_TEXTURE=1,VERTEX_COLOR=1,DIFFUSE=1,LIGHTS=1"
    "forward.frag.glsl:LOOKUP=2,DIFFUSE=1"
    "forward.frag.glsl:LOOKUP=3,ENV_CORRECTION=0,DISTANCE_OUTPUT=1"
    "forward.frag.glsl:LOOKUP=3,ENV_CORRECTION=1,DIFFUSE=1,LIGHTS=1"
    "forward.frag.glsl:DIFFUSE=1,LIGHTS=1,LIGHT_COUNT=1,LIGHT_KINDS=5"
    "forward.frag.glsl:LOOKUP=3,ENV_CORRECTION=2"
    "forward.frag.glsl:LOOKUP=4,ENV_CORRECTION=1"
    "forward.frag.glsl:LOOKUP=4,ENV_CORRECTION=2,DISTANCE_OUTPUT=1"
    "forward.frag.glsl:LOOKUP=5,VERTEX_COLOR=1"
    "forward.frag.glsl:LOOKUP=6,DIFFUSE=1"
    "forward.frag.glsl:LOOKUP=7,DIFFUSE=1"
    "forward.frag.glsl:LOOKUP=7,DIFFUSE=1,LIGHTS=1,LIGHT_COUNT=1,LIGHT_KINDS=4,TRACE_CONES=1"
    "forward.frag.glsl:LOOKUP=7,DIFFUSE=1,LIGHTS=1,TRACE_GLOSSY=1,BASE_COLOR_TEXTURE=1"
    "forward.frag.glsl:COMPOSE=1,DIFFUSE=1,LIGHTS=1,BASE_COLOR_TEXTURE=1"
    "forward.frag.glsl:UNLIT=1,COMPOSE=1"
    "forward.frag.glsl:UNLIT=1,DISTANCE_OUTPUT=1,BASE_COLOR_TEXTURE=1"
    "gloss_blur.frag.glsl:PLANAR=0" "gloss_blur.frag.glsl:PLANAR=1"
    "plain.frag.glsl:LIGHT_COUNT=0" "plain.frag.glsl:LIGHT_COUNT=2")
