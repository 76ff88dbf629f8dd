// Runs the specula executable (or any command) for end-to-end tests and captures what it says.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace specula::test {

struct ProcessResult {
  int exitCode = -1;       // -1 when the process did not exit normally (crashed, signalled)
  std::string out;         // stdout
  std::string err;         // stderr
};

// Runs `program` with `args` (no shell involved) in `workingDir` ("" = the current one).
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::string& workingDir = "");

// Runs SPECULA_BINARY with `args`; again (up to twice) where LeakSanitizer itself failed at
// the child's exit, after removing what the failed run wrote into the test's folder or
// `workingDir` (tests/support/process.cpp).
ProcessResult runSpecula(const std::vector<std::string>& args, const std::string& workingDir = "");

// Runs SPECULA_BINARY with `args` and SPECULA_TEST_STOP_BEFORE_PUBLISH=1 in its environment:
// each time it stops itself, its outputs written to their temporaries and none published
// (core/base/output_file.h, OutputSet::publish), `onStop(pid)` runs (it may race the process:
// run another command, create a file, send it a signal) and then the process is continued.
// No timing involved: the stop is the process's own.
ProcessResult runSpeculaStopping(const std::vector<std::string>& args,
                                 const std::function<void(int pid)>& onStop,
                                 const std::string& workingDir = "");

// The temporary files (".NAME.tmpPID...") in `dir`.
std::vector<std::string> temporaryFilesIn(const std::string& dir);

// The folder under SPECULA_TEST_OUTPUT_DIR named after the current test (it may not exist).
std::string testDirPath();

// testDirPath(), made fresh and empty.
std::string freshTestDir();

}  // namespace specula::test
