#pragma once
/// \file md/state.hpp
/// What every MD method (the EOS, Green–Kubo, SLLOD shear, heat flow; docs/design.md, "Dense
/// fluid") is told about the fluid and the run, what it says about the run (RunInfo), and the
/// checks before a run. The box is periodic, square (cubic), L = (N/ρ)^{1/D}, or elongated along x.
/// The range of the potential sets the unit of length (Lucy's h), ε its energy, m the mass; times
/// are in units of h (m/ε)^{1/2}.
#include <ktc/core/error.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace ktc {

class Potential;

/// Thermostats on the peculiar velocities:
///   - gaussian: Gauss's isokinetic constraint, integrated exactly for the force held over each
///     half kick (Zhang 1997; Minary, Martyna & Tuckerman 2003) — the kinetic energy is constant to
///     rounding;
///   - rescale: plain kicks, then the kinetic energy reset to (D/2) N kT after every step (the paper's);
///   - none: Newton (SLLOD) without a thermostat.
enum class Thermostat { gaussian, rescale, none };
const char* to_string(Thermostat t) noexcept;
/// The thermostat spelled `name` by to_string; InvalidArgument listing the names otherwise.
Thermostat thermostat_from_string(const std::string& name);

/// Integrators: velocity Verlet (one force evaluation per step; every method's) and classical
/// fourth-order Runge–Kutta (four, each at its stage's positions; the EOS's, as the paper's).
enum class Integrator { rk4, verlet };
const char* to_string(Integrator i) noexcept;
/// The integrator spelled `name` by to_string ("rk4", "verlet"); InvalidArgument otherwise.
Integrator integrator_from_string(const std::string& name);

struct MdState {
  long particles = 1024;
  double density = 4;      ///< N / L^D
  double temperature = 1;  ///< kT of the thermostat (the starting kinetic energy without one)
  double dt = 0.01;
  /// Production steps. The EOS, SLLOD and heat flow, which block their production into
  /// blocks·2^k fine blocks, round it up to whole blocks — by at most a sixteenth, or to a multiple
  /// of the blocks — and run.steps says how many were run; never fewer than asked.
  long steps = 20000;
  long equilibration = 2000;  ///< steps discarded first, thermostatted
  std::uint64_t seed = 1;
  double mass = 1, boltzmann = 1;
  double skin = 0.3;  ///< neighbour-list skin in units of the range
  double elongation = 1;  ///< Lx/Ly of a rectangular box (Ly = Lz); V = N/ρ either way
  /// The sane range of an unthermostatted (NVE) stretch: |E(t) − E(0)| at most this fraction of
  /// max(|E(0)|, (D/2) N kT); beyond it the run stops with Status::unstable (docs/faults.md).
  double max_energy_drift = 0.05;
  /// Signs of life: called with the number of steps just done, every 1000 steps, from the thread
  /// running them (several runs may call it at once). Empty: nothing.
  std::function<void(long)> progress;
};

/// The value of a quantity an MD run did not measure (the values of a run that did not finish, the
/// energy drift and momentum of a LAMMPS run).
inline constexpr double not_measured = std::numeric_limits<double>::quiet_NaN();

/// What every MD result says about its run (`result.run`): the work, the measured temperature, the
/// conservation diagnostics, the status. Filled by ktc::Simulation::run (ktc/md/simulation.hpp).
struct RunInfo {
  long steps = 0;  ///< steps done, equilibration included (unstable: the step the run stopped at)
  long force_evaluations = 0, pair_evaluations = 0, list_builds = 0;
  double temperature = not_measured;  ///< mean 2K/(D N k) of the (peculiar) motion over the production
  /// max |E(t) − E_ref|/|E_ref| before any rescaling, over the steps since the energy reference:
  /// the start, or the switch to Newton after the equilibration (Green–Kubo, heat flow).
  double energy_drift = not_measured;
  double momentum = not_measured;  ///< |Σ m c| / (N (m kT)^{1/2}) at the end
  Status status = Status::ok;
  std::string reason;  ///< why the status is not ok (e.g. "unstable: ... at step 1234"); empty when ok
};

/// Several runs as one (Green–Kubo's): steps and work summed, the temperature averaged, the largest
/// drift and momentum, the worst status with its reason — a run that did not finish as it is.
RunInfo combine(const std::vector<RunInfo>& runs);

/// Thrown inside an MD run that left its sane range (a position or energy not finite, the energy
/// drift beyond MdState::max_energy_drift); Simulation::run catches it and reports Status::unstable
/// with the step in RunInfo::steps, never a value with status ok.
class UnstableRun : public Error {
 public:
  /// `step` < 0: not known where it is thrown (the simulation that catches it adds it).
  UnstableRun(const std::string& reason, long step)
      : Error(step < 0 ? reason : reason + " at step " + std::to_string(step)), reason_(reason), step_(step) {}
  const std::string& reason() const noexcept { return reason_; }
  long step() const noexcept { return step_; }

 private:
  std::string reason_;
  long step_;
};

/// The box sides of the state: Lx = elongation·Ly, Ly = Lz = (N/(ρ·elongation))^{1/D}.
void box_sides(const MdState& s, int dim, double out[3]);

/// Throws InvalidArgument for N < 2, a non-positive density, temperature, dt, mass or k, negative
/// equilibration or skin, steps < 1, a non-positive elongation, a non-positive energy-drift bound,
/// step counts whose sum overflows, or more particles than `max_md_particles`.
void validate(const char* function, const MdState& s);

/// The most particles an MD run takes; beyond it InvalidArgument, before anything is allocated.
inline constexpr long max_md_particles = 100'000'000;
/// The most memory an MD run may plan to use (bytes; `md_memory_estimate`): 4 GiB.
inline constexpr double max_md_memory = 4.0 * 1024 * 1024 * 1024;
/// The most steps (equilibration + production) of one run: 10¹² (hours per thousand particles).
inline constexpr long max_md_steps = 1'000'000'000'000L;

/// The equilibration when none is given: a tenth of the production steps (the apps' --equilibration
/// and Python's equilibration=None; MdState's 2000 is this rule at its 20000 steps).
constexpr long default_equilibration(long steps) { return steps / 10; }

/// The time step against the potential's fastest time scales at the state, before a run starts
/// (a coarse check; the run's own health checks catch the rest): the thermal crossing time
/// range/(kT/m)^{1/2} and the curvature time (m/max|φ″|)^{1/2} over the radii a pair reaches
/// (φ ≤ accessible_energy · kT). Throws InvalidArgument when dt exceeds `max_step_fraction` of
/// the shorter (the integration would not resolve a collision; docs/faults.md), and when the whole
/// run, (equilibration + steps)·dt, is shorter than `min_run_fraction` of it (the particles would
/// not move: --dt 1e-300 reported the starting lattice's energy as the fluid's, status ok).
void validate_time_step(const char* function, const MdState& s, const Potential& p);
inline constexpr double max_step_fraction = 0.5;
inline constexpr double min_run_fraction = 0.01;
inline constexpr double accessible_energy = 10;  ///< in kT: the pair energies the curvature is taken over

/// Bytes an MD run of this state and potential will hold: the particle arrays (positions,
/// velocities, forces, unwrapping shifts, list reference, ids, sort keys; RK4's stage arrays) and
/// the half pair list within range + skin at the state's density.
double md_memory_estimate(const MdState& s, const Potential& p, Integrator integrator = Integrator::verlet);

/// Bytes of `particles` particles at `per_particle` bytes each and of a half pair list within
/// range·(1 + skin) at `density`, `per_pair` bytes a pair — the shape of the MD engine's memory
/// (md_memory_estimate).
double md_memory(const Potential& p, long particles, double density, double skin, double per_particle, double per_pair);
/// Throws InvalidArgument (naming `particles`) when `bytes` exceeds max_md_memory.
void require_md_memory(const char* function, double bytes, long particles);
/// Throws InvalidArgument (naming `opt.runs`, with the estimate) when `runs` runs held at once,
/// `bytes_each` each, exceed max_md_memory (Green–Kubo's: green_kubo_memory_estimate).
void require_runs_memory(const char* function, double bytes_each, long runs);

/// Throws InvalidArgument when md_memory_estimate exceeds max_md_memory.
void validate_memory(const char* function, const MdState& s, const Potential& p, Integrator integrator = Integrator::verlet);

/// Everything checked before an MD run of `p` starts: validate(), the time step
/// (validate_time_step), the box (validate_box) and the memory (validate_memory), each an
/// InvalidArgument.
void validate_run(const char* function, const MdState& s, const Potential& p, Integrator integrator = Integrator::verlet);
/// The box (box_sides) at least two ranges of p wide along every axis (PairEngine's rule, so that
/// every state point of a set is refused before the first run); nothing for a potential without a
/// finite range or with a hard core (PairEngine refuses those). Part of validate_run.
void validate_box(const char* function, const MdState& s, const Potential& p);

}  // namespace ktc
