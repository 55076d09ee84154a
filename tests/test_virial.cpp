#include <ktc/potential/tabulated_potential.hpp>
#include <ktc/dilute/virial.hpp>

#include <boost/math/special_functions/expint.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace ktc;

TEST_CASE("hard disks and spheres: B2 and B3 exactly", "[virial][analytic]") {
  for (double sigma : {1.0, 0.7}) {
    const double b2_2 = pi * sigma * sigma / 2, b2_3 = 2 * pi * sigma * sigma * sigma / 3;
    for (double T : {0.3, 2.0}) {  // athermal: independent of T
      const VirialCoefficient d2 = second_virial(HardSphere(2, sigma), T), d3 = second_virial(HardSphere(3, sigma), T);
      CHECK(std::abs(d2.value / b2_2 - 1) <= 1e-12);
      CHECK(std::abs(d3.value / b2_3 - 1) <= 1e-12);
      CHECK(std::abs(d2.dT) <= 1e-15);
      const VirialCoefficient t2 = third_virial(HardSphere(2, sigma), T), t3 = third_virial(HardSphere(3, sigma), T);
      REQUIRE(t2.status == Status::ok);
      REQUIRE(t3.status == Status::ok);
      CHECK(std::abs(t2.value / (b2_2 * b2_2) - (4.0 / 3 - std::sqrt(3.0) / pi)) <= 1e-10);
      CHECK(std::abs(t3.value / (b2_3 * b2_3) - 5.0 / 8) <= 1e-10);
      CHECK(t2.error <= 1e-10 * t2.value);
    }
  }
}

TEST_CASE("2D Gaussian potential: B2 = (pi sigma^2/2) Ein(eps/kT)", "[virial][analytic]") {
  // φ = ε e^{−r²/σ²}: with x = r²/σ² and y = (ε/kT) e^{−x}, B2 = −(πσ²/2) ∫₀^a (e^{−y} − 1)/y dy
  // = (πσ²/2) Ein(a), a = ε/kT, Ein(a) = E1(a) + ln a + γ.
  const double eps = 2.0, sigma = 0.8;
  UserPotentialSpec spec;
  spec.phi = [=](double r) { return eps * std::exp(-r * r / (sigma * sigma)); };
  spec.dphi = [=](double r) { return -2 * r / (sigma * sigma) * eps * std::exp(-r * r / (sigma * sigma)); };
  spec.dim = 2;
  spec.name = "gaussian-2d";
  const Potential g = UserPotential(spec);
  for (double T : {0.1, 1.0, 10.0}) {
    const double a = eps / T;
    const double ein = boost::math::expint(1, a) + std::log(a) + 0.57721566490153286061;
    const double exact = pi * sigma * sigma / 2 * ein;
    const VirialCoefficient b = second_virial(g, T);
    INFO("T = " << T);
    CHECK(std::abs(b.value / exact - 1) <= 1e-12);
    // dB2/dT = (πσ²/2) dEin(a)/da · (−a/T) = −(πσ²/2)(1 − e^{−a})/T
    CHECK(std::abs(b.dT / (-pi * sigma * sigma / 2 * (-std::expm1(-a)) / T) - 1) <= 1e-10);
  }
}

TEST_CASE("Lennard-Jones 12-6: B2* against the exact series", "[virial][lj]") {
  // B2*/b0 with b0 = 2πσ³/3: B2* = −Σ_j 2^{j−3/2}/j! Γ((2j − 1)/4) T*^{−(2j+1)/4}
  // (Hirschfelder, Curtiss & Bird, Eq. 3.6-9).
  const Potential lj = LennardJones(3);
  for (double T : {1.0, 2.0, 5.0}) {
    double series = 0;
    for (int j = 0; j < 80; ++j)
      series -= std::pow(2.0, j - 1.5) / std::tgamma(j + 1.0) * std::tgamma((2 * j - 1) / 4.0) * std::pow(T, -(2 * j + 1) / 4.0);
    const VirialCoefficient b = second_virial(lj, T);
    INFO("T* = " << T << "  B2* = " << b.value / (2 * pi / 3) << "  series " << series);
    CHECK(std::abs(b.value / (2 * pi / 3) - series) <= 1e-10 * std::max(1.0, std::abs(series)));
  }
}

TEST_CASE("Lennard-Jones 12-6: B3 against an independent bipolar-coordinate quadrature", "[virial][lj]") {
  // 3D: B3 = −(8π²/3) ∫∫ r s f(r) f(s) [F(r + s) − F(|r − s|)] dr ds, F(u) = ∫₀^u t f(t) dt —
  // a different reduction (no θ-integral) evaluated here with plain composite Gauss–Legendre.
  const Potential lj = LennardJones(3);
  for (double T : {1.0, 2.0, 5.0}) {
    auto f = [&](double r) { return std::expm1(-lj.phi(r) / T); };
    // F on a fine grid by composite 5-point Gauss–Legendre, then the double integral likewise.
    const double L = 12.0;
    const int n = 1200;
    const double h = L / n;
    const double x5[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    const double w5[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
    std::vector<double> Fgrid(2 * n + 1, 0.0);
    for (int i = 0; i < 2 * n; ++i) {
      double s = 0;
      for (int k = 0; k < 5; ++k) {
        const double t = (i + 0.5 + 0.5 * x5[k]) * h;
        s += w5[k] * t * f(t);
      }
      Fgrid[i + 1] = Fgrid[i] + 0.5 * h * s;
    }
    auto F = [&](double u) {  // cubic-free: integrate the last partial cell exactly with 5 points
      const int i = std::min(2 * n - 1, static_cast<int>(u / h));
      const double a = i * h, len = u - a;
      double s = 0;
      for (int k = 0; k < 5; ++k) {
        const double t = a + 0.5 * len * (1 + x5[k]);
        s += w5[k] * t * f(t);
      }
      return Fgrid[i] + 0.5 * len * s;
    };
    double sum = 0;
    const int m = 300;
    const double hm = L / m;
    for (int i = 0; i < m; ++i)
      for (int ki = 0; ki < 5; ++ki) {
        const double r = (i + 0.5 + 0.5 * x5[ki]) * hm, fr = f(r);
        for (int j = 0; j < m; ++j)
          for (int kj = 0; kj < 5; ++kj) {
            const double s = (j + 0.5 + 0.5 * x5[kj]) * hm;
            sum += 0.25 * hm * hm * w5[ki] * w5[kj] * r * s * fr * f(s) * (F(r + s) - F(std::abs(r - s)));
          }
      }
    const double ref = -(8 * pi * pi / 3) * sum;  // the r, s > 12σ tail is below 1e-7 of B3
    const VirialCoefficient b = third_virial(lj, T);
    const double b0 = 2 * pi / 3;
    INFO("T* = " << T << "  B3* = " << b.value / (b0 * b0) << "  reference " << ref / (b0 * b0));
    REQUIRE(b.status == Status::ok);
    CHECK(std::abs(b.value - ref) <= 1e-6 * std::abs(ref));
  }
}

TEST_CASE("Lucy 2D: high-temperature B2 -> 1/(2kT), and Table 3 at rho = 1", "[virial][lucy][paper]") {
  const Potential lucy = Lucy(2, 1.0);
  // Mean field: f ≈ −φ/kT and ∫φ d²r = 1, so 2kT B2 → 1 with a correction ∝ 1/T.
  double prev = 1;
  for (double T : {10.0, 100.0, 1000.0}) {
    const double gap = 1 - 2 * T * second_virial(lucy, T).value;
    CHECK(gap > 0);
    CHECK(gap < prev / 5);
    prev = gap;
  }
  CHECK(prev < 2e-3);
  // Table 3 (isokinetic MD, K/N = kT): potential part of PV/N at ρ = 1 (data/table3_...csv).
  std::ifstream in(std::string(KTC_DATA_DIR) + "/table3_hoover_hess_1996.csv");
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    double rho, T, e_pot, e_kin, pv_pot, pv_kin;
    char c;
    ss >> rho >> c >> T >> c >> e_pot >> c >> e_kin >> c >> pv_pot >> c >> pv_kin;
    if (rho != 1) continue;
    ++rows;
    const VirialState s = virial_state(second_virial(lucy, T), third_virial(lucy, T), rho);
    INFO("T = " << T << "  three-term PV_pot/N = " << s.PV_pot_3 << "  paper " << pv_pot);
    CHECK(std::abs(s.PV_pot_3 / pv_pot - 1) < 0.02);
  }
  CHECK(rows == 4);
}

TEST_CASE("virial coefficients: tightening changes values by less than the reported error", "[virial]") {
  VirialOptions loose, tight;
  loose.rel_tol = 1e-7;
  tight.rel_tol = 1e-12;
  for (const Potential& p : {Potential(Lucy(2, 1.0)), Potential(Lucy(3, 1.0)), Potential(WendlandC4(2, 1.0)),
                             Potential(CubicSpline(2, 1.0))})
    for (double T : {0.3, 3.0}) {
      const VirialCoefficient a2 = second_virial(p, T, loose), b2 = second_virial(p, T, tight);
      const VirialCoefficient a3 = third_virial(p, T, loose), b3 = third_virial(p, T, tight);
      INFO(p.name() << " T = " << T);
      CHECK(std::abs(a2.value - b2.value) <= a2.error + b2.error);
      CHECK(std::abs(a3.value - b3.value) <= a3.error + b3.error);
      CHECK(std::abs(a3.dT - b3.dT) <= a3.dT_error + b3.dT_error + 1e-7 * std::abs(b3.dT));
    }
}

TEST_CASE("virial: temperature derivatives against central differences", "[virial]") {
  for (const Potential& p : {Potential(Lucy(2, 1.0)), Potential(Lucy(3, 1.0)), Potential(LennardJones(3))})
    for (double T : {0.7, 3.0}) {
      // Richardson-extrapolated central differences: O(h⁴) ≈ 1e-11 relative, plus ~1e-10/h from
      // the values themselves.
      const double h = 2e-3 * T;
      auto cd = [&](auto&& B, double step) { return (B(T + step) - B(T - step)) / (2 * step); };
      auto B2v = [&](double t) { return second_virial(p, t).value; };
      auto B3v = [&](double t) { return third_virial(p, t).value; };
      const double d2 = (4 * cd(B2v, h / 2) - cd(B2v, h)) / 3, d3 = (4 * cd(B3v, h / 2) - cd(B3v, h)) / 3;
      const VirialCoefficient b2 = second_virial(p, T), b3 = third_virial(p, T);
      INFO(p.spec() << " T = " << T);
      CHECK(std::abs(b2.dT - d2) <= 1e-7 * std::abs(d2) + 1e-9);
      CHECK(std::abs(b3.dT - d3) <= 1e-7 * std::abs(d3) + 1e-9);
    }
}

TEST_CASE("virial: extreme temperatures stay finite (hard-disk and mean-field limits)", "[virial]") {
  const Potential lucy = Lucy(2, 1.0);
  const VirialCoefficient cold = second_virial(lucy, 1e-300), hot = second_virial(lucy, 1e300);
  CHECK(cold.status == Status::ok);
  CHECK(std::abs(cold.value / (pi / 2) - 1) < 1e-12);  // hard disks of diameter h
  CHECK(std::isfinite(cold.dT));
  CHECK(hot.status == Status::ok);
  CHECK(std::abs(hot.value * 2e300 - 1) < 1e-12);  // B2 → 1/(2kT)
}

TEST_CASE("virial: bad input", "[virial][errors]") {
  const Potential lucy = Lucy(2, 1.0);
  CHECK_THROWS_AS(second_virial(lucy, 0.0), InvalidArgument);
  CHECK_THROWS_AS(third_virial(lucy, -1.0), InvalidArgument);
  CHECK_THROWS_AS(second_virial(lucy, std::nan("")), InvalidArgument);
  VirialOptions bad;
  bad.rel_tol = 0;
  CHECK_THROWS_AS(second_virial(lucy, 1.0, bad), InvalidArgument);
  const VirialCoefficient a = second_virial(lucy, 1.0), b = third_virial(lucy, 2.0);
  CHECK_THROWS_AS(virial_state(a, b, 1.0), InvalidArgument);
  CHECK_THROWS_AS(virial_state(a, third_virial(lucy, 1.0), -1.0), InvalidArgument);
}

TEST_CASE("virial series: an overflowing value is not ok", "[virial][faults]") {
  // issue 31 (d): rho = 1e300 gave PV_pot_3 = inf with status ok
  const Potential lucy = Lucy(2, 1.0);
  const VirialCoefficient b2 = second_virial(lucy, 1.0), b3 = third_virial(lucy, 1.0);
  CHECK(virial_state(b2, b3, 1.0).status == Status::ok);
  const VirialState s = virial_state(b2, b3, 1e300);
  CHECK(std::isinf(s.PV_pot_3));
  CHECK(s.status == Status::inaccurate);
}

TEST_CASE("B3 of a rough table: the levels above a failed inner quadrature stop refining", "[virial][table][faults]") {
  // issue 31 (i): a 10^5-row table of Lucy's phi with 0.1 % noise (a spline of 10^5 pieces, no smooth
  // series) made B3's nested quadratures spend the whole default budget, 2e9 evaluations (328 s).
  const std::size_t n = 100000;
  std::vector<double> r(n), phi(n);
  std::uint64_t state = 12345;
  for (std::size_t i = 0; i < n; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;  // [-0.5, 0.5)
    r[i] = static_cast<double>(i) / static_cast<double>(n - 1);
    phi[i] = i + 1 == n ? 0.0 : Lucy(2, 1.0).phi(r[i]) * (1 + 2e-3 * u);
  }
  const Potential rough = tabulated_potential(r, phi, 2);
  VirialOptions o;
  o.max_evaluations = 200'000'000;  // a tenth of the default: before, B3 spent all of it
  const VirialCoefficient b3 = third_virial(rough, 1.0, o);
  CHECK(b3.status == Status::max_intervals);
  CHECK(b3.evaluations < 50'000'000);
  CHECK(std::abs(b3.value - third_virial(Lucy(2, 1.0), 1.0).value) < 1e-2 * b3.value);
}
