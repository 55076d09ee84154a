#include <ktc/sph/viscosity_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace ktc;

TEST_CASE("the paper's interpolation formula", "[viscosity_fit]") {
  CHECK(std::abs(eta_interpolation(1.0) - 1.18) < 1e-15);
  CHECK(std::abs(eta_interpolation(0.01) - (0.024 + 0.94 * 0.1 * 1e-4)) < 1e-15);
  // h enters as (mkT)^{1/2}/h and (kTh²)²: h = 2 at T equals h = 1 at T h² in the hot term.
  CHECK(std::abs(eta_interpolation(1.0, 2.0, 0.0, 1.0) - 16 / 2.0) < 1e-13);
  CHECK_THROWS_AS(eta_interpolation(-1.0), InvalidArgument);
}

TEST_CASE("refit recovers known coefficients and reports residuals", "[viscosity_fit]") {
  std::vector<double> T, eta;
  for (int i = 0; i <= 12; ++i) {
    T.push_back(0.01 * std::pow(1000.0, i / 12.0));
    eta.push_back(eta_interpolation(T.back(), 1.0, 0.28, 0.97));
  }
  const ViscosityRefitResult f = refit_eta_interpolation(T, eta);
  REQUIRE(f.status == Status::ok);
  CHECK(std::abs(f.a - 0.28) < 1e-12);
  CHECK(std::abs(f.c - 0.97) < 1e-12);
  CHECK(f.rms_log_residual < 1e-12);
  CHECK(f.points == 13);
  // A perturbed point shows up in the residuals.
  eta[6] *= 1.1;
  const ViscosityRefitResult g = refit_eta_interpolation(T, eta);
  CHECK(g.max_rel_residual > 0.05);
  CHECK_THROWS_AS(refit_eta_interpolation({1.0}, {1.0}), InvalidArgument);
  CHECK_THROWS_AS(refit_eta_interpolation({1.0, 2.0}, {1.0}), InvalidArgument);
  CHECK_THROWS_AS(refit_eta_interpolation({1.0, 2.0}, {1.0, -1.0}), InvalidArgument);
}
