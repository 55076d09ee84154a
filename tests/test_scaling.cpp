#include <ktc/bird/bird.hpp>
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/sph/scaling.hpp>
#include <ktc/dilute/virial.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ktc;

TEST_CASE("corresponding states: a range-h system equals the mapped h = 1 system", "[scaling][paper]") {
  // Direct computation with range h and mass m, against the h = 1 system at the mapped
  // temperature and mass (Table 1), mapped back.
  for (int dim : {2, 3})
    for (double h : {0.5, 2.5}) {
      const double T = 0.8, m = 1.7;
      const double T1 = to_unit_range(Quantity::temperature, dim, h, T);
      const double m1 = to_unit_range(Quantity::mass, dim, h, m);
      CollisionOptions oh, o1;
      oh.mass = m;
      o1.mass = m1;
      for (const Potential& ph : {Potential(Lucy(dim, h)), Potential(WendlandC4(dim, h))}) {
        const Potential p1 = ph.name() == "lucy" ? Potential(Lucy(dim, 1.0)) : Potential(WendlandC4(dim, 1.0));
        INFO(ph.spec() << " D = " << dim);
        const TransportResult a = first_order_transport(ph, T, oh), b = first_order_transport(p1, T1, o1);
        CHECK(std::abs(a.eta / from_unit_range(Quantity::viscosity, dim, h, b.eta) - 1) <= 1e-9);
        CHECK(std::abs(a.kappa / from_unit_range(Quantity::conductivity, dim, h, b.kappa) - 1) <= 1e-9);
        CHECK(std::abs(a.nD / from_unit_range(Quantity::density_diffusion, dim, h, b.nD) - 1) <= 1e-7);
        const VirialCoefficient b2h = second_virial(ph, T), b21 = second_virial(p1, T1);
        const VirialCoefficient b3h = third_virial(ph, T), b31 = third_virial(p1, T1);
        CHECK(std::abs(b2h.value / from_unit_range(Quantity::second_virial, dim, h, b21.value) - 1) <= 1e-10);
        CHECK(std::abs(b3h.value / from_unit_range(Quantity::third_virial, dim, h, b31.value) - 1) <= 1e-9);
      }
    }
}

TEST_CASE("corresponding states for the equation of state (MD) and Bird's chain", "[scaling][paper]") {
  // The range-h system with the same seed runs the mapped trajectory: E/N, PV/N scale as energy,
  // η as viscosity, κ as conductivity, and PV/NkT, E/NkT are identical (to rounding and a short
  // chaotic run).
  for (int dim : {2, 3})
    for (double h : {0.5, 2.0}) {
      const double T = 1.3, m = 0.7, rho1 = dim == 2 ? 3.0 : 1.5;
      const double T1 = to_unit_range(Quantity::temperature, dim, h, T), m1 = to_unit_range(Quantity::mass, dim, h, m);
      const double rho = from_unit_range(Quantity::number_density, dim, h, rho1);
      INFO("D = " << dim << ", h = " << h);
      EosOptions a, b;
      a.state.particles = b.state.particles = 128;
      a.integrator = b.integrator = Integrator::verlet;
      a.state.dt = b.state.dt = 0.01;  // time h⁰
      a.state.steps = b.state.steps = 64;
      a.state.equilibration = b.state.equilibration = 16;
      a.state.density = rho;
      b.state.density = rho1;
      a.state.temperature = T;
      b.state.temperature = T1;
      a.state.mass = m;
      b.state.mass = m1;
      const EosResult rh = md_eos(Lucy(dim, h), a), r1 = md_eos(Lucy(dim, 1.0), b);
      CHECK(rh.E_pot == Approx(from_unit_range(Quantity::energy, dim, h, r1.E_pot)).epsilon(1e-8));
      CHECK(rh.PV_pot == Approx(from_unit_range(Quantity::energy, dim, h, r1.PV_pot)).epsilon(1e-8));
      CHECK(rh.PV_pot / T == Approx(r1.PV_pot / T1).epsilon(1e-8));

      ChiTableOptions to;  // a coarse table: the mapping, not the table's accuracy, is under test
      to.energy_nodes = 128, to.b_nodes = 64;
      const ChiTable th(Lucy(dim, h), 1e-4 * T, 40 * T, to), t1(Lucy(dim, 1.0), 1e-4 * T1, 40 * T1, to);
      BirdOptions o;
      o.particles = 1000;
      o.collisions = 20000;
      o.mass = m;
      const BirdEquilibriumResult bh = bird_equilibrium(th, T, o);
      o.mass = m1;
      const BirdEquilibriumResult b1 = bird_equilibrium(t1, T1, o);
      CHECK(bh.eta == Approx(from_unit_range(Quantity::viscosity, dim, h, b1.eta)).epsilon(1e-8));
      CHECK(bh.kappa == Approx(from_unit_range(Quantity::conductivity, dim, h, b1.kappa)).epsilon(1e-8));
    }
}

TEST_CASE("scaling factors: Table 1 and consistency", "[scaling]") {
  CHECK(scale_factor(Quantity::time, 2, 3.0) == 1.0);
  CHECK(std::abs(scale_factor(Quantity::mass, 2, 3.0) - std::pow(3.0, -4)) < 1e-18);
  CHECK(std::abs(scale_factor(Quantity::viscosity, 3, 2.0) - std::pow(2.0, -6)) < 1e-18);
  // The paper's worked example: D = 2, h = 3, N/V = 1 corresponds to density 9 at h = 1, and
  // E_scaled = 9 E.
  CHECK(std::abs(to_unit_range(Quantity::number_density, 2, 3.0, 1.0) - 9.0) < 1e-12);
  CHECK(std::abs(to_unit_range(Quantity::energy, 2, 3.0, 1.0) - 9.0) < 1e-12);
  // Kinetic energy m v² and force × length are energies; stress = energy / volume.
  for (int D : {2, 3}) {
    const double h = 1.7;
    CHECK(std::abs(scale_factor(Quantity::mass, D, h) * std::pow(scale_factor(Quantity::velocity, D, h), 2) /
                       scale_factor(Quantity::energy, D, h) - 1) < 1e-14);
    CHECK(std::abs(scale_factor(Quantity::force, D, h) * scale_factor(Quantity::length, D, h) /
                       scale_factor(Quantity::energy, D, h) - 1) < 1e-14);
    CHECK(std::abs(scale_factor(Quantity::energy, D, h) / scale_factor(Quantity::volume, D, h) /
                       scale_factor(Quantity::pressure, D, h) - 1) < 1e-14);
  }
  CHECK_THROWS_AS(scale_factor(Quantity::time, 4, 1.0), InvalidArgument);
  CHECK_THROWS_AS(scale_factor(Quantity::time, 2, -1.0), InvalidArgument);
}
