#include <ktc/potential/potential.hpp>
#include <ktc/core/quadrature.hpp>

#include <boost/math/quadrature/gauss.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using ktc::integrate;
using ktc::detail::GaussLegendreTable;

TEST_CASE("Gauss-Kronrod integrates polynomials and smooth functions", "[quadrature]") {
  // K21 is exact for polynomials of degree 31.
  auto poly = [](double x) { return std::pow(x, 20) - 3 * x * x + 1; };
  const auto r = integrate<21>(poly, 0.0, 2.0);
  const double exact = std::pow(2.0, 21) / 21 - 8 + 2;
  CHECK(r.value == Approx(exact).epsilon(1e-15));
  CHECK(r.status == ktc::Status::ok);
  CHECK(std::abs(r.value - exact) <= r.error);
  // The G10 part is not exact for x^20, so the (conservative) estimate may ask for a bisection.
  CHECK(r.evaluations % 21 == 0);

  const auto e = integrate<15>([](double x) { return std::exp(x); }, 0.0, 1.0);
  CHECK(std::abs(e.value - std::expm1(1.0)) <= 4 * ktc::epsilon);
  CHECK(std::abs(e.value - std::expm1(1.0)) <= e.error);
}

TEST_CASE("adaptivity resolves a sharp peak and the error estimate is honest", "[quadrature]") {
  const double a = 1e-4;  // Lorentzian of width a: ∫_{-1}^{1} a/(x² + a²) dx = 2 atan(1/a)
  auto f = [a](double x) { return a / (x * x + a * a); };
  ktc::QuadratureOptions opt;
  opt.abs_tol = 1e-12;
  opt.rel_tol = 0;
  const auto r = integrate<21>(f, -1.0, 1.0, opt);
  const double exact = 2 * std::atan(1 / a);
  REQUIRE(r.status == ktc::Status::ok);
  CHECK(std::abs(r.value - exact) <= r.error);
  CHECK(r.error <= 1e-12 + 100 * ktc::epsilon * r.l1);
  CHECK(r.evaluations > 21);
}

TEST_CASE("break points and budget exhaustion", "[quadrature]") {
  // |x - 1/3| has a kink: with the break point the rule is exact at once.
  auto f = [](double x) { return std::abs(x - 1.0 / 3); };
  const double br[3] = {0.0, 1.0 / 3, 1.0};
  const auto r = integrate<21>(f, br, 3);
  CHECK(r.value == Approx(1.0 / 18 + 2.0 / 9).epsilon(1e-15));
  CHECK(r.evaluations == 42);
  // 1/√x is not smooth at 0: with a budget of 3 intervals the result is flagged, not hidden.
  ktc::QuadratureOptions tight;
  tight.abs_tol = 1e-14;
  tight.max_intervals = 3;
  const auto s = integrate<21>([](double x) { return 1 / std::sqrt(x); }, 0.0, 1.0, tight);
  CHECK(s.status == ktc::Status::max_intervals);
  CHECK(std::abs(s.value - 2) > 1e-14);
  CHECK(std::abs(s.value - 2) <= s.error);
}

TEST_CASE("Gauss-Legendre tables equal Boost.Math's nodes", "[quadrature][potential]") {
  // potential.hpp keeps compile-time copies for m = 2 … 6 (phi_increment's hot loop): they must be
  // Boost's rule, to the last bit or one ulp.
  auto check = [](auto table, const auto& bx, const auto& bw) {
    const std::size_t n = sizeof(table.x) / sizeof(double);
    REQUIRE(n == bx.size());
    for (std::size_t i = 0; i < n; ++i) {
      CHECK(std::abs(table.x[i] - bx[i]) <= 2.3e-16 * std::max(1.0, std::abs(bx[i])));
      CHECK(std::abs(table.w[i] - bw[i]) <= 2.3e-16 * std::max(1.0, std::abs(bw[i])));
    }
  };
  using boost::math::quadrature::gauss;
  check(GaussLegendreTable<2>{}, gauss<double, 2>::abscissa(), gauss<double, 2>::weights());
  check(GaussLegendreTable<3>{}, gauss<double, 3>::abscissa(), gauss<double, 3>::weights());
  check(GaussLegendreTable<4>{}, gauss<double, 4>::abscissa(), gauss<double, 4>::weights());
  check(GaussLegendreTable<5>{}, gauss<double, 5>::abscissa(), gauss<double, 5>::weights());
  check(GaussLegendreTable<6>{}, gauss<double, 6>::abscissa(), gauss<double, 6>::weights());
}
