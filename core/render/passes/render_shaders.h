// The renderer's shader files (core/render/shaders), embedded at build time by
// cmake/SpeculaShaders.cmake; gl::findShaderFile and gl::shaderSource turn one into a source.
#pragma once

#include <span>

#include "core/gl/shader_file.h"

namespace specula {

std::span<const gl::ShaderFile> renderShaderFiles();

}  // namespace specula
