#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/sph/viscosity_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace ktc;

namespace {

struct Table4Row {
  double T, rate, eta_noneq, eta_eq;
};

std::vector<Table4Row> read_table4() {
  std::ifstream in(std::string(KTC_DATA_DIR) + "/table4_hoover_hess_1996.csv");
  std::vector<Table4Row> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    Table4Row r{};
    char c;
    ss >> r.T >> c >> r.rate >> c >> r.eta_noneq >> c >> r.eta_eq;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("hard disks: first-order eta, kappa and nD in closed form", "[chapman_enskog][analytic]") {
  for (double sigma : {1.0, 0.5})
    for (double T : {0.01, 1.0, 30.0}) {
      const TransportResult t = first_order_transport(HardSphere(2, sigma), T);
      REQUIRE(t.status == Status::ok);
      const double eta = std::sqrt(T / pi) / (2 * sigma);  // (1/2σ)(mkT/π)^{1/2}
      const double kappa = 2 / sigma * std::sqrt(T / pi);  // (2k/σ)(kT/πm)^{1/2}
      const double nD = std::sqrt(T / pi) / (2 * sigma);   // (1/2σ)(kT/πm)^{1/2}
      CHECK(std::abs(t.eta / eta - 1) <= 1e-10);
      CHECK(std::abs(t.kappa / kappa - 1) <= 1e-10);
      CHECK(std::abs(t.nD / nD - 1) <= 1e-10);
      CHECK(t.eta_error <= 1e-10 * t.eta);
    }
  // Mass enters as (m)^{1/2} in η and (m)^{-1/2} in κ.
  CollisionOptions heavy;
  heavy.mass = 4;
  const TransportResult t = first_order_transport(HardSphere(2, 1.0), 1.0, heavy);
  CHECK(std::abs(t.eta / (std::sqrt(4 / pi) / 2) - 1) <= 1e-10);
  CHECK(std::abs(t.kappa / (2 * std::sqrt(1 / (4 * pi))) - 1) <= 1e-10);
}

TEST_CASE("hard spheres: first-order eta = (5/16 sigma^2)(mkT/pi)^1/2", "[chapman_enskog][analytic]") {
  for (double sigma : {1.0, 2.0})
    for (double T : {0.1, 5.0}) {
      const TransportResult t = first_order_transport(HardSphere(3, sigma), T);
      REQUIRE(t.status == Status::ok);
      const double eta = 5.0 / (16 * sigma * sigma) * std::sqrt(T / pi);
      CHECK(std::abs(t.eta / eta - 1) <= 1e-10);
      CHECK(std::abs(t.kappa / (3.75 * eta) - 1) <= 1e-10);  // (m/k)κ/η = 15/4
      CHECK(std::abs(t.nD / (3.0 / (8 * sigma * sigma) * std::sqrt(T / pi)) - 1) <= 1e-10);
    }
  CHECK(first_order_eucken_ratio(2) == 4.0);
  CHECK(first_order_eucken_ratio(3) == 3.75);
}

TEST_CASE("inverse-power potentials: eta ~ T^(1/2 + (D-1)/n) exactly", "[chapman_enskog][analytic]") {
  // φ = ε(σ/r)^n: χ depends on b (E/ε)^{1/n}/σ only, so Q^(l) ∝ E^{−(D−1)/n}, Ω ∝ T^{1/2 − (D−1)/n}
  // and η = kT/(c Ω) ∝ T^{1/2 + (D−1)/n} (Chapman & Cowling §10.3 in 3D).
  for (int dim : {2, 3})
    for (double n : {6.0, 12.0}) {
      const Potential p = InversePower(dim, n, 1.0, 1.0);
      const TransportResult a = first_order_transport(p, 0.5), b = first_order_transport(p, 8.0);
      REQUIRE(a.status == Status::ok);
      REQUIRE(b.status == Status::ok);
      INFO("D = " << dim << ", n = " << n);
      CHECK(std::abs(b.eta / a.eta / std::pow(16.0, 0.5 + (dim - 1) / n) - 1) <= 1e-9);
      CHECK(std::abs(b.nD / a.nD / std::pow(16.0, 0.5 + (dim - 1) / n) - 1) <= 1e-8);
    }
}

TEST_CASE("overflow is reported, not returned as a number", "[chapman_enskog][errors]") {
  // At T = 1e300 the cross sections underflow (Q ∝ E^{−2}) and η overflows: status, not "ok".
  const TransportResult t = first_order_transport(Lucy(2, 1.0), 1e300);
  CHECK(t.status != Status::ok);
  // Through a shared table the bad row is flagged; the table's status is shared by all rows (it
  // is conservative: the value at T = 1 is still right).
  const auto rows = first_order_transport(Lucy(2, 1.0), std::vector<double>{1.0, 1e300});
  CHECK(rows[1].status != Status::ok);
  CHECK(std::abs(rows[0].eta / first_order_transport(Lucy(2, 1.0), 1.0).eta - 1) <= 1e-10);
}

TEST_CASE("every kernel: eta converges and its error estimate covers tightening", "[chapman_enskog][kernels]") {
  // The splines M4 and M6 have interior knots (breaks in b where the turning point crosses one).
  for (const char* name : {"hoover-posch", "m4", "m6", "wendland-c2", "wendland-c6", "gaussian"})
    for (int dim : {2, 3}) {
      const Potential p = parse_potential(name, dim);
      CollisionOptions a, b;
      a.rel_tol = 1e-7;
      b.rel_tol = 1e-11;
      const TransportResult x = first_order_transport(p, 1.0, a), y = first_order_transport(p, 1.0, b);
      INFO(p.spec());
      CHECK(x.status == Status::ok);
      CHECK(y.status == Status::ok);
      CHECK(std::abs(x.eta - y.eta) <= x.eta_error + y.eta_error);
      CHECK(y.eta_error <= 1e-11 * y.eta);
    }
}

TEST_CASE("Lucy 2D: eta(T) against Hoover & Hess Table 4, converged to 1e-9", "[chapman_enskog][lucy][paper]") {
  const Potential lucy = Lucy(2, 1.0);
  const auto table = read_table4();
  REQUIRE(table.size() == 7);
  CollisionOptions def, tight;
  tight.rel_tol = 1e-12;
  for (const auto& row : table) {
    const TransportResult a = first_order_transport(lucy, row.T, def), b = first_order_transport(lucy, row.T, tight);
    REQUIRE(a.status == Status::ok);
    REQUIRE(b.status == Status::ok);
    INFO("T = " << row.T << "  eta = " << a.eta << "  paper eta_EQ = " << row.eta_eq);
    CHECK(std::abs(a.eta - b.eta) <= 1e-9 * b.eta);       // converged
    CHECK(std::abs(a.eta - b.eta) <= a.eta_error + b.eta_error);  // error estimate honest
    CHECK(a.eta_error <= 1e-10 * a.eta);
    // The paper claims about 1 %; the largest difference is 2.7 % at T = 0.3 (0.2168 vs 0.211),
    // where the paper's own nonequilibrium value is 0.22. None exceeds 3 %.
    CHECK(std::abs(a.eta / row.eta_eq - 1) < 0.03);
  }
}

TEST_CASE("hard disks and spheres: first-order eta and kappa against the closed forms", "[chapman_enskog][literature]") {
  // Through the numerical chain (χ, Q, Ω for a hard core), against the textbook closed forms —
  // κ's Eucken factor and the Ω normalisation are checked, not assumed:
  // 2D (Gass 1971): η = (1/2σ)(mkT/π)^{1/2}, κ = (2k/σ)(kT/πm)^{1/2};
  // 3D (Chapman & Cowling, Eq. 10.21): η = (5/16σ²)(mkT/π)^{1/2}, κ = (75k/64σ²)(kT/πm)^{1/2}.
  const double sigma = 0.8, m = 1.7, T = 2.3;
  CollisionOptions o;
  o.mass = m;
  const TransportResult d2 = first_order_transport(HardSphere(2, sigma), T, o), d3 = first_order_transport(HardSphere(3, sigma), T, o);
  REQUIRE(d2.status == Status::ok);
  REQUIRE(d3.status == Status::ok);
  CHECK(d2.eta == Approx(1 / (2 * sigma) * std::sqrt(m * T / pi)).epsilon(1e-10));
  CHECK(d2.kappa == Approx(2 / sigma * std::sqrt(T / (pi * m))).epsilon(1e-10));
  CHECK(d3.eta == Approx(5 / (16 * sigma * sigma) * std::sqrt(m * T / pi)).epsilon(1e-10));
  CHECK(d3.kappa == Approx(75 / (64 * sigma * sigma) * std::sqrt(T / (pi * m))).epsilon(1e-10));
}

TEST_CASE("Lucy: corresponding states, eta_h(T) = h^(1 - 3D/2) eta_1(T h^D) at fixed m", "[chapman_enskog][scaling]") {
  // φ_h(r) = h^{−D} φ_1(r/h): χ depends on E h^D and b/h, so Q_h(E) = h^{D−1} Q_1(E h^D) and the
  // γ-integral gives η_h(T) = h^{1 − 3D/2} η_1(T h^D) (m = k = 1).
  for (int dim : {2, 3})
    for (double h : {0.5, 3.0}) {
      const double T = 0.7;
      const TransportResult direct = first_order_transport(Lucy(dim, h), T);
      const TransportResult mapped = first_order_transport(Lucy(dim, 1.0), T * std::pow(h, dim));
      const double expect = std::pow(h, 1 - 1.5 * dim) * mapped.eta;
      INFO("dim " << dim << " h " << h);
      CHECK(std::abs(direct.eta / expect - 1) <= 1e-9);
    }
}

TEST_CASE("Lucy: the paper's Table 1 (mass h^(-D-2), temperature h^(-D), viscosity h^(-2D))", "[chapman_enskog][scaling][paper]") {
  // Hoover & Hess Table 1: a system of range h and mass m_h corresponds to the h = 1 system with
  // mass m_h h^{D+2} at temperature T h^D, and η_h / η_1 = h^{−2D}.
  for (int dim : {2, 3})
    for (double h : {0.5, 3.0}) {
      const double T = 0.4, m = 1.0;
      CollisionOptions oh, o1;
      oh.mass = m;
      o1.mass = m * std::pow(h, dim + 2);
      const TransportResult direct = first_order_transport(Lucy(dim, h), T, oh);
      const TransportResult scaled = first_order_transport(Lucy(dim, 1.0), T * std::pow(h, dim), o1);
      INFO("dim " << dim << " h " << h);
      CHECK(std::abs(direct.eta / (std::pow(h, -2.0 * dim) * scaled.eta) - 1) <= 1e-9);
    }
}

TEST_CASE("Lucy: cold and hot limits of the first-order viscosity", "[chapman_enskog][limits]") {
  const Potential lucy = Lucy(2, 1.0);
  const ViscosityLimits L = viscosity_limits(lucy);
  CHECK(std::abs(L.cold - 1 / (2 * std::sqrt(pi))) < 1e-15);  // hard disks of diameter h
  // η/T^{1/2} approaches 1/(2√π) = 0.28209 from above as T → 0 (the soft wall sits inside h).
  double prev = 1e9;
  for (double T : {1e-2, 1e-4, 1e-6}) {
    const double c = first_order_transport(lucy, T).eta / std::sqrt(T);
    CHECK(c > L.cold);
    CHECK(c < prev);
    prev = c;
  }
  CHECK(std::abs(prev / L.cold - 1) < 0.01);
  // Hot: η/T^{5/2} → 2/(√π S); the approach is O(1/T).
  REQUIRE(std::isfinite(L.hot));
  CHECK(L.hot_error < 1e-10 * L.hot);
  const double c2 = first_order_transport(lucy, 1e2).eta / std::pow(1e2, 2.5);
  const double c3 = first_order_transport(lucy, 1e3).eta / std::pow(1e3, 2.5);
  CHECK(std::abs(c3 / L.hot - 1) < std::abs(c2 / L.hot - 1));
  CHECK(std::abs(c3 / L.hot - 1) < 2e-3);
}
