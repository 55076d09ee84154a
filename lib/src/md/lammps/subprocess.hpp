#pragma once
// Another program run as untrusted (docs/md_transport.md, "LAMMPS as an untrusted program"):
// started without a shell from an argument vector, in a session and process group of its own,
// with its output in a file, waited for under a time limit, and stopped together with its
// children — SIGTERM to the group and every process of the session (mpirun's ranks, each in a
// group of its own), SIGKILL after a grace period — on the time limit, on the caller's cancel
// flag or on ktc::interrupt_requested(). Private to the library (the LAMMPS engine is its one user).
#include <atomic>
#include <string>
#include <vector>

namespace ktc::detail {

/// What to run, where, and how long to wait for it.
struct ProgramRun {
  std::vector<std::string> argv;  ///< argv[0]: a name looked up on PATH, or a path (made absolute)
  std::string workdir;            ///< the child's working directory (it must exist)
  std::string output;             ///< stdout and stderr go to this file in workdir (truncated first)
  double timeout = 0;             ///< seconds of wall time; 0: no limit
  double grace = 2;               ///< seconds between SIGTERM and SIGKILL when it must be stopped
  /// Flags set by the caller (e.g. a sibling run failed): when any is set the program is not
  /// started, or is stopped (ProgramEnd::Kind::cancelled). Null entries are ignored.
  std::vector<const std::atomic<bool>*> cancel;
};

/// How a run ended.
struct ProgramEnd {
  enum class Kind {
    exited,       ///< it ended by itself; `code` is its exit status
    signalled,    ///< a signal ended it (not ours); `code` is the signal number
    timed_out,    ///< it outlived ProgramRun::timeout and was stopped
    cancelled,    ///< ProgramRun::cancel was set and it was stopped
    not_started,  ///< it could not be started; `code` is the errno (ENOENT: no such program)
  };
  Kind kind = Kind::exited;
  int code = 0;
  bool ok() const { return kind == Kind::exited && code == 0; }
};

/// Runs `run` to its end (polling every ≤ 50 ms). On an interrupt request it stops the process
/// group and session, reaps the child and throws ktc::Interrupted; nothing of the session is left
/// behind on any path (a throw included, and stragglers of a program that ended by itself).
/// Throws Error only when the child cannot be waited for.
ProgramEnd run_program(const ProgramRun& run);

/// The end in words, after the program's name: "exited with status 0", "failed (exit status 1)",
/// "was killed by signal 11", "did not finish within 1 s", "was stopped (...)", "could not be started (...)".
std::string describe(const ProgramEnd& end, const ProgramRun& run);

/// True when `name` can be executed: a path to an executable file, or a name found on PATH.
bool program_available(const std::string& name);

}  // namespace ktc::detail
