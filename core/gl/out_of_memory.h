// Turning a driver's failed allocation into an error. Free of GL headers.
#pragma once

#include <string>

namespace specula::gl {

// Called right before an allocation (texture or renderbuffer storage): until takeOutOfMemory()
// on this thread, a KHR_debug error message is held instead of logged (holdDebugError), so
// that an allocation that fails is said once, by its Result, and not also by the driver's
// "GL_OUT_OF_MEMORY in glTexStorage2D" line beside it. Needs synchronous debug output (Context).
void beginAllocation();

// Drains glGetError and says whether GL_OUT_OF_MEMORY was among the errors: called right after
// an allocation so that a driver that cannot allocate becomes a Result error instead of an
// object that silently has no storage. Other errors were already reported through the debug
// callback (Context), so dropping their flags loses nothing. Ends beginAllocation(): the held
// messages are dropped when the allocation ran out of memory (the caller's error says it), and
// logged as errors otherwise.
bool takeOutOfMemory();

// For the debug callback: true when `line` was held because an allocation is under way on
// this thread.
bool holdDebugError(const std::string& line);

}  // namespace specula::gl
