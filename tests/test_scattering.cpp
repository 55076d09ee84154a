#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/scattering.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using namespace ktc;

namespace {

const std::vector<double> kEnergies{1e-6, 1e-3, 0.1, 0.5, 1.0, 1.5, 2.0, 10.0, 1e3, 1e6};

struct RefPoint {
  double E, b, chi;
};

std::vector<RefPoint> read_reference(const std::string& path) {
  std::ifstream in(path);
  std::vector<RefPoint> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'E') continue;
    std::stringstream ss(line);
    RefPoint p{};
    char comma;
    ss >> p.E >> comma >> p.b >> comma >> p.chi;
    out.push_back(p);
  }
  return out;
}

}  // namespace

TEST_CASE("hard disks: chi = pi - 2 asin(b/sigma)", "[scattering][chi][analytic]") {
  for (double sigma : {1.0, 0.3}) {
    const Potential disks = HardSphere(2, sigma);
    for (double E : kEnergies)
      for (int i = 0; i <= 40; ++i) {
        const double b = 1.2 * sigma * i / 40;
        const DeflectionResult d = deflection(disks, E, b);
        const double exact = b < sigma ? pi - 2 * std::asin(b / sigma) : 0.0;
        CHECK(std::abs(d.chi - exact) <= 1e-12);
        CHECK(d.status == Status::ok);
      }
  }
}

TEST_CASE("2D inverse-square potential: chi = pi (1 - b / sqrt(b^2 + C/E))", "[scattering][chi][analytic]") {
  // φ = C/r² gives 1 − (b² + C/E)/r² under the root: χ in closed form (Landau & Lifshitz §18,
  // problem 2). This exercises the infinite-range path (u = r0/r).
  for (double C : {0.5, 2.0}) {
    const Potential p = InversePower(2, 2.0, C, 1.0);
    for (double E : {1e-3, 0.1, 1.0, 10.0, 1e3})
      for (double b : {1e-3, 0.1, 0.5, 1.0, 2.0, 10.0}) {
        const DeflectionResult d = deflection(p, E, b);
        // 1 − b/√(b² + a) written without cancellation, a = C/E.
        const double a = C / E, root = std::sqrt(b * b + a);
        const double exact = pi * a / (root * (root + b));
        INFO("C=" << C << " E=" << E << " b=" << b);
        CHECK(std::abs(d.chi - exact) <= 1e-12);
        CHECK(std::abs(d.chi - exact) <= d.error);
        CHECK(d.status == Status::ok);
        // r0 = √(b² + C/E)
        CHECK(d.r0 == Approx(std::sqrt(b * b + C / E)).epsilon(1e-14));
      }
  }
}

TEST_CASE("Lucy's chi against the 50-digit reference in data/", "[scattering][chi][lucy][reference]") {
  const auto ref = read_reference(std::string(KTC_DATA_DIR) + "/chi_lucy_reference.csv");
  REQUIRE(ref.size() >= 150);
  const Potential lucy = Lucy(2);
  double worst = 0;
  for (const auto& p : ref) {
    const DeflectionResult d = deflection(lucy, p.E, p.b);
    const double diff = std::abs(d.chi - p.chi);
    worst = std::max(worst, diff);
    INFO("E=" << p.E << " b=" << p.b << " chi=" << d.chi << " ref=" << p.chi << " err est=" << d.error);
    CHECK(d.status == Status::ok);
    CHECK(diff <= 1e-11);
    CHECK(diff <= d.error);  // the error estimate is an upper bound
  }
  WARN("worst |chi - reference| over " << ref.size() << " points: " << worst);
}

TEST_CASE("the small-angle limit", "[scattering][small-angle]") {
  // For φ = C/r² the first-order formula is exact to O(1/E²): χ_sa = π C / (2 E b²).
  const Potential ip = InversePower(2, 2.0, 1.5, 1.0);
  for (double b : {0.1, 1.0, 3.0})
    for (double E : {1.0, 100.0}) {
      const DeflectionResult s = small_angle_deflection(ip, E, b);
      CHECK(s.chi == Approx(pi * 1.5 / (2 * E * b * b)).epsilon(1e-12));
    }
  // Lucy: the relative difference χ/χ_sa − 1 falls like 1/E. (Above E ~ 1e5 the absolute
  // accuracy of χ, ~1e-15, no longer resolves it.)
  const Potential lucy = Lucy(2);
  for (double b : {0.1, 0.5, 0.9}) {
    std::vector<double> dev;
    for (double E : {1e2, 1e3, 1e4}) {
      const double chi = deflection(lucy, E, b).chi;
      const double sa = small_angle_deflection(lucy, E, b).chi;
      dev.push_back(chi / sa - 1);
    }
    INFO("b=" << b << " deviations " << dev[0] << " " << dev[1] << " " << dev[2]);
    CHECK(dev[1] / dev[0] == Approx(0.1).epsilon(0.02));
    CHECK(dev[2] / dev[1] == Approx(0.1).epsilon(0.02));
  }
  CHECK(small_angle_deflection(lucy, 1.0, 0.0).chi == 0);
  CHECK(small_angle_deflection(lucy, 1.0, 1.5).chi == 0);
  CHECK_THROWS_AS(small_angle_deflection(HardSphere(2), 1.0, 0.5), InvalidArgument);
}

TEST_CASE("both sides of E = phi(0)", "[scattering][chi][lucy][limits]") {
  const Potential lucy = Lucy(2);
  const double phi0 = lucy.phi0();
  // Head-on: bounce back below the barrier top, pass through above it.
  CHECK(deflection(lucy, 0.5 * phi0, 0.0).chi == pi);
  CHECK(deflection(lucy, 2.0 * phi0, 0.0).chi == 0);
  CHECK(deflection(lucy, 2.0 * phi0, 0.0).r0 == 0);
  // ... and continuously so as b → 0, linearly in b on both sides.
  for (double f : {0.999, 1.001}) {
    const double target = f < 1 ? pi : 0.0;
    const double d7 = std::abs(deflection(lucy, f * phi0, 1e-7).chi - target);
    const double d9 = std::abs(deflection(lucy, f * phi0, 1e-9).chi - target);
    CHECK(d9 < 1e-5);
    CHECK(d7 / d9 == Approx(100).epsilon(1e-3));
  }
  // At E = φ(0) exactly: with φ ≈ φ0 − c r² near 0 the radicand is ≈ (c/E) r² − b²/r², for which
  // 2b ∫ dr / (r² √(c r²/E − b²/r²)) = π/2 over the small-r region; so χ → π/2 as b → 0, and the
  // rest of the orbit adds O(√b).
  std::vector<double> gap;
  for (double b : {1e-6, 1e-8, 1e-10}) {
    const DeflectionResult d = deflection(lucy, phi0, b);
    CHECK(d.status == Status::ok);
    gap.push_back(std::abs(d.chi - half_pi));
  }
  CHECK(gap[0] < 1e-3);
  CHECK(gap[0] / gap[1] == Approx(10).epsilon(0.01));  // ∝ √b
  CHECK(gap[1] / gap[2] == Approx(10).epsilon(0.01));
  // b = 0 at E = φ(0) is undefined, and says so.
  const DeflectionResult d0 = deflection(lucy, phi0, 0.0);
  CHECK(d0.status == Status::degenerate);
  CHECK(d0.error >= half_pi);
}

TEST_CASE("range, cold and hot limits", "[scattering][chi][limits]") {
  const Potential lucy = Lucy(2);
  // No interaction beyond the range.
  for (double b : {1.0, 1.5, 10.0}) {
    const DeflectionResult d = deflection(lucy, 1.0, b);
    CHECK(d.chi == 0);
    CHECK(d.r0 == b);
  }
  // Just inside the range χ is tiny (~5e-22; φ ~ (1 − r)³ ~ 1e-27 there), positive, known to a
  // small relative error, and — φ/E being ~1e-27 — equal to its small-angle limit within the two
  // error estimates.
  const DeflectionResult edge = deflection(lucy, 1.0, 1 - 1e-9);
  const DeflectionResult edge_sa = small_angle_deflection(lucy, 1.0, 1 - 1e-9);
  CHECK(edge.chi > 0);
  CHECK(edge.error < 1e-5 * edge.chi);
  CHECK(std::abs(edge.chi - edge_sa.chi) <= edge.error + edge_sa.error);
  // Cold: Lucy's potential becomes a hard disk of diameter h, with 1 − r0 ∝ E^{1/3}.
  std::vector<double> dev;
  for (double E : {1e-6, 1e-9, 1e-12}) {
    const DeflectionResult d = deflection(lucy, E, 0.5);
    CHECK(d.status == Status::ok);
    dev.push_back(std::abs(d.chi - (pi - 2 * std::asin(0.5))));
  }
  CHECK(dev[0] / dev[1] == Approx(10).epsilon(0.02));
  CHECK(dev[1] / dev[2] == Approx(10).epsilon(0.02));
  // Hot: χ keeps its relative accuracy, so χ/χ_sa − 1 ∝ 1/E stays visible up to E = 1e10.
  std::vector<double> scaled;
  for (double E : {1e6, 1e8, 1e10}) {
    const DeflectionResult d = deflection(lucy, E, 0.5);
    const DeflectionResult s = small_angle_deflection(lucy, E, 0.5);
    CHECK(d.status == Status::ok);
    CHECK(d.error < 1e-13 * d.chi);
    scaled.push_back((d.chi / s.chi - 1) * E);
  }
  CHECK(scaled[1] == Approx(scaled[0]).epsilon(1e-3));
  CHECK(scaled[2] == Approx(scaled[0]).epsilon(1e-3));
}

TEST_CASE("scaling relations", "[scattering][chi][scaling]") {
  // Corresponding states (Hoover & Hess 1996, Table 1): φ_h(r) = φ_1(r/h)/h² in 2D, so
  // χ_h(E, b) = χ_1(E h², b/h).
  const double h = 2.5;
  const Potential l1 = Lucy(2, 1.0), lh = Lucy(2, h);
  // 3D normalisation is 21/16 times the 2D one: χ_3D(E) = χ_2D(16E/21).
  const Potential l3 = Lucy(3, 1.0);
  for (double E : {0.1, 1.0, 1.5, 5.0})
    for (double b : {0.05, 0.3, 0.7}) {
      CHECK(deflection(lh, E, b * h).chi == Approx(deflection(l1, E * h * h, b).chi).margin(1e-12));
      CHECK(deflection(l3, E, b).chi == Approx(deflection(l1, E * 16 / 21, b).chi).margin(1e-12));
    }
}

TEST_CASE("every kernel: the library's path agrees with a user-supplied copy", "[scattering][chi][user]") {
  // UserPotential goes through the generic increment (no cancellation-free member), so this
  // compares two evaluations of the radicand.
  for (const char* spec : {"lucy", "hoover-posch", "cubic-spline", "quintic-spline", "wendland-c2", "wendland-c4",
                           "wendland-c6", "gaussian", "lucy:dim=3"}) {
    const Potential p = parse_potential(spec);
    UserPotentialSpec us;
    us.phi = [p](double r) { return p.phi(r); };
    us.dphi = [p](double r) { return p.dphi(r); };
    us.range = p.range();
    const Knots k = p.knots();
    for (int i = 0; i < k.size; ++i) us.knots.push_back(k.r[i]);
    const Potential u = UserPotential(us);
    for (double E : {0.05, 0.5, 0.95 * p.phi0(), 1.05 * p.phi0(), 5.0})
      for (double b : {0.01, 0.2, 0.5, 0.8}) {
        const DeflectionResult a = deflection(p, E, b), c = deflection(u, E, b);
        INFO(spec << " E=" << E << " b=" << b);
        CHECK(a.status == Status::ok);
        CHECK(c.status == Status::ok);
        CHECK(a.chi >= 0);
        CHECK(a.chi <= pi);
        CHECK(std::abs(a.chi - c.chi) <= 1e-11);
      }
  }
}

TEST_CASE("Lennard-Jones: attraction, rainbow and orbiting", "[scattering][chi][lj]") {
  const LennardJones lj;
  const Potential p = lj;
  // The error estimate is honest: tightening the tolerance moves χ by less than the estimate.
  for (double E : {0.1, 0.5, 2.0})
    for (double b : {0.5, 1.0, 1.5, 2.0, 3.0}) {
      const DeflectionResult d = deflection(p, E, b);
      ScatteringOptions tight;
      tight.abs_tol = 1e-15;
      const DeflectionResult t = deflection(p, E, b, tight);
      INFO("E=" << E << " b=" << b);
      CHECK(d.status == Status::ok);
      CHECK(std::abs(d.chi - t.chi) <= d.error);
    }
  // Orbiting: a double turning point at r_c needs E = φ(r_c) + r_c φ'(r_c)/2 and
  // b_c² = r_c³ φ'(r_c)/(2E). Approaching b_c from above (three turning points, the outer one
  // tending to r_c) χ diverges logarithmically: equal steps in χ per factor 100 in b − b_c.
  const double rc = 1.6;
  const double E = lj.phi(rc) + rc * lj.dphi(rc) / 2;
  const double bc = std::sqrt(rc * rc * rc * lj.dphi(rc) / (2 * E));
  std::vector<double> chis;
  for (double delta : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const DeflectionResult d = deflection(p, E, bc * (1 + delta));
    CHECK(d.status == Status::ok);
    CHECK(d.r0 > rc);
    CHECK(d.r0 < rc * (1 + 10 * std::sqrt(delta)));
    chis.push_back(d.chi);
  }
  // At b_c itself (to rounding) the double root is detected: χ is undetermined there.
  const DeflectionResult at = deflection(p, E, bc);
  CHECK(at.status == Status::orbiting);
  CHECK(std::isinf(at.error));
  // Close to it the error estimate grows with the conditioning of r0 (∝ 1/(b − b_c)).
  CHECK(deflection(p, E, bc * (1 + 1e-8)).error > deflection(p, E, bc * (1 + 1e-4)).error);
  const double step = chis[1] - chis[0];
  CHECK(step < -1);
  CHECK(chis[2] - chis[1] == Approx(step).epsilon(1e-3));
  CHECK(chis[3] - chis[2] == Approx(step).epsilon(1e-3));
  // From below the trajectory passes the orbiting radius twice: the divergence is twice as
  // strong, and the result is either converged or flagged — never silently wrong.
  const DeflectionResult below = deflection(p, E, bc * (1 - 1e-4));
  CHECK(below.status == Status::ok);
  CHECK(below.r0 < 1.2);
  const DeflectionResult closer = deflection(p, E, bc * (1 - 1e-6));
  CHECK((closer.status == Status::ok || closer.status == Status::max_intervals));
  CHECK(closer.chi - below.chi == Approx(2 * step).epsilon(1e-3));
}

TEST_CASE("bad input throws naming the argument", "[scattering][errors]") {
  const Potential lucy = Lucy(2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto arg_of = [&](double E, double b) {
    try {
      deflection(lucy, E, b);
    } catch (const InvalidArgument& e) {
      return e.argument();
    }
    return std::string("none");
  };
  CHECK(arg_of(0.0, 0.5) == "E");
  CHECK(arg_of(-1.0, 0.5) == "E");
  CHECK(arg_of(nan, 0.5) == "E");
  CHECK(arg_of(infinity, 0.5) == "E");
  CHECK(arg_of(1.0, -0.5) == "b");
  CHECK(arg_of(1.0, nan) == "b");
  CHECK(arg_of(1.0, infinity) == "b");
  CHECK_THROWS_AS(turning_point(lucy, -1.0, 0.5), InvalidArgument);
  CHECK_THROWS_AS(small_angle_deflection(lucy, 1.0, -1.0), InvalidArgument);
  ScatteringOptions bad;
  bad.abs_tol = 0;
  CHECK_THROWS_AS(deflection(lucy, 1.0, 0.5, bad), InvalidArgument);
  bad.abs_tol = 1e-12;
  bad.max_intervals = 0;
  CHECK_THROWS_AS(deflection(lucy, 1.0, 0.5, bad), InvalidArgument);
}

TEST_CASE("turning point and evaluation counts", "[scattering][r0]") {
  const Potential lucy = Lucy(2);
  // Head-on below the barrier: φ(r0) = E.
  const TurningPoint t = turning_point(lucy, 1.0, 0.0);
  CHECK(lucy.phi(t.r0) == Approx(1.0).epsilon(1e-14));
  // Otherwise r0²(1 − φ(r0)/E) = b².
  for (double E : {0.01, 1.0, 3.0})
    for (double b : {0.1, 0.6}) {
      const TurningPoint tp = turning_point(lucy, E, b);
      // r0 is within 2 ulp of the root: r² − b² − r² φ(r)/E (in long double, with Lucy's
      // polynomial written out) changes sign between r0 − 2 ulp and r0 + 2 ulp.
      auto resid = [&](double r) {
        const long double rl = r, u = 1 - rl;
        const long double phi = static_cast<long double>(lucy.phi0()) * (1 + 3 * rl) * u * u * u;
        return rl * rl - static_cast<long double>(b) * b - rl * rl * phi / E;
      };
      double lo = tp.r0, hi = tp.r0;
      for (int i = 0; i < 2; ++i) lo = std::nextafter(lo, 0.0), hi = std::nextafter(hi, 2.0);
      CHECK(resid(lo) <= 0);
      CHECK(resid(hi) >= 0);
      CHECK(tp.evaluations > 0);
    }
  const DeflectionResult d = deflection(lucy, 1.0, 0.5);
  CHECK(d.evaluations > 0);
  CHECK(d.evaluations < 1000);
}
