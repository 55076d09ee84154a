#include <ktc/bird/bird.hpp>
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/bird/chi_table.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace ktc;

namespace {

/// A modest table for the tests (the apps use the 1024 × 512 default).
ChiTable small_table(const Potential& p, double E_min, double E_max) {
  ChiTableOptions o;
  o.energy_nodes = 384;
  o.b_nodes = 192;
  o.abs_tol = 1e-5;
  o.threads = 2;
  return ChiTable(p, E_min, E_max, o);
}

}  // namespace

TEST_CASE("chi table: worst error on random points stays below its bound, both sides of phi(0)", "[bird][chi_table]") {
  for (const char* spec : {"lucy", "lucy:dim=3", "wendland-c4"}) {
    const Potential p = parse_potential(spec);
    const ChiTable t = small_table(p, 1e-5, 300);
    INFO(spec << ": bound " << t.error_bound() << ", exact cells " << t.exact_cell_fraction());
    CHECK(t.error_bound() > 0);
    CHECK(t.error_bound() <= 4e-5);
    CHECK(t.exact_cell_fraction() < 0.05);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    for (int k = 0; k < 4000; ++k) {
      double E;
      switch (k % 4) {
        case 0: E = std::exp(std::log(1e-5) + u(rng) * std::log(300 / 1e-5)); break;  // whole range
        case 1: E = p.phi0() * (1 + (u(rng) - 0.5) * 2e-3); break;                   // at the barrier top
        case 2: E = 1e-5 * (1 + 20 * u(rng)); break;                                  // cold edge
        default: E = 300 * (1 - 0.5 * u(rng)); break;                                 // hot edge
      }
      const double b = u(rng) * t.b_max();
      worst = std::max(worst, std::abs(t.chi(E, b) - deflection(p, E, b).chi));
    }
    INFO("worst " << worst);
    CHECK(worst <= t.error_bound());
  }
}

TEST_CASE("chi table: exact outside its range, closed form for hard disks, bad input", "[bird][chi_table]") {
  const Potential lucy = parse_potential("lucy");
  const ChiTable t = small_table(lucy, 0.01, 10);
  for (double E : {1e-4, 50.0, lucy.phi0()}) {
    bool exact = false;
    const double c = t.chi(E, 0.3, &exact);
    CHECK(exact);
    CHECK(c == deflection(lucy, E, 0.3, {1e-10, 200}).chi);
  }
  CHECK(t.chi(1.0, 1.5) == 0);
  CHECK(t.chi(1.0, -0.3) == t.chi(1.0, 0.3));
  const ChiTable hd(parse_potential("hard-disk"), 0.01, 10);
  CHECK(hd.closed_form());
  CHECK(hd.chi(1.0, 0.5) == Approx(2 * std::acos(0.5)).epsilon(1e-15));
  CHECK_THROWS_AS(ChiTable(parse_potential("lennard-jones"), 0.01, 10), InvalidArgument);
  CHECK_THROWS_AS(ChiTable(lucy, 10, 1), InvalidArgument);
  CHECK_THROWS_AS(ChiTable(lucy, 0, 1), InvalidArgument);
}

TEST_CASE("equilibrium chain: expectation is the first Chapman-Enskog eta and kappa (3 standard errors)",
          "[bird][equilibrium]") {
  struct Case {
    const char* spec;
    double T;
  };
  for (const Case c : {Case{"lucy", 0.03}, Case{"lucy", 1.0}, Case{"lucy", 10.0}, Case{"hard-disk", 1.0},
                       Case{"lucy:dim=3", 1.0}}) {
    const Potential p = parse_potential(c.spec);
    const ChiTable t = small_table(p, 1e-4 * c.T, 40 * c.T);
    BirdOptions o;
    o.particles = 20000;
    o.collisions = 400000;
    o.seed = 7;
    const BirdEquilibriumResult r = bird_equilibrium(t, c.T, o);
    const TransportResult q = first_order_transport(p, c.T);
    INFO(c.spec << " T = " << c.T << ": eta " << r.eta << " ± " << r.eta_error << " vs " << q.eta << "; kappa "
                << r.kappa << " ± " << r.kappa_error << " vs " << q.kappa);
    REQUIRE(r.status == Status::ok);
    CHECK(std::abs(r.eta - q.eta) < 3 * r.eta_error);
    CHECK(std::abs(r.kappa - q.kappa) < 3 * r.kappa_error);
    CHECK(r.eta_error < 0.01 * r.eta);
    // Conservation: every collision to rounding, and the population as a whole.
    CHECK(r.max_energy_error < 1e-14);
    CHECK(std::abs(r.energy_drift) < 1e-11);
    CHECK(r.momentum_drift < 1e-12);
    CHECK(r.collisions >= o.collisions - o.collisions / 64);
  }
}

TEST_CASE("equilibrium chain: deterministic for a seed, different for another", "[bird][equilibrium]") {
  const Potential p = parse_potential("lucy");
  const ChiTable t = small_table(p, 1e-4, 40);
  BirdOptions o;
  o.particles = 2000;
  o.collisions = 20000;
  const BirdEquilibriumResult a = bird_equilibrium(t, 1.0, o), b = bird_equilibrium(t, 1.0, o);
  CHECK(a.eta == b.eta);
  CHECK(a.kappa == b.kappa);
  o.seed = 2;
  CHECK(bird_equilibrium(t, 1.0, o).eta != a.eta);
  CHECK_THROWS_AS(bird_equilibrium(t, -1.0, o), InvalidArgument);
  o.particles = 1;
  CHECK_THROWS_AS(bird_equilibrium(t, 1.0, o), InvalidArgument);
  o.particles = 100;
  o.blocks = 1;
  CHECK_THROWS_AS(bird_equilibrium(t, 1.0, o), InvalidArgument);
}

TEST_CASE("homogeneous shear of hard disks tends to the converged Boltzmann viscosity, not the first order",
          "[bird][shear][long]") {
  // At 2ε̇/Γ₁ = 0.1 (ε̇ ≈ 0.05 of the stress relaxation rate) the nonlinear effects are below 0.3 %;
  // the converged factor is 1.02197 (ktc/dilute/sonine_transport.hpp), so the first order is 2.2 % low.
  const Potential hd = parse_potential("hard-disk");
  const ChiTable t(hd, 1e-4, 40);
  BirdShearOptions o;
  o.bird.particles = 2000;
  o.bird.collisions = 40000000;
  o.bird.seed = 3;
  const BirdShearResult r = bird_shear(t, 1.0, 0.1, o);
  const double first = first_order_transport(hd, 1.0).eta;
  const int N = 11;
  const double converged =
      sonine_transport(hard_sphere_collision_integrals(2, 1.0, sonine_lmax(2, N), sonine_smax(2, N), 1.0), N).eta.at(N);
  INFO("eta " << r.eta << " ± " << r.eta_error << ", first " << first << ", converged " << converged);
  REQUIRE(r.status == Status::ok);
  CHECK(std::abs(r.eta - converged) < 3 * r.eta_error);
  CHECK(r.eta - first > 3 * r.eta_error);
  CHECK(r.block_relaxation_times > 10);
  CHECK(r.pxy_over_p < 0);
  CHECK(static_cast<double>(r.majorant_misses) <= 1e-6 * static_cast<double>(r.candidates));
}

TEST_CASE("homogeneous shear: shear thinning at the paper's T = 0.01 rate, bad input", "[bird][shear]") {
  // Lucy at T = 0.01 and 2ε̇/Γ₁ = 0.2 (Table 4): the viscosity is below its zero-rate value.
  const Potential lucy = parse_potential("lucy");
  const ChiTable t = small_table(lucy, 1e-6, 0.4);
  BirdShearOptions o;
  o.bird.particles = 1000;
  o.bird.collisions = 4000000;
  const BirdShearResult fast = bird_shear(t, 0.01, 0.8, o), slow = bird_shear(t, 0.01, 0.2, o);
  INFO("rate 0.8: " << fast.eta << " ± " << fast.eta_error << "; rate 0.2: " << slow.eta << " ± " << slow.eta_error);
  CHECK(slow.eta - fast.eta > 3 * std::hypot(slow.eta_error, fast.eta_error));
  CHECK(fast.normal_stress > slow.normal_stress);
  CHECK_THROWS_AS(bird_shear(t, 0.01, 0.0, o), InvalidArgument);
  o.step = -1;
  CHECK_THROWS_AS(bird_shear(t, 0.01, 0.2, o), InvalidArgument);
}

TEST_CASE("Bird's production is never shorter than asked: whole blocks covering it, at most a sixteenth more",
          "[bird][faults]") {
  // issue 31: the blocks were per = ⌊items/nfine⌋ long, so 1000 collisions in 16 blocks counted 512
  // and a shear of 10⁴ expected collisions ran 128 of its 200 steps.
  const Potential p = parse_potential("lucy");
  const ChiTable t = small_table(p, 1e-4, 40);
  for (long c : {1000L, 1001L, 40000L}) {
    BirdOptions o;
    o.particles = 200, o.collisions = c;
    const BirdEquilibriumResult r = bird_equilibrium(t, 1.0, o);
    INFO(c << " asked, " << r.collisions << " counted");
    CHECK(r.collisions >= c);
    CHECK(r.collisions <= c + c / 16);
  }
  BirdShearOptions s;
  s.bird.particles = 200, s.bird.collisions = 10000, s.bird.equilibration = 0;
  const BirdShearResult r = bird_shear(t, 1.0, 0.1, s);
  const double per_step = 0.5 * 200 * s.step;  // expected collisions per step, N·step/2
  const double expected = per_step * static_cast<double>(r.production_steps);
  INFO(r.production_steps << " production steps, " << r.collisions << " collisions");
  CHECK(expected >= 10000);
  CHECK(expected <= 10000 + 10000 / 16);
  CHECK(r.steps == r.production_steps);  // no equilibration asked
  CHECK(std::abs(static_cast<double>(r.collisions) - expected) < 4 * std::sqrt(expected));  // a Poisson count
}

TEST_CASE("bird_chi_table: energies 1e-4 kT_min ... 40 kT_max in the caller's units", "[bird]") {
  const Potential hp = parse_potential("hp:sigma=3.4e-10,eps=1.6e-21");
  ChiTableOptions o;
  o.energy_nodes = 64, o.b_nodes = 32;
  const double k = 1.380649e-23;
  const ChiTable t = bird_chi_table(hp, 100, 300, k, o);
  CHECK(t.E_min() == Approx(1e-4 * k * 100).epsilon(1e-15));
  CHECK(t.E_max() == Approx(40 * k * 300).epsilon(1e-15));
  CHECK_THROWS_AS(bird_chi_table(hp, 300, 100, k, o), InvalidArgument);
  CHECK_THROWS_AS(bird_chi_table(hp, 0, 100, k, o), InvalidArgument);
  CHECK_THROWS_AS(bird_chi_table(hp, 1, 2, -1, o), InvalidArgument);
}
