# The renderer library, one static library per layer (cmake/SpeculaLayers.cmake). None opens a
# window or includes GLFW; *_test.cpp files live under tests/, not here. A layer links, and its
# files include, only the layers below it (docs/layout.md, "Layers"):
#
#   base                                     checks, results, logging, limits
#   image     -> base                        float RGBA images, OpenImageIO (a module, loaded on use)
#   scene     -> base                        Scene, glTF loading
#   gl        -> base                        the only code that includes GL
#   metrics   -> base, image
#   trace     -> base, scene, image          the GPU tracer's BVH, texture sampling of both tracers
#   reference -> base, scene, image, trace   the Embree ray tracer
#   render    -> base, scene, image, gl, trace
#   bench     -> every layer above
#
# What every layer's users see: the source root for includes, GLM's conventions.
add_library(specula_core_options INTERFACE)
target_include_directories(specula_core_options INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(specula_core_options INTERFACE
  GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_ENABLE_EXPERIMENTAL
  SPECULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(specula_core_options INTERFACE glm::glm Threads::Threads)

specula_layer(base)
# The TrueType font of the overlay and of the charts (core/base/font_path.h): Debian's
# fonts-dejavu-core. SPECULA_UI_FONT_PATH, its earlier name, still sets it.
set(SPECULA_FONT_DEFAULT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
if(DEFINED SPECULA_UI_FONT_PATH)
  set(SPECULA_FONT_DEFAULT "${SPECULA_UI_FONT_PATH}")
endif()
set(SPECULA_FONT_PATH "${SPECULA_FONT_DEFAULT}" CACHE FILEPATH
  "TrueType font the overlay and the bench charts draw their text with")
target_compile_definitions(specula_base PRIVATE SPECULA_FONT_PATH="${SPECULA_FONT_PATH}")
specula_layer(image DEPENDS base LIBRARIES ${CMAKE_DL_LIBS} EXCLUDE oiio)
specula_add_image_module(LAYER specula_image
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/image/oiio/oiio_library.cpp)
specula_layer(scene DEPENDS base
  LIBRARIES TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json meshoptimizer::meshoptimizer PkgConfig::STB)
specula_layer(gl DEPENDS base LIBRARIES PkgConfig::EPOXY)
specula_layer(metrics DEPENDS base image)
specula_layer(trace DEPENDS base scene image)
specula_layer(reference DEPENDS base scene image trace LIBRARIES embree TBB::tbb)
specula_layer(render DEPENDS base scene image gl trace LIBRARIES nlohmann_json::nlohmann_json)
specula_layer(bench DEPENDS base scene image gl metrics reference render
  LIBRARIES nlohmann_json::nlohmann_json)

# Every layer, for app/, ui/ and tests/ that use them all.
add_library(specula_core INTERFACE)
get_property(layers GLOBAL PROPERTY SPECULA_LAYERS)
target_link_libraries(specula_core INTERFACE ${layers})

# The shaders (core/render/shaders), checked and embedded at build time. VARIANTS: one check per
# branch of each file's compile-time variants (core/render/passes/forward_pass.h, ForwardVariant).
specula_embed_shaders(specula_render FUNCTION renderShaderFiles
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
