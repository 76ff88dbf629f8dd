// The sub-commands of `specula`: each registers its options on the CLI and returns a function
// to run after parsing. main.cpp only wires them together.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace specula::app {

using Command = std::function<int()>;

Command addRenderCommand(CLI::App& app);
Command addInfoCommand(CLI::App& app);
Command addReferenceCommand(CLI::App& app);
Command addCompareCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);
Command addSoakCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addStabilityCommand(CLI::App& app);

}  // namespace specula::app
