#pragma once
// What the three LAMMPS methods share before a run: numbers as deck text, the lines every deck
// starts with, the inputs written to a fresh work directory, and the refusal of a target error
// (LAMMPS runs its stated length). Private to the library.
#include <ktc/md/lammps/lammps.hpp>

#include "md/lammps/work_dir.hpp"

#include <string>

namespace ktc::detail::lammps {

/// x with 17 significant digits ("%.17g"): read back as the same double.
std::string num(double x);

/// The lines every deck starts with: units, box from the data file, the table, the list, velocities.
std::string deck_head(const Potential& p, const MdState& s, const LammpsOptions& lo);

/// A fresh start in `dir`: ktc's old files removed, then the table, the data file and the deck.
void write_inputs(const WorkDir& dir, const Potential& p, const MdState& s, const LammpsOptions& lo, bool triclinic,
                  const std::string& deck);

/// The LAMMPS engine runs its stated length: a target error is the native engine's.
void refuse_target(const char* fn, const TargetRequest& t);

}  // namespace ktc::detail::lammps
