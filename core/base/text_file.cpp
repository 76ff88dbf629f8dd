// Atomic text files (see text_file.h).
#include "core/base/text_file.h"

#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace specula {

namespace fs = std::filesystem;

Status writeFileAtomically(const std::string& path, const std::string& contents) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    return makeError(path + ": not a regular file; refusing to replace it");
  const fs::path target(path);
  const fs::path temp = target.parent_path() /
                        ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      return makeError(path + ": cannot write (" +
                       std::error_code(errno, std::generic_category()).message() + ")");
    out << contents;
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      return makeError(path + ": write failed");
    }
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    return makeError(path + ": cannot move the written file into place: " + ec.message());
  }
  return Ok{};
}

}  // namespace specula
