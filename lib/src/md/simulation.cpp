// The one MD simulation and its run loop: see ktc/md/simulation.hpp.
#include <ktc/md/simulation.hpp>

#include "md/lattice.hpp"
#include "md/masses.hpp"
#include "core/random.hpp"

#include <ktc/core/interrupt.hpp>

#include <cmath>
#include <string>

namespace ktc {

namespace {
Box sides_of(const MdState& s, int dim) {
  double L[3];
  box_sides(s, dim, L);
  return {L[0], L[1], L[2]};
}
}  // namespace

void Sampler::start(Simulation&) {}

Simulation::Simulation(const Potential& p, const MdState& s, const Dynamics& d)
    : p_(p), st_(s), dyn_(d), dim_(p.dim()), L_{0, 0, 0}, engine_(p, sides_of(s, p.dim()), s.skin) {
  start({});
}

Simulation::Simulation(const PairTable& t, const MdState& s, const MdMixture& m, const Dynamics& d)
    : p_(t.widest()), st_(s), dyn_(d), dim_(t.dim()), L_{0, 0, 0}, engine_(t, sides_of(s, t.dim()), s.skin),
      species_mass_(m.masses) {
  validate("Simulation", s, m, t);
  if (d.integrator == Integrator::rk4)
    throw InvalidArgument("Simulation", "dynamics.integrator", "rk4", "a mixture is integrated by velocity Verlet only");
  start(species_labels(m, s.seed));
}

/// The lattice, the velocities, the forces, the kinetic energy at its target, the energy reference.
void Simulation::start(std::vector<std::uint8_t> species) {
  const MdState& s = st_;
  if (dyn_.integrator == Integrator::rk4 && dyn_.rate != 0)
    throw InvalidArgument("Simulation", "dynamics.rate", format_value(dyn_.rate), "RK4 integrates equilibrium MD only (rate 0)");
  box_sides(s, dim_, L_);
  const auto n = static_cast<std::size_t>(s.particles);
  detail::Rng rng(s.seed);
  detail::lattice_positions(rng, n, dim_, L_, s_.x);
  detail::maxwellian_velocities(rng, n, dim_, 1.0, s_.v);
  s_.unwrap.assign(3 * n, 0.0);
  s_.id.resize(n);
  for (std::size_t k = 0; k < n; ++k) s_.id[k] = static_cast<std::uint32_t>(k);
  s_.species = std::move(species);
  if (!species_mass_.empty()) weigh_velocities();
  engine_.rebuild(s_);
  recompute();
  set_kinetic_to_target();  // after the forces: an isoenergetic target needs Φ
  take_energy_reference();
}

/// A mixture's starting velocities: of variance 1/m_i (the kinetic energy is set afterwards),
/// the centre of mass at rest.
void Simulation::weigh_velocities() {
  double P[3] = {0, 0, 0}, M = 0;
  const detail::SpeciesMass mass{species_mass_, s_.species};
  for (std::size_t i = 0; i < s_.size(); ++i) {
    const double m = mass(i);
    M += m;
    for (std::size_t c = 0; c < 3; ++c) s_.v[3 * i + c] /= std::sqrt(m), P[c] += m * s_.v[3 * i + c];
  }
  for (std::size_t i = 0; i < s_.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) s_.v[3 * i + c] -= P[c] / M;
}

double Simulation::volume() const { return dim_ == 2 ? L_[0] * L_[1] : L_[0] * L_[1] * L_[2]; }

double Simulation::measure_kinetic() {
  double s = 0;
  if (!species_mass_.empty()) {
    const detail::SpeciesMass mass{species_mass_, s_.species};
    for (std::size_t i = 0; i < s_.size(); ++i)
      s += mass(i) * (s_.v[3 * i] * s_.v[3 * i] + s_.v[3 * i + 1] * s_.v[3 * i + 1] + s_.v[3 * i + 2] * s_.v[3 * i + 2]);
    return kinetic_ = 0.5 * s;
  }
  for (double u : s_.v) s += u * u;
  return kinetic_ = 0.5 * st_.mass * s;
}

double Simulation::temperature() const { return 2 * kinetic_ / (dim_ * static_cast<double>(st_.particles) * st_.boltzmann); }

double Simulation::target_kinetic() const {
  if (!std::isnan(dyn_.energy)) return dyn_.energy * static_cast<double>(st_.particles) - sums_.potential;
  return 0.5 * dim_ * static_cast<double>(st_.particles) * st_.boltzmann * st_.temperature;
}

bool Simulation::set_kinetic_to_target() { return rescale_kinetic(measure_kinetic()); }

bool Simulation::rescale_kinetic(double K) {
  const double target = target_kinetic();
  if (!(target > 0)) return false;
  const double c = std::sqrt(target / K);
  for (double& u : s_.v) u *= c;
  kinetic_ = target;  // to rounding
  return true;
}

void Simulation::take_energy_reference() {
  k_ref_ = kinetic_;
  e_ref_ = sums_.potential + k_ref_;
  drift_ = 0;
}

void Simulation::start_newton() {
  dyn_.thermostat = Thermostat::none;
  dyn_.rescale = false;
  set_kinetic_to_target();
  take_energy_reference();
}

bool Simulation::newtonian() const { return dyn_.thermostat == Thermostat::none && !dyn_.rescale && dyn_.rate == 0; }

void Simulation::want_atoms(bool on) {
  const bool was = atoms_on_;
  atoms_on_ = on;
  if (on && !was) recompute();
}

void Simulation::recompute() {
  engine_.refresh(s_);
  sums_ = engine_.compute(s_, f_, atoms_on_ ? &atoms_ : nullptr);
  ++force_evals_;
  pair_evals_ += sums_.pairs;
}

void Simulation::restart() {
  engine_.rebuild(s_);
  sums_ = engine_.compute(s_, f_, atoms_on_ ? &atoms_ : nullptr);
  measure_kinetic();
  take_energy_reference();
}

RunInfo Simulation::run(long equilibration, long steps, Sampler& sampler) {
  begin(equilibration, sampler);
  return produce(steps, sampler);
}

namespace {

RunInfo unstable_info(RunInfo r, const UnstableRun& e, long steps_done) {
  r.steps = e.step() >= 0 ? e.step() : steps_done;
  r.status = Status::unstable;
  r.reason = std::string("unstable: ") + e.what();
  return r;
}

}  // namespace

void Simulation::begin(long equilibration, Sampler& sampler) {
  try {
    for (long k = 0; k < equilibration; ++k) step();
    if (dyn_.newton_production) start_newton();
    sampler.start(*this);
  } catch (const UnstableRun& e) {
    unstable_ = unstable_info(info(), e, steps_);
  }
}

RunInfo Simulation::produce(long steps, Sampler& sampler) {
  if (unstable_) return *unstable_;
  try {
    for (long k = 0; k < steps; ++k) {
      step();
      T_sum_ += temperature();
      sampler.sample(*this, produced_++);
    }
  } catch (const UnstableRun& e) {
    unstable_ = unstable_info(info(), e, steps_);
    return *unstable_;
  }
  RunInfo r = info();
  r.temperature = T_sum_ / static_cast<double>(produced_);
  r.energy_drift = drift_;
  r.momentum = momentum(r.temperature);
  return r;
}

RunInfo Simulation::info() const {
  RunInfo r;
  r.steps = steps_, r.force_evaluations = force_evals_, r.pair_evaluations = pair_evals_, r.list_builds = engine_.builds();
  return r;
}

void Simulation::step() {
  try {
    if (dyn_.integrator == Integrator::rk4) rk4_step();
    else verlet_step();
  } catch (const UnstableRun& e) {  // the engine does not know the step
    if (e.step() >= 0) throw;
    throw UnstableRun(e.reason(), steps_ + 1);
  }
  ++steps_;
  const double K = measure_kinetic();
  drift_ = std::max(drift_, std::abs(sums_.potential + K - e_ref_) / std::abs(e_ref_));
  if ((dyn_.thermostat == Thermostat::rescale || dyn_.rescale) && !rescale_kinetic(K))
    throw UnstableRun("the potential energy exceeds the total energy: no kinetic energy to rescale to", steps_);
  check_health(K);
  if (steps_ % 1000 == 0 && st_.progress) st_.progress(1000);
}

void Simulation::check_health(double K) {
  const PairSums& q = sums_;
  if (!std::isfinite(q.potential + q.virial[0] + q.virial[1] + q.virial[2]))
    throw UnstableRun("the potential energy or the virial is not finite", steps_);
  if (!std::isfinite(K)) throw UnstableRun("the kinetic energy is not finite", steps_);
  if (steps_ % health_interval == 0) throw_if_interrupted();
  if (!newtonian()) return;  // SLLOD without a thermostat heats up by design
  const double E = q.potential + K, scale = std::max(std::abs(e_ref_), k_ref_);
  if (std::abs(E - e_ref_) > st_.max_energy_drift * scale)
    throw UnstableRun("the energy drifted by " + format_value((E - e_ref_) / scale) + " (relative), beyond the bound " +
                          format_value(st_.max_energy_drift),
                      steps_);
}

double Simulation::momentum(double T) const {
  double P[3] = {0, 0, 0};
  const double N = static_cast<double>(st_.particles), kT = std::max(st_.boltzmann * T, 1e-300);
  if (!species_mass_.empty()) {  // |Σ m c| / (N (m̄ kT)^{1/2}), m̄ the mean mass
    const detail::SpeciesMass mass{species_mass_, s_.species};
    double M = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      M += mass(i);
      for (std::size_t c = 0; c < 3; ++c) P[c] += mass(i) * s_.v[3 * i + c];
    }
    return std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]) / (N * std::sqrt(M / N * kT));
  }
  for (std::size_t k = 0; k < s_.v.size(); k += 3)
    for (std::size_t c = 0; c < 3; ++c) P[c] += s_.v[k + c];
  return st_.mass * std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]) / (N * std::sqrt(st_.mass * kT));
}

// ---- velocity Verlet -----------------------------------------------------------------------

void Simulation::verlet_step() {
  const double dt = st_.dt;
  kick(0.5 * dt);
  drift(dt);
  recompute();
  kick(0.5 * dt);
}

void Simulation::kick(double h) {
  const bool gauss = dyn_.thermostat == Thermostat::gaussian;
  if (species_mass_.empty()) {
    const detail::UniformMass m{st_.mass};
    gauss ? gaussian_kick(h, m) : plain_kick(h, m);
  } else {
    const detail::SpeciesMass m{species_mass_, s_.species};
    gauss ? gaussian_kick(h, m) : plain_kick(h, m);
  }
}

/// dv/dt = G/m, G = F − γ̇ m c_y x̂, for G held: c_y does not change under the shear term.
template <class Mass>
void Simulation::plain_kick(double h, const Mass& mass) {
  const double rate = dyn_.rate;
  for (std::size_t k = 0; k < s_.v.size(); k += 3) {
    const double m = mass(k / 3);
    s_.v[k] += h * (f_[k] / m - rate * s_.v[k + 1]);
    s_.v[k + 1] += h * f_[k + 1] / m;
    s_.v[k + 2] += h * f_[k + 2] / m;
  }
}

/// dv/dt = G/m − α v with α = Σ G·v / Σ m v², for G held over h: v(h) = (v + G s/m)/q with
/// s'' = a + b s, s(0) = 0, s'(0) = 1, q = s', a = Σ G·v / 2K, b = Σ G²/m / 2K. K is conserved.
template <class Mass>
void Simulation::gaussian_kick(double h, const Mass& mass) {
  const double rate = dyn_.rate;
  std::vector<double>& v = s_.v;
  double gv = 0, gg = 0, vv = 0;
  for (std::size_t k = 0; k < v.size(); k += 3) {
    const double m = mass(k / 3);
    const double g[3] = {f_[k] - rate * m * v[k + 1], f_[k + 1], f_[k + 2]};
    for (std::size_t c = 0; c < 3; ++c) gv += g[c] * v[k + c], gg += g[c] * g[c] / m, vv += m * v[k + c] * v[k + c];
  }
  const double a = gv / vv, b = gg / vv, rb = std::sqrt(b), x = rb * h;
  double s, q;
  if (x < 1e-3) {
    s = h * (1 + x * x / 6) + 0.5 * a * h * h * (1 + x * x / 12);
    q = 1 + 0.5 * x * x + a * h * (1 + x * x / 6);
  } else {
    s = a / b * (std::cosh(x) - 1) + std::sinh(x) / rb;
    q = a * std::sinh(x) / rb + std::cosh(x);
  }
  for (std::size_t k = 0; k < v.size(); k += 3) {
    const double m = mass(k / 3);
    const double gx = f_[k] - rate * m * v[k + 1];
    v[k] = (v[k] + gx * s / m) / q;
    v[k + 1] = (v[k + 1] + f_[k + 1] * s / m) / q;
    v[k + 2] = (v[k + 2] + f_[k + 2] * s / m) / q;
  }
}

void Simulation::drift(double h) {
  std::vector<double>& x = s_.x;
  const std::vector<double>& v = s_.v;
  const double rate = dyn_.rate;
  for (std::size_t k = 0; k < x.size(); k += 3) {
    x[k] += h * (v[k] + rate * x[k + 1]) + 0.5 * rate * h * h * v[k + 1];
    x[k + 1] += h * v[k + 1];
    x[k + 2] += h * v[k + 2];
  }
  engine_.set_offset(engine_.offset() + rate * L_[1] * h);
}

// ---- RK4 -----------------------------------------------------------------------------------

/// The classical four stages on (x, v); s_.v holds the step's starting velocities throughout, s_.x
/// each stage's positions, f_ each stage's forces.
void Simulation::rk4_step() {
  const double h = st_.dt, w[4] = {1, 2, 2, 1}, c[4] = {0, 0.5, 0.5, 1};
  Rk4& r = rk4_;
  const std::size_t n3 = s_.x.size();
  r.x0 = s_.x;
  r.vs = s_.v;
  r.sx.assign(n3, 0.0);
  r.sv.assign(n3, 0.0);
  for (int st = 0; st < 4; ++st) {
    if (st > 0) {
      for (std::size_t k = 0; k < n3; ++k) s_.x[k] = r.x0[k] + c[st] * h * r.vs[k], r.vs[k] = s_.v[k] + c[st] * h * r.kv[k];
      rk4_stage_forces();
    }
    acceleration(r.vs, r.kv);
    for (std::size_t k = 0; k < n3; ++k) r.sx[k] += w[st] * r.vs[k], r.sv[k] += w[st] * r.kv[k];
  }
  for (std::size_t k = 0; k < n3; ++k) s_.x[k] = r.x0[k] + h / 6 * r.sx[k], s_.v[k] += h / 6 * r.sv[k];
  recompute();
}

/// Forces at a stage's positions. When the list may miss a pair there it is rebuilt for them, and
/// the step's arrays follow the particles into their new order (and x0 follows the stage positions
/// through the wrapping into the box).
void Simulation::rk4_stage_forces() {
  if (engine_.stale(s_)) {
    const std::vector<std::uint32_t> id = s_.id;
    const std::vector<double> unwrap = s_.unwrap;
    engine_.rebuild(s_);
    reorder_rk4(id, unwrap);
  }
  sums_ = engine_.compute(s_, f_);
  ++force_evals_;
  pair_evals_ += sums_.pairs;
}

void Simulation::reorder_rk4(const std::vector<std::uint32_t>& old_id, const std::vector<double>& old_unwrap) {
  const std::size_t n = s_.size();
  std::vector<std::size_t> slot(n);  // slot of each original particle before the rebuild
  for (std::size_t k = 0; k < n; ++k) slot[old_id[k]] = k;
  std::vector<double> t(3 * n);
  for (std::vector<double>* a : {&rk4_.x0, &rk4_.vs, &rk4_.kv, &rk4_.sx, &rk4_.sv}) {
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t c = 0; c < 3; ++c) t[3 * k + c] = (*a)[3 * slot[s_.id[k]] + c];
    a->swap(t);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < 3; ++c) rk4_.x0[3 * k + c] -= s_.unwrap[3 * k + c] - old_unwrap[3 * slot[s_.id[k]] + c];
}

/// dv/dt = F/m − ζ v at the stage's forces f_; ζ = Σ F·v / Σ m v² with the Gaussian thermostat.
void Simulation::acceleration(const std::vector<double>& v, std::vector<double>& a) const {
  const double m = st_.mass;
  double zeta = 0;
  if (dyn_.thermostat == Thermostat::gaussian) {
    double fv = 0, vv = 0;
    for (std::size_t k = 0; k < v.size(); ++k) fv += f_[k] * v[k], vv += v[k] * v[k];
    zeta = fv / (m * vv);
  }
  a.resize(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) a[k] = f_[k] / m - zeta * v[k];
}

void Simulation::pressure_tensor(double out[6]) const {
  if (species_mass_.empty()) kinetic_tensor(s_, st_.mass, out);
  else kinetic_tensor(s_, species_mass_, out);
  for (int c = 0; c < 6; ++c) out[c] += sums_.virial[c];
}

void Simulation::heat_flux(double out[3]) const {
  if (species_mass_.empty()) ktc::heat_flux(s_, atoms_, st_.mass, out);
  else ktc::heat_flux(s_, atoms_, species_mass_, out);
}

}  // namespace ktc
