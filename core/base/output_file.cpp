// Publishing outputs without replacing, and the signal cleanup of temporaries (see output_file.h).
//
//   registry       fixed slots of live temporary paths, readable from a signal handler
//   signals        the handler, the deferral state machine
//   detail         moveWithoutReplacing
//   PendingFile, OutputSet
#include "core/base/output_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

namespace specula {
namespace {

namespace fs = std::filesystem;

// --- registry ---------------------------------------------------------------------------------
// A slot is free (0), being filled (1), live (2) or being removed by the handler (3, for good:
// the process exits right after). Only live slots are read by the handler, and it claims one
// (2 -> 3) before reading its path, so that a slot is never reused under it.
enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2, kRemoving = 3 };
constexpr int kSlots = 256;
constexpr std::size_t kPathBytes = 4096;

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};
Slot gSlots[kSlots];

[[noreturn]] void waitForExit() {
  for (;;) ::pause();  // the handler that claimed the process is about to _exit
}

int registerTemporary(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!gSlots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
    gSlots[i].state.store(kLive);
    return i;
  }
  return -1;  // more than kSlots live temporaries: this one is still removed by its destructor
}

void unregisterTemporary(int slot) {
  if (slot < 0) return;
  int expected = kLive;
  if (!gSlots[slot].state.compare_exchange_strong(expected, kFree) && expected == kRemoving)
    waitForExit();
}

void removeLiveTemporaries() {
  for (Slot& slot : gSlots) {
    int expected = kLive;
    if (slot.state.compare_exchange_strong(expected, kRemoving)) ::unlink(slot.path);
  }
}

// --- signals ----------------------------------------------------------------------------------
// gState: 0 normal, N > 0 deferred N deep, -1 a thread is removing the temporaries and exiting.
// A signal first notes itself in gPending, then exits unless deferred; the last SignalsDeferred
// to end reads gPending after leaving, so that a signal noted while deferred is never lost.
std::atomic<int> gState{0};
std::atomic<int> gPending{0};

[[noreturn]] void cleanUpAndExit(int signal) {
  removeLiveTemporaries();
  ::_exit(128 + signal);
}

// Claims the exit (0 -> -1) when nothing defers it and a signal is noted.
void exitIfPending() {
  const int signal = gPending.load();
  if (signal == 0) return;
  int expected = 0;
  if (gState.compare_exchange_strong(expected, -1)) cleanUpAndExit(signal);
  if (expected == -1) waitForExit();
  // expected > 0: deferred again; that holder's end acts on it.
}

void onSignal(int signal) {
  const int savedErrno = errno;
  gPending.store(signal);
  exitIfPending();
  errno = savedErrno;
}

bool stopBeforePublishing() {
  const char* hook = std::getenv("SPECULA_TEST_STOP_BEFORE_PUBLISH");
  return hook != nullptr && *hook != '\0';
}

// The test hook's stop. A signal sent while the process is stopped is pending for the whole
// process, and any thread (llvmpipe's, the tracer's) may take it once the process continues, so
// the main thread could enter the deferred section before that thread's handler runs. Waiting a
// moment after continuing lets the handler act first: such a signal always counts as sent
// before publishing, which is what the hook promises.
void stopForTest() {
  ::kill(::getpid(), SIGSTOP);
  const timespec settle{0, 300'000'000};
  ::nanosleep(&settle, nullptr);
  exitIfPending();
}

fs::path temporaryBeside(const fs::path& target, bool keepExtension) {
  const std::string pid = std::to_string(::getpid());
  const std::string name = keepExtension
                               ? "." + target.stem().string() + ".tmp" + pid + target.extension().string()
                               : "." + target.filename().string() + ".tmp" + pid;
  return target.parent_path() / name;
}

std::string reason(int error) { return std::error_code(error, std::generic_category()).message(); }

}  // namespace

void installTemporaryCleanup() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
}

SignalsDeferred::SignalsDeferred() {
  for (int state = gState.load();;) {
    if (state < 0) waitForExit();
    if (gState.compare_exchange_weak(state, state + 1)) return;
  }
}

SignalsDeferred::~SignalsDeferred() {
  gState.fetch_sub(1);
  exitIfPending();
}

namespace detail {

int moveWithoutReplacing(const char* from, const char* to, NoReplaceMove how) {
  if (how == NoReplaceMove::Auto) {
#if defined(RENAME_NOREPLACE)
    if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) == 0) return 0;
#elif defined(SYS_renameat2)
    if (::syscall(SYS_renameat2, AT_FDCWD, from, AT_FDCWD, to, 1 /* RENAME_NOREPLACE */) == 0)
      return 0;
#else
    errno = ENOSYS;
#endif
    const int error = errno;
    // Kernels before 3.15 and file systems without the flag (some network and FUSE ones).
    if (error != EINVAL && error != ENOSYS && error != EOPNOTSUPP && error != ENOTSUP) return error;
    how = NoReplaceMove::Link;
  }
  if (how == NoReplaceMove::Link) {
    // link() never replaces; the temporary's own name is then dropped.
    if (::link(from, to) == 0) {
      ::unlink(from);
      return 0;
    }
    const int error = errno;
    // File systems without hard links (vfat, some FUSE ones).
    if (error != EPERM && error != EOPNOTSUPP && error != ENOTSUP && error != ENOSYS) return error;
  }
  // An exclusive placeholder claims the name; the rename then replaces only our own empty file.
  const int fd = ::open(to, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  ::close(fd);
  if (::rename(from, to) == 0) return 0;
  const int error = errno;
  ::unlink(to);
  return error;
}

}  // namespace detail

// --- PendingFile ------------------------------------------------------------------------------

PendingFile::PendingFile(fs::path target, bool keepExtension)
    : mTarget(std::move(target)), mTemporary(temporaryBeside(mTarget, keepExtension)) {
  mSlot = registerTemporary(mTemporary.string());
}

PendingFile::~PendingFile() { discard(); }

PendingFile::PendingFile(PendingFile&& other) noexcept
    : mTarget(std::move(other.mTarget)),
      mTemporary(std::move(other.mTemporary)),
      mSlot(other.mSlot),
      mPublished(other.mPublished),
      mTargetExists(other.mTargetExists) {
  other.mSlot = -1;
  other.mPublished = true;  // nothing left for the moved-from one to remove
}

PendingFile& PendingFile::operator=(PendingFile&& other) noexcept {
  if (this == &other) return *this;
  discard();
  mTarget = std::move(other.mTarget);
  mTemporary = std::move(other.mTemporary);
  mSlot = other.mSlot;
  mPublished = other.mPublished;
  mTargetExists = other.mTargetExists;
  other.mSlot = -1;
  other.mPublished = true;
  return *this;
}

void PendingFile::discard() {
  if (!mPublished && !mTemporary.empty()) ::unlink(mTemporary.c_str());
  unregisterTemporary(mSlot);
  mSlot = -1;
}

Status PendingFile::publish(bool replace) {
  const std::string target = mTarget.string();
  mTargetExists = false;
  SignalsDeferred deferred;  // published and unregistered together
  int error = 0;
  if (replace) {
    // A device, FIFO or socket (say /dev/full, or a link to it) would be replaced by the rename,
    // and for root that deletes the device node: refuse it.
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      discard();
      return makeError(target + (S_ISDIR(st.st_mode) ? ": is a directory"
                                                     : ": not a regular file; refusing to replace it"));
    }
    error = ::rename(mTemporary.c_str(), target.c_str()) == 0 ? 0 : errno;
  } else {
    error = detail::moveWithoutReplacing(mTemporary.c_str(), target.c_str());
  }
  if (error == 0) {
    mPublished = true;
    unregisterTemporary(mSlot);
    mSlot = -1;
    return Ok{};
  }
  if (error == EEXIST) {
    mTargetExists = true;
    return makeError(target + ": file exists (it appeared while this run worked); kept it and "
                              "wrote nothing; use --force to overwrite it");
  }
  return makeError(target + ": cannot move the written file into place: " + reason(error));
}

// --- OutputSet --------------------------------------------------------------------------------

std::size_t OutputSet::add(PendingFile file) {
  mFiles.push_back(std::move(file));
  return mFiles.size() - 1;
}

Status OutputSet::publish(bool replace, const std::function<bool(PendingFile&)>& nextName) {
  mTargetExists = false;
  if (stopBeforePublishing()) stopForTest();
  SignalsDeferred deferred;  // all of the set's renames, or a signal waits for their end
  for (std::size_t i = 0; i < mFiles.size(); ++i) {
    Status moved = mFiles[i].publish(replace);
    while (!moved && mFiles[i].targetExists() && nextName && nextName(mFiles[i]))
      moved = mFiles[i].publish(replace);
    if (moved) continue;
    mTargetExists = mFiles[i].targetExists();
    mFailed = i;
    // None of the set stays new: what this call published goes again, and the temporaries.
    for (std::size_t k = 0; k < mFiles.size(); ++k) {
      if (k < i) ::unlink(mFiles[k].target().c_str());
      else mFiles[k].discard();
    }
    return moved;
  }
  return Ok{};
}

}  // namespace specula
