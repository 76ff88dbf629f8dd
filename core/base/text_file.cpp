// Atomic text files (see text_file.h).
#include "core/base/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

Result<std::string> readTextFile(const std::string& path, std::uint64_t maxBytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) return makeError(path + ": cannot open: no such file");
    if (e == EACCES) return makeError(path + ": cannot open: permission denied");
    return makeError(path + ": cannot open: " + std::strerror(e));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return makeError(path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return makeError(path + ": is a directory");
  if (S_ISFIFO(st.st_mode)) return makeError(path + ": is a FIFO (named pipe), not a regular file");
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode))
    return makeError(path + ": is a device, not a regular file");
  if (!S_ISREG(st.st_mode)) return makeError(path + ": not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > maxBytes)
    return makeError(path + ": " + std::to_string(size) + " bytes exceeds the " +
                     std::to_string(maxBytes) + "-byte limit");
  // One byte more than the limit: a file that grows while it is read is still caught.
  std::string text(static_cast<std::size_t>(maxBytes) + 1, '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return makeError(path + ": read failed: " + std::strerror(errno));
    }
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  if (done > maxBytes)
    return makeError(path + ": more than the " + std::to_string(maxBytes) + "-byte limit");
  text.resize(done);
  return text;
}

}  // namespace specula
