#pragma once
/// \file md/eos.hpp
/// The equation of state of a fluid of particles interacting through a finite-range pair
/// potential, in D = 2 and 3, by molecular dynamics on the one MD engine (docs/design.md, "Dense
/// fluid"): the pair forces of ktc/md/engine.hpp, a periodic square (cubic) box — elongated with
/// state.elongation —, the potential part of the pressure from the virial, PV_pot = −(1/D) Σ_pairs
/// r φ'(r), the kinetic part PV_kin = (2/D) K (in 2D the kinetic parts of E/N and PV/N are equal, as
/// the paper notes).
///
/// Integrators: classical fourth-order Runge–Kutta on (x, v) (the paper's, four force evaluations
/// per step, each at its stage's positions) and velocity Verlet (one). Ensembles:
///   - isoenergetic: Newton's equations; with `rescale` the velocities are rescaled after every step
///     so that Φ + K equals the prescribed total energy (Hoover & Hess: "rescaling the velocities
///     as needed to retain 12-digit accuracy in the total energy");
///   - isokinetic: with RK4, Gauss's constraint dv/dt = F/m − ζv, ζ = Σ F·v / Σ m v², and with
///     `rescale` also the kinetic energy reset to (D/2) N kT after every step; with Verlet, the
///     rescaling thermostat (plain kicks, then the reset), or without `rescale` the exact Gaussian
///     kick of ktc/md/state.hpp.
/// Averages are block averages after the equilibration with standard errors by the blocking
/// method (as in ktc/bird/bird.hpp). Deterministic for a given seed.
#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>
#include <ktc/potential/potential.hpp>

#include <string>

namespace ktc {

enum class Ensemble { isoenergetic, isokinetic };
const char* to_string(Ensemble e) noexcept;
/// The ensemble spelled `name` by to_string; InvalidArgument otherwise.
Ensemble ensemble_from_string(const std::string& name);

/// The EOS's state unless told otherwise: N = 256, ρ = 1, kT = 1, the paper's Δt = 0.02, 5000
/// production steps after default_equilibration(5000) = 500 (the rest as MdState's).
MdState eos_state();

struct EosOptions {
  MdState state = eos_state();  ///< state.temperature: the isokinetic kT
  Integrator integrator = Integrator::rk4;
  Ensemble ensemble = Ensemble::isokinetic;
  double energy = 1;  ///< isoenergetic: (Φ + K)/N
  bool rescale = true;  ///< the per-step rescaling above (off: free dynamics, to measure the integrator)
  int blocks = 16;      ///< coarsest blocking level of the standard errors
};

/// The EOS (values NaN until a run has finished; the temperature, the energy drift — max |E(t) −
/// E(0)|/|E(0)| over the run before any rescaling — and the momentum are in `run`).
struct EosResult {
  double density = 0;
  long particles = 0;
  Ensemble ensemble = Ensemble::isokinetic;
  double E_pot = not_measured, E_pot_error = not_measured;    ///< Φ/N
  double E_kin = not_measured, E_kin_error = not_measured;    ///< K/N
  double PV_pot = not_measured, PV_pot_error = not_measured;  ///< potential part of PV/N
  double PV_kin = not_measured, PV_kin_error = not_measured;  ///< kinetic part of PV/N
  RunInfo run;
};

/// Runs the simulation. Throws InvalidArgument for a potential without a finite range or with a
/// hard core, a box narrower than two ranges, a bad state (validate_run of ktc/md/state.hpp: step
/// counts, memory, the time step against the potential at the starting temperature — isoenergetic:
/// the starting lattice's), blocks < 2 or steps < blocks, or an isoenergetic energy below the
/// potential energy of the starting lattice. A run that leaves its sane range (ktc/md/state.hpp;
/// free isoenergetic dynamics: the energy drift beyond MdState::max_energy_drift) stops with
/// Status::unstable and the step in `run.steps`.
EosResult md_eos(const Potential& p, const EosOptions& opt);

}  // namespace ktc
