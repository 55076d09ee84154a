#pragma once
/// \file md/simulation.hpp
/// The one MD simulation of ktc and its run loop (docs/design.md, "Dense fluid"): the particles in
/// a periodic box (square, cubic or elongated along x; Lees–Edwards under shear), the pair forces
/// of ktc/md/engine.hpp, an integrator and a thermostat (ktc/md/state.hpp). Every MD method — the
/// EOS (ktc/md/eos.hpp), Green–Kubo, SLLOD, heat flow — is a set-up, a Sampler over
/// Simulation::run, and a summary of what its sampler collected into its result.
///
/// A velocity Verlet step: kick ½dt with G = F − γ̇ m c_y x̂ (Gaussian: exactly isokinetic for G
/// held fixed); drift dt with ẋ = c + γ̇ y x̂ (exact for c fixed) and δ += γ̇ L dt; forces; kick ½dt
/// (c is the peculiar velocity, SLLOD's p/m; γ̇ = 0 is equilibrium). An RK4 step (equilibrium only):
/// the classical four stages on ẋ = v, v̇ = F/m − ζv (ζ = Σ F·v / Σ m v², Gauss's constraint, with
/// the Gaussian thermostat; else 0), each stage's forces at its own positions (the list refreshed
/// for them). After either: the energy drift is measured, the kinetic energy is reset to its target
/// if the thermostat rescales (or Dynamics::rescale asks), and the run's health is checked
/// (ktc/md/state.hpp: UnstableRun).
#include <ktc/md/engine.hpp>
#include <ktc/md/mixture.hpp>
#include <ktc/md/state.hpp>
#include <ktc/potential/potential.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace ktc {

/// Steps between polls of interrupt requests in a run (the health checks run every step).
inline constexpr long health_interval = 16;

/// How a simulation moves.
struct Dynamics {
  Thermostat thermostat = Thermostat::gaussian;
  double rate = 0;  ///< SLLOD's γ̇ (velocity Verlet only)
  Integrator integrator = Integrator::verlet;
  /// The total energy per particle the kinetic energy is set to (K = N·energy − Φ) at the start and
  /// by every rescaling — the EOS's isoenergetic ensemble. NaN: K = (D/2) N kT.
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// Also reset K to its target after every step when the thermostat alone would not (the EOS's RK4
  /// with Gauss's constraint: the constraint, and the rescaling against RK4's error in it).
  bool rescale = false;
  /// At the end of the equilibration switch to Newton for the production: no thermostat, the
  /// kinetic energy reset to its target once, a new energy reference (Green–Kubo, heat flow).
  bool newton_production = false;
};

class Simulation;

/// What a method measures in the production of Simulation::run. To add a method: derive, collect
/// in sample(), summarise after run() (docs/design.md, "Dense fluid").
class Sampler {
 public:
  virtual ~Sampler() = default;
  /// Once, when the production starts: after the equilibration and (Dynamics::newton_production)
  /// the switch to Newton, before the first production step. May ask for what the steps must
  /// compute (Simulation::want_atoms). The default does nothing.
  virtual void start(Simulation& sim);
  /// After production step k (0 … steps − 1), with the state at the end of that step: positions,
  /// velocities, the forces and their sums (sums(), atoms(), pressure_tensor(), heat_flux()), after
  /// the thermostat acted. It may change velocities (heat flow's exchanges), not positions.
  virtual void sample(Simulation& sim, long k) = 0;
};

class Simulation {
 public:
  /// Particles on a lattice with Maxwellian velocities (seed s.seed), the forces, the kinetic
  /// energy at its target when that is > 0 (target_kinetic), the energy reference. Throws
  /// InvalidArgument for RK4 with a nonzero rate, and what PairEngine refuses.
  Simulation(const Potential& p, const MdState& s, const Dynamics& d = {});
  /// A mixture (ktc/md/mixture.hpp): the species on the lattice sites in an order drawn from
  /// s.seed, velocities of variance kT/m_a without centre-of-mass motion, per-particle masses in
  /// every step, thermostat and measurement (MdState::mass is not used). Velocity Verlet only.
  /// The table must outlive the simulation. Throws InvalidArgument for a bad mixture (validate)
  /// or RK4, and as above.
  Simulation(const PairTable& t, const MdState& s, const MdMixture& m, const Dynamics& d = {});

  /// The run loop: `equilibration` steps; the switch to Newton if the dynamics asks for it;
  /// sampler.start; `steps` production steps, each followed by sampler.sample. Returns the run's
  /// RunInfo (its temperature measured over the production). A run that leaves its sane range
  /// (UnstableRun) ends there: status unstable, the step, the reason, NaN measurements — the one
  /// place every MD method handles it. Interrupted and other errors propagate.
  RunInfo run(long equilibration, long steps, Sampler& sampler);

  /// run() in pieces, for a run whose length is decided as it goes (a target error): begin() is
  /// the equilibration, the switch to Newton and sampler.start; each produce() adds `steps`
  /// production steps (the sampler's k continues) and returns the RunInfo of the production so far.
  /// After an unstable piece every later produce() returns that same unstable RunInfo.
  /// run(e, n, s) is begin(e, s) then produce(n, s).
  void begin(long equilibration, Sampler& sampler);
  RunInfo produce(long steps, Sampler& sampler);

  /// One step (integrator, drift measurement, thermostat, health check); throws UnstableRun.
  void step();
  /// Per-particle sums are computed with the forces from now on (for the heat flux); computes them
  /// at once when they were off.
  void want_atoms(bool on);
  /// Resets the kinetic energy to its target; false (nothing changed) when the target is not > 0.
  bool set_kinetic_to_target();

  int dim() const { return dim_; }
  /// Box sides (Lz = 0 in 2D).
  const double* sides() const { return L_; }
  double volume() const;
  const MdState& state() const { return st_; }
  /// The kinetic energy (of the peculiar motion) at the end of the last step, rescaling or restart.
  double kinetic() const { return kinetic_; }
  /// 2K/(D N k): the kinetic temperature of the (peculiar) motion.
  double temperature() const;
  /// (D/2) N kT, or with Dynamics::energy the total energy's share N·energy − Φ.
  double target_kinetic() const;
  const Particles& particles() const { return s_; }
  /// The species' masses of a mixture; empty for one species (MdState::mass).
  const std::vector<double>& species_masses() const { return species_mass_; }
  /// For a caller that changes velocities (a sampler) or positions (then restart()).
  Particles& particles() { return s_; }
  const PairSums& sums() const { return sums_; }
  const AtomSums& atoms() const { return atoms_; }
  const PairEngine& engine() const { return engine_; }
  /// Pressure tensor times V (kinetic + virial, six components).
  void pressure_tensor(double out[6]) const;
  /// Heat flux times V (needs want_atoms(true) before the last step).
  void heat_flux(double out[3]) const;
  long steps() const { return steps_; }
  long force_evaluations() const { return force_evals_; }
  long pair_evaluations() const { return pair_evals_; }
  /// max |E − E_ref| / |E_ref| over the steps since the energy reference (the start, a restart or
  /// the switch to Newton), each measured before any rescaling.
  double energy_drift() const { return drift_; }
  /// |Σ m c| / (N (m kT)^{1/2}) at temperature T.
  double momentum(double T) const;
  /// After the caller replaced positions or velocities: rebuilds the list, recomputes the forces
  /// and takes a new energy reference.
  void restart();

 private:
  /// Throws UnstableRun when an energy is not finite or, under Newton's equations, has drifted
  /// beyond MdState::max_energy_drift from the reference; polls interrupts.
  void check_health(double K);
  void take_energy_reference();
  double measure_kinetic();
  /// Scales the velocities from kinetic energy K to the target; false when the target is not > 0.
  bool rescale_kinetic(double K);
  void start_newton();
  bool newtonian() const;
  RunInfo info() const;

  void start(std::vector<std::uint8_t> species);
  void weigh_velocities();
  void recompute();
  void verlet_step();
  void kick(double h);
  template <class Mass>
  void plain_kick(double h, const Mass& m);
  template <class Mass>
  void gaussian_kick(double h, const Mass& m);
  void drift(double h);

  void rk4_step();
  void rk4_stage_forces();
  void acceleration(const std::vector<double>& v, std::vector<double>& a) const;
  void reorder_rk4(const std::vector<std::uint32_t>& old_id, const std::vector<double>& old_unwrap);

  const Potential& p_;
  MdState st_;
  Dynamics dyn_;
  int dim_;
  double L_[3];
  PairEngine engine_;
  Particles s_;
  std::vector<double> species_mass_;  ///< a mixture's; empty for one species
  std::vector<double> f_;
  PairSums sums_;
  AtomSums atoms_;
  bool atoms_on_ = false;
  long force_evals_ = 0, pair_evals_ = 0, steps_ = 0;
  double kinetic_ = 0, e_ref_ = 0, k_ref_ = 0, drift_ = 0;
  long produced_ = 0;    ///< production steps so far (begin/produce)
  double T_sum_ = 0;     ///< Σ temperature over them
  std::optional<RunInfo> unstable_;  ///< the run left its sane range (begin/produce)
  struct Rk4 {
    std::vector<double> x0, vs, kv, sx, sv;  // start positions, stage velocity and acceleration, weighted sums
  } rk4_;
};

}  // namespace ktc
