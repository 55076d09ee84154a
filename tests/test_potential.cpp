#include <ktc/potential/potential.hpp>
#include <ktc/core/quadrature.hpp>

#include <boost/math/differentiation/finite_difference.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace ktc;

namespace {

std::vector<Potential> kernels(int dim) {
  return {Lucy(dim), HooverPosch(dim), CubicSpline(dim), QuinticSpline(dim), WendlandC2(dim),
          WendlandC4(dim), WendlandC6(dim), TruncatedGaussian(dim), Lucy(dim, 2.5), WendlandC4(dim, 0.3),
          TruncatedGaussian(dim, 1.7, std::nan(""), shapes::TruncatedGaussian{2.0})};
}

/// ∫ φ(|x|) d^D x by Gauss–Kronrod, split at the knots.
double space_integral(const Potential& p) {
  const int D = p.dim();
  const double surface = D == 2 ? 2 * pi : 4 * pi;
  std::vector<double> br{0.0};
  const Knots k = p.knots();
  for (int i = 0; i < k.size; ++i) br.push_back(k.r[i]);
  br.push_back(p.range());
  QuadratureOptions opt;
  opt.abs_tol = 1e-16;
  opt.rel_tol = 1e-16;
  const auto q = integrate<31>([&](double r) { return surface * std::pow(r, D - 1) * p.phi(r); }, br.data(),
                               br.size(), opt);
  return q.value;
}

}  // namespace

TEST_CASE("every kernel integrates to one in its dimension", "[potential][normalisation]") {
  for (int dim : {2, 3})
    for (const auto& p : kernels(dim)) {
      INFO(p.spec());
      // 1e-13 is the bound; the quadrature itself is good to a few ulp here.
      CHECK(std::abs(space_integral(p) - 1) <= 1e-13);
    }
}

TEST_CASE("Lucy's normalisation is the paper's", "[potential][lucy]") {
  // Hoover & Hess 1996, Sec. 1: 5/(π h²) in 2D, 105/(16 π h³) in 3D.
  CHECK(Lucy(2).phi0() == Approx(5 / pi).epsilon(1e-15));
  CHECK(Lucy(3).phi0() == Approx(105 / (16 * pi)).epsilon(1e-15));
  CHECK(Lucy(2, 2.0).phi0() == Approx(5 / (4 * pi)).epsilon(1e-15));
  // The expanded form of Table 4: (5/πh²)[1 − 6(r/h)² + 8(r/h)³ − 3(r/h)⁴].
  for (double r : {0.0, 0.1, 0.37, 0.5, 0.9, 0.999}) {
    const double expanded = 5 / pi * (1 - 6 * r * r + 8 * r * r * r - 3 * r * r * r * r);
    // The expanded form cancels near r = 1 (terms of size 8 summing to ~1e-8): its own rounding
    // error is ~8 ε absolute, hence the margin.
    CHECK(Lucy(2).phi(r) == Approx(expanded).epsilon(1e-14).margin(16 * epsilon));
  }
  CHECK(Lucy(2).phi(1.0) == 0);
  CHECK(Lucy(2).phi(3.0) == 0);
  CHECK(Lucy(2).range() == 1);
  // Hoover–Posch with its default ε is the paper's ε = 5/πh², σ = h in 2D.
  CHECK(HooverPosch(2).phi0() == Approx(5 / pi).epsilon(1e-15));
  CHECK(HooverPosch(2, 1.0, 2.0).phi0() == 2.0);
}

TEST_CASE("kernels are non-negative, decreasing, and phi' is the derivative of phi", "[potential]") {
  using boost::math::differentiation::finite_difference_derivative;
  for (int dim : {2, 3})
    for (const auto& p : kernels(dim)) {
      INFO(p.spec());
      const double h = p.range();
      double prev = p.phi(0);
      CHECK(prev == Approx(p.phi0()).epsilon(1e-15));
      for (int i = 1; i <= 400; ++i) {
        const double r = h * i / 400.0;
        const double v = p.phi(r);
        CHECK(v >= 0);
        CHECK(v <= prev);
        prev = v;
      }
      CHECK(p.phi(h) == 0);
      // Sixth-order finite differences (Boost.Math) at points away from the knots; their error is
      // ~1e-10 of the scale φ0/h, hence the tolerance.
      const double scale = p.phi0() / h;
      auto phi = [&](double x) { return p.phi(x); };
      for (double q : {0.05, 0.2, 0.3, 0.45, 0.6, 0.7, 0.8, 0.95}) {
        const double r = q * h;
        const double fd = finite_difference_derivative<decltype(phi), double, 6>(phi, r);
        CHECK(std::abs(p.dphi(r) - fd) <= 1e-8 * scale);
      }
    }
}

TEST_CASE("phi_increment agrees with the plain difference and does not cancel", "[potential]") {
  const Lucy lucy(2);
  const LennardJones lj;
  for (double r0 : {0.01, 0.3, 0.8})
    for (double dr : {0.1, 0.01, 1e-3}) {
      CHECK(phi_increment(lucy, r0, dr) == Approx(lucy.phi(r0 + dr) - lucy.phi(r0)).epsilon(1e-9));
      CHECK(phi_increment(lj, 1 + r0, dr) == Approx(lj.phi(1 + r0 + dr) - lj.phi(1 + r0)).epsilon(1e-9));
    }
  // For a tiny step the increment is φ'(r0) dr to first order, which the plain difference loses.
  for (double r0 : {0.01, 0.3, 0.8}) {
    const double dr = 1e-12;
    CHECK(phi_increment(lucy, r0, dr) == Approx(lucy.dphi(r0) * dr).epsilon(1e-10));
    CHECK(phi_increment(lj, 1 + r0, dr) == Approx(lj.dphi(1 + r0) * dr).epsilon(1e-10));
  }
}

TEST_CASE("validation potentials", "[potential]") {
  const HardSphere hs(3, 2.0);
  CHECK(std::isinf(hs.phi(1.999)));
  CHECK(hs.phi(2.0) == 0);
  CHECK(hs.core() == 2.0);
  CHECK(HardSphere(2).name() == "hard-disk");
  const InversePower ip(2, 2.0, 0.5, 1.0);
  CHECK(ip.phi(2.0) == Approx(0.125));
  CHECK(ip.dphi(2.0) == Approx(-0.125));
  const LennardJones lj(3, 2.0, 1.5);
  const double rmin = std::pow(2.0, 1.0 / 6) * 1.5;
  CHECK(lj.phi(rmin) == Approx(-2.0).epsilon(1e-14));
  CHECK(std::abs(lj.dphi(rmin)) < 1e-14);
  CHECK(lj.phi(1.5) == 0);
  CHECK_FALSE(lj.monotone());
}

TEST_CASE("user-supplied potential", "[potential][user]") {
  UserPotentialSpec s;
  s.phi = [](double r) { return (1 - r) * (1 - r); };
  s.dphi = [](double r) { return -2 * (1 - r); };
  s.range = 1;
  const UserPotential u(s);
  CHECK(u.phi0() == 1);
  CHECK(u.phi(0.5) == 0.25);
  CHECK(u.phi(1.5) == 0);  // beyond the range
  const Potential p = u;
  CHECK(p.name() == "user");

  UserPotentialSpec bad = s;
  bad.phi = nullptr;
  CHECK_THROWS_AS(UserPotential(bad), InvalidArgument);
  bad = s;
  bad.range = -1;
  CHECK_THROWS_AS(UserPotential(bad), InvalidArgument);
  bad = s;
  bad.knots = {2.0};
  CHECK_THROWS_AS(UserPotential(bad), InvalidArgument);
  bad = s;
  bad.dim = 4;
  CHECK_THROWS_AS(UserPotential(bad), InvalidArgument);
}

TEST_CASE("bad potential parameters throw", "[potential][errors]") {
  CHECK_THROWS_AS(Lucy(4), InvalidArgument);
  CHECK_THROWS_AS(Lucy(2, -1.0), InvalidArgument);
  CHECK_THROWS_AS(Lucy(2, std::nan("")), InvalidArgument);
  // issue 31: a size whose square underflows (phi' was NaN everywhere), or whose force overflows
  CHECK_THROWS_WITH(Lucy(2, 1e-150), Catch::Contains("h = 1e-150"));
  CHECK_THROWS_AS(WendlandC2(3, 1e-160), InvalidArgument);
  CHECK_THROWS_AS(Lucy(3, 1e-100), InvalidArgument);  // A/h = 1e400
  CHECK(std::isfinite(Lucy(2, 1e-100).dphi(0.5e-100)));
  CHECK_THROWS_AS(HooverPosch(2, 1.0, -3.0), InvalidArgument);
  CHECK_THROWS_AS(HardSphere(3, 0.0), InvalidArgument);
  CHECK_THROWS_AS(InversePower(2, -1.0), InvalidArgument);
  CHECK_THROWS_AS(LennardJones(3, 1.0, -1.0), InvalidArgument);
  try {
    Lucy(2, -1.0);
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "h");
    CHECK(std::string(e.what()).find("lucy") != std::string::npos);
  }
}
