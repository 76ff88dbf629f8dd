// specula: the command line. main() only parses and dispatches to the sub-commands (app/*_command.cpp).
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <new>
#include <string>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/base/message_text.h"
#include "core/base/output_file.h"

namespace {

// A closed standard output (`specula info >&-`) would let the next file opened take
// descriptor 1, and printf would then write into that file: descriptor 1 becomes /dev/full, so
// that printing fails and is reported at exit, and a closed 0 or 2 becomes /dev/null. True when
// descriptor 1 was closed.
bool reopenClosedStandardDescriptors() {
  bool stdoutClosed = false;
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const char* standIn = fd == 1 ? "/dev/full" : "/dev/null";
    const int opened = ::open(standIn, fd == 0 ? O_RDONLY : O_WRONLY);
    if (opened >= 0 && opened != fd) {
      ::dup2(opened, fd);
      ::close(opened);
    }
    stdoutClosed = stdoutClosed || fd == 1;
  }
  return stdoutClosed;
}

// The exit code once everything printed has been flushed: a write to standard output that
// failed (a full disk, /dev/full, a closed descriptor) turns success into 1, with one line on
// stderr, so that `specula info SCENE > out.txt` never exits 0 with out.txt cut short.
int checkStandardOutput(int code, bool stdoutClosed) {
  std::cout.flush();
  errno = 0;
  const bool flushFailed = std::fflush(stdout) != 0;
  const int reason = errno;
  if (!flushFailed && !std::ferror(stdout) && std::cout.good()) return code;
  std::string why = stdoutClosed ? "it is closed"
                    : flushFailed && reason != 0 ? std::strerror(reason)
                                                 : "a write failed";
  std::fprintf(stderr, "specula: cannot write to standard output: %s\n", why.c_str());
  return code == specula::app::kExitOk ? specula::app::kExitFailure : code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace specula::app;
  const bool stdoutClosed = reopenClosedStandardDescriptors();
  const auto finish = [stdoutClosed](int code) { return checkStandardOutput(code, stdoutClosed); };
  CLI::App app{"Specula: real-time recursive specular reflections on planar and curved surfaces\n"
               "(Nielsen & Christensen 2002), with a reference ray tracer to measure them.\n"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", "specula 0.1.0");
  app.footer("Run 'specula COMMAND --help' for a command's options.\n"
             "Exit codes: 0 success, 1 the work failed (GL, I/O), 2 bad input or options.");

  std::map<CLI::App*, Command> commands;
  auto add = [&](Command (*make)(CLI::App&)) {
    Command run = make(app);
    commands[app.get_subcommands({}).back()] = std::move(run);
  };
  add(addRenderCommand);
  add(addInfoCommand);
  add(addReferenceCommand);
  add(addCompareCommand);
  add(addViewCommand);
  add(addSoakCommand);
  add(addBenchCommand);
  add(addStabilityCommand);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return finish(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return finish(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return finish(app.exit(e));
  } catch (const CLI::ParseError& e) {
    // CLI11 echoes values itself ("The following argument was not expected: ..."); the
    // message as a whole is escaped, with room for the validators' own cut values.
    const std::string message =
        specula::printableForMessage(e.what(), 4 * specula::kMaxEchoedChars);
    std::fprintf(stderr, "specula: %s\n", message.c_str());
    return kExitBadInput;
  }
  // SIGINT, SIGTERM, SIGHUP: every live temporary output file is removed, exit 128 + signal.
  specula::installTemporaryCleanup();
  try {
    for (auto& [command, run] : commands)
      if (command->parsed()) return finish(run());
  } catch (const std::bad_alloc&) {
    // Host memory (image read-back, scene arrays): as clear as the GL out-of-memory errors.
    std::fprintf(stderr, "specula: out of memory\n");
    return finish(kExitFailure);
  } catch (const std::exception& e) {
    const std::string message = specula::printableForMessage(e.what());
    std::fprintf(stderr, "specula: internal error: %s\n", message.c_str());
    return finish(kExitFailure);
  }
  return kExitBadInput;
}
