// Someone else's quadrature against ours: GSL's QAGIU/QAG (QUADPACK's QAGS extrapolation on a
// mapped or finite interval) for B2 and for the γ-integral of Ω^(2,2), given the same cross
// sections. GSL is used only here (docs/design.md, "Dependencies").
#include <ktc/dilute/collision.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/virial.hpp>

#include <catch2/catch.hpp>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <functional>

using namespace ktc;

namespace {

struct GslResult {
  double value = 0, error = 0;
  int status = 0;
};

double trampoline(double x, void* f) { return (*static_cast<std::function<double(double)>*>(f))(x); }

/// ∫_a^∞ f (b = ∞) or ∫_a^b f by GSL, to relative tolerance rel.
GslResult gsl_integral(std::function<double(double)> f, double a, double b, double rel) {
  gsl_set_error_handler_off();
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(2000);
  gsl_function F{&trampoline, &f};
  GslResult r;
  r.status = std::isfinite(b) ? gsl_integration_qags(&F, a, b, 0, rel, 2000, w, &r.value, &r.error)
                              : gsl_integration_qagiu(&F, a, 0, rel, 2000, w, &r.value, &r.error);
  gsl_integration_workspace_free(w);
  return r;
}

}  // namespace

TEST_CASE("GSL cross-check: B2 of Lucy (2D) and Lennard-Jones (3D)", "[virial][gsl]") {
  const Potential lucy = Lucy(2, 1.0), lj = LennardJones(3);
  for (double T : {0.1, 1.0, 10.0}) {
    INFO("T = " << T);
    const GslResult g2 = gsl_integral([&](double r) { return -pi * r * std::expm1(-lucy.phi(r) / T); }, 0, 1, 1e-12);
    const GslResult g3 =
        gsl_integral([&](double r) { return r > 0 ? -2 * pi * r * r * std::expm1(-lj.phi(r) / T) : 2 * pi * 0.0; }, 0,
                     infinity, 1e-11);
    REQUIRE(g2.status == GSL_SUCCESS);
    REQUIRE(g3.status == GSL_SUCCESS);
    const VirialCoefficient b2 = second_virial(lucy, T), b3 = second_virial(lj, T);
    CHECK(std::abs(b2.value - g2.value) <= b2.error + g2.error + 1e-14 * std::abs(g2.value));
    CHECK(std::abs(b3.value - g3.value) <= b3.error + g3.error + 1e-13 * std::abs(g3.value));
    CHECK(std::abs(b3.value / g3.value - 1) <= 1e-9);
  }
}

TEST_CASE("GSL cross-check: the γ-integral of Omega(2,2) for Lennard-Jones (3D) at T = 1", "[collision][gsl][lj]") {
  // Ω^(2,2) = (kT/πm)^{1/2} ∫₀^∞ e^{−γ²} γ⁷ Q^(2)(γ² kT) dγ (m = 1, μ = 1/2), with our Q at GSL's nodes.
  const Potential lj = LennardJones(3);
  const double T = 1;
  CrossSectionOptions co;
  co.rel_tol = 1e-10;
  long calls = 0;
  const GslResult g = gsl_integral(
      [&](double gam) {
        if (!(gam > 0)) return 0.0;
        ++calls;
        return std::exp(-gam * gam) * std::pow(gam, 7) * cross_sections(lj, gam * gam * T, 2, co).Q[2];
      },
      0, infinity, 1e-9);
  REQUIRE(g.status == GSL_SUCCESS);
  CollisionOptions opt;
  opt.rel_tol = 1e-9;
  const CollisionIntegralResult c = collision_integrals(lj, T, 2, 2, opt, {{2, 2}});
  const double ours = c.omega(2, 2), theirs = std::sqrt(T / pi) * g.value;
  INFO("GSL used " << calls << " cross sections");
  CHECK(c.status == Status::ok);
  CHECK(std::abs(ours / theirs - 1) <= 1e-8);
}
