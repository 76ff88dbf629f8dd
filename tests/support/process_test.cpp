// The tests' process runner: a command's output and exit code come back once it has exited,
// even where something it started outlives it holding its output pipes, as a virtual display
// server that its wrapper script failed to stop did, and that leftover is ended with it.
#include <chrono>
#include <csignal>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/process.h"

namespace specula::test {
namespace {

// Whether process `pid` still runs: it exists and is no zombie (which init may be slow to reap).
bool runs(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const std::size_t afterName = line.rfind(')');
  return afterName != std::string::npos && line.size() > afterName + 2 && line[afterName + 2] != 'Z';
}

TEST(ProcessRunner, ReturnsOutputAndExitCode) {
  const auto r = runProcess("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
}

TEST(ProcessRunner, ASignalledCommandHasNoExitCode) {
  const auto r = runProcess("/bin/sh", {"-c", "kill -9 $$"});
  EXPECT_EQ(r.exitCode, -1);
}

TEST(ProcessRunner, ReturnsWhenALeftoverHoldsThePipesAndEndsIt) {
  // The shell starts a sleep, which inherits its stdout and stderr, prints the sleep's pid and
  // exits.
  // Before the runner ended leftovers, this call returned only when the sleep did.
  const auto r = runProcess("/bin/sh", {"-c", "sleep 300 & echo $!; echo done >&2; exit 5"});
  EXPECT_EQ(r.exitCode, 5);
  EXPECT_EQ(r.err, "done\n");
  ASSERT_FALSE(r.out.empty());
  const int sleeper = std::stoi(r.out);
  // A signal is delivered at once, but the killed process takes a moment to become a zombie.
  for (int i = 0; i < 100 && runs(sleeper); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(runs(sleeper)) << "the leftover sleep " << sleeper << " still runs";
  kill(sleeper, SIGKILL);
}

}  // namespace
}  // namespace specula::test
