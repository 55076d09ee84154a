#include <ktc/dilute/cross_section.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ktc;

TEST_CASE("hard disks and spheres: Q^(l) in closed form", "[cross_section][analytic]") {
  // 2D: Q^(1) = 8σ/3, Q^(2) = 16σ/15 (cos χ = 2b²/σ² − 1 over the whole line).
  CHECK(std::abs(hard_sphere_cross_section(2, 1, 1.0) - 8.0 / 3) < 1e-15);
  CHECK(std::abs(hard_sphere_cross_section(2, 2, 1.0) - 16.0 / 15) < 1e-15);
  // 3D: Q^(1) = πσ², Q^(2) = 2πσ²/3.
  CHECK(std::abs(hard_sphere_cross_section(3, 1, 1.0) - pi) < 1e-15);
  CHECK(std::abs(hard_sphere_cross_section(3, 2, 1.0) - 2 * pi / 3) < 1e-15);
  for (int dim : {2, 3})
    for (double sigma : {1.0, 0.4}) {
      const Potential p = HardSphere(dim, sigma);
      for (double E : {1e-3, 1.0, 1e3}) {
        const CrossSectionResult q = cross_sections(p, E, 6);
        REQUIRE(q.status == Status::ok);
        for (int l = 1; l <= 6; ++l) {
          const double exact = hard_sphere_cross_section(dim, l, sigma);
          CHECK(std::abs(q.Q[l] / exact - 1) <= 1e-12);
          CHECK(q.error[l] <= 1e-11 * exact);
        }
      }
    }
}

TEST_CASE("2D inverse-square potential: Q^(1) and Q^(2) against the closed-form chi", "[cross_section][analytic]") {
  // φ = C/r²: χ = π(1 − b/√(b² + C/E)); with b = a sinh-free substitution the integrals are 1D
  // quadratures of a closed form, done here independently with a fine midpoint rule in
  // θ = atan(b/a), a = √(C/E): b = a tan θ, χ = π(1 − sin θ).
  const double C = 0.5;
  const Potential p = InversePower(2, 2.0, C, 1.0);
  for (double E : {0.1, 1.0, 10.0}) {
    const double a = std::sqrt(C / E);
    const int n = 200000;
    double q1 = 0, q2 = 0;
    for (int i = 0; i < n; ++i) {
      const double th = (i + 0.5) * (0.5 * pi) / n, chi = pi * (1 - std::sin(th));
      const double db = a / (std::cos(th) * std::cos(th)) * (0.5 * pi / n);
      q1 += 2 * (1 - std::cos(chi)) * db;
      q2 += 2 * std::sin(chi) * std::sin(chi) * db;
    }
    const CrossSectionResult q = cross_sections(p, E, 2);
    REQUIRE(q.status == Status::ok);
    CHECK(std::abs(q.Q[1] / q1 - 1) < 1e-8);  // the midpoint reference is good to ~1e-9
    CHECK(std::abs(q.Q[2] / q2 - 1) < 1e-8);
    // Q ∝ a = √(C/E): exact scaling between energies, to the library's own accuracy.
    const CrossSectionResult q4 = cross_sections(p, 4 * E, 2);
    CHECK(std::abs(q4.Q[2] / q.Q[2] - 0.5) < 1e-11);
  }
}

TEST_CASE("Lucy: cross sections on both sides of phi(0), errors honest under tightening", "[cross_section][lucy]") {
  const Potential lucy = Lucy(2, 1.0);
  const double phi0 = lucy.phi0();
  for (double E : {1e-6, 1e-2, 0.5, phi0 * (1 - 1e-6), phi0 * (1 + 1e-6), 2.0, 1e2, 1e4}) {
    CrossSectionOptions loose, tight;
    loose.rel_tol = 1e-9;
    tight.rel_tol = 1e-13;
    const CrossSectionResult a = cross_sections(lucy, E, 4, loose), b = cross_sections(lucy, E, 4, tight);
    REQUIRE(a.status == Status::ok);
    for (int l = 1; l <= 4; ++l) {
      CHECK(std::abs(a.Q[l] - b.Q[l]) <= a.error[l] + b.error[l]);
      CHECK(a.error[l] <= 1e-8 * a.Q[l]);
      CHECK(a.Q[l] > 0);
    }
  }
  // Continuity at φ(0): Q^(2) has a kink there, so Q(φ0(1 ± δ)) − Q(φ0) = O(δ).
  const double q_minus = cross_sections(lucy, phi0 * (1 - 1e-9), 2).Q[2];
  const double q_plus = cross_sections(lucy, phi0 * (1 + 1e-9), 2).Q[2];
  CHECK(std::abs(q_plus - q_minus) < 1e-8);
  // High energy: Q^(2) ≈ S/E² with S from the small-angle χ; E²Q^(2) converges like 1/E.
  const double s3 = 1e6 * cross_sections(lucy, 1e3, 2).Q[2], s4 = 1e8 * cross_sections(lucy, 1e4, 2).Q[2];
  CHECK(std::abs(s4 / s3 - 1) < 1e-2);
}

TEST_CASE("Lennard-Jones: orbiting impact parameters and bounded cross sections", "[cross_section][orbiting]") {
  const Potential lj = LennardJones(3);
  // Orbiting exists below E = 0.8ε (the maximum of F = φ + rφ'/2 = −20r⁻¹² + 8r⁻⁶).
  CHECK(orbits(lj, 0.5).b_orbit.size() == 1);
  CHECK(orbits(lj, 0.7999999).b_orbit.size() == 1);
  CHECK(orbits(lj, 0.8000001).b_orbit.empty());
  CHECK(orbits(lj, 0.8000001).b_ridge.size() >= 1);
  // At the orbiting b_c the radicand has a double root: F(r_c) = E with b_c² = r_c²(1 − φ/E).
  for (double E : {0.01, 0.3, 0.79}) {
    const double bc = orbits(lj, E).b_orbit.at(0);
    const DeflectionResult below = deflection(lj, E, bc * (1 - 1e-6)), above = deflection(lj, E, bc * (1 + 1e-6));
    CHECK(below.chi < -5);  // χ → −∞ logarithmically from both sides
    CHECK(above.chi < -3);
    CrossSectionOptions loose, tight;
    loose.rel_tol = 1e-7;
    tight.rel_tol = 1e-11;
    const CrossSectionResult a = cross_sections(lj, E, 2, loose), b = cross_sections(lj, E, 2, tight);
    REQUIRE(a.status == Status::ok);
    for (int l = 1; l <= 2; ++l) {
      CHECK(std::abs(a.Q[l] - b.Q[l]) <= a.error[l] + b.error[l]);
      // The logarithmic continuation past u = 14 limits the attainable accuracy near orbiting:
      // ~1e-10 relative well below the onset, ~1e-7 just below it (E = 0.79ε). The status says
      // so when a tighter target is asked for.
      CHECK(b.error[l] <= (E < 0.5 ? 1e-9 : 2e-7) * b.Q[l]);
    }
    if (b.error[2] > 10 * tight.rel_tol * b.Q[2]) CHECK(b.status == Status::max_intervals);
  }
}

TEST_CASE("cross sections: bad input is rejected", "[cross_section][errors]") {
  const Potential lucy = Lucy(2, 1.0);
  CHECK_THROWS_AS(cross_sections(lucy, 0.0, 2), InvalidArgument);
  CHECK_THROWS_AS(cross_sections(lucy, -1.0, 2), InvalidArgument);
  CHECK_THROWS_AS(cross_sections(lucy, std::nan(""), 2), InvalidArgument);
  CHECK_THROWS_AS(cross_sections(lucy, 1.0, 0), InvalidArgument);
  CHECK_THROWS_AS(cross_sections(lucy, 1.0, max_cross_section_order + 1), InvalidArgument);
  CrossSectionOptions bad;
  bad.rel_tol = 0;
  CHECK_THROWS_AS(cross_sections(lucy, 1.0, 2, bad), InvalidArgument);
  CHECK_THROWS_AS(hard_sphere_cross_section(4, 1, 1.0), InvalidArgument);
}
