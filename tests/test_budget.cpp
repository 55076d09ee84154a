// Bounded work (docs/design.md, "Bounded work"): every run ends, within its budget, with its best
// value, an honest error and a status that says whether it converged.
#include <ktc/core/budget.hpp>
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/virial.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace ktc;

TEST_CASE("a tiny budget: status budget_exhausted and a value inside its stated error", "[budget][lj]") {
  const Potential lj = LennardJones(3);
  CollisionOptions full;
  full.rel_tol = 1e-8;
  const TransportResult ref = first_order_transport(lj, 1.0, full);
  REQUIRE(ref.status == Status::ok);
  CollisionOptions tiny = full;
  tiny.max_evaluations = 2'000'000;  // ~3 % of what 1e-8 needs
  const TransportResult t = first_order_transport(lj, 1.0, tiny);
  CHECK(t.status == Status::budget_exhausted);
  CHECK(t.evaluations <= 2 * tiny.max_evaluations);  // overshoot: the units of work in flight
  CHECK(t.eta_error > full.rel_tol * t.eta);         // it says it did not converge...
  CHECK(std::abs(t.eta - ref.eta) <= t.eta_error);   // ...and its error covers the truth
  CHECK(std::abs(t.kappa - ref.kappa) <= t.kappa_error);
}

TEST_CASE("a shared budget is honoured across many temperatures", "[budget][table]") {
  const Potential lj = LennardJones(3);
  CollisionOptions o;
  o.rel_tol = 1e-10;
  WorkBudget b(5'000'000);
  o.budget = &b;
  const auto r = first_order_transport(lj, std::vector<double>{1.0, 2.0}, o);
  REQUIRE(r.size() == 2);
  for (const TransportResult& t : r) CHECK(t.status == Status::budget_exhausted);
  CHECK(b.used() >= b.limit());
  CHECK(b.used() <= 4 * b.limit());
}

TEST_CASE("a shared budget is a hard cap: the overshoot is the unit of work in flight", "[budget][virial][faults]") {
  // issue 31 (g): 1000 temperatures on 2e7 Mayer evaluations did 8.9e7 — each temperature after
  // the budget ran out still made its first pass of B2 and B3.
  const Potential lucy = parse_potential("lucy");
  VirialOptions one;
  one.max_evaluations = 1;  // the least a B3 does: its first pass (B2's included), the unit in flight
  const long unit = third_virial(lucy, 0.3, one).evaluations;
  WorkBudget b(2'000'000);
  VirialOptions o;
  o.budget = &b;
  long done = 0, skipped = 0;
  for (int k = 0; k < 1000; ++k) {
    const double T = 0.3 * std::pow(10.0 / 0.3, k / 999.0);
    const VirialCoefficient b2 = second_virial(lucy, T, o), b3 = third_virial(lucy, T, o);
    done += b2.evaluations + b3.evaluations;
    if (b3.status == Status::budget_exhausted && b3.evaluations == 0) {
      ++skipped;
      CHECK(std::isnan(b3.value));
    }
  }
  CHECK(b.used() >= b.limit());
  CHECK(skipped > 0);
  CHECK(done <= b.limit() + 2 * unit + 4096);  // one unit in flight (and the Mayer counter's 4096 granularity)
}

TEST_CASE("catalogue: every potential in 2D and 3D at the app's defaults stays within the default budget",
          "[budget][catalogue]") {
  // ktc-viscosity's defaults: Table 4's temperatures, rtol 1e-10, first order. The hard-core and
  // closed-form entries cost nothing; Lennard-Jones is the one that may exhaust the budget (its
  // T = 0.01 … 0.03 rows), and then must report so. Checked by evaluation counts, not by time.
  const std::vector<double> T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};
  for (const PotentialInfo& info : potential_catalogue()) {
    if (info.name == "lennard-jones" || info.name == "mie") continue;  // covered above and by the app test (exit 3); mie's default is 12-6
    if (info.name == "table") continue;          // needs a file: test_tabulated_potential.cpp
    for (int dim : {2, 3}) {
      const Potential p = parse_potential(info.name + ":dim=" + std::to_string(dim), dim);
      INFO(p.spec());
      CollisionOptions two;
      two.threads = 2;
      const auto r = first_order_transport(p, T, two);
      for (const TransportResult& t : r) {
        CHECK(t.evaluations <= default_max_evaluations);
        CHECK(t.status == Status::ok);
      }
    }
  }
}

TEST_CASE("B3 under a tiny budget: budget_exhausted, and the value inside its stated error", "[budget][virial]") {
  const Potential disks = HardSphere(2, 1.0);  // f jumps at σ: the costliest B3 of the catalogue
  const VirialCoefficient full = third_virial(disks, 1.0);
  REQUIRE(full.status == Status::ok);
  VirialOptions tiny;
  tiny.max_evaluations = 200'000;  // ~2 % of what the default target needs
  const VirialCoefficient b = third_virial(disks, 1.0, tiny);
  CHECK(b.status == Status::budget_exhausted);
  CHECK(std::abs(b.value - full.value) <= b.error);
}
