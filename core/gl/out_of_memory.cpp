// See out_of_memory.h.
#include "core/gl/out_of_memory.h"

#include <epoxy/gl.h>

#include <vector>

#include "core/base/log.h"

namespace specula::gl {
namespace {

// Per thread: a context is current on one thread, and its synchronous callback runs there.
thread_local bool tAllocating = false;
thread_local std::vector<std::string> tHeld;

}  // namespace

void beginAllocation() {
  tAllocating = true;
  tHeld.clear();
}

bool holdDebugError(const std::string& line) {
  if (!tAllocating) return false;
  tHeld.push_back(line);
  return true;
}

bool takeOutOfMemory() {
  bool outOfMemory = false;
  // Bounded: a lost context may keep returning GL_CONTEXT_LOST.
  for (int i = 0; i < 16; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    outOfMemory = outOfMemory || error == GL_OUT_OF_MEMORY;
  }
  tAllocating = false;
  for (const std::string& line : tHeld)
    logMessage(outOfMemory ? LogLevel::Debug : LogLevel::Error, line);
  tHeld.clear();
  return outOfMemory;
}

}  // namespace specula::gl
