// Publishing written files without losing anyone's: each output is written to a temporary file
// beside its target, then moved into place without replacing what is there (unless asked);
// SIGINT/SIGTERM/SIGHUP remove the live temporaries. POSIX (Linux) only; no GL, no images.
//
//   PendingFile    one temporary beside its target, removed unless published
//   OutputSet      files published together: all of them new, or none
//   signals        installTemporaryCleanup(), SignalsDeferred
//   detail         the no-replace move and its fallbacks (for tests)
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "core/base/result.h"

namespace specula {

// A file being written: the temporary ".NAME.tmpPID" beside `target` (".STEM.tmpPID.EXT" with
// `keepExtension`, so that a writer that picks its format by the extension still can). The
// name is registered at construction, so that a signal removes the temporary from then on;
// nothing is created. The destructor removes the temporary unless it was published.
class PendingFile {
 public:
  explicit PendingFile(std::filesystem::path target, bool keepExtension = false);
  ~PendingFile();
  PendingFile(PendingFile&& other) noexcept;
  PendingFile& operator=(PendingFile&& other) noexcept;
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::filesystem::path& temporary() const { return mTemporary; }
  const std::filesystem::path& target() const { return mTarget; }
  // Publishes under another name (the next free default name); the temporary stays where it is.
  void setTarget(std::filesystem::path target) { mTarget = std::move(target); }

  // Moves the temporary to the target, with signals deferred meanwhile. Without `replace` an
  // existing target is kept, atomically (no check-then-rename window): the error says
  // "TARGET: file exists ..." and targetExists() is true. With `replace` only a regular file
  // is replaced (a rename would replace a device node). After a failure the temporary stays
  // (for another target) until discard() or the destructor.
  Status publish(bool replace);
  bool published() const { return mPublished; }
  bool targetExists() const { return mTargetExists; }
  // Removes the temporary now (idempotent).
  void discard();

 private:
  std::filesystem::path mTarget, mTemporary;
  int mSlot = -1;  // the signal registry's slot; -1 when not registered
  bool mPublished = false, mTargetExists = false;
};

// Files a command writes as one set (bench.csv, bench.json, bench.md and the charts; an image
// and its statistics): every one written to its temporary first, then publish() moves them into
// place. A failure part way removes the files this call had published, so that the folder never
// holds new files beside old ones of the same set.
class OutputSet {
 public:
  // Adds a file whose temporary has been written; returns its index.
  std::size_t add(PendingFile file);
  PendingFile& operator[](std::size_t i) { return mFiles[i]; }
  std::size_t size() const { return mFiles.size(); }

  // Publishes every file in the order added, signals deferred for the whole set. Test hook:
  // with SPECULA_TEST_STOP_BEFORE_PUBLISH set in the environment the process stops itself
  // (SIGSTOP) first, every temporary written and none published, so that a test can race it or
  // signal it deterministically. On a failure targetExists() says whether an existing file
  // refused it (another run published first) and failedIndex() which file. `nextName`, when
  // given, is asked on such a refusal to set the file's next target (PendingFile::setTarget)
  // and returns false when there is none: the next free default name, taken atomically.
  Status publish(bool replace, const std::function<bool(PendingFile&)>& nextName = {});
  bool targetExists() const { return mTargetExists; }
  std::size_t failedIndex() const { return mFailed; }

 private:
  std::vector<PendingFile> mFiles;
  bool mTargetExists = false;
  std::size_t mFailed = 0;
};

// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every live temporary
// (PendingFile) and exit with 128 + the signal. Signal-safe: unlink() and _exit() only.
void installTemporaryCleanup();

// While one is alive a signal is only noted; the last one to end acts on it (removes the
// temporaries and exits with 128 + signal). Publishing runs deferred, so that a set of renames
// is never cut in half. Nests.
class SignalsDeferred {
 public:
  SignalsDeferred();
  ~SignalsDeferred();
  SignalsDeferred(const SignalsDeferred&) = delete;
  SignalsDeferred& operator=(const SignalsDeferred&) = delete;
};

namespace detail {
// How a no-replace move is done: renameat2(RENAME_NOREPLACE); else, where the file system does
// not support it, link() + unlink(); else an exclusive placeholder (O_CREAT|O_EXCL) renamed over.
enum class NoReplaceMove { Auto, Link, Placeholder };
// Moves `from` to `to` unless `to` exists. Returns 0, or the errno (EEXIST: `to` exists; `from`
// is then left where it was).
int moveWithoutReplacing(const char* from, const char* to, NoReplaceMove how = NoReplaceMove::Auto);
}  // namespace detail

}  // namespace specula
