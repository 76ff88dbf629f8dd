// Input and output path checks (see file_check.h).
#include "core/base/file_check.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "core/base/message_text.h"

namespace specula {
namespace {

// What a non-regular file is, for "PATH: is a FIFO (named pipe), not a file".
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device";
  if (S_ISSOCK(mode)) return "is a socket";
  return "is not a regular file";
}

Error failure(const std::string& path, const std::string& reason) {
  return makeError(printableForMessage(path) + ": " + reason);
}

std::string lookupReason(int error) {
  if (error == ENOENT || error == ENOTDIR) return "no such file";
  if (error == EACCES) return "permission denied";
  return std::strerror(error);
}

}  // namespace

Status checkInputFile(const std::string& path) {
  struct stat st {};
  if (path.empty()) return makeError("an empty path names no file");
  if (::stat(path.c_str(), &st) != 0) return failure(path, lookupReason(errno));
  if (!S_ISREG(st.st_mode)) return failure(path, std::string(kindOf(st.st_mode)) + ", not a file");
  return Ok{};
}

Status checkOutputFile(const std::string& path, bool force) {
  struct stat st {};
  if (path.empty()) return makeError("an empty path names no file");
  if (::stat(path.c_str(), &st) != 0) {
    const int error = errno;
    // Missing: the file is new. Another reason (ELOOP, ENAMETOOLONG, EACCES) would fail the
    // write after all the work, so it is said now.
    if (error == ENOENT) return Ok{};
    if (error == ENOTDIR)
      return failure(path, "a part of the path before the name is not a folder");
    return failure(path, lookupReason(error));
  }
  if (S_ISDIR(st.st_mode)) return failure(path, "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    return failure(path, std::string(kindOf(st.st_mode)) + ", not a file; refusing to replace it");
  if (!force) return failure(path, "file exists; use --force to overwrite it");
  return Ok{};
}

bool pathExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

}  // namespace specula
