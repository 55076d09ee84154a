// The equation of state by MD on the one engine: see ktc/md/eos.hpp.
#include <ktc/md/eos.hpp>

#include <ktc/md/simulation.hpp>

#include "core/blocking.hpp"
#include "core/enum_names.hpp"

#include <cmath>
#include <vector>

namespace ktc {

const char* to_string(Ensemble e) noexcept { return e == Ensemble::isokinetic ? "isokinetic" : "isoenergetic"; }

Ensemble ensemble_from_string(const std::string& name) {
  return detail::enum_from_string("ensemble_from_string", name, {Ensemble::isoenergetic, Ensemble::isokinetic});
}

MdState eos_state() {
  MdState s;
  s.particles = 256, s.density = 1, s.temperature = 1, s.dt = 0.02, s.steps = 5000;
  s.equilibration = default_equilibration(s.steps);
  return s;
}

namespace {

constexpr const char* fn = "md_eos";

/// The checks before anything is allocated (isoenergetic: the time step waits for the lattice's
/// temperature, check_isoenergetic_start).
void validate_eos(const EosOptions& o, const Potential& p) {
  if (o.ensemble == Ensemble::isokinetic) {
    validate_run(fn, o.state, p, o.integrator);
  } else {
    validate(fn, o.state);
    validate_memory(fn, o.state, p, o.integrator);
    require_finite(fn, "opt.energy", o.energy);
  }
  if (o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 2");
  if (o.state.steps < o.blocks)
    throw InvalidArgument(fn, "opt.state.steps", format_value(static_cast<double>(o.state.steps)), "must be ≥ blocks");
}

/// The ensemble and integrator as the simulation's dynamics (ktc/md/eos.hpp).
Dynamics dynamics(const EosOptions& o) {
  Dynamics d;
  d.integrator = o.integrator;
  if (o.ensemble == Ensemble::isoenergetic) {
    d.thermostat = Thermostat::none, d.energy = o.energy, d.rescale = o.rescale;
  } else if (o.integrator == Integrator::rk4) {
    d.thermostat = Thermostat::gaussian, d.rescale = o.rescale;
  } else {
    d.thermostat = o.rescale ? Thermostat::rescale : Thermostat::gaussian;
  }
  return d;
}

/// An isoenergetic start: the energy must leave the lattice some kinetic energy, and the time step
/// is checked at the temperature that gives.
void check_isoenergetic_start(const EosOptions& o, const Potential& p, const Simulation& sim) {
  if (!(sim.target_kinetic() > 0))
    throw InvalidArgument(fn, "opt.energy", format_value(o.energy),
                          "is below the potential energy per particle of the starting lattice (" +
                              format_value(sim.sums().potential / static_cast<double>(o.state.particles)) + ")");
  MdState at = o.state;
  at.temperature = sim.temperature();
  validate_time_step(fn, at, p);
}

/// Block means of Φ/N, K/N and PV_pot/N over the production; the EOS from their blocking statistics.
class EosSampler : public Sampler {
 public:
  EosSampler(long production, long per_block)
      : per_(per_block), phi_(static_cast<std::size_t>(production / per_block), 0.0), kin_(phi_), vir_(phi_) {}

  void sample(Simulation& sim, long k) override {
    const auto b = static_cast<std::size_t>(k / per_);
    const double inv = 1.0 / (static_cast<double>(sim.state().particles) * static_cast<double>(per_));
    const double* W = sim.sums().virial;
    const int D = sim.dim();
    phi_[b] += sim.sums().potential * inv;
    kin_[b] += sim.kinetic() * inv;
    vir_[b] += (W[0] + W[1] + (D == 3 ? W[2] : 0.0)) / D * inv;
  }

  void summarise(int blocks, int D, EosResult& r) const {
    const detail::BlockStats sp = detail::block_stats(phi_, blocks), sk = detail::block_stats(kin_, blocks),
                             sv = detail::block_stats(vir_, blocks);
    r.E_pot = sp.mean, r.E_pot_error = sp.stderr_;
    r.E_kin = sk.mean, r.E_kin_error = sk.stderr_;
    r.PV_pot = sv.mean, r.PV_pot_error = sv.stderr_;
    r.PV_kin = 2.0 / D * sk.mean, r.PV_kin_error = 2.0 / D * sk.stderr_;
    for (double q : {r.E_pot, r.E_kin, r.PV_pot})
      if (!std::isfinite(q)) r.run.status = worst(r.run.status, Status::degenerate);
  }

 private:
  long per_;
  std::vector<double> phi_, kin_, vir_;
};

}  // namespace

EosResult md_eos(const Potential& p, const EosOptions& opt) {
  validate_eos(opt, p);
  Simulation sim(p, opt.state, dynamics(opt));
  if (opt.ensemble == Ensemble::isoenergetic) check_isoenergetic_start(opt, p, sim);
  const detail::FineBlocks fine = detail::covering_blocks(opt.state.steps, opt.blocks);
  EosSampler sampler(fine.total(), fine.per);
  EosResult r;
  r.density = opt.state.density, r.particles = opt.state.particles, r.ensemble = opt.ensemble;
  r.run = sim.run(opt.state.equilibration, fine.total(), sampler);
  if (r.run.status != Status::unstable) sampler.summarise(opt.blocks, p.dim(), r);
  return r;
}

}  // namespace ktc
