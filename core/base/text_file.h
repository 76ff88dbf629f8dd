// Writing a text file so that a failure never damages what was there: through a temporary file
// beside the target and a rename. Used by every text output (settings files, statistics, bench
// tables); images have their own writer with the same rule (core/image/image_io.h).
#pragma once

#include <string>

#include "core/base/result.h"

namespace specula {

// Writes `contents` to `path` through ".NAME.tmpPID" beside it and a rename over the target.
// Refuses to replace anything but a regular file (a rename would replace a device or FIFO:
// for root, /dev/full itself). The caller decides first whether an existing file may be
// replaced. Errors are one line starting with `path`; the temporary file never stays behind.
Status writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace specula
