// Running lmp: see md/lammps/run_lammps.hpp. LAMMPS is run as an untrusted program
// (docs/md_transport.md, "LAMMPS as an untrusted program").
#include "md/lammps/run_lammps.hpp"

#include <ktc/core/error.hpp>

#include "md/lammps/output_reader.hpp"
#include "md/lammps/subprocess.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace ktc::detail::lammps {

namespace {

/// The last three non-empty lines of log.lammps and of lmp.out (from their last 4 KiB), on one
/// line: "; the end of log.lammps: a | b | c".
std::string log_tail(const WorkDir& dir) {
  std::string tail;
  for (const char* name : {file::log, file::screen}) {
    std::ifstream in(dir / name, std::ios::binary | std::ios::ate);
    if (!in) continue;
    const std::streamoff size = in.tellg(), from = size > 4096 ? size - 4096 : 0;
    in.seekg(from);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
    if (lines.empty()) continue;
    tail += std::string("; the end of ") + name + ":";
    for (std::size_t k = lines.size() > 3 ? lines.size() - 3 : 0; k < lines.size(); ++k)
      tail += (tail.back() == ':' ? " " : " | ") + printable(lines[k]);
  }
  return tail.empty() ? "; log.lammps and lmp.out are empty or missing" : tail;
}

/// `lmp -in in.ktc -log log.lammps -screen none`, under `mpirun ... -np R` for R > 1 ranks, as
/// an argument vector (no shell); a relative path to lmp made absolute (lmp starts in the work dir).
std::vector<std::string> lmp_argv(const LammpsOptions& lo) {
  std::string exe = lo.executable;
  if (exe.find('/') != std::string::npos) exe = fs::absolute(exe).string();
  std::vector<std::string> argv;
  if (lo.ranks > 1) argv = {"mpirun", "--allow-run-as-root", "-np", std::to_string(lo.ranks)};
  argv.insert(argv.end(), {exe, "-in", file::deck, "-log", file::log, "-screen", "none"});
  return argv;
}

}  // namespace

void run_lammps(const WorkDir& dir, const LammpsOptions& lo, std::initializer_list<const char*> outputs,
                const std::atomic<bool>* cancel) {
  detail::ProgramRun run;
  run.argv = lmp_argv(lo);
  run.workdir = dir.path().string();
  run.output = file::screen;
  run.timeout = lo.timeout, run.grace = lo.kill_grace, run.cancel = {lo.cancel, cancel};
  const detail::ProgramEnd end = detail::run_program(run);
  const std::string who = "lammps: `" + lo.executable + "`" + (lo.ranks > 1 ? " (under mpirun)" : "");
  if (!end.ok()) throw Error(who + " " + detail::describe(end, run) + log_tail(dir));
  for (const char* name : outputs)
    if (!fs::is_regular_file(dir / name))
      throw Error("lammps: " + (dir / name).string() + ": not written (`" + lo.executable + "` exited with status 0)" + log_tail(dir));
}

}  // namespace ktc::detail::lammps
