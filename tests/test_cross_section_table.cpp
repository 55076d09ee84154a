#include <ktc/chapman_enskog.hpp>
#include <ktc/cross_section_table.hpp>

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
    const CrossSections d = cross_sections(lucy, E, 2);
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
    const CrossSections d = cross_sections(lj, E, 2, co);
    INFO("E = " << E);
    for (int l = 1; l <= 2; ++l) {
      CHECK(std::abs(tab.Q(l, E) - d.Q[l]) <= tab.error(l, E) + d.error[l]);
      CHECK(std::abs(tab.Q(l, E) / d.Q[l] - 1) <= 1e-6);
    }
  }
}

TEST_CASE("many temperatures through one table equal the direct path", "[table][chapman_enskog]") {
  const std::vector<double> T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};
  const Potential lucy = Lucy(2, 1.0);
  const auto one = first_order_transport(lucy, T, {}, 1);
  const auto two = first_order_transport(lucy, T, {}, 2);
  REQUIRE(one.size() == T.size());
  for (std::size_t i = 0; i < T.size(); ++i) {
    const Transport d = first_order_transport(lucy, T[i]);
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
  opt.rel_tol = 1e-6;
  const std::vector<double> T{1.0, 2.3, 10.0};
  const auto tab = first_order_transport(lj, T, opt, 2);
  for (std::size_t i = 0; i < T.size(); ++i) {
    const Transport d = first_order_transport(lj, T[i], opt);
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
