#pragma once
/// \file md/lammps.hpp
/// Scale past one machine: the same state and method run by LAMMPS (Debian's `lmp`, under
/// `mpirun -np R` for R ranks), results read back into ktc's result types (docs/md_transport.md,
/// "LAMMPS engine").
///
///   - The potential goes to LAMMPS as `pair_style table linear` (ktc::lammps_table): energies and
///     forces F = −φ′ from ktc's own φ and φ′ (so consistent), at `points` equally spaced r on
///     [r_min, r_c], ending at the cut-off, with r_min > 0 (LAMMPS stops on a pair closer than it:
///     r_min = 1e-7 r_c makes that a 1e-13 event per pair and step for a bounded potential).
///   - The start is ktc's lattice (a data file), velocities Gaussian at kT with zero momentum.
///   - Green–Kubo: equilibration under Nosé–Hoover (`fix nvt`), the kinetic energy rescaled to
///     (D/2) N kT (`velocity scale`), then `fix nve`; `compute pressure` (with the kinetic part) and
///     `compute heat/flux` (ke/atom, pe/atom, stress/atom virial), correlated by `fix
///     ave/correlate ... ave one` with Nfreq = one block, so every block is an independent
///     estimate, exactly as the native engine's blocks (ktc::running_integrals). The stress
///     channels are xy and (xx − yy)/2 in 2D; xy, xz, yz, (xx − yy)/2, (yy − zz)/2 in 3D — each has
///     the autocorrelation ⟨P_xy P_xy⟩ in an isotropic fluid.
///   - Shear: lab-frame Newton in a sheared triclinic box, `fix deform ... xy erate γ̇ remap v` with
///     `fix nvt` thermostatting the peculiar velocities (`compute temp/deform`) and the streaming
///     profile imposed at the start — not Debian's `fix nvt/sllod`, which applies the SLLOD
///     coupling twice (docs/md_transport.md, trap (a)); −⟨P_xy⟩/γ̇ from block averages (`fix ave/time`).
///   - Heat flow: Müller-Plathe's exchange by `fix thermal/conductivity` (the same layers and
///     swap period as ktc::heat_flow, in the same elongated box), equilibrated under `fix nvt`,
///     then Newton; the layer temperatures (`fix ave/chunk ... temp`) and the energy moved per
///     block go through ktc::summarise_heat_blocks, so flux, gradient and κ are reduced as the
///     native engine's. The transient and the blocks are whole numbers of exchanges.
/// The run's files stay in `workdir` when one is given (a fresh temporary directory otherwise,
/// removed afterwards).
///
/// LAMMPS is an untrusted program (docs/md_transport.md, "LAMMPS as an untrusted program"): ktc
/// first removes its own files from the work directory (never any other), runs `lmp` without a
/// shell in its own process group with a time limit, stops the whole group (SIGTERM, then SIGKILL)
/// on the limit or on ktc::request_interrupt() — then throws ktc::Interrupted — and checks every
/// row and column of what it reads back. Throws Error ("lammps: <file>: <what> (line N)", or the
/// way `lmp` ended with the end of its log) whenever LAMMPS fails, hangs, writes nothing or writes
/// anything but the complete output the deck asks for; never a partial result.
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/md/sllod.hpp>

#include <atomic>
#include <string>

namespace ktc {

/// The default time limit of one LAMMPS run: a day (seconds).
inline constexpr double default_lammps_timeout = 86400;

struct LammpsOptions {
  std::string executable = "lmp";  ///< a name on PATH or a path
  int ranks = 1;          ///< > 1: run under `mpirun --allow-run-as-root -np ranks`
  std::string workdir;    ///< empty: a temporary directory, removed afterwards
  int table_points = 4000;
  double timeout = default_lammps_timeout;  ///< wall seconds per LAMMPS process; 0: no limit
  double kill_grace = 2;  ///< seconds between SIGTERM and SIGKILL when LAMMPS must be stopped
  /// A set of runs in parallel (state points, rates) passes its loop's stop flag (parallel_for's
  /// body(i, stop)): once it is set — a sibling failed — this run starts no LAMMPS, or stops the one
  /// it runs within ~50 ms, and throws Error ("was stopped (another run failed)"), which the set
  /// drops for the first failure. Null: no such flag. Not owned.
  const std::atomic<bool>* cancel = nullptr;
};

/// Throws InvalidArgument (naming `function`) for an empty executable, ranks < 1, table_points < 2,
/// or a timeout or kill_grace that is not finite and ≥ 0. Every lammps_* function calls it first.
void validate(const char* function, const LammpsOptions& lo);

/// True when `executable` (and mpirun, for ranks > 1) can be run (found on PATH, or an executable
/// file); nothing is started.
bool lammps_available(const LammpsOptions& opt = {});

/// The `pair_style table` file for p, keyword KTC (see above).
std::string lammps_table(const Potential& p, int points, double r_min_fraction = 1e-7);

/// Green–Kubo η, κ (D is not computed by LAMMPS here: NaN) for the state of `opt` (runs one
/// LAMMPS process per run, `opt.threads` at a time).
GreenKuboResult lammps_green_kubo(const Potential& p, const GreenKuboOptions& opt, const LammpsOptions& lo = {});

/// η(γ̇), N1, N2 by the deforming box (only the Gaussian and Nosé–Hoover thermostats differ).
SllodResult lammps_shear(const Potential& p, const SllodOptions& opt, const LammpsOptions& lo = {});

/// κ by Müller-Plathe's heat flow (energy drift: NaN; the momentum is conserved by the swaps).
HeatFlowResult lammps_heat_flow(const Potential& p, const HeatFlowOptions& opt, const LammpsOptions& lo = {});

}  // namespace ktc
