// The SPH equations of state and the binary-encounter pair potential (ktc/sph/): against the
// closed forms written out here independently, the paper's P = Kρ² limit, and Chapman–Enskog of
// the kernel itself.
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/sph/binary_encounter.hpp>
#include <ktc/sph/equation_of_state.hpp>
#include <ktc/sph/sph_fluid.hpp>
#include <ktc/core/constants.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ktc;

namespace {

/// Tait's u(ρ) as one expression (γ > 1), the pressure P = B[(ρ/ρ₀)^γ − 1] + p_b integrated by hand.
double tait_energy(const EquationOfState& e, double rho) {
  const double B = e.rho0 * e.c0 * e.c0 / e.gamma;
  return B * std::pow(rho, e.gamma - 1) / ((e.gamma - 1) * std::pow(e.rho0, e.gamma)) + (B - e.background) / rho;
}

/// Tait with γ = 7, ρ₀ = 1, c₀ = 10, and p_b = 0 or p_b = B (then P = B(ρ/ρ₀)^γ > 0 at every ρ).
EquationOfState tait(bool background) {
  EquationOfState e;
  e.form = EosForm::tait, e.rho0 = 1, e.c0 = 10, e.gamma = 7;
  e.background = background ? e.rho0 * e.c0 * e.c0 / e.gamma : 0;
  return e;
}

}  // namespace

TEST_CASE("equation of state: P = rho^2 du/drho for every form, the increment without cancellation", "[sph]") {
  EquationOfState iso;
  iso.form = EosForm::isothermal, iso.c0 = 3;
  EquationOfState quad;
  quad.K = 0.7;
  for (const EquationOfState& e : {quad, tait(false), tait(true), iso}) {
    for (double rho : {0.3, 1.0, 2.5}) {
      const double d = 1e-5 * rho;  // du/dρ by a central difference of the increments
      const double du = (e.energy_increment(rho, d) + e.energy_increment(rho - d, d)) / (2 * d);
      CHECK(du * rho * rho == Approx(e.pressure(rho)).epsilon(1e-8).margin(1e-9 * std::abs(e.pressure(2 * rho))));
    }
  }
  const EquationOfState t = tait(false);
  CHECK(t.energy_increment(0.8, 0.4) == Approx(tait_energy(t, 1.2) - tait_energy(t, 0.8)).epsilon(1e-13));
  // a tiny increment keeps its digits: the difference of two energies would keep none
  CHECK(t.energy_increment(0.8, 1e-14) == Approx(t.energy_derivative(0.8) * 1e-14).epsilon(1e-9));
  CHECK(t.sound_speed_squared(t.rho0) == Approx(t.c0 * t.c0));
}

TEST_CASE("binary encounter: P = K rho^2 gives the paper's 2 K m^2 W exactly", "[sph]") {
  const Potential w = parse_potential("cubic-spline:dim=2,h=2");
  EquationOfState e;
  e.K = 0.37;
  const double m = 0.6;
  const Potential phi = binary_encounter_potential(w, m, e);
  CHECK(phi.monotone());
  CHECK(phi.range() == w.range());
  for (double r : {0.0, 0.3, 0.99, 1.0, 1.01, 1.7, 1.999}) {
    CHECK(phi.phi(r) == Approx(2 * e.K * m * m * w.phi(r)).epsilon(1e-14));
    CHECK(phi.dphi(r) == Approx(2 * e.K * m * m * w.dphi(r)).epsilon(1e-14).margin(1e-300));
  }
}

TEST_CASE("binary encounter: Tait's two-particle energy relative to apart, and its force", "[sph]") {
  const Potential w = parse_potential("wendland-c2:dim=2,h=1.5");
  const double m = 0.05, rho_apart = m * w.phi0();
  for (bool pb : {false, true}) {
    const EquationOfState e = tait(pb);
    const Potential phi = binary_encounter_potential(w, m, e);
    for (double r : {0.1, 0.5, 0.9, 1.3}) {
      const double rho = rho_apart + m * w.phi(r);  // each of the two: itself and the other
      const double direct = 2 * m * (tait_energy(e, rho) - tait_energy(e, rho_apart));
      CHECK(phi.phi(r) == Approx(direct).epsilon(1e-9));
      const double dr = 1e-6;
      CHECK(phi.dphi(r) == Approx((phi.phi(r + dr) - phi.phi(r - dr)) / (2 * dr)).epsilon(1e-6));
    }
    // ρ ≤ 2mW(0) ≪ ρ₀: without a background pressure P < 0 there, the pair attracts (tensile instability)
    CHECK(phi.monotone() == pb);
    CHECK((phi.phi(0.5) > 0) == pb);
  }
}

TEST_CASE("binary encounter: Chapman-Enskog of 2Km^2 W is the kernel's, through the generic path", "[sph]") {
  EquationOfState e;
  e.K = 0.5;  // A = 2Km² = 1: the same potential as the kernel, computed as a caller's callables
  CollisionOptions o;
  o.rel_tol = 1e-9;
  // the cubic spline ended max_iterations before the pair potential had its own increment
  for (const char* spec : {"lucy:dim=2,h=1", "cubic-spline:dim=2,h=2.6"}) {
    const Potential w = parse_potential(spec), phi = binary_encounter_potential(w, 1.0, e);
    for (double T : {0.1, 1.0}) {
      const TransportResult a = first_order_transport(w, T, o), b = first_order_transport(phi, T, o);
      REQUIRE(a.status == Status::ok);
      REQUIRE(b.status == Status::ok);
      // within the two values' own error estimates (the two paths agree to the last bit today)
      CHECK(std::abs(b.eta - a.eta) <= a.eta_error + b.eta_error);
      CHECK(std::abs(b.kappa - a.kappa) <= a.kappa_error + b.kappa_error);
    }
    for (double r0 : {0.05, 0.7, 1.29}) {  // the increment: the difference where that keeps its digits
      CHECK(phi.phi_increment(r0, 0.1) == Approx(phi.phi(r0 + 0.1) - phi.phi(r0)).epsilon(1e-12));
      CHECK(phi.phi_increment(r0, 1e-9) == Approx(phi.dphi(r0) * 1e-9).epsilon(1e-6));
    }
  }
  const TransportResult t = first_order_transport(binary_encounter_potential(parse_potential("cubic-spline:dim=2,h=2.6"), 1.0, tait(true)), 1.0, o);
  CHECK(t.status == Status::ok);
  CHECK(t.eta > 0);
}

TEST_CASE("binary encounter: bad input is refused", "[sph]") {
  const Potential w = parse_potential("cubic-spline:dim=2");
  EquationOfState e;
  e.K = 0;
  CHECK_THROWS_AS(binary_encounter_potential(w, 1, e), InvalidArgument);
  EquationOfState t = tait(false);
  t.gamma = 0.5;
  CHECK_THROWS_WITH(binary_encounter_potential(w, 1, t), Catch::Contains("eos.gamma = 0.5"));
  CHECK_THROWS_AS(binary_encounter_potential(w, 0, EquationOfState{}), InvalidArgument);
  CHECK_THROWS_WITH(binary_encounter_potential(parse_potential("lj:dim=2"), 1, EquationOfState{}),
                    Catch::Contains("not a smooth-particle kernel"));
  CHECK(eos_form_from_string("Tait") == EosForm::tait);
  CHECK_THROWS_WITH(eos_form_from_string("isotermal"), Catch::Contains("did you mean"));
}

TEST_CASE("SPH fluid: PySPH's smoothing length, the mapping of docs/sph.md", "[sph]") {
  SphFluid f;  // docs/sph.md's example: cubic spline, PySPH h = 1.3, K = m = n = 1, kT = 0.1
  f.h = 1.3, f.eos.K = 1, f.kT = 0.1;
  const SphMapping m = map_sph_fluid(f);
  CHECK(m.support == Approx(2.6));
  CHECK(m.n_star == Approx(6.76));
  const double phi0 = 2 * 40 / (7 * pi * 2.6 * 2.6);  // 2Km² · 40/(7πR²), the table of docs/sph.md
  CHECK(m.pair.phi0() == Approx(phi0).epsilon(1e-14));
  CHECK(m.T_star == Approx(0.1 / phi0).epsilon(1e-14));
  CHECK(m.pressure == Approx(1.0));
  CHECK_FALSE(m.many_body);
  CHECK(support_radius("m6", SmoothingConvention::pysph, 1.0) == 3.0);  // the quintic spline, by its alias
  CHECK(support_radius("lucy", SmoothingConvention::support, 1.5) == 1.5);
  CHECK_THROWS_WITH(support_radius("lucy", SmoothingConvention::pysph, 1.0), Catch::Contains("no PySPH counterpart"));
  CHECK_THROWS_WITH(support_radius("lennard-jones", SmoothingConvention::support, 1.0), Catch::Contains("not a smooth-particle kernel"));
  CHECK_THROWS_WITH(support_radius("cubic-splin", SmoothingConvention::pysph, 1.0), Catch::Contains("did you mean"));
  f.eos = tait(true);
  CHECK(map_sph_fluid(f).many_body);
  f.kT = 0;
  CHECK_THROWS_WITH(map_sph_fluid(f), Catch::Contains("kT = 0"));
  CHECK(smoothing_convention_from_string("PySPH") == SmoothingConvention::pysph);
}
