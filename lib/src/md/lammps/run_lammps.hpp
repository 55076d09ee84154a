#pragma once
// Running lmp on a deck in a work directory (md/lammps/subprocess.hpp does the process side) and
// telling how it ended, with the end of its logs. Private to the library.
#include <ktc/md/lammps/lammps.hpp>

#include "md/lammps/work_dir.hpp"

#include <atomic>
#include <initializer_list>

namespace ktc::detail::lammps {

/// Runs LAMMPS on the deck in `dir` (md/subprocess.hpp: no shell, its own process group, lo.timeout,
/// stopped on an interrupt or when lo.cancel or `cancel` is set) and checks that it exited with status 0 and
/// wrote every file of `outputs`; throws Error saying how it ended, with the end of its logs.
void run_lammps(const WorkDir& dir, const LammpsOptions& lo, std::initializer_list<const char*> outputs,
                const std::atomic<bool>* cancel = nullptr);

}  // namespace ktc::detail::lammps
