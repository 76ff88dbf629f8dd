// Process running for end-to-end tests (see process.h). POSIX only.
#include "tests/support/process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

namespace specula::test {

namespace {

// The read ends of a child's stdout and stderr pipes, and what came through them.
struct ChildOutput {
  pollfd fds[2];
  int open = 2;

  // Waits up to `timeoutMs` (-1: no limit) for output, then appends what is there to `result`;
  // a pipe whose every writer has gone is closed.
  void read(ProcessResult& result, int timeoutMs) {
    if (open == 0 || poll(fds, 2, timeoutMs) <= 0) return;
    char buffer[4096];
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        (i == 0 ? result.out : result.err).append(buffer, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
};

// Collects the output of child `pid` until it exits, running `onStop` (when given) each time
// it stops and then continuing it. The exited child is left unreaped, so that its process
// group (its pid) cannot be taken by another process before endChild.
void awaitExit(pid_t pid, ChildOutput& output, ProcessResult& result,
               const std::function<void(int)>& onStop) {
  const int events = WEXITED | (onStop ? WSTOPPED : 0);
  for (;;) {
    // While a pipe is open, output is read as it comes, with a look at the child every 20 ms;
    // once both are closed, the child is simply waited for.
    output.read(result, 20);
    siginfo_t info{};
    const int hang = output.open > 0 ? WNOHANG : 0;
    if (waitid(P_PID, static_cast<id_t>(pid), &info, events | WNOWAIT | hang) != 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (info.si_pid == 0) continue;
    if (info.si_code != CLD_STOPPED) return;
    int status = 0;
    waitpid(pid, &status, WUNTRACED);
    onStop(pid);
    kill(pid, SIGCONT);
  }
}

// Ends child `pid`, which has exited: whatever it left running in its process group (a
// server that a wrapper script started and failed to stop, say) is killed, since it may hold
// the pipes open, and the child is reaped. Returns its exit code, -1 if it did not exit.
int endChild(pid_t pid, ChildOutput& output, ProcessResult& result) {
  kill(-pid, SIGKILL);
  int status = 0;
  const bool reaped = waitpid(pid, &status, 0) == pid;
  // What was written before the exit is still in the pipes. A process that left the group
  // could keep them open for ever: it gets 2 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (output.open > 0 && std::chrono::steady_clock::now() < deadline) output.read(result, 20);
  for (pollfd& fd : output.fds)
    if (fd.fd >= 0) close(fd.fd);
  return reaped && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs `program` as runProcess does, with `extraEnv` ("NAME=value") added to the environment;
// `onStop`, when given, runs each time the child stops, which is then continued. The child
// leads a process group of its own, so that what it leaves behind can be ended with it.
ProcessResult runChild(const std::string& program, const std::vector<std::string>& args,
                       const std::string& workingDir, const std::vector<std::string>& extraEnv,
                       const std::function<void(int)>& onStop) {
  ProcessResult result;
  int outPipe[2], errPipe[2];
  if (pipe(outPipe) != 0 || pipe(errPipe) != 0) return result;
  // Built before fork: the child only calls async-signal-safe functions.
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
  for (const std::string& e : extraEnv) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    dup2(outPipe[1], 1);
    dup2(errPipe[1], 2);
    close(outPipe[0]);
    close(errPipe[0]);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    if (!workingDir.empty() && chdir(workingDir.c_str()) != 0) _exit(127);
    execve(program.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  close(outPipe[1]);
  close(errPipe[1]);
  if (pid < 0) {
    close(outPipe[0]);
    close(errPipe[0]);
    return result;
  }
  setpgid(pid, pid);  // also here, so that no kill(-pid) can come before the child's own
  ChildOutput output{{{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}}};
  awaitExit(pid, output, result, onStop);
  result.exitCode = endChild(pid, output, result);
  return result;
}

}  // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::string& workingDir) {
  return runChild(program, args, workingDir, {}, {});
}

ProcessResult runSpeculaStopping(const std::vector<std::string>& args,
                                 const std::function<void(int pid)>& onStop,
                                 const std::string& workingDir) {
  return runChild(SPECULA_BINARY, args, workingDir, {"SPECULA_TEST_STOP_BEFORE_PUBLISH=1"},
                  onStop);
}

std::vector<std::string> temporaryFilesIn(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.' && name.find(".tmp") != std::string::npos) found.push_back(name);
  }
  return found;
}

namespace {

// The entries directly under each folder of `dirs` that exists.
std::set<std::filesystem::path> entriesIn(const std::vector<std::string>& dirs) {
  std::set<std::filesystem::path> found;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) found.insert(e.path());
  }
  return found;
}

}  // namespace

ProcessResult runSpecula(const std::vector<std::string>& args, const std::string& workingDir) {
  // Under LeakSanitizer a child's exit check can fail in LSan itself while llvmpipe's and
  // TBB's worker threads are torn down ("LeakSanitizer has encountered a fatal error",
  // scripts/sanitize.sh): the command has done its work and no leak was found. Such a run is
  // repeated, up to twice; a leak report or any other failure is returned as it is. What the
  // failed run wrote into the test's folder (or its working folder) is removed first, so that
  // the repeat meets the files the first run met: an output that run published would make the
  // repeat refuse to overwrite it.
  const std::vector<std::string> watched = {testDirPath(), workingDir};
  ProcessResult result;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::set<std::filesystem::path> before = entriesIn(watched);
    result = runProcess(SPECULA_BINARY, args, workingDir);
    if (result.exitCode == 0 ||
        result.err.find("LeakSanitizer has encountered a fatal error") == std::string::npos ||
        result.err.find("detected memory leaks") != std::string::npos)
      return result;
    for (const std::filesystem::path& entry : entriesIn(watched)) {
      std::error_code ec;
      if (!before.count(entry)) std::filesystem::remove_all(entry, ec);
    }
  }
  return result;
}

std::string testDirPath() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  return (std::filesystem::path(SPECULA_TEST_OUTPUT_DIR) / name).string();
}

std::string freshTestDir() {
  const std::filesystem::path dir = testDirPath();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace specula::test
