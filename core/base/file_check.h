// Checking a path given as an input or output file before any work, without exceptions: the
// std::filesystem calls that throw on odd paths (a symlink loop, a name over 255 bytes, a
// folder without search permission) are replaced by stat() and its reason. Depends on nothing
// but the standard library and result.h.
#pragma once

#include <string>

#include "core/base/result.h"

namespace specula {

// A file to read: it exists and is a regular file (a symlink to one counts). Errors are one
// line starting with the path (printableForMessage): "no such file", "is a directory, not a
// file", "is a FIFO (named pipe), not a file", "is a device, not a file", "is a socket, not a
// file", "permission denied", "Too many levels of symbolic links", ...
Status checkInputFile(const std::string& path);

// A file to write: where `path` exists it must be a regular file (a directory, FIFO, device or
// socket is refused: "is a directory, not a file"), and without `force` it must not exist ("file
// exists; use --force to overwrite it"). A path whose lookup fails for another reason than a
// missing file or folder is refused with that reason ("File name too long"). A missing folder
// is not checked here: the write says so.
Status checkOutputFile(const std::string& path, bool force);

// True when `path` exists (a dangling symlink does not); false where it cannot be looked up.
// The error_code form of std::filesystem::exists, for loops over candidate names.
bool pathExists(const std::string& path);

}  // namespace specula
