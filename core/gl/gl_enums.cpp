// Engine enum <-> GLenum conversions (see gl_enums.h).
#include "core/gl/gl_enums.h"

#include <cstdio>

#include "core/base/check.h"

namespace specula::gl {

const char* toString(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex: return "vertex";
    case ShaderStage::Fragment: return "fragment";
    case ShaderStage::Geometry: return "geometry";
    case ShaderStage::Compute: return "compute";
    case ShaderStage::TessControl: return "tessellation control";
    case ShaderStage::TessEvaluation: return "tessellation evaluation";
  }
  return "unknown";
}

GLenum toGL(TextureFormat format) {
  switch (format) {
    case TextureFormat::RGBA8: return GL_RGBA8;
    case TextureFormat::SRGB8_ALPHA8: return GL_SRGB8_ALPHA8;
    case TextureFormat::RGBA16F: return GL_RGBA16F;
    case TextureFormat::RGBA32F: return GL_RGBA32F;
    case TextureFormat::R32F: return GL_R32F;
    case TextureFormat::Depth32F: return GL_DEPTH_COMPONENT32F;
    case TextureFormat::Depth24Stencil8: return GL_DEPTH24_STENCIL8;
    case TextureFormat::Depth32FStencil8: return GL_DEPTH32F_STENCIL8;
  }
  SPECULA_CHECK_MSG(false, "unknown TextureFormat");
  return GL_NONE;
}

GLenum toGL(Filter filter) { return filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR; }

GLenum toGLMinFilter(Filter filter, MipmapMode mipmap) {
  switch (mipmap) {
    case MipmapMode::None: return toGL(filter);
    case MipmapMode::Nearest:
      return filter == Filter::Nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_NEAREST;
    case MipmapMode::Linear:
      return filter == Filter::Nearest ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR;
  }
  SPECULA_CHECK_MSG(false, "unknown MipmapMode");
  return GL_NONE;
}

GLenum toGL(WrapMode wrap) {
  switch (wrap) {
    case WrapMode::Repeat: return GL_REPEAT;
    case WrapMode::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case WrapMode::MirroredRepeat: return GL_MIRRORED_REPEAT;
  }
  SPECULA_CHECK_MSG(false, "unknown WrapMode");
  return GL_NONE;
}

GLenum toGL(CompareFunc func) {
  switch (func) {
    case CompareFunc::Never: return GL_NEVER;
    case CompareFunc::Less: return GL_LESS;
    case CompareFunc::Equal: return GL_EQUAL;
    case CompareFunc::LessEqual: return GL_LEQUAL;
    case CompareFunc::Greater: return GL_GREATER;
    case CompareFunc::NotEqual: return GL_NOTEQUAL;
    case CompareFunc::GreaterEqual: return GL_GEQUAL;
    case CompareFunc::Always: return GL_ALWAYS;
  }
  SPECULA_CHECK_MSG(false, "unknown CompareFunc");
  return GL_NONE;
}

GLenum toGL(FrontFace face) { return face == FrontFace::Clockwise ? GL_CW : GL_CCW; }

GLenum toGL(StencilOp op) {
  switch (op) {
    case StencilOp::Keep: return GL_KEEP;
    case StencilOp::Zero: return GL_ZERO;
    case StencilOp::Replace: return GL_REPLACE;
    case StencilOp::Increment: return GL_INCR;
    case StencilOp::Decrement: return GL_DECR;
    case StencilOp::Invert: return GL_INVERT;
  }
  SPECULA_CHECK_MSG(false, "unknown StencilOp");
  return GL_NONE;
}

GLenum toGL(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex: return GL_VERTEX_SHADER;
    case ShaderStage::Fragment: return GL_FRAGMENT_SHADER;
    case ShaderStage::Geometry: return GL_GEOMETRY_SHADER;
    case ShaderStage::Compute: return GL_COMPUTE_SHADER;
    case ShaderStage::TessControl: return GL_TESS_CONTROL_SHADER;
    case ShaderStage::TessEvaluation: return GL_TESS_EVALUATION_SHADER;
  }
  SPECULA_CHECK_MSG(false, "unknown ShaderStage");
  return GL_NONE;
}

GLenum toGL(BufferUsage usage) {
  return usage == BufferUsage::Dynamic ? GLenum(GL_DYNAMIC_STORAGE_BIT) : GLenum(0);
}

GLenum pixelFormatOf(PixelType type) {
  switch (type) {
    case PixelType::RGBA8:
    case PixelType::RGBA32F: return GL_RGBA;
    case PixelType::R32F: return GL_RED;
    case PixelType::Depth32F: return GL_DEPTH_COMPONENT;
  }
  SPECULA_CHECK_MSG(false, "unknown PixelType");
  return GL_NONE;
}

GLenum pixelTypeOf(PixelType type) {
  return type == PixelType::RGBA8 ? GLenum(GL_UNSIGNED_BYTE) : GLenum(GL_FLOAT);
}

int bytesPerPixel(PixelType type) {
  switch (type) {
    case PixelType::RGBA8: return 4;
    case PixelType::RGBA32F: return 16;
    case PixelType::R32F:
    case PixelType::Depth32F: return 4;
  }
  SPECULA_CHECK_MSG(false, "unknown PixelType");
  return 0;
}

GLint componentsOf(VertexFormat format) {
  switch (format) {
    case VertexFormat::Float1: return 1;
    case VertexFormat::Float2: return 2;
    case VertexFormat::Float3: return 3;
    case VertexFormat::Float4: return 4;
  }
  SPECULA_CHECK_MSG(false, "unknown VertexFormat");
  return 0;
}

bool isDepthFormat(TextureFormat format) {
  return format == TextureFormat::Depth32F || format == TextureFormat::Depth24Stencil8 ||
         format == TextureFormat::Depth32FStencil8;
}

bool hasStencil(TextureFormat format) {
  return format == TextureFormat::Depth24Stencil8 || format == TextureFormat::Depth32FStencil8;
}

std::string glEnumName(GLenum value) {
  switch (value) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS: return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    default: break;
  }
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%04X", static_cast<unsigned>(value));
  return buffer;
}

}  // namespace specula::gl
