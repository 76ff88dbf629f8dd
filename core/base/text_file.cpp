// Atomic text files (see text_file.h).
#include "core/base/text_file.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace specula {

namespace fs = std::filesystem;

Result<PendingFile> writeTemporaryFile(const std::string& path, const std::string& contents) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(path + ": is a directory");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    return makeError(path + ": not a regular file; refusing to replace it");
  PendingFile file{fs::path(path)};
  {
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    if (!out)
      return makeError(path + ": cannot write (" +
                       std::error_code(errno, std::generic_category()).message() + ")");
    out << contents;
    out.close();
    if (!out) return makeError(path + ": write failed");
  }
  return file;
}

Status writeFileAtomically(const std::string& path, const std::string& contents, bool replace) {
  auto file = writeTemporaryFile(path, contents);
  if (!file) return file.error();
  return file->publish(replace);
}

}  // namespace specula
