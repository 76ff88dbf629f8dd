// See out_of_memory.h.
#include "core/gl/out_of_memory.h"

#include <epoxy/gl.h>

namespace specula::gl {

bool takeOutOfMemory() {
  bool outOfMemory = false;
  // Bounded: a lost context may keep returning GL_CONTEXT_LOST.
  for (int i = 0; i < 16; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    outOfMemory = outOfMemory || error == GL_OUT_OF_MEMORY;
  }
  return outOfMemory;
}

}  // namespace specula::gl
