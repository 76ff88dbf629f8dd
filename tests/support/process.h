// Runs the specula executable (or any command) for end-to-end tests and captures what it says.
#pragma once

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
// the child's exit (tests/support/process.cpp).
ProcessResult runSpecula(const std::vector<std::string>& args, const std::string& workingDir = "");

// A fresh empty folder under SPECULA_TEST_OUTPUT_DIR named after the current test.
std::string freshTestDir();

}  // namespace specula::test
