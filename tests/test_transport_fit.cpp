#include <ktc/export/transport_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace ktc;

namespace {

std::vector<double> log_grid(double lo, double hi, int n) {
  std::vector<double> T;
  for (int i = 0; i < n; ++i) T.push_back(lo * std::pow(hi / lo, i / (n - 1.0)));
  return T;
}

template <class F>
std::vector<double> values(const std::vector<double>& T, F f) {
  std::vector<double> y;
  for (double t : T) y.push_back(f(t));
  return y;
}

}  // namespace

TEST_CASE("every form recovers data it can represent exactly", "[transport_fit]") {
  const auto T = log_grid(100, 1000, 40);
  struct Case {
    FitForm form;
    std::vector<double> a;
  };
  const std::vector<Case> cases{
      {FitForm::power_series, {2e-6, 5e-8, -2e-11, 1e-14}},
      {FitForm::log_power_series, {-16.0, 0.9, -0.02}},
      {FitForm::sutherland, {1.4792e-6, 116}},
      {FitForm::cantera_viscosity, {-0.01, 2e-3, 1e-4}},
      {FitForm::cantera_conductivity, {1e-3, 2e-4, -1e-5, 2e-7}},
      {FitForm::cantera_diffusion, {1e-9, 3e-10}},
      {FitForm::power_law, {3e-7, 0.81}},
  };
  for (const Case& c : cases) {
    INFO(to_string(c.form));
    const auto y = values(T, [&](double t) { return evaluate_fit(c.form, c.a, t); });
    const TransportFitResult f =
        fit_transport(c.form, T, y, fixed_coefficient_count(c.form) ? 0 : static_cast<int>(c.a.size()));
    REQUIRE(f.coefficients.size() == c.a.size());
    CHECK(f.max_rel_error < 1e-12);
    for (std::size_t k = 0; k < c.a.size(); ++k) CHECK(std::abs(f.coefficients[k] / c.a[k] - 1) < 1e-7);
    CHECK(f.points == 40);
    CHECK(f.T_min == 100);
    CHECK(f.T_max == Approx(1000).epsilon(1e-15));
  }
}

TEST_CASE("the error is the consumer's: the rule evaluated with the written coefficients", "[transport_fit]") {
  // √T is no polynomial: the error of the degree-3 fit shrinks with the degree and is the
  // largest |fit/y − 1| over the points, reached where the fit says.
  const auto T = log_grid(200, 2000, 60);
  const auto y = values(T, [](double t) { return 1e-6 * std::sqrt(t); });
  const TransportFitResult f3 = fit_transport(FitForm::power_series, T, y, 4);
  const TransportFitResult f8 = fit_transport(FitForm::power_series, T, y, 8);
  CHECK(f8.max_rel_error < f3.max_rel_error / 10);
  double worst = 0, where = 0;
  for (std::size_t i = 0; i < T.size(); ++i) {
    double s = 0;
    for (std::size_t k = 0; k < f3.coefficients.size(); ++k) s += f3.coefficients[k] * std::pow(T[i], static_cast<double>(k));
    if (std::abs(s / y[i] - 1) > worst) worst = std::abs(s / y[i] - 1), where = T[i];
  }
  CHECK(f3.max_rel_error == Approx(worst).epsilon(1e-9));
  CHECK(f3.T_at_max_error == where);
  // Hard spheres are Sutherland with T_s = 0 and a power law with ω = 1/2.
  const TransportFitResult s = fit_transport(FitForm::sutherland, T, y);
  CHECK(std::abs(s.coefficients[1]) < 1e-6);
  CHECK(fit_transport(FitForm::power_law, T, y).coefficients[1] == Approx(0.5).epsilon(1e-12));
}

TEST_CASE("fits refuse bad and degenerate input", "[transport_fit]") {
  const auto T = log_grid(100, 1000, 10);
  const auto y = values(T, [](double t) { return std::sqrt(t); });
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, T, {1, 2, 3}, 2), InvalidArgument);      // sizes differ
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, {100, 200}, {1, 2}, 3), InvalidArgument);  // too few points
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, {100, 100, 200}, {1, 1, 2}, 2), InvalidArgument);  // repeated T
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, {-1, 100, 200}, {1, 1, 2}, 2), InvalidArgument);
  CHECK_THROWS_AS(fit_transport(FitForm::log_power_series, {100, 200}, {1, -2}, 2), InvalidArgument);
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, T, y, 0), InvalidArgument);
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, T, y, 9), InvalidArgument);
  CHECK_THROWS_AS(fit_transport(FitForm::sutherland, T, y, 3), InvalidArgument);
  CHECK_THROWS_AS(fit_transport(FitForm::power_series, T, values(T, [](double) { return std::nan(""); }), 2), InvalidArgument);
  // z = √T/y = −1 + 5/T is Sutherland's line with 1/A = −1: no Sutherland law has A < 0.
  const std::vector<double> Ts{1, 2, 3, 4};
  CHECK_THROWS_AS(fit_transport(FitForm::sutherland, Ts, values(Ts, [](double t) { return std::sqrt(t) / (-1 + 5 / t); })),
                  InvalidArgument);
}
