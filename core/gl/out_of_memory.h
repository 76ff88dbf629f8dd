// Turning a driver's failed allocation into an error. Free of GL headers.
#pragma once

namespace specula::gl {

// Drains glGetError and says whether GL_OUT_OF_MEMORY was among the errors: called right after
// an allocation (texture or renderbuffer storage) so that a driver that cannot allocate becomes
// a Result error instead of an object that silently has no storage. Other errors were already
// reported through the debug callback (Context), so dropping their flags loses nothing.
bool takeOutOfMemory();

}  // namespace specula::gl
