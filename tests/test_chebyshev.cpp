// Chebyshev series (ktc/core/chebyshev.hpp): Clenshaw's value and derivative against the closed form of
// T_k, the cancellation-free increment against an independent closed form (Lucy's divided
// difference) where the plain difference of values loses most of its digits.
#include <ktc/core/chebyshev.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/potential/tabulated_potential.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <variant>
#include <vector>

using namespace ktc;

TEST_CASE("chebyshev: value and derivative of T_3 + 2 T_1 − 1 on [0, 2]", "[chebyshev]") {
  const ChebyshevSeries s({-1, 2, 0, 1}, 2.0);
  CHECK(s.degree() == 3);
  for (double r : {0.0, 0.25, 0.9, 1.0, 1.7, 2.0}) {
    const double x = r - 1;  // 2r/R − 1 with R = 2
    CHECK(s.value(r) == Approx(4 * x * x * x - 3 * x + 2 * x - 1).margin(1e-15));
    CHECK(s.derivative(r) == Approx(12 * x * x - 3 + 2).margin(1e-14));  // dx/dr = 1
  }
}

TEST_CASE("chebyshev: the increment is the difference of values for large steps", "[chebyshev]") {
  const ChebyshevSeries s({0.5, -0.3, 0.2, 0.1, -0.05, 0.02, 0.01}, 1.5);
  for (double r0 : {0.0, 0.3, 1.1})
    for (double dr : {0.4, 0.1, -0.2}) {
      if (r0 + dr < 0) continue;
      CHECK(s.increment(r0, dr) == Approx(s.value(r0 + dr) - s.value(r0)).margin(1e-15));
    }
  CHECK(s.increment(0.7, 0.0) == 0.0);
  CHECK(ChebyshevSeries({3.0}, 1.0).increment(0.2, 0.1) == 0.0);  // a constant
}

TEST_CASE("chebyshev: tiny increments keep their digits (a table of Lucy's phi against Lucy's own)", "[chebyshev]") {
  const Lucy lucy(2, 1);
  std::vector<double> r, phi;
  for (int i = 0; i <= 400; ++i) r.push_back(i / 400.0), phi.push_back(lucy.phi(i / 400.0));
  TabulatedPotentialInfo info;
  const Potential t = tabulated_potential(r, phi, 2, &info);
  REQUIRE(std::holds_alternative<ChebyshevPotential>(t.variant()));
  const auto& c = std::get<ChebyshevPotential>(t.variant());
  CHECK(info.chebyshev_degree == 4);  // Lucy is a quartic: the lowest degree tried fits it
  for (double r0 : {0.05, 0.3, 0.77})
    for (double dr : {1e-3, 1e-7, 1e-11}) {
      const double exact = lucy.phi_increment(r0, dr), inc = c.phi_increment(r0, dr);
      const double plain = c.phi(r0 + dr) - c.phi(r0);
      INFO("r0 " << r0 << " dr " << dr << ": increment " << inc << ", closed form " << exact << ", plain " << plain);
      CHECK(std::abs(inc / exact - 1) < 1e-12);
      if (dr <= 1e-11) CHECK(std::abs(plain / exact - 1) > 1e-9);  // what the increment is for
    }
  CHECK(c.phi_increment(0.9, 0.2) == Approx(-c.phi(0.9)).margin(1e-15));  // across the range
}
