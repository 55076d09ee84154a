#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dilute/cross_section_table.hpp>

#include "dilute/table_truncation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace ktc;

TEST_CASE("cross-section table: interpolant against direct cross sections", "[table]") {
  const Potential lucy = Lucy(2, 1.0);
  CrossSectionTableOptions opt;
  opt.rel_tol = 1e-11;
  opt.controlled = {2};
  const CrossSectionTable tab(lucy, 1e-6, 300.0, 2, opt);
  REQUIRE(tab.status() == Status::ok);
  CHECK(tab.panels() >= 3);
  const double phi0 = lucy.phi0();
  // Points off the nodes, both sides of φ(0) and close to it.
  for (double E : {1.3e-6, 7e-5, 0.013, 0.5, phi0 * (1 - 1e-5), phi0 * (1 - 1e-9), phi0, phi0 * (1 + 1e-7), 1.9, 2.7,
                   33.0, 290.0}) {
    const CrossSectionResult d = cross_sections(lucy, E, 2);
    const double q = tab.Q(2, E), e = tab.error(2, E);
    INFO("E = " << E);
    CHECK(std::abs(q - d.Q[2]) <= e + d.error[2]);
    CHECK(std::abs(q / d.Q[2] - 1) <= 1e-10);
    // Q^(1) is carried along uncontrolled: its error estimate still covers the difference.
    CHECK(std::abs(tab.Q(1, E) - d.Q[1]) <= tab.error(1, E) + d.error[1]);
  }
  CHECK_THROWS_AS(tab.Q(2, 1e-7), InvalidArgument);
  CHECK_THROWS_AS(tab.Q(2, 400.0), InvalidArgument);
  CHECK_THROWS_AS(tab.Q(3, 1.0), InvalidArgument);
}

TEST_CASE("cross-section table: Lennard-Jones across the orbiting onset", "[table][lj]") {
  const Potential lj = LennardJones(3);
  CrossSectionTableOptions opt;
  opt.rel_tol = 1e-7;
  const CrossSectionTable tab(lj, 0.05, 50.0, 2, opt);
  for (double E : {0.07, 0.4, 0.79, 0.7999, 0.8001, 0.85, 3.3, 41.0}) {
    CrossSectionOptions co;
    co.rel_tol = 1e-9;
    const CrossSectionResult d = cross_sections(lj, E, 2, co);
    INFO("E = " << E);
    for (int l = 1; l <= 2; ++l) {
      CHECK(std::abs(tab.Q(l, E) - d.Q[l]) <= tab.error(l, E) + d.error[l]);
      CHECK(std::abs(tab.Q(l, E) / d.Q[l] - 1) <= 1e-6);
    }
  }
}

// Just below the orbiting onset E_b = 0.8 the Q values' own error estimates grow a thousandfold
// (1e-8 at E = (1 − 3e-6) E_b, right to 5e-12), so the noise floor once accepted the panel
// [E_b/2, E_b] at 33 points: Q^(1) off by up to 1.8e-10 against a 1e-11 target, its stated error
// 2.3e-9 — honest, but enough to make an LJ binary's Ω(1,1) max_intervals on its defaults at
// T* ≤ 2. The panel is now graded toward the onset: below E_b the table meets its target itself,
// checked against direct cross sections at 1e-14 (an independent b-quadrature per point).
TEST_CASE("cross-section table: graded toward an orbiting onset: Q^(1) meets a tight target below it", "[table][lj]") {
  const Potential lj = LennardJones(3);
  CrossSectionTableOptions opt;
  opt.rel_tol = 1e-11;
  opt.controlled = {1, 2};
  const CrossSectionTable tab(lj, 0.3, 1.2, 2, opt);
  REQUIRE(tab.status() == Status::ok);
  CrossSectionOptions tight;
  tight.rel_tol = 1e-14;
  for (double f : {0.55, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 0.997}) {
    const double E = f * 0.8;
    const CrossSectionResult d = cross_sections(lj, E, 1, tight);
    INFO("E/E_b = " << f);
    CHECK(std::abs(tab.Q(1, E) / d.Q[1] - 1) <= opt.rel_tol);
    CHECK(tab.error(1, E) <= 10 * opt.rel_tol * tab.Q(1, E));
    CHECK(std::abs(tab.Q(1, E) - d.Q[1]) <= tab.error(1, E) + d.error[1]);
  }
}

// Units must not change a table (issue 31): LJ argon in SI ended max_intervals, 9 panels, where the
// same table in reduced units was ok with 11 — an absolute floor on the panel variable √|E − E_b|
// stopped the SI panels from splitting. The same potential in units with ε = 1e-21, σ = 1e-10
// must give the same panels, the same status and Q scaled by σ². [long]: 2 × 6.7e8 evaluations.
TEST_CASE("cross-section table: the same panels in SI-sized and reduced units", "[table][lj][units][long]") {
  const double eps = 1e-21, sigma = 1e-10;
  CrossSectionTableOptions opt;
  opt.rel_tol = 1e-9;
  opt.controlled = {1, 2};
  opt.threads = 2;
  const CrossSectionTable reduced(LennardJones(3), 3.13189e-4, 45.0, 2, opt);
  const CrossSectionTable si(LennardJones(3, eps, sigma), 3.13189e-4 * eps, 45.0 * eps, 2, opt);
  CHECK(reduced.status() == Status::ok);
  CHECK(si.status() == reduced.status());
  CHECK(si.panels() == reduced.panels());
  for (double E : {1e-3, 0.5, 0.8001, 3.0, 40.0})
    for (int l = 1; l <= 2; ++l) {
      INFO("E = " << E << ", l = " << l);
      CHECK(std::abs(si.Q(l, E * eps) / (sigma * sigma * reduced.Q(l, E)) - 1) <=
            reduced.error(l, E) / reduced.Q(l, E) + si.error(l, E * eps) / si.Q(l, E * eps));
    }
}

TEST_CASE("many temperatures through one table equal the direct path", "[table][chapman_enskog]") {
  const std::vector<double> T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};
  const Potential lucy = Lucy(2, 1.0);
  CollisionOptions two_threads;
  two_threads.threads = 2;
  const auto one = first_order_transport(lucy, T, {});
  const auto two = first_order_transport(lucy, T, two_threads);
  REQUIRE(one.size() == T.size());
  for (std::size_t i = 0; i < T.size(); ++i) {
    const TransportResult d = first_order_transport(lucy, T[i]);
    INFO("T = " << T[i]);
    CHECK(one[i].status == Status::ok);
    CHECK(std::abs(one[i].eta / d.eta - 1) <= 1e-10);
    CHECK(std::abs(one[i].eta - d.eta) <= one[i].eta_error + d.eta_error);
    CHECK(one[i].eta_error <= 1e-10 * one[i].eta);
    CHECK(one[i].eta == two[i].eta);  // independent of the thread count
    CHECK(one[i].kappa == two[i].kappa);
  }
  // Hard disks through the table: exact.
  const auto hd = first_order_transport(HardSphere(2, 1.0), {0.5, 2.0});
  CHECK(std::abs(hd[1].eta / (0.5 * std::sqrt(2.0 / pi)) - 1) <= 1e-10);
  CHECK_THROWS_AS(first_order_transport(lucy, std::vector<double>{}), InvalidArgument);
  CHECK_THROWS_AS(first_order_transport(lucy, std::vector<double>{1.0, -1.0}), InvalidArgument);
}

TEST_CASE("Lennard-Jones viscosity through the table equals the direct path", "[table][lj]") {
  const Potential lj = LennardJones(3);
  CollisionOptions opt;
  opt.rel_tol = 1e-6, opt.threads = 2;
  const std::vector<double> T{1.0, 2.3, 10.0};
  const auto tab = first_order_transport(lj, T, opt);
  for (std::size_t i = 0; i < T.size(); ++i) {
    const TransportResult d = first_order_transport(lj, T[i], opt);
    INFO("T* = " << T[i]);
    CHECK(tab[i].status == Status::ok);
    CHECK(std::abs(tab[i].eta - d.eta) <= tab[i].eta_error + d.eta_error);
    CHECK(tab[i].eta_error <= 1e-6 * tab[i].eta);
  }
}

TEST_CASE("cross-section table: bad input", "[table][errors]") {
  const Potential lucy = Lucy(2, 1.0);
  CHECK_THROWS_AS(CrossSectionTable(lucy, 0.0, 1.0, 2), InvalidArgument);
  CHECK_THROWS_AS(CrossSectionTable(lucy, 2.0, 1.0, 2), InvalidArgument);
  CHECK_THROWS_AS(CrossSectionTable(lucy, 0.1, 1.0, 0), InvalidArgument);
  CrossSectionTableOptions bad;
  bad.controlled = {3};
  CHECK_THROWS_AS(CrossSectionTable(lucy, 0.1, 1.0, 2, bad), InvalidArgument);
  // A table that does not cover the energies a temperature needs is refused.
  const CrossSectionTable tab(lucy, 0.1, 10.0, 2);
  CHECK_THROWS_AS(collision_integrals(tab, 1.0, 2, 2), InvalidArgument);
}

namespace {

/// The largest |f − p| over a fine grid of [−1, 1], p the Chebyshev interpolant of f at n Lobatto
/// points (from detail::chebyshev_coefficients, the table's own fit).
double interpolation_error(double (*f)(double), int n, std::vector<double>& coef) {
  std::vector<double> values(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) values[static_cast<std::size_t>(j)] = f(std::cos(pi * j / (n - 1)));
  coef = detail::chebyshev_coefficients(values);
  double worst = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = -1 + 2.0 * i / 4000, theta = std::acos(t);
    double p = 0;
    for (std::size_t k = 0; k < coef.size(); ++k) p += coef[k] * std::cos(static_cast<double>(k) * theta);
    worst = std::max(worst, std::abs(f(t) - p));
  }
  return worst;
}

double x2_log_x(double t) {  // x² ln x at the break x = 0 (t = −1), as next to an orbiting onset
  const double x = 0.5 * (1 + t);
  return x > 0 ? x * x * std::log(x) : 0.0;
}
double x3_log_x(double t) { const double x = 0.5 * (1 + t); return x > 0 ? x * x * x * std::log(x) : 0.0; }
double runge(double t) { return 1 / (1 + 4 * t * t); }  // poles at ±i/2: |c_k| ~ 1.618^{−k}

}  // namespace

TEST_CASE("table truncation estimate: algebraic and geometric series", "[table][analytic]") {
  std::vector<double> c;
  for (int n : {17, 33, 65}) {
    for (auto f : {x2_log_x, x3_log_x}) {
      const double truth = interpolation_error(f, n, c);
      const detail::TruncationError onset = detail::truncation_error(c, true, true);
      INFO("n = " << n << ", true error " << truth << ", estimate " << onset.value << ", tail " << onset.decides);
      // The onset estimate bounds the true error (the bare tail does not at 33 and 65 points) and
      // is within a factor 30 of it (the upper half of the series, the bound before, was 100 …
      // 1e5 times the error of Lennard-Jones's panels at the onset).
      CHECK(onset.value >= truth);
      CHECK(onset.value <= 30 * truth);
    }
    // A series that converges geometrically (at 17 points indistinguishable from an algebraic
    // one): bounded too, within the same factor (measured 24 … 30; 5 … 7 above).
    const double truth = interpolation_error(runge, n, c);
    const detail::TruncationError e = detail::truncation_error(c, true, true);
    INFO("n = " << n << ", geometric: true error " << truth << ", estimate " << e.value);
    CHECK(e.value >= truth);
    CHECK(e.value <= 30 * truth);
  }
}
