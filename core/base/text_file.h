// Writing a text file so that a failure never damages what was there: through a temporary file
// beside the target and a rename (core/base/output_file.h). Used by every text output (settings
// files, statistics, bench tables); images have their own writer with the same rule
// (core/image/image_io.h). Also reading a small text input (settings file, view script) with a
// size cap, regular files only.
#pragma once

#include <cstdint>
#include <string>

#include "core/base/output_file.h"
#include "core/base/result.h"

namespace specula {

// Writes `contents` to the temporary ".NAME.tmpPID" beside `path` and returns it unpublished
// (PendingFile::publish, or with other outputs an OutputSet). Refuses a target that exists and
// is not a regular file. Errors are one line starting with `path`; on an error no temporary
// stays behind, and a signal removes it meanwhile.
Result<PendingFile> writeTemporaryFile(const std::string& path, const std::string& contents);

// writeTemporaryFile, then publish: with `replace` over whatever regular file is there (the
// caller has decided it may go), else never over an existing file, atomically (another run's
// file that appeared meanwhile is kept and this is an error).
Status writeFileAtomically(const std::string& path, const std::string& contents,
                           bool replace = true);

// Reads the whole of a regular file of at most `maxBytes` bytes. Opening never blocks (a FIFO
// without a writer), and nothing is read from a FIFO, device or socket (/dev/urandom would never
// end). Errors are one line starting with `path`: "cannot open: no such file", "cannot open:
// permission denied", "is a directory", "is a FIFO (named pipe), not a regular file", "is a
// device, not a regular file", "2000000 bytes exceeds the 1048576-byte limit", "read failed: ...".
Result<std::string> readTextFile(const std::string& path, std::uint64_t maxBytes);

}  // namespace specula
