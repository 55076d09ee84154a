// η(k) by the transverse current (ktc/md/transverse_current.hpp): the analysis on synthetic
// correlations, a short Lucy 2D run, the refusals and the description.
#include <ktc/core/constants.hpp>
#include <ktc/md/transverse_current.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

using namespace ktc;

namespace {

/// Lags 0, dt, … up to t_max and exp(−t/τ) on them.
std::vector<double> lag_grid(double t_max, double dt) {
  std::vector<double> t;
  for (long l = 0; static_cast<double>(l) * dt <= t_max + 1e-12; ++l) t.push_back(static_cast<double>(l) * dt);
  return t;
}
std::vector<double> exponential(const std::vector<double>& t, double tau, double amplitude = 1) {
  std::vector<double> c;
  for (double x : t) c.push_back(amplitude * std::exp(-x / tau));
  return c;
}

}  // namespace

TEST_CASE("transverse current: the analysis returns the eta an exponential correlation was built from",
          "[md][transverse_current]") {
  const double eta = 3.3, rho_m = 4, k = 2 * pi / 32, tau = rho_m / (eta * k * k);  // τ ≈ 31
  const std::vector<double> t = lag_grid(25 * tau, 0.05);
  CHECK(transverse_current_viscosity(k, rho_m, t, exponential(t, tau)) == Approx(eta).epsilon(1e-5));
  // Blocks of different amplitude (C(0) differs): the normalisation cancels it, the jackknife error is 0.
  const TransverseMode m =
      transverse_mode(k, rho_m, t, {exponential(t, tau, 1000), exponential(t, tau, 1200), exponential(t, tau, 900)});
  CHECK(m.eta == Approx(eta).epsilon(1e-5));
  CHECK(m.eta_error < 1e-9);
  CHECK(m.integral == Approx(tau).epsilon(1e-5));
  CHECK(std::abs(m.c_end) < 1e-10);
  CHECK(m.status == Status::ok);
  CHECK(m.c.front() == 1);
  // Cut near 2τ: c_end ≈ e⁻² ≈ 0.14 beyond max_transverse_c_end with no noise: inaccurate, η high by 1/(1 − c_end).
  const std::vector<double> short_t = lag_grid(2 * tau, 0.05);
  const TransverseMode s =
      transverse_mode(k, rho_m, short_t, {exponential(short_t, tau), exponential(short_t, tau, 2)});
  const double c_end = std::exp(-short_t.back() / tau);
  CHECK(s.t_end == short_t.back());
  CHECK(s.c_end == Approx(c_end).epsilon(1e-9));
  CHECK(s.eta == Approx(eta / (1 - c_end)).epsilon(1e-5));
  CHECK(s.status == Status::inaccurate);
  CHECK_THROWS_AS(transverse_current_viscosity(k, rho_m, {0.0}, {1.0}), InvalidArgument);
  CHECK_THROWS_AS(transverse_mode(k, rho_m, t, {exponential(t, tau)}), InvalidArgument);
  CHECK_THROWS_AS(transverse_mode(k, rho_m, t, {exponential(t, tau), exponential(short_t, tau)}), InvalidArgument);
}

TEST_CASE("transverse current: the k -> 0 fit of eta0 - a k^2 returns the line it was built from",
          "[md][transverse_current]") {
  TransverseCurrentResult r;
  for (std::size_t n = 0; n < transverse_modes; ++n) {
    TransverseMode& m = r.modes[n];
    m.k = 0.2 * static_cast<double>(n + 1), m.eta = 2 - 3 * m.k * m.k, m.eta_error = 0.1;
  }
  transverse_current_extrapolate(r);
  CHECK(r.eta0 == Approx(2).epsilon(1e-12));
  CHECK(r.slope == Approx(3).epsilon(1e-12));
  CHECK(r.eta0_error > 0.1);  // an extrapolation: larger than each point's error
  CHECK(r.chi2 < 1e-20);
  CHECK(r.fit_status == Status::ok);
  r.modes[1].eta_error = 0;
  transverse_current_extrapolate(r);
  CHECK(r.fit_status == Status::degenerate);
  CHECK(std::isnan(r.eta0));
}

TEST_CASE("transverse current: a short Lucy 2D run gives finite positive eta(k) with errors",
          "[md][transverse_current]") {
  // N = 256 at ρ = 4 in a box twice as long as wide: Lx = 11.3, k_1 = 0.56, the mode-1 decay time
  // ρ_m/(η k²) ≈ 4; 4 blocks of 100 (t_max 20).
  const Potential p = parse_potential("lucy:dim=2");
  TransverseCurrentOptions o;
  o.state.particles = 256, o.state.steps = 40000, o.state.equilibration = 1000, o.state.elongation = 2;
  o.blocks = 4, o.t_max = 20;
  const double Lx = std::sqrt(256 / 4.0 * 2);
  const TransverseCurrentResult r = transverse_current(p, o);
  REQUIRE(r.run.status != Status::unstable);
  CHECK(r.mass_density == Approx(4));
  CHECK(r.run.energy_drift < 1e-3);
  CHECK(r.t.back() <= o.t_max);
  for (std::size_t n = 0; n < transverse_modes; ++n) {
    const TransverseMode& m = r.modes[n];
    INFO("mode " << n + 1 << ": eta " << m.eta << " +- " << m.eta_error << ", c_end " << m.c_end << " +- "
                 << m.c_end_error);
    CHECK(m.k == Approx(2 * pi * static_cast<double>(n + 1) / Lx));
    CHECK(m.eta > 0);
    CHECK(m.eta_error > 0);
    CHECK(m.eta_error < 0.5 * m.eta);
    CHECK(std::abs(m.c_end) < max_transverse_c_end + 3 * m.c_end_error);  // decayed (within its noise)
    CHECK((m.status == Status::ok || m.status == Status::inaccurate));
    CHECK(m.c.size() <= r.t.size());
    CHECK(m.t_end <= o.t_max / static_cast<double>(n + 1) + 1e-9);
  }
  // Lucy 2D at ρ = 4, kT = 1 has η ≈ 3.3 (Green–Kubo): the shortest wave's η(k) is of that size.
  CHECK(r.modes[0].eta > 1.5);
  CHECK(r.modes[0].eta < 6);
  CHECK(std::isfinite(r.eta0));
  CHECK(r.eta0_error > 0);
}

TEST_CASE("transverse current refuses one block, a non-positive t_max and one longer than a block",
          "[md][transverse_current][faults]") {
  const Potential p = parse_potential("lucy:dim=2");
  TransverseCurrentOptions o;
  o.blocks = 1;
  CHECK_THROWS_AS(validate_transverse_current(o, p), InvalidArgument);
  o = TransverseCurrentOptions{};
  o.t_max = 0;
  CHECK_THROWS_AS(validate_transverse_current(o, p), InvalidArgument);
  o.t_max = 0.001;  // shorter than dt
  CHECK_THROWS_AS(validate_transverse_current(o, p), InvalidArgument);
  o.t_max = 250;  // a block is 200000/8 steps of 0.01 = 250: its longest lag 249.99
  CHECK_THROWS_AS(transverse_current(p, o), InvalidArgument);
  o.t_max = 249.99;
  CHECK_NOTHROW(validate_transverse_current(o, p));
  o.blocks = 300'000;  // more blocks than steps
  CHECK_THROWS_AS(validate_transverse_current(o, p), InvalidArgument);
  // Every refusal at once.
  o = TransverseCurrentOptions{};
  o.blocks = 1, o.t_max = -1;
  try {
    validate_transverse_current(o, p);
    FAIL("no refusal");
  } catch (const InvalidArgument& e) {
    CHECK(e.refusals().size() == 2);
  }
}

TEST_CASE("transverse current's description: option keys and columns read the fields", "[md][transverse_current]") {
  const auto& m = transverse_current_method();
  const auto& d = m.description;
  CHECK(d.name == "transverse_current");
  TransverseCurrentOptions o;
  const TransverseCurrentOptions defaults;
  REQUIRE(d.option("blocks") != nullptr);
  REQUIRE(d.option("t_max") != nullptr);
  CHECK(d.options.size() == 2);
  CHECK(option_value(*d.option("blocks"), o) == defaults.blocks);
  CHECK(option_value(*d.option("t_max"), o) == defaults.t_max);
  CHECK(d.option("t_max")->time);
  CHECK(defaults.state.elongation == 4);
  std::get<std::function<int&(TransverseCurrentOptions&)>>(d.option("blocks")->ref)(o) = 5;
  CHECK(o.blocks == 5);
  CHECK(m.lammps == nullptr);
  CHECK(m.target == nullptr);
  CHECK(m.threads == nullptr);
  CHECK(m.streams == nullptr);
  CHECK((o.*(m.state)).elongation == 4);
  const std::vector<std::string> names{"N",          "k1",           "eta_k1",       "eta_k1_error", "c_end1",
                                       "k2",         "eta_k2",       "eta_k2_error", "c_end2",       "k3",
                                       "eta_k3",     "eta_k3_error", "c_end3",       "eta0",         "eta0_error",
                                       "T_measured", "energy_drift", "steps",        "status"};
  CHECK(d.column_names() == names);
  TransverseCurrentResult r;
  r.particles = 7, r.eta0 = 2.5, r.eta0_error = 0.1, r.run.status = Status::inaccurate, r.run.steps = 11,
  r.run.temperature = 0.9;
  for (std::size_t n = 0; n < transverse_modes; ++n) {
    const double x = static_cast<double>(n + 1);
    r.modes[n].k = x, r.modes[n].eta = 10 * x, r.modes[n].eta_error = 100 * x, r.modes[n].c_end = 1000 * x;
  }
  using G = double (*)(const TransverseCurrentResult&);
  for (const auto& c : d.columns) {
    const std::string& s = c.name;
    if (s == "N") CHECK(std::get<long (*)(const TransverseCurrentResult&)>(c.get)(r) == 7);
    if (s == "steps") CHECK(std::get<long (*)(const TransverseCurrentResult&)>(c.get)(r) == 11);
    if (s == "status") CHECK(std::get<Status (*)(const TransverseCurrentResult&)>(c.get)(r) == Status::inaccurate);
    if (s == "eta0") CHECK(std::get<G>(c.get)(r) == 2.5);
    if (s == "eta0_error") CHECK(std::get<G>(c.get)(r) == 0.1);
    if (s == "T_measured") CHECK(std::get<G>(c.get)(r) == 0.9);
    for (int n = 1; n <= transverse_modes; ++n) {
      const std::string i = std::to_string(n);
      if (s == "k" + i) CHECK(std::get<G>(c.get)(r) == n);
      if (s == "eta_k" + i) CHECK(std::get<G>(c.get)(r) == 10 * n);
      if (s == "eta_k" + i + "_error") CHECK(std::get<G>(c.get)(r) == 100 * n);
      if (s == "c_end" + i) CHECK(std::get<G>(c.get)(r) == 1000 * n);
    }
  }
}
