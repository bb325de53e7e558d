// A one-node SLURM cluster on loopback for tests (tests/integration/slurm_cluster_test.cc): the
// munge key, slurm.conf, state, spool and logs in a temp directory; munged, slurmctld and slurmd
// started as children of the test process and stopped by PID (stop(), also from the destructor);
// a guardian process that kills whatever the cluster left if the test process dies first. Needs
// root and Debian's slurm-wlm and munge (scripts/bootstrap.sh test installs them).
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "engine/sweep/run_program.h"
#include "tests/test_support.h"

extern char** environ;

namespace vtr::test {

// The absolute path of program `name` on PATH or in the sbin directories ("" if none).
inline std::string find_program(const std::string& name) {
  const std::string on_path = find_on_path(name);
  if (!on_path.empty()) return on_path;
  for (const char* dir : {"/usr/sbin", "/usr/local/sbin", "/sbin"})
    if (::access((std::string(dir) + "/" + name).c_str(), X_OK) == 0)
      return std::string(dir) + "/" + name;
  return "";
}

// The host name up to the first '.', as slurmd names its node.
inline std::string short_hostname() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  const std::string host = name;
  return host.substr(0, host.find('.'));
}

// `n` distinct TCP ports free on 127.0.0.1 now (bound to port 0 together, then released).
inline std::vector<int> free_loopback_ports(int n) {
  std::vector<int> sockets, ports;
  for (int i = 0; i < n; ++i) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      if (fd >= 0) ::close(fd);
      break;
    }
    sockets.push_back(fd);
    ports.push_back(ntohs(address.sin_port));
  }
  for (const int fd : sockets) ::close(fd);
  return ports;
}

// The last `lines` lines of a file, for failure messages.
inline std::string tail(const std::string& path, int lines = 30) {
  const std::string text = read_file(path);
  std::size_t start = text.size();
  for (int n = 0; start > 0; --start)
    if (text[start - 1] == '\n' && ++n > lines) break;
  return "--- " + path + " (end):\n" + text.substr(start) + "\n";
}

// The lines of `text`, empty ones dropped.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

// Polls `done` every `period` until it is true or `timeout` has passed; returns its last answer.
inline bool poll_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                       std::chrono::milliseconds period = std::chrono::milliseconds(200)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(period);
  }
}

// True once child `pid` has exited (reaped here) or is no child; false while it runs.
inline bool reaped(pid_t pid) {
  if (pid <= 0) return true;  // never waitpid(-1): that would reap any child
  int status = 0;
  const pid_t r = ::waitpid(pid, &status, WNOHANG);
  return r == pid || (r < 0 && errno == ECHILD);
}

// The processes besides this one whose environment holds the entry `mark` (a cluster's
// SLURM_CONF=...), with their command lines; a zombie has no environment left.
inline std::map<pid_t, std::string> marked_processes(const std::string& mark) {
  std::map<pid_t, std::string> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = std::stoi(name);
    if (pid == ::getpid()) continue;
    const std::string environment = read_file(entry.path().string() + "/environ");
    for (std::size_t at = 0; at < environment.size();) {
      const std::size_t end = std::min(environment.find('\0', at), environment.size());
      if (environment.compare(at, end - at, mark) == 0) {
        std::string command = read_file(entry.path().string() + "/cmdline");
        std::replace(command.begin(), command.end(), '\0', ' ');
        found[pid] = command;
        break;
      }
      at = end + 1;
    }
  }
  return found;
}

// A child of this process that outlives it only to clean up: when this process dies before
// release() (ctest's timeout kills it, say), the guardian SIGKILLs every process carrying `mark`.
// The daemons die with this process anyway (PR_SET_PDEATHSIG), but SLURM's job steps are not
// their children and would run on.
class SlurmGuardian {
 public:
  void start(const std::string& mark) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;
    const pid_t pid = ::fork();
    if (pid == 0) {
      for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(sig, SIG_IGN);
      ::close(fds[1]);
      char byte = 0;
      ssize_t n;
      while ((n = ::read(fds[0], &byte, 1)) < 0 && errno == EINTR) {
      }
      if (n != 1)  // end of file without the release byte: the test process is gone
        for (int round = 0; round < 40; ++round) {
          for (const auto& entry : marked_processes(mark)) ::kill(entry.first, SIGKILL);
          std::this_thread::sleep_for(std::chrono::milliseconds(250));
        }
      ::_exit(0);
    }
    ::close(fds[0]);
    if (pid < 0) {
      ::close(fds[1]);
      return;
    }
    pid_ = pid;
    write_end_ = fds[1];
  }

  // Tells the guardian that the cleanup is done and waits for it to exit.
  void release() {
    if (pid_ <= 0) return;
    const char byte = 1;
    if (::write(write_end_, &byte, 1) != 1) ::kill(pid_, SIGKILL);
    ::close(write_end_);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  int write_end_ = -1;
};

// A one-node SLURM cluster on loopback owned by this process: munged, slurmctld and slurmd with
// their configuration, state, spool and logs under `dir`.
class LocalSlurmCluster {
 public:
  // Programs it needs that are missing ("" when all are there).
  static std::string missing_programs() {
    std::string missing;
    for (const char* name :
         {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "sinfo", "scontrol"})
      if (find_program(name).empty()) missing += std::string(missing.empty() ? "" : ", ") + name;
    return missing;
  }

  explicit LocalSlurmCluster(std::string dir) : dir_(std::move(dir)), conf_(dir_ + "/slurm.conf") {}
  ~LocalSlurmCluster() {
    if (!stopped_) stop();
  }
  LocalSlurmCluster(const LocalSlurmCluster&) = delete;
  LocalSlurmCluster& operator=(const LocalSlurmCluster&) = delete;

  // Writes the munge key and slurm.conf, starts the three daemons and waits until the node is
  // idle. Returns "" or why the cluster did not come up (with the daemons' log tails).
  std::string start() {
    host_ = short_hostname();
    const std::vector<int> ports = free_loopback_ports(2);
    if (ports.size() != 2) return "no free TCP ports on 127.0.0.1";
    for (const char* sub : {"munge", "state", "spool", "log"})
      std::filesystem::create_directories(dir_ + "/" + sub);
    // munged refuses a socket directory that not everyone may search.
    for (const std::string& d : {dir_, dir_ + "/munge"}) ::chmod(d.c_str(), 0755);
    const std::string key = dir_ + "/munge/munge.key";
    {
      std::ifstream random("/dev/urandom", std::ios::binary);
      std::string bytes(1024, '\0');
      random.read(&bytes[0], static_cast<std::streamsize>(bytes.size()));
      if (!random) return "cannot read /dev/urandom for the munge key";
      std::ofstream(key, std::ios::binary) << bytes;
      ::chmod(key.c_str(), 0600);
    }
    const std::string socket = dir_ + "/munge/munge.socket";
    std::ofstream(conf_)
        << "ClusterName=vtrtest\n"
        << "SlurmctldHost=" << host_ << "(127.0.0.1)\n"
        << "SlurmctldPort=" << ports[0] << "\nSlurmdPort=" << ports[1] << "\n"
        << "SlurmUser=root\nSlurmdUser=root\n"
        << "AuthType=auth/munge\nCredType=cred/munge\n"
        << "AuthInfo=socket=" << socket
        << "\n"
        // Listen on 127.0.0.1 only, not on every address of the machine.
        << "CommunicationParameters=NoInAddrAny,NoCtldInAddrAny\n"
        << "StateSaveLocation=" << dir_ << "/state\n"
        << "SlurmdSpoolDir=" << dir_ << "/spool\n"
        << "SlurmctldPidFile=" << dir_ << "/slurmctld.pid\n"
        << "SlurmdPidFile=" << dir_ << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << dir_ << "/log/slurmctld.log\n"
        << "SlurmdLogFile=" << dir_ << "/log/slurmd.log\n"
        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
        << "JobAcctGatherType=jobacct_gather/none\n"
        << "AccountingStorageType=accounting_storage/none\n"
        << "JobCompType=jobcomp/none\nSchedulerType=sched/builtin\n"
        // Start a task as soon as a CPU is free, not up to 3 s later (the default delay).
        << "SchedulerParameters=batch_sched_delay=0\n"
        << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
        << "MailProg=/bin/true\nMpiDefault=none\nSwitchType=switch/none\nReturnToService=2\n"
        << "SlurmctldTimeout=30\nSlurmdTimeout=30\nInactiveLimit=0\n"
        << "KillWait=5\nMinJobAge=300\n"
        // Two CPUs (one where the machine has one: more than it has would drain the node; no
        // RealMemory either): two shards run at a time on any machine, so that two are still
        // pending when the first has ended (the scancel of the test lands midway).
        << "NodeName=" << host_
        << " NodeAddr=127.0.0.1 CPUs=" << std::clamp(std::thread::hardware_concurrency(), 1u, 2u)
        << " State=UNKNOWN\n"
        << "PartitionName=debug Nodes=" << host_ << " Default=YES MaxTime=INFINITE State=UP\n";

    guardian_.start("SLURM_CONF=" + conf_);
    // The job steps (slurmstepd) leave slurmd: this process, not init, becomes their parent and
    // reaps them in stop().
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    munged_ =
        spawn({find_program("munged"), "-F", "--key-file=" + key, "--socket=" + socket,
               "--pid-file=" + dir_ + "/munge/munged.pid", "--log-file=" + dir_ + "/log/munged.log",
               "--seed-file=" + dir_ + "/munge/munged.seed"},
              dir_ + "/log/munged.out");
    if (munged_ < 0) return "cannot start munged";
    bool munged_died = false;
    const bool socket_ready = poll_until(
        [&] {
          munged_died = munged_died || reaped(munged_);
          return munged_died || std::filesystem::exists(socket);
        },
        std::chrono::seconds(10), std::chrono::milliseconds(50));
    if (munged_died || !socket_ready) {
      const std::string why = munged_died ? "munged exited" : "munged made no socket in 10 s";
      if (munged_died) munged_ = -1;
      return why + "\n" + tail(dir_ + "/log/munged.out") + tail(dir_ + "/log/munged.log");
    }
    slurmctld_ =
        spawn({find_program("slurmctld"), "-D", "-i", "-f", conf_}, dir_ + "/log/slurmctld.out");
    slurmd_ =
        spawn({find_program("slurmd"), "-D", "-f", conf_, "-N", host_}, dir_ + "/log/slurmd.out");
    if (slurmctld_ < 0 || slurmd_ < 0) return "cannot start slurmctld or slurmd";
    std::string state, died;
    const bool idle = poll_until(
        [&] {
          const std::pair<const char*, pid_t*> daemons[] = {
              {"munged", &munged_}, {"slurmctld", &slurmctld_}, {"slurmd", &slurmd_}};
          for (const auto& [name, pid] : daemons) {
            if (!reaped(*pid)) continue;
            died = name;
            *pid = -1;
            return true;
          }
          run_shell(client("sinfo -h -o %t 2>&1"), &state);
          return state == "idle\n";
        },
        std::chrono::seconds(30));
    if (!died.empty() || !idle)
      return (died.empty() ? "the node is not idle after 30 s (sinfo: " + state + ")"
                           : died + " exited") +
             "\n" + logs();
    return "";
  }

  // `command` as a shell command line for this cluster: SLURM_CONF set, the SLURM and sbatch
  // input variables of an enclosing job removed, stopped after 60 s.
  std::string client(const std::string& command) const {
    std::string line = "env";
    for (char** var = environ; *var != nullptr; ++var) {
      const std::string entry = *var;
      const std::string name = entry.substr(0, entry.find('='));
      for (const char* prefix :
           {"SLURM_", "SBATCH_", "SQUEUE_", "SINFO_", "SCANCEL_", "SALLOC_", "SRUN_", "SCONTROL_"})
        if (name.rfind(prefix, 0) == 0 &&
            name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos)
          line += " -u " + name;
    }
    return "timeout -k 5 60 " + line + " SLURM_CONF=" + conf_ + " " + command;
  }

  // True once none of `jobs` is pending, running or completing; polls squeue for `timeout`.
  bool wait_left_queue(const std::vector<std::string>& jobs, std::chrono::seconds timeout) const {
    std::string list;
    for (const std::string& job : jobs) list += (list.empty() ? "" : ",") + job;
    return poll_until(
        [&] {
          std::string out;
          return run_shell(client("squeue -h -o %i -j " + list + " 2>&1"), &out) == 0 &&
                 out.empty();
        },
        timeout);
  }

  // The queue, the daemons' log tails and every job log under `sweep_dirs`, for failure messages.
  std::string logs(const std::vector<std::string>& sweep_dirs = {}) const {
    std::string text;
    if (slurmctld_ > 0) {
      std::string queue;
      run_shell(client("squeue 2>&1"), &queue);
      text = "--- squeue:\n" + queue;
    }
    for (const char* log :
         {"munged.log", "slurmctld.out", "slurmctld.log", "slurmd.out", "slurmd.log"})
      text += tail(dir_ + "/log/" + log, 15);
    for (const std::string& sweep : sweep_dirs) {
      std::error_code ec;
      for (const auto& entry : std::filesystem::directory_iterator(sweep + "/slurm/logs", ec))
        text += tail(entry.path().string(), 15);
    }
    return text + "(cluster directory " + dir_ + ")\n";
  }

  // Cancels every job, waits for the queue to empty, stops the daemons by PID (SIGTERM, SIGKILL
  // after 10 s) and SIGKILLs any process still carrying this cluster's SLURM_CONF. Returns what
  // went wrong: jobs that would not leave, daemons that had to be killed, processes left running.
  std::vector<std::string> stop() {
    stopped_ = true;
    std::vector<std::string> problems;
    if (slurmctld_ > 0 && !reaped(slurmctld_)) {
      std::string out;
      run_shell(client("scancel --user=root 2>&1"), &out);
      const bool empty = poll_until(
          [&] {
            std::string queue;
            return run_shell(client("squeue -h 2>&1"), &queue) != 0 || queue.empty();
          },
          std::chrono::seconds(30));
      if (!empty) problems.push_back("jobs still queued 30 s after scancel\n" + logs());
    }
    // slurmd first (it ends its job steps), munged last (the others authenticate through it).
    for (pid_t* daemon : {&slurmd_, &slurmctld_, &munged_}) {
      if (*daemon <= 0) continue;
      const pid_t pid = *daemon;
      *daemon = -1;
      if (reaped(pid)) continue;
      ::kill(pid, SIGTERM);
      if (poll_until([&] { return reaped(pid); }, std::chrono::seconds(10),
                     std::chrono::milliseconds(50)))
        continue;
      ::kill(pid, SIGKILL);
      poll_until([&] { return reaped(pid); }, std::chrono::seconds(5),
                 std::chrono::milliseconds(50));
      problems.push_back("daemon " + std::to_string(pid) + " ignored SIGTERM for 10 s: killed");
    }
    // Jobs and job steps inherit SLURM_CONF: a process that still has it a few seconds after the
    // daemons have stopped (time for exiting steps to be reaped) was left behind.
    std::map<pid_t, std::string> left;
    poll_until([&] { return (left = marked_processes("SLURM_CONF=" + conf_)).empty(); },
               std::chrono::seconds(3), std::chrono::milliseconds(50));
    std::string list;
    for (const auto& [pid, command] : left) {
      ::kill(pid, SIGKILL);
      list += " " + std::to_string(pid) + " (" + command + ")";
    }
    if (!list.empty()) problems.push_back("left running, now killed:" + list);
    // Reap the job steps that ended (and those just killed): no zombie stays behind.
    if (!left.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    guardian_.release();
    return problems;
  }

 private:
  // Starts `argv` with SLURM_CONF set, stdout and stderr to `log`; it dies with this process.
  pid_t spawn(const std::vector<std::string>& argv, const std::string& log) const {
    std::vector<std::string> env_strings{"SLURM_CONF=" + conf_};
    for (char** var = environ; *var != nullptr; ++var)
      if (std::strncmp(*var, "SLURM_", 6) != 0) env_strings.emplace_back(*var);
    std::vector<char*> args, env;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    for (const std::string& var : env_strings) env.push_back(const_cast<char*>(var.c_str()));
    env.push_back(nullptr);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      // A daemon must not outlive a test process that is killed before its TearDown.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      ::dup2(null, 0);
      ::dup2(out, 1);
      ::dup2(out, 2);
      ::execve(args[0], args.data(), env.data());
      ::_exit(127);
    }
    ::close(out);
    ::close(null);
    return pid;
  }

  std::string dir_, conf_, host_;
  pid_t munged_ = -1, slurmctld_ = -1, slurmd_ = -1;
  SlurmGuardian guardian_;
  bool stopped_ = false;
};

}  // namespace vtr::test
