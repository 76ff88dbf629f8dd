// The overlay's shader files (ui/gl/shaders), embedded at build time by cmake/SpeculaShaders.cmake.
#pragma once

#include <span>

#include "core/gl/shader_file.h"

namespace specula {

std::span<const gl::ShaderFile> uiShaderFiles();

}  // namespace specula
