#include "engine/sweep/run_program.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace vtr {
namespace {

// Closes both ends of a pipe on every path out.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() {
    if (::pipe2(fd, O_CLOEXEC) != 0)
      throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  ~Pipe() {
    for (int& f : fd)
      if (f >= 0) ::close(f);
  }
  void close_end(int end) {
    if (fd[end] >= 0) ::close(fd[end]);
    fd[end] = -1;
  }
};

// Reads what is there from `fd` into `text` (kept up to the limit); false at end of file.
bool drain(int fd, std::string& text) {
  char buffer[16384];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0) return errno == EINTR || errno == EAGAIN;
  if (n == 0) return false;
  const std::size_t room = kMaxProgramOutputBytes - std::min(kMaxProgramOutputBytes, text.size());
  text.append(buffer, std::min(room, static_cast<std::size_t>(n)));
  return true;
}

}  // namespace

std::string find_on_path(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  const std::string dirs = path != nullptr ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

ProgramOutput run_program(const std::vector<std::string>& argv, double timeout_s,
                          const std::vector<std::string>& unset, const std::atomic<bool>* stop) {
  if (argv.empty()) throw std::runtime_error("run_program: no program given");
  Pipe out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out.fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err.fd[1], STDERR_FILENO);
  std::vector<std::string> args = argv;
  std::vector<char*> c_args;
  for (std::string& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  std::vector<char*> environment;
  for (char** var = environ; *var != nullptr; ++var) {
    const std::string name(*var, std::strcspn(*var, "="));
    if (std::find(unset.begin(), unset.end(), name) == unset.end()) environment.push_back(*var);
  }
  environment.push_back(nullptr);
  pid_t pid = -1;
  const int started =
      ::posix_spawn(&pid, c_args[0], &actions, nullptr, c_args.data(), environment.data());
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0)
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(started));
  out.close_end(1);
  err.close_end(1);

  ProgramOutput result;
  auto deadline = std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                      std::chrono::duration<double>(timeout_s));
  // A stop request: SIGTERM now, and the deadline (then SIGKILL) in 2 s at the latest.
  const auto stop_if_asked = [&] {
    if (stop == nullptr || result.stopped || !stop->load()) return;
    result.stopped = true;
    ::kill(pid, SIGTERM);
    deadline = std::min(deadline, std::chrono::steady_clock::now() + std::chrono::seconds(2));
  };
  bool out_open = true, err_open = true;
  int status = 0;
  bool reaped = false;
  while (out_open || err_open) {
    stop_if_asked();
    // Once stopped, the program's own end is enough: a child it left may hold the streams open.
    if (result.stopped && ::waitpid(pid, &status, WNOHANG) == pid) {
      reaped = true;
      break;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      result.timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    pollfd fds[2] = {{out.fd[0], POLLIN, 0}, {err.fd[0], POLLIN, 0}};
    const int ready = ::poll(fds, 2, static_cast<int>(std::min<long long>(left.count(), 50)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    if (out_open && (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0)
      out_open = drain(out.fd[0], result.out);
    if (err_open && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0)
      err_open = drain(err.fd[0], result.err);
    if (!out_open) out.close_end(0);  // poll() skips a closed (-1) descriptor
    if (!err_open) err.close_end(0);
  }
  // The streams are closed (or the program was killed): reap it. A program that closed its
  // streams but goes on running is killed at the deadline too.
  while (!reaped) {
    stop_if_asked();
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return result;
    if (std::chrono::steady_clock::now() >= deadline && !result.timed_out) {
      result.timed_out = true;
      ::kill(pid, SIGKILL);
    }
    ::usleep(2000);
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.exit_code = 128 + WTERMSIG(status);
  return result;
}

}  // namespace vtr
