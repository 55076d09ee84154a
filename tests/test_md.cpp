// The EOS MD (ktc/md/eos.hpp) on the one engine: forces, integrator orders, conservation, the
// paper's Tables 2 and 3, finite size, the mean-field limit, bad input.
#include <ktc/md/engine.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace ktc;

namespace {

std::vector<double> random_positions(std::size_t n, int dim, double L, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, L);
  std::vector<double> x(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < dim; ++k) x[3 * i + static_cast<std::size_t>(k)] = u(rng);
  return x;
}

double total_potential(const Potential& p, const std::vector<double>& x, double L) {
  std::vector<double> f;
  return direct_pair_forces(p, x, L, 0, f).potential;
}

/// The engine's forces (list, cells, particles sorted by cell) in the original particle order.
std::vector<double> engine_forces(const Potential& p, const std::vector<double>& x, double L, PairSums& sums) {
  Particles s;
  s.x = x, s.v.assign(x.size(), 0.0), s.unwrap = s.v;
  for (std::size_t i = 0; i < x.size() / 3; ++i) s.id.push_back(static_cast<std::uint32_t>(i));
  PairEngine e(p, L, 0.3);
  e.rebuild(s);
  std::vector<double> f, out(x.size());
  sums = e.compute(s, f);
  for (std::size_t k = 0; k < s.size(); ++k)
    for (std::size_t c = 0; c < 3; ++c) out[3 * s.id[k] + c] = f[3 * k + c];
  return out;
}

/// The energy-error order of an integrator: log2 of the drift ratio between Δt and Δt/2 over a
/// fixed time (free dynamics, no rescaling).
double energy_order(const char* spec, Integrator integ, double dt) {
  const Potential p = parse_potential(spec);
  double drift[2];
  for (int k = 0; k < 2; ++k) {
    EosOptions o;
    o.state.density = 4;
    o.state.particles = 64;
    o.ensemble = Ensemble::isoenergetic;
    o.energy = 3.0;
    o.integrator = integ;
    o.state.dt = dt / (1 << k);
    o.rescale = false;
    o.state.equilibration = 0;
    o.state.steps = std::lround(8.0 / o.state.dt);
    o.blocks = 2;
    drift[k] = md_eos(p, o).run.energy_drift;
  }
  return std::log2(drift[0] / drift[1]);
}

struct PaperRow {
  double rho, x, E_pot, E_kin, PV_pot;
};

std::vector<PaperRow> read_table(const std::string& name) {
  std::ifstream in(std::string(KTC_DATA_DIR) + "/" + name);
  std::vector<PaperRow> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    PaperRow r{};
    char c;
    double pv_kin;
    // rho,E_total|T,E_pot,E_kin,PV_pot,PV_kin
    ss >> r.rho >> c >> r.x >> c >> r.E_pot >> c >> r.E_kin >> c >> r.PV_pot >> c >> pv_kin;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("the engine's list finds exactly the pairs of the all-images sum", "[md][cells]") {
  // Small boxes too: below 2.6 ranges the skin shrinks and the list is built from all pairs.
  for (const char* spec : {"lucy", "lucy:dim=3", "wendland-c4:h=1.3"}) {
    const Potential p = parse_potential(spec);
    const int dim = p.dim();
    for (double L : {2.7, 3.0, 4.4, 7.9}) {
      if (L < 2 * p.range()) continue;
      const std::size_t n = dim == 2 ? 300 : 400;
      const auto x = random_positions(n, dim, L, 5);
      std::vector<double> fd;
      PairSums got;
      const PairSums ref = direct_pair_forces(p, x, L, 0, fd);
      const std::vector<double> f = engine_forces(p, x, L, got);
      INFO(spec << " L = " << L);
      CHECK(got.pairs == ref.pairs);
      CHECK(ref.pairs > 0);
      double worst = 0;
      for (std::size_t k = 0; k < f.size(); ++k) worst = std::max(worst, std::abs(f[k] - fd[k]));
      CHECK(worst < 1e-11);
    }
  }
  CHECK_THROWS_AS(PairEngine(parse_potential("lucy"), 1.5), InvalidArgument);
  CHECK_THROWS_AS(PairEngine(parse_potential("lennard-jones"), 5), InvalidArgument);
}

TEST_CASE("forces are minus the gradient of the potential energy", "[md][forces]") {
  for (const char* spec : {"lucy", "lucy:dim=3", "m4"}) {
    const Potential p = parse_potential(spec);
    const double L = 3.5;
    auto x = random_positions(40, p.dim(), L, 9);
    PairSums sums;
    const std::vector<double> f = engine_forces(p, x, L, sums);
    for (std::size_t k : {0ul, 4ul, 10ul, 31ul}) {
      if (p.dim() == 2 && k % 3 == 2) continue;
      const double h = 1e-6, x0 = x[k];
      x[k] = x0 + h;
      const double up = total_potential(p, x, L);
      x[k] = x0 - h;
      const double dn = total_potential(p, x, L);
      x[k] = x0;
      INFO(spec << " component " << k);
      CHECK(f[k] == Approx(-(up - dn) / (2 * h)).epsilon(1e-6).margin(1e-8));
    }
  }
}

TEST_CASE("energy error orders: Verlet dt^2; RK4 dt^4 for a smooth kernel, less for Lucy's", "[md][integrators]") {
  const double verlet = energy_order("lucy", Integrator::verlet, 0.02);
  const double rk4_smooth = energy_order("wendland-c6", Integrator::rk4, 0.02);
  const double rk4_lucy = energy_order("lucy", Integrator::rk4, 0.01);
  INFO("Verlet " << verlet << ", RK4 Wendland C6 " << rk4_smooth << ", RK4 Lucy " << rk4_lucy);
  CHECK(verlet == Approx(2).margin(0.15));
  CHECK(rk4_smooth > 3.8);
  // Lucy's φ is only C² at r = h (φ ∝ (1 − r)³): each pair crossing the range costs RK4 a local
  // error of lower order, and the measured order is between 2 and 3 (README).
  CHECK(rk4_lucy > 1.8);
  CHECK(rk4_lucy < 3.2);
}

TEST_CASE("momentum is conserved to rounding; Gauss's constraint and Newton hold K and E without rescaling",
          "[md][conservation]") {
  // With the per-step rescaling off, nothing sets K or E: Gauss's isokinetic equations (RK4) must
  // keep K/N = kT, and Newton's equations E/N, to the integrator's accuracy alone — checks of the
  // constraint force and of the force–energy consistency, not of a value the code assigns.
  const Potential lucy = parse_potential("lucy");
  auto options = [](Integrator integ, bool rescale, double dt) {  // ρ = 4, N = 100, kT = 2, 400 steps
    EosOptions o;
    o.state.density = 4;
    o.state.particles = 100;
    o.state.temperature = 2;
    o.integrator = integ;
    o.rescale = rescale;
    o.state.dt = dt;
    o.state.steps = 400;
    o.state.equilibration = 0;
    return o;
  };
  for (Integrator integ : {Integrator::rk4, Integrator::verlet})
    CHECK(md_eos(lucy, options(integ, true, 0.02)).run.momentum < 1e-13);
  const EosResult rg = md_eos(lucy, options(Integrator::rk4, false, 0.01));
  CHECK(rg.run.momentum < 1e-13);
  CHECK(std::abs(rg.E_kin - 2.0) < 1e-6);  // K/N = kT in 2D, held by the constraint force only
  EosOptions n = options(Integrator::rk4, false, 0.01);
  n.ensemble = Ensemble::isoenergetic;
  n.energy = 5;
  n.state.equilibration = 2000;  // 2000 steps of free NVE before the 400 measured
  const EosResult rn = md_eos(lucy, n);
  CHECK(rn.run.momentum < 1e-13);
  CHECK(rn.run.energy_drift < 2e-5);  // measured 4e-6: RK4 with Lucy's C² kink at the range
  CHECK(std::abs(rn.E_pot + rn.E_kin - 5) < 1e-5);  // the block means of a conserved total
}

TEST_CASE("Tables 2 and 3: within the printed precision (0.01) or 1 %", "[md][paper]") {
  // One state point per density from each table, N = 256, the paper's RK4 with dt = 0.02; our
  // statistical error (2000 steps) is added to the tolerance.
  const Potential lucy = parse_potential("lucy");
  for (const char* name : {"table3_hoover_hess_1996.csv", "table2_hoover_hess_1996.csv"}) {
    const bool iso_t = std::string(name).find("table3") != std::string::npos;
    const auto rows = read_table(name);
    REQUIRE(rows.size() == 16);
    for (std::size_t k = 1; k < rows.size(); k += 4) {
      const PaperRow& pr = rows[k];
      EosOptions o;
      o.state.particles = 256;
      o.state.density = pr.rho;
      o.ensemble = iso_t ? Ensemble::isokinetic : Ensemble::isoenergetic;
      if (iso_t) o.state.temperature = pr.x;
      else o.energy = pr.x;
      o.state.steps = 2000;
      o.state.equilibration = 300;
      o.state.seed = 11 + k;
      const EosResult r = md_eos(lucy, o);
      INFO(name << " rho " << pr.rho << " x " << pr.x << ": E_pot " << r.E_pot << " ± " << r.E_pot_error << " (paper "
                << pr.E_pot << "), PV_pot " << r.PV_pot << " ± " << r.PV_pot_error << " (paper " << pr.PV_pot
                << "), E_kin " << r.E_kin << " (paper " << pr.E_kin << ")");
      REQUIRE(r.run.status == Status::ok);
      auto tol = [](double paper) { return std::max(0.01, 0.01 * std::abs(paper)); };
      CHECK(std::abs(r.E_pot - pr.E_pot) <= tol(pr.E_pot) + 3 * r.E_pot_error);
      CHECK(std::abs(r.PV_pot - pr.PV_pot) <= tol(pr.PV_pot) + 3 * r.PV_pot_error);
      CHECK(std::abs(r.E_kin - pr.E_kin) <= tol(pr.E_kin) + 3 * r.E_kin_error);
      CHECK(r.E_pot_error < 0.01);
    }
  }
}

TEST_CASE("finite size: N = 100 and N = 1024 agree within errors", "[md][paper]") {
  const Potential lucy = parse_potential("lucy");
  double e[2], s[2];
  int k = 0;
  for (long n : {100L, 1024L}) {
    EosOptions o;
    o.state.particles = n;
    o.state.density = 4;
    o.state.temperature = 3.5;
    o.integrator = Integrator::verlet;
    o.state.dt = 0.01;
    o.state.steps = n == 100 ? 20000 : 2000;
    o.state.equilibration = 500;
    const EosResult r = md_eos(lucy, o);
    e[k] = r.PV_pot;
    s[k] = r.PV_pot_error;
    ++k;
  }
  INFO("PV_pot: N = 100 " << e[0] << " ± " << s[0] << ", N = 1024 " << e[1] << " ± " << s[1]);
  CHECK(std::abs(e[0] - e[1]) < 3 * std::hypot(s[0], s[1]) + 0.005);
}

TEST_CASE("mean-field limit: PV_pot/N and E_pot/N approach rho/2 at high density and temperature", "[md][limits]") {
  // ∫φ d²r = 1, so when the pair distribution is flat Φ/N = PV_pot/N = ρ/2 (PV_pot: −(ρ/2D)∫rφ'd^Dr = ρ/2).
  const Potential lucy = parse_potential("lucy");
  double prev = 1;
  for (double rho : {10.0, 40.0}) {
    EosOptions o;
    o.state.particles = 400;
    o.state.density = rho;
    o.state.temperature = 4 * rho;
    o.integrator = Integrator::verlet;
    o.state.dt = 0.02 / std::sqrt(o.state.temperature);
    o.state.steps = 600;
    o.state.equilibration = 100;
    const EosResult r = md_eos(lucy, o);
    const double d = std::abs(r.PV_pot / (rho / 2) - 1);
    INFO("rho " << rho << ": PV_pot " << r.PV_pot << ", E_pot " << r.E_pot << ", rho/2 " << rho / 2);
    CHECK(d < prev);
    CHECK(std::abs(r.E_pot / (rho / 2) - 1) < 0.05);
    prev = d;
  }
  CHECK(prev < 0.01);
}

TEST_CASE("md_eos: bad input", "[md][errors]") {
  const Potential lucy = parse_potential("lucy");
  EosOptions o;
  o.state.particles = 1;
  CHECK_THROWS_AS(md_eos(lucy, o), InvalidArgument);
  o.state.particles = 16;
  o.state.density = 10;  // box 1.26 < 2 ranges
  CHECK_THROWS_AS(md_eos(lucy, o), InvalidArgument);
  o.state.density = 1;
  o.state.dt = 0;
  CHECK_THROWS_AS(md_eos(lucy, o), InvalidArgument);
  o.state.dt = 0.02;
  o.blocks = 1;
  CHECK_THROWS_AS(md_eos(lucy, o), InvalidArgument);
  o.blocks = 16;
  o.ensemble = Ensemble::isoenergetic;
  o.energy = -1;
  CHECK_THROWS_AS(md_eos(lucy, o), InvalidArgument);
  CHECK_THROWS_AS(md_eos(parse_potential("hard-disk"), EosOptions{}), InvalidArgument);
}

TEST_CASE("md enums: X_from_string inverts to_string and lists the names on a bad one", "[md]") {
  for (Thermostat t : {Thermostat::gaussian, Thermostat::rescale, Thermostat::none})
    CHECK(thermostat_from_string(to_string(t)) == t);
  for (Integrator i : {Integrator::rk4, Integrator::verlet}) CHECK(integrator_from_string(to_string(i)) == i);
  for (Ensemble e : {Ensemble::isokinetic, Ensemble::isoenergetic}) CHECK(ensemble_from_string(to_string(e)) == e);
  CHECK(integrator_from_string("RK4") == Integrator::rk4);  // any case, where unambiguous (issue 31)
  CHECK_THROWS_WITH(integrator_from_string("rk5"), Catch::Contains("rk4, verlet"));
  CHECK_THROWS_AS(thermostat_from_string(""), InvalidArgument);
  CHECK_THROWS_WITH(ensemble_from_string("nvt"), Catch::Contains("isoenergetic, isokinetic"));
}
