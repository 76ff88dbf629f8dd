// specula: the command line. main() only parses and dispatches to the sub-commands (app/*_command.cpp).
#include <cstdio>
#include <exception>
#include <map>
#include <new>

#include <CLI/CLI.hpp>

#include "app/cli_common.h"
#include "app/commands.h"
#include "core/base/output_file.h"

int main(int argc, char** argv) {
  using namespace specula::app;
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
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "specula: %s\n", e.what());
    return kExitBadInput;
  }
  // SIGINT, SIGTERM, SIGHUP: every live temporary output file is removed, exit 128 + signal.
  specula::installTemporaryCleanup();
  try {
    for (auto& [command, run] : commands)
      if (command->parsed()) return run();
  } catch (const std::bad_alloc&) {
    // Host memory (image read-back, scene arrays): as clear as the GL out-of-memory errors.
    std::fprintf(stderr, "specula: out of memory\n");
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "specula: internal error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitBadInput;
}
