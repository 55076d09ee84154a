// Another program run as untrusted: see md/subprocess.hpp.
#include "md/lammps/subprocess.hpp"

#include <ktc/core/error.hpp>
#include <ktc/core/interrupt.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace ktc::detail {

namespace {

using Clock = std::chrono::steady_clock;

std::string errno_text(int code) { return std::error_code(code, std::generic_category()).message(); }

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// posix_spawn's file actions and attributes, destroyed on every path.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

/// The child's start: cwd = workdir, stdin /dev/null, stdout and stderr the output file, no other
/// inherited descriptor, its own session and process group (sid = pgid = its pid), default
/// dispositions for the signals a parent may catch or ignore, nothing blocked. Returns 0 or the
/// errno of the failure.
int spawn(const ProgramRun& run, const std::vector<std::string>& argv, pid_t& pid) {
  SpawnSetup s;
  int rc = posix_spawn_file_actions_addchdir_np(&s.actions, run.workdir.c_str());
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&s.actions, 0, "/dev/null", O_RDONLY, 0);
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&s.actions, 1, run.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (rc == 0) rc = posix_spawn_file_actions_adddup2(&s.actions, 1, 2);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
  if (rc == 0) rc = posix_spawn_file_actions_addclosefrom_np(&s.actions, 3);
#endif
  if (rc != 0) return rc;
  sigset_t defaults, none;
  sigemptyset(&defaults);
  sigemptyset(&none);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGCHLD}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigdefault(&s.attr, &defaults);
  posix_spawnattr_setsigmask(&s.attr, &none);
#ifdef POSIX_SPAWN_SETSID
  const short group = POSIX_SPAWN_SETSID;
#else
  const short group = POSIX_SPAWN_SETPGROUP;
  posix_spawnattr_setpgroup(&s.attr, 0);
#endif
  posix_spawnattr_setflags(&s.attr, static_cast<short>(group | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK));
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  return posix_spawnp(&pid, args[0], &s.actions, &s.attr, args.data(), environ);
}

/// The live processes of session `sid` other than its leader, from /proc (Linux; none elsewhere).
/// A process that left the child's process group (mpirun puts every rank in a group of its own)
/// stays in its session, and keeps it when it outlives its parent.
std::vector<pid_t> session_members(pid_t sid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(it->path() / "stat");
    std::string stat;
    std::getline(in, stat);
    const std::size_t close = stat.rfind(')');  // "pid (comm) state ppid pgrp session ..."
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 1));
    std::string state;
    long ppid = 0, pgrp = 0, session = 0;
    if (!(fields >> state >> ppid >> pgrp >> session)) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (session == sid && pid != sid && state != "Z") out.push_back(pid);  // a zombie has ended
  }
  return out;
}

/// The started child, leader of its own session and process group. Until reaped, the child is at
/// least a zombie, so its pid — the session's and the group's id — cannot be reused and
/// signalling them is safe. The destructor kills and reaps whatever is left (an exception on the
/// way out).
class Child {
 public:
  explicit Child(pid_t pid) : pid_(pid) {}
  ~Child() {
    if (pid_ <= 0) return;
    try {
      signal_all(SIGKILL);
    } catch (...) {  // the /proc scan failed (memory): the group at least
      ::kill(-pid_, SIGKILL);
    }
    int status;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// True once the child has ended (not reaped: WNOWAIT).
  bool ended() const {
    siginfo_t info{};
    while (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) < 0)
      if (errno != EINTR) throw Error("run_program: cannot wait for process " + std::to_string(pid_) + ": " + errno_text(errno));
    return info.si_pid == pid_;
  }

  /// `sig` to the child's process group and to every other process of its session.
  void signal_all(int sig) const {
    ::kill(-pid_, sig);
    for (pid_t p : session_members(pid_)) ::kill(p, sig);
  }

  /// SIGTERM to all; once the leader and the rest have ended, or after `grace` seconds, SIGKILL
  /// to all, which takes children that ignore SIGTERM too.
  void stop(double grace) const {
    signal_all(SIGTERM);
    const Clock::time_point start = Clock::now();
    while (!(ended() && session_members(pid_).empty()) && seconds_since(start) < grace)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    signal_all(SIGKILL);
  }

  /// Kills what is left of the session (a child that outlived an lmp that ended by itself
  /// included) and collects the child's wait status.
  int reap() {
    signal_all(SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0)
      if (errno != EINTR) throw Error("run_program: cannot reap process " + std::to_string(pid_) + ": " + errno_text(errno));
    pid_ = 0;
    return status;
  }

 private:
  pid_t pid_;
};

/// True when any of the caller's cancel flags is set.
bool cancelled(const ProgramRun& run) {
  return std::any_of(run.cancel.begin(), run.cancel.end(), [](const std::atomic<bool>* f) { return f && f->load(); });
}

/// argv with a relative path in argv[0] made absolute (the child starts in workdir).
std::vector<std::string> resolved(const std::vector<std::string>& argv) {
  std::vector<std::string> out = argv;
  if (out[0].find('/') != std::string::npos) out[0] = std::filesystem::absolute(out[0]).string();
  return out;
}

}  // namespace

ProgramEnd run_program(const ProgramRun& run) {
  if (run.argv.empty() || run.argv[0].empty()) throw Error("run_program: no program given");
  throw_if_interrupted();
  if (cancelled(run)) return {ProgramEnd::Kind::cancelled, 0};  // not started
  const Clock::time_point start = Clock::now();
  pid_t pid = 0;
  if (const int rc = spawn(run, resolved(run.argv), pid); rc != 0) return {ProgramEnd::Kind::not_started, rc};
  Child child(pid);
  ProgramEnd::Kind kind = ProgramEnd::Kind::exited;
  // Poll: 1 ms doubling to 50 ms, so that a quick program costs little and a request is seen soon.
  for (auto tick = std::chrono::milliseconds(1); !child.ended(); tick = std::min(2 * tick, std::chrono::milliseconds(50))) {
    if (interrupt_requested()) {
      child.stop(run.grace);
      child.reap();
      throw_if_interrupted();
      return {ProgramEnd::Kind::cancelled, 0};  // the request was withdrawn meanwhile
    }
    if (cancelled(run)) {
      kind = ProgramEnd::Kind::cancelled;
      break;
    }
    if (run.timeout > 0 && seconds_since(start) >= run.timeout) {
      kind = ProgramEnd::Kind::timed_out;
      break;
    }
    std::this_thread::sleep_for(tick);
  }
  if (kind != ProgramEnd::Kind::exited) {
    child.stop(run.grace);
    child.reap();
    return {kind, 0};
  }
  const int status = child.reap();
  if (WIFSIGNALED(status)) return {ProgramEnd::Kind::signalled, WTERMSIG(status)};
  return {ProgramEnd::Kind::exited, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

std::string describe(const ProgramEnd& end, const ProgramRun& run) {
  switch (end.kind) {
    case ProgramEnd::Kind::exited:
      return end.code == 0 ? "exited with status 0" : "failed (exit status " + std::to_string(end.code) + ")";
    case ProgramEnd::Kind::signalled: return "was killed by signal " + std::to_string(end.code);
    case ProgramEnd::Kind::timed_out: return "did not finish within " + format_value(run.timeout) + " s (stopped)";
    case ProgramEnd::Kind::cancelled: return "was stopped (another run failed)";
    case ProgramEnd::Kind::not_started: return "could not be started (" + errno_text(end.code) + ")";
  }
  return "ended";
}

bool program_available(const std::string& name) {
  const auto executable = [](const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
  };
  if (name.empty()) return false;
  if (name.find('/') != std::string::npos) return executable(name);
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t b = 0;;) {
    const std::size_t e = dirs.find(':', b);
    const std::string dir = dirs.substr(b, e == std::string::npos ? std::string::npos : e - b);
    if (executable((dir.empty() ? std::string(".") : dir) + "/" + name)) return true;
    if (e == std::string::npos) return false;
    b = e + 1;
  }
}

}  // namespace ktc::detail
