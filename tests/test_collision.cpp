#include <ktc/dilute/collision.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace ktc;

namespace {

struct LjRow {
  double T, o22, o11;
  std::string note;
};

std::vector<LjRow> read_lj_table() {
  std::ifstream in(std::string(KTC_DATA_DIR) + "/lj_omega_monchick_mason.csv");
  std::vector<LjRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f[4];
    for (auto& x : f) std::getline(ss, x, ',');
    rows.push_back({std::stod(f[0]), std::stod(f[1]), std::stod(f[2]), f[3]});
  }
  return rows;
}

/// Half a unit in the last printed digit of a value printed with `sig` significant digits.
double half_unit(double v, int sig) { return 0.5 * std::pow(10.0, std::floor(std::log10(v)) - (sig - 1)); }

}  // namespace

TEST_CASE("hard disks and spheres: reduced collision integrals are exactly 1", "[collision][analytic]") {
  for (int dim : {2, 3})
    for (double T : {0.1, 2.0}) {
      const Potential p = HardSphere(dim, 1.0);
      const CollisionIntegralResult c = collision_integrals(p, T, 3, 4);
      REQUIRE(c.status == Status::ok);
      for (int l = 1; l <= 3; ++l)
        for (int s = 1; s <= 4; ++s) {
          const double h = hard_sphere_omega(dim, l, s, T, 1.0);
          CHECK(std::abs(c.omega(l, s) / h - 1) <= 1e-10);
          CHECK(c.omega_error(l, s) <= 1e-10 * h);
        }
    }
  // 2D: Ω^(1,1) = Ω^(2,2) = σ (kT/m)^{1/2} for hard disks.
  CHECK(std::abs(hard_sphere_omega(2, 1, 1, 2.0, 1.0) - std::sqrt(2.0)) < 1e-15);
  CHECK(std::abs(hard_sphere_omega(2, 2, 2, 2.0, 1.0) - std::sqrt(2.0)) < 1e-15);
}

TEST_CASE("Lennard-Jones 12-6: Omega(2,2)* and Omega(1,1)* against Monchick-Mason", "[collision][lj][slow]") {
  const Potential lj = LennardJones(3);
  const auto table = read_lj_table();
  REQUIRE(table.size() >= 10);
  CollisionOptions loose, tight;
  // 1e-6: near the attainable accuracy at T* = 0.5, where cross sections just below the orbiting
  // onset (E ≈ 0.8ε) are limited to ~1e-7 by the logarithmic continuation (test_cross_section).
  loose.rel_tol = 1e-4;
  tight.rel_tol = 1e-6;
  for (double T : {0.5, 1.0, 2.0, 5.0, 10.0}) {
    const LjRow* row = nullptr;
    for (const auto& r : table)
      if (r.T == T) row = &r;
    REQUIRE(row != nullptr);
    const CollisionIntegralResult a = collision_integrals(lj, T, 2, 2, loose, {{1, 1}, {2, 2}});
    const CollisionIntegralResult b = collision_integrals(lj, T, 2, 2, tight, {{1, 1}, {2, 2}});
    REQUIRE(a.status == Status::ok);
    REQUIRE(b.status == Status::ok);
    const double h11 = hard_sphere_omega(3, 1, 1, T, 1.0), h22 = hard_sphere_omega(3, 2, 2, T, 1.0);
    const double o11 = b.omega(1, 1) / h11, o22 = b.omega(2, 2) / h22;
    // Our own convergence: tightening 1e-4 → 1e-6 moves each value by less than the loose error.
    CHECK(std::abs(a.omega(1, 1) - b.omega(1, 1)) <= a.omega_error(1, 1));
    CHECK(std::abs(a.omega(2, 2) - b.omega(2, 2)) <= a.omega_error(2, 2));
    CHECK(b.omega_error(2, 2) <= 1e-6 * b.omega(2, 2));
    constexpr int sig = 4;
    INFO("T* = " << T << "  ours: O22* = " << o22 << ", O11* = " << o11 << "  table: " << row->o22 << ", "
                 << row->o11);
    // Ω^(1,1)* agrees with the table to its printed digits everywhere tested.
    CHECK(std::abs(o11 - row->o11) <= half_unit(row->o11, sig) + 1e-9);
    if (T == 0.5) {
      // Documented discrepancy: at T* = 0.5 the table's Ω^(2,2)* = 2.284 is 1.2e-3 below our
      // converged 2.285229 (stable to 1e-6 under tightening, above; 2.2852292 at 1e-7) — outside its rounding.
      CHECK(std::abs(o22 - 2.285229) < 1e-6);
      CHECK(std::abs(o22 - row->o22) > half_unit(row->o22, sig));
      CHECK(std::abs(o22 - row->o22) < 2e-3);
    } else {
      CHECK(std::abs(o22 - row->o22) <= half_unit(row->o22, sig) + 1e-9);
    }
  }
}

TEST_CASE("collision integrals: bad input is rejected", "[collision][errors]") {
  const Potential lucy = Lucy(2, 1.0);
  CHECK_THROWS_AS(collision_integrals(lucy, 0.0, 2, 2), InvalidArgument);
  CHECK_THROWS_AS(collision_integrals(lucy, std::nan(""), 2, 2), InvalidArgument);
  CHECK_THROWS_AS(collision_integrals(lucy, 1.0, 0, 2), InvalidArgument);
  CHECK_THROWS_AS(collision_integrals(lucy, 1.0, 2, 0), InvalidArgument);
  CHECK_THROWS_AS(collision_integrals(lucy, 1.0, 2, 2, {}, {{3, 1}}), InvalidArgument);
  const CollisionIntegralResult c = collision_integrals(HardSphere(2, 1.0), 1.0, 1, 1);
  CHECK_THROWS_AS(c.omega(2, 2), InvalidArgument);
  CollisionOptions bad;
  bad.mass = -1;
  CHECK_THROWS_AS(collision_integrals(lucy, 1.0, 2, 2, bad), InvalidArgument);
}
