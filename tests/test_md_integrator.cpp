// The one MD simulation (ktc/md/simulation.hpp): SLLOD's shear coupling on an ideal gas, the exact
// Gaussian kick, momentum, the heat flux against the Helfand moment it is the derivative of, RK4
// across list rebuilds, and the run loop.
#include <ktc/md/eos.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace ktc;

namespace {

MdState state(long n, double rho, double T, double dt) {
  MdState s;
  s.particles = n, s.density = rho, s.temperature = T, s.dt = dt, s.seed = 3;
  return s;
}

double sum_cxcy(const Particles& s, double* cy2) {
  double a = 0, b = 0;
  for (std::size_t k = 0; k < s.x.size(); k += 3) a += s.v[k] * s.v[k + 1], b += s.v[k + 1] * s.v[k + 1];
  *cy2 = b;
  return a;
}

}  // namespace

TEST_CASE("sllod: on an ideal gas sum c_x c_y changes by exactly -rate sum c_y^2 per unit time", "[sllod]") {
  // Lucy with h = 1e-4 at ρ = 1: no pair ever comes within range (checked), so the gas is ideal.
  const Potential p = parse_potential("lucy:dim=2,h=1e-4");
  for (double rate : {0.3, -1.1}) {
    Simulation sim(p, state(200, 1, 1, 0.01), {Thermostat::none, rate});
    double cy2 = 0, before = sum_cxcy(sim.particles(), &cy2);
    for (int k = 0; k < 300; ++k) {
      sim.step();
      double cy2_after = 0;
      const double after = sum_cxcy(sim.particles(), &cy2_after);
      REQUIRE(cy2_after == Approx(cy2).epsilon(1e-14));  // c_y is not coupled
      REQUIRE((after - before) == Approx(-rate * 0.01 * cy2).epsilon(1e-9));
      before = after;
    }
    CHECK(sim.pair_evaluations() == 0);
  }
}

TEST_CASE("sllod: the Gaussian kick holds the peculiar kinetic energy and momentum under shear", "[sllod]") {
  const Potential p = parse_potential("lucy:dim=2");
  Simulation sim(p, state(256, 4, 1, 0.01), {Thermostat::gaussian, 0.5});
  const double K = sim.target_kinetic();
  double worst = 0;
  for (int k = 0; k < 500; ++k) {
    sim.step();
    worst = std::max(worst, std::abs(sim.kinetic() / K - 1));
  }
  double mom[3] = {0, 0, 0};
  for (std::size_t k = 0; k < sim.particles().v.size(); ++k) mom[k % 3] += sim.particles().v[k];
  CHECK(worst < 1e-12);
  for (double q : mom) CHECK(std::abs(q) < 1e-11);
}

/// max_c |∫J_c dt − ΔG_c| / |ΔG_c| over t = 1 from a blob in the middle of a large box: no pair
/// meets across the boundary, so the energy moment G = Σ r_i e_i is well defined and dG/dt = J V
/// exactly (Newton, no thermostat). The trapezoid sum of J and the Verlet trajectory are second
/// order in dt.
double helfand_mismatch(const char* spec, double dt) {
  const Potential p = parse_potential(spec);
  const int dim = p.dim();
  const long n = dim == 2 ? 100 : 125, per = dim == 2 ? 10 : 5;
  Simulation sim(p, state(n, 1e-3, 1, dt), {Thermostat::none});
  Particles& s = sim.particles();
  const double L = sim.sides()[0], side = dim == 2 ? 10 : 5;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0, 1);
  for (long i = 0; i < n; ++i)
    for (int c = 0; c < dim; ++c) {
      const long ix = c == 0 ? i % per : (c == 1 ? (i / per) % per : i / (per * per));
      const std::size_t k = 3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c);
      s.x[k] = 0.5 * L - 0.5 * side + (static_cast<double>(ix) + 0.5) * side / static_cast<double>(per);
      s.v[k] = g(rng);
    }
  sim.want_atoms(true);
  sim.restart();
  auto moment = [&](double out[3]) {
    const AtomSums& a = sim.atoms();
    out[0] = out[1] = out[2] = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double* v = &s.v[3 * k];
      const double e = 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + a.energy[k];
      for (std::size_t c = 0; c < 3; ++c) out[c] += (s.x[3 * k + c] + s.unwrap[3 * k + c]) * e;
    }
  };
  double G0[3], G1[3], J[3], Jsum[3];
  moment(G0);
  sim.heat_flux(J);
  for (int c = 0; c < 3; ++c) Jsum[c] = 0.5 * dt * J[c];
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 0; k < steps; ++k) {
    sim.step();
    sim.heat_flux(J);
    for (int c = 0; c < 3; ++c) Jsum[c] += (k == steps - 1 ? 0.5 : 1.0) * dt * J[c];
  }
  moment(G1);
  REQUIRE(sim.pair_evaluations() > 0);
  double worst = 0;
  for (int c = 0; c < dim; ++c) worst = std::max(worst, std::abs(Jsum[c] - (G1[c] - G0[c])) / std::abs(G1[c] - G0[c]));
  return worst;
}

TEST_CASE("heat flux: its time integral equals the change of the Helfand moment sum r_i e_i", "[heat_flux]") {
  for (const char* spec : {"lucy:dim=2", "lucy:dim=3"}) {
    const double coarse = helfand_mismatch(spec, 0.004), fine = helfand_mismatch(spec, 0.002);
    INFO(spec << ": mismatch " << coarse << " at dt = 0.004, " << fine << " at 0.002");
    CHECK(coarse / fine > 3.5);  // second order: the mismatch is the integrator's, not the flux's
    CHECK(fine < 1e-3);
  }
}

TEST_CASE("transport md: the pressure-tensor trace equals the EOS MD's pressure", "[sllod]") {
  // Same state (Lucy 2D, ρ = 4, kT = 1, N = 256) by the EOS engine (RK4, Gauss isokinetic) and by
  // the transport integrator at rate 0 (velocity Verlet, Gaussian kicks): independent runs.
  const Potential p = parse_potential("lucy:dim=2");
  EosOptions o;
  o.state.density = 4, o.state.temperature = 1, o.state.steps = 4000, o.state.equilibration = 500;
  const EosResult eos = md_eos(p, o);
  Simulation sim(p, state(256, 4, 1, 0.01), {Thermostat::gaussian});
  for (int k = 0; k < 500; ++k) sim.step();
  std::vector<double> blocks(16, 0.0);
  for (int k = 0; k < 8000; ++k) {
    sim.step();
    const double* W = sim.sums().virial;
    blocks[static_cast<std::size_t>(k / 500)] += (W[0] + W[1]) / (2 * 256.0) / 500;
  }
  double m = 0, ss = 0;
  for (double b : blocks) m += b / 16;
  for (double b : blocks) ss += (b - m) * (b - m);
  const double err = std::sqrt(ss / 15 / 16);
  INFO("eos " << eos.PV_pot << " ± " << eos.PV_pot_error << ", transport " << m << " ± " << err);
  CHECK(std::abs(m - eos.PV_pot) < 4 * std::hypot(err, eos.PV_pot_error));
  CHECK(std::abs(m - eos.PV_pot) < 0.01 * eos.PV_pot);
}

namespace {

/// Unwrapped positions in the particles' original order.
std::vector<double> unwrapped(const Particles& s) {
  std::vector<double> out(s.x.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    for (std::size_t c = 0; c < 3; ++c) out[3 * s.id[k] + c] = s.x[3 * k + c] + s.unwrap[3 * k + c];
  return out;
}

/// Counts what a sampler is shown.
struct CountingSampler : Sampler {
  long starts = 0, samples = 0, last = -1, started_at = -1;
  bool in_order = true;
  void start(Simulation& sim) override { ++starts, started_at = sim.steps(); }
  void sample(Simulation&, long k) override { in_order = in_order && k == last + 1, last = k, ++samples; }
};

}  // namespace

TEST_CASE("rk4: stages across list rebuilds give the trajectory of a list that never needs one", "[md][integrators]") {
  // Skin 0: the list is rebuilt (particles re-sorted, wrapped) for nearly every stage, and the
  // step's arrays must follow; skin 0.3: rebuilt every few steps. Same trajectory to rounding.
  for (const char* spec : {"lucy:dim=2", "lucy:dim=3"}) {
    const Potential p = parse_potential(spec);
    MdState a = state(p.dim() == 2 ? 256 : 216, 4, 3, 0.01), b = a;
    a.skin = 0, b.skin = 0.3;
    Dynamics d{Thermostat::gaussian};
    d.integrator = Integrator::rk4;
    Simulation x(p, a, d), y(p, b, d);
    for (int k = 0; k < 40; ++k) x.step(), y.step();
    const std::vector<double> ux = unwrapped(x.particles()), uy = unwrapped(y.particles());
    double worst = 0;
    for (std::size_t k = 0; k < ux.size(); ++k) worst = std::max(worst, std::abs(ux[k] - uy[k]));
    INFO(spec << ": builds " << x.engine().builds() << " and " << y.engine().builds());
    CHECK(x.engine().builds() > 100);
    CHECK(y.engine().builds() < 40);
    CHECK(worst < 1e-9);
    CHECK(x.kinetic() == Approx(x.target_kinetic()).epsilon(1e-6));  // Gauss's constraint in RK4
  }
  CHECK_THROWS_AS(Simulation(parse_potential("lucy"), state(64, 4, 1, 0.01), {Thermostat::gaussian, 0.1, Integrator::rk4}),
                  InvalidArgument);
}

TEST_CASE("run loop: the sampler sees the production only, in order; the run says what happened", "[md][run]") {
  const Potential p = parse_potential("lucy:dim=2");
  Dynamics d;
  d.newton_production = true;
  Simulation sim(p, state(128, 4, 1, 0.01), d);
  CountingSampler c;
  const RunInfo r = sim.run(50, 300, c);
  CHECK(c.starts == 1);
  CHECK(c.started_at == 50);
  CHECK(c.samples == 300);
  CHECK(c.in_order);
  CHECK(r.status == Status::ok);
  CHECK(r.reason.empty());
  CHECK(r.steps == 350);
  CHECK(r.force_evaluations >= 351);
  CHECK(r.list_builds == sim.engine().builds());
  CHECK(r.energy_drift < 1e-3);  // Newton after the switch: Verlet's fluctuation only
  CHECK(r.temperature == Approx(1).epsilon(0.1));
  CHECK(r.momentum < 1e-12);
  // Gaussian throughout: the measured temperature is the thermostat's to rounding.
  Simulation g(p, state(128, 4, 1, 0.01), {Thermostat::gaussian});
  CHECK(g.run(10, 100, c).temperature == Approx(1).epsilon(1e-12));
  // A run that leaves its sane range: status unstable with the step and the reason, nothing measured.
  Simulation u(p, state(64, 4, 1, 0.01), {Thermostat::gaussian, 1e10});  // issue 20's shear run
  CountingSampler cu;
  const RunInfo bad = u.run(5, 100, cu);
  CHECK(bad.status == Status::unstable);
  CHECK(bad.steps >= 1);
  CHECK(bad.steps <= 105);
  CHECK(bad.reason.find("at step " + std::to_string(bad.steps)) != std::string::npos);
  CHECK(std::isnan(bad.temperature));
  CHECK(std::isnan(bad.energy_drift));
  // Several runs as one.
  RunInfo a, b;
  a.steps = 10, b.steps = 20, a.temperature = 1, b.temperature = 2, a.energy_drift = 1e-4, b.energy_drift = 3e-4;
  b.status = Status::inaccurate, b.reason = "b";
  const RunInfo ab = combine({a, b});
  CHECK(ab.steps == 30);
  CHECK(ab.temperature == 1.5);
  CHECK(ab.energy_drift == 3e-4);
  CHECK(ab.status == Status::inaccurate);
  CHECK(ab.reason == "b");
  CHECK(combine({a, bad, b}).status == Status::unstable);
}
