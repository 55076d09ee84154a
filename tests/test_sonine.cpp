#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/sonine.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace ktc;

namespace {

/// Generalised Laguerre L_p^{(α)}(y) by the three-term recurrence (independent of the library).
double laguerre(int p, double alpha, double y) {
  double l0 = 1, l1 = 1 + alpha - y;
  if (p == 0) return l0;
  for (int k = 1; k < p; ++k) {
    const double l2 = ((2 * k + 1 + alpha - y) * l1 - (k + alpha) * l0) / (k + 1);
    l0 = l1;
    l1 = l2;
  }
  return l1;
}

/// Gauss–Hermite nodes and weights for e^{−u²} (Golub–Welsch).
void gauss_hermite(int n, std::vector<double>& x, std::vector<double>& w) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) J(k, k - 1) = J(k - 1, k) = std::sqrt(0.5 * k);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
  x.resize(static_cast<std::size_t>(n));
  w.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    x[static_cast<std::size_t>(k)] = es.eigenvalues()(k);
    w[static_cast<std::size_t>(k)] = std::sqrt(M_PI) * es.eigenvectors()(0, k) * es.eigenvectors()(0, k);
  }
}

using Vec = std::array<double, 3>;

/// F_p(W) for viscosity (the D×D traceless tensor times L_p^{(D/2+1)}) or conductivity and
/// self-diffusion (the vector times L_p^{(D/2)}), flattened.
std::vector<double> sonine_function(SonineKind kind, int dim, int p, const Vec& W) {
  double w2 = 0;
  for (int i = 0; i < dim; ++i) w2 += W[static_cast<std::size_t>(i)] * W[static_cast<std::size_t>(i)];
  std::vector<double> f;
  if (kind != SonineKind::viscosity) {
    const double L = laguerre(p, 0.5 * dim, w2);
    for (int i = 0; i < dim; ++i) f.push_back(L * W[static_cast<std::size_t>(i)]);
  } else {
    const double L = laguerre(p, 0.5 * dim + 1, w2);
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j)
        f.push_back(L * (W[static_cast<std::size_t>(i)] * W[static_cast<std::size_t>(j)] - (i == j ? w2 / dim : 0.0)));
  }
  return f;
}

/// ⟨ΔF_p · ΔF_q⟩ over u ~ e^{−u²}/π^{D/2}, W₁,₂ = (u ± γ)/√2, W₁',₂' = (u ± γ')/√2, by a
/// tensor-product Gauss–Hermite rule (exact for these polynomials).
double brute_force_kernel(SonineKind kind, int dim, int p, int q, double gamma, double chi) {
  std::vector<double> x, w;
  gauss_hermite(12, x, w);
  const Vec g{gamma, 0, 0}, gp{gamma * std::cos(chi), gamma * std::sin(chi), 0};
  const std::size_t n = x.size(), n3 = dim == 3 ? n : 1;
  double sum = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t c = 0; c < n3; ++c) {
        const Vec u{x[a], x[b], dim == 3 ? x[c] : 0.0};
        const double wt = w[a] * w[b] * (dim == 3 ? w[c] : 1.0);
        auto vel = [&](const Vec& off, double sign) {
          Vec v{};
          for (std::size_t i = 0; i < 3; ++i) v[i] = (u[i] + sign * off[i]) / std::sqrt(2.0);
          return v;
        };
        auto delta = [&](int k) {  // F₁' + F₂' − F₁ − F₂; the labelled particle's F₁' − F₁ for diffusion
          const bool self = kind == SonineKind::diffusion;
          std::vector<double> d = sonine_function(kind, dim, k, vel(gp, 1));
          const auto f2 = sonine_function(kind, dim, k, vel(gp, -1));
          const auto f3 = sonine_function(kind, dim, k, vel(g, 1));
          const auto f4 = sonine_function(kind, dim, k, vel(g, -1));
          for (std::size_t i = 0; i < d.size(); ++i) d[i] += self ? -f3[i] : f2[i] - f3[i] - f4[i];
          return d;
        };
        const auto dp = delta(p), dq = delta(q);
        double dot = 0;
        for (std::size_t i = 0; i < dp.size(); ++i) dot += dp[i] * dq[i];
        sum += wt * dot;
      }
  return sum / std::pow(M_PI, 0.5 * dim);
}

/// Σ c γ^{2s} (1 − cos^l χ): the library's kernel for a cross section concentrated at (γ, χ).
double library_kernel(const SonineBrackets& br, int p, int q, double gamma, double chi) {
  double k = 0;
  for (const BracketTerm& t : br.terms(p, q))
    k += static_cast<double>(t.coefficient) * std::pow(gamma, 2 * t.s) * (1 - std::pow(std::cos(chi), t.l));
  return k;
}

}  // namespace

TEST_CASE("Sonine brackets, 3D: the second approximation equals Chapman & Cowling's coefficients", "[sonine][analytic]") {
  // Chapman & Cowling (1970) §9.3 / Hirschfelder, Curtiss & Bird Eq. 7.4-?: with b_00 = 4Ω22 there,
  // b_01 = 7Ω22 − 2Ω23, b_11 = 301/12 Ω22 − 7Ω23 + Ω24 (viscosity) and a_11 = 77/4 Ω22 − 7Ω23 + Ω24.
  // Here b_00 = Ω22, i.e. one quarter of theirs. Checked as linear functionals of random Ω.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  std::array<double, 8> o{};
  for (auto& v : o) v = u(rng);
  auto omega = [&](int l, int s) { return l == 2 ? o[static_cast<std::size_t>(s)] : 100.0 * l + s; };
  const SonineBrackets& b = sonine_brackets(3, SonineKind::viscosity, 2);
  const SonineBrackets& a = sonine_brackets(3, SonineKind::conductivity, 2);
  CHECK(b.evaluate_with(0, 0, omega) == Approx(o[2]).epsilon(1e-15));
  CHECK(b.evaluate_with(0, 1, omega) == Approx((7 * o[2] - 2 * o[3]) / 4).epsilon(1e-15));
  CHECK(b.evaluate_with(1, 0, omega) == Approx((7 * o[2] - 2 * o[3]) / 4).epsilon(1e-15));
  CHECK(b.evaluate_with(1, 1, omega) == Approx((301.0 / 12 * o[2] - 7 * o[3] + o[4]) / 4).epsilon(1e-15));
  CHECK(a.evaluate_with(0, 0, omega) == Approx(o[2]).epsilon(1e-15));
  CHECK(a.evaluate_with(0, 1, omega) == Approx((7 * o[2] - 2 * o[3]) / 4).epsilon(1e-15));
  CHECK(a.evaluate_with(1, 1, omega) == Approx((77.0 / 4 * o[2] - 7 * o[3] + o[4]) / 4).epsilon(1e-15));
  // Third order brings in Ω^(4,4) (Chapman & Cowling's b_33, a_33).
  bool has44 = false;
  for (const BracketTerm& t : sonine_brackets(3, SonineKind::viscosity, 3).terms(2, 2)) has44 = has44 || (t.l == 4 && t.s == 4);
  CHECK(has44);
  CHECK(b.lmax() == 2);
  CHECK(b.smax() == 4);
}

TEST_CASE("self-diffusion, 3D: the second approximation equals Chapman & Cowling's (Kihara's) formula", "[sonine][analytic]") {
  // [D]_2/[D]_1 = 1/(1 − Δ), Δ = (6C* − 5)²/(55 − 12B* + 16A*) (Hirschfelder, Curtiss & Bird
  // §8.2; Δ = d01²/(d00 d11) for the labelled particle's brackets), with A* = Ω*(2,2)/Ω*(1,1),
  // B* = (5Ω*(1,2) − 4Ω*(1,3))/Ω*(1,1), C* = Ω*(1,2)/Ω*(1,1) and Ω* = Ω/Ω_hard-sphere. Checked
  // for random Ω* (any potential's): the identity is exact.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  const SonineBrackets& d = sonine_brackets(3, SonineKind::diffusion, 2);
  for (int trial = 0; trial < 5; ++trial) {
    std::array<std::array<double, 8>, 8> r{};
    for (auto& row : r)
      for (auto& v : row) v = u(rng);
    auto omega = [&](int l, int s) {
      return hard_sphere_omega(3, l, s, 1.0, 1.0) * r[static_cast<std::size_t>(l)][static_cast<std::size_t>(s)];
    };
    const double A = r[2][2] / r[1][1], B = (5 * r[1][2] - 4 * r[1][3]) / r[1][1], C = r[1][2] / r[1][1];
    const double delta = std::pow(6 * C - 5, 2) / (55 - 12 * B + 16 * A);
    const long double d00 = d.evaluate_with(0, 0, omega), d01 = d.evaluate_with(0, 1, omega),
                      d11 = d.evaluate_with(1, 1, omega);
    CHECK(static_cast<double>(d01 * d01 / (d00 * d11)) == Approx(delta).epsilon(1e-12));
    CHECK(static_cast<double>(d00) == Approx(omega(1, 1)).epsilon(1e-14));  // normalised to Ω^(1,1)
  }
}

TEST_CASE("Sonine brackets equal a brute-force Gauss-Hermite average of the collisional change, 2D and 3D",
          "[sonine][independent]") {
  // An independent evaluation of the defining integral for a cross section concentrated at one
  // (γ, χ): explicit velocity vectors, explicit Laguerre polynomials, a product rule over u.
  // The ratio to the library's coefficient sum must be one constant (the normalisation).
  for (int dim : {2, 3})
    for (SonineKind kind : {SonineKind::viscosity, SonineKind::conductivity, SonineKind::diffusion}) {
      const SonineBrackets& br = sonine_brackets(dim, kind, 4);
      const int shift = kind == SonineKind::conductivity ? 1 : 0;  // Laguerre index of bracket index 0
      const double ref = brute_force_kernel(kind, dim, shift, shift, 1.0, 1.0) / library_kernel(br, 0, 0, 1.0, 1.0);
      for (double gamma : {0.4, 1.3, 2.2})
        for (double chi : {0.3, 1.7, 3.0})
          for (int p = 0; p < 4; ++p)
            for (int q = p; q < 4; ++q) {
              const double direct = brute_force_kernel(kind, dim, p + shift, q + shift, gamma, chi);
              const double lib = library_kernel(br, p, q, gamma, chi) * ref;
              INFO("dim " << dim << " kind " << static_cast<int>(kind) << " (p,q) = (" << p << "," << q << ") γ " << gamma
                          << " χ " << chi);
              CHECK(lib == Approx(direct).epsilon(1e-10).margin(1e-12 * std::abs(ref)));
            }
    }
}

TEST_CASE("Maxwell molecules: every off-diagonal bracket vanishes for any angular dependence", "[sonine][analytic]") {
  // For Q^(l) ∝ 1/g (φ ∝ r^{−4} in 3D, r^{−2} in 2D) Ω^(l,s) = Γ(s + D/2)·A_l for some A_l; the
  // Sonine polynomials are then eigenfunctions of the collision operator, whatever the A_l.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.2, 3.0);
  std::array<double, 32> A{};
  for (auto& v : A) v = u(rng);
  for (int dim : {2, 3})
    for (SonineKind kind : {SonineKind::viscosity, SonineKind::conductivity, SonineKind::diffusion}) {
      const int N = 12;
      const SonineBrackets& br = sonine_brackets(dim, kind, N);
      auto omega = [&](int l, int s) { return std::tgamma(s + 0.5 * dim) * A[static_cast<std::size_t>(l)]; };
      for (int p = 0; p < N; ++p)
        for (int q = p + 1; q < N; ++q) {
          long double mag = 0;
          for (const BracketTerm& t : br.terms(p, q)) mag += std::fabs(t.coefficient * omega(t.l, t.s));
          INFO("dim " << dim << " (p,q) = (" << p << "," << q << ")");
          CHECK(std::fabs(br.evaluate_with(p, q, omega)) <= 1e-15L * mag);
        }
    }
}

TEST_CASE("hard spheres, 3D: Sonine sequence to the classical converged factors", "[sonine][analytic]") {
  const int N = 10;
  const CollisionIntegralResult om = hard_sphere_collision_integrals(3, 1.7, sonine_lmax(3, N), sonine_smax(3, N), 0.8);
  const SonineTransportResult r = sonine_transport(om, N);
  CHECK(r.status == Status::ok);
  // Exact second approximations (Chapman & Cowling): 1 + 3/202 and 1 + 1/44.
  CHECK(r.eta.ratio(2) == Approx(1 + 3.0 / 202).epsilon(1e-12));
  CHECK(r.kappa.ratio(2) == Approx(1 + 1.0 / 44).epsilon(1e-12));
  // Pekeris & Alterman (1957); Tompson, Tipton & Loyalka (2007): 1.016034 and 1.025218.
  CHECK(std::abs(r.eta.ratio(N) - 1.016034) < 1e-6);
  CHECK(std::abs(r.kappa.ratio(N) - 1.025218) < 1e-6);
  // First order is the closed form; the sequence increases (a variational bound) and converges.
  CHECK(r.eta.at(1) == Approx(first_order_transport(om).eta).epsilon(1e-14));
  for (int n = 2; n <= N; ++n) {
    CHECK(r.eta.at(n) > r.eta.at(n - 1));
    CHECK(r.kappa.at(n) > r.kappa.at(n - 1));
  }
  CHECK(r.eta.converged_order > 0);
  CHECK(r.kappa.converged_order > 0);
  // κ from its own (conductivity) bracket at first order, against the closed form (75k/64σ²)(kT/πm)^{1/2}.
  CHECK(r.kappa.at(1) == Approx(75.0 / (64 * 0.8 * 0.8) * std::sqrt(1.7 / pi)).epsilon(1e-13));
  // Self-diffusion: nD₁ = (3/8σ²)(kT/πm)^{1/2}; the second approximation 1/(1 − 1/59) = 59/58
  // (Chapman & Cowling's formula with A* = B* = C* = 1, tested above); the sequence increases and
  // converges (to 1.018954, between the η and κ factors).
  CHECK(r.nD.at(1) == Approx(3.0 / (8 * 0.8 * 0.8) * std::sqrt(1.7 / pi)).epsilon(1e-13));
  CHECK(r.nD.ratio(2) == Approx(59.0 / 58).epsilon(1e-12));
  for (int n = 2; n <= N; ++n) CHECK(r.nD.at(n) > r.nD.at(n - 1));
  CHECK(r.nD.converged_order > 0);
  CHECK(r.nD.ratio(N) > r.eta.ratio(N));
  CHECK(r.nD.ratio(N) < r.kappa.ratio(N));
}

TEST_CASE("hard disks, 2D: converged factors against Gass (1971)", "[sonine][literature]") {
  const int N = 14;
  const CollisionIntegralResult om = hard_sphere_collision_integrals(2, 1.0, sonine_lmax(2, N), sonine_smax(2, N), 1.0);
  const SonineTransportResult r = sonine_transport(om, N, 1e-7);
  REQUIRE(r.status == Status::ok);
  // Converged to 1e-7: every step from the converged order on is below 1e-7.
  REQUIRE(r.eta.converged_order > 0);
  REQUIRE(r.kappa.converged_order > 0);
  // Gass quotes 1.022 (η) and 1.029 (κ) to three decimals: η rounds to 1.022; κ = 1.02972… lies in
  // [1.029, 1.030), i.e. Gass's κ digit is truncated (or a third-order value, 1.02910).
  CHECK(std::abs(r.eta.ratio(N) - 1.022) < 5e-4);
  CHECK(r.kappa.ratio(N) >= 1.029);
  CHECK(r.kappa.ratio(N) < 1.030);
  // κ from its own bracket at first order, against Gass's (2k/σ)(kT/πm)^{1/2} (σ = T = m = 1).
  CHECK(r.kappa.at(1) == Approx(2 * std::sqrt(1 / pi)).epsilon(1e-13));
  for (int n = 2; n <= N; ++n) CHECK(r.eta.at(n) > r.eta.at(n - 1));
  // Self-diffusion: nD₁ = (1/2σ)(kT/πm)^{1/2} (the 2D closed form), increasing to its converged value.
  CHECK(r.nD.at(1) == Approx(0.5 * std::sqrt(1 / pi)).epsilon(1e-13));
  for (int n = 2; n <= N; ++n) CHECK(r.nD.at(n) > r.nD.at(n - 1));
  CHECK(r.nD.converged_order > 0);
}

TEST_CASE("Maxwell molecules through the whole chain: every order equals the first", "[sonine][chain]") {
  CollisionOptions opt;
  opt.rel_tol = 1e-10;
  for (const char* spec : {"inverse-power:n=2,dim=2", "inverse-power:n=4,dim=3"}) {
    const Potential p = parse_potential(spec);
    const SonineTransportResult r = sonine_transport(p, 0.7, 8, 1e-6, opt);
    INFO(spec);
    REQUIRE(r.status == Status::ok);
    for (int n = 2; n <= 8; ++n) {
      CHECK(std::abs(r.eta.ratio(n) - 1) < 1e-10);
      CHECK(std::abs(r.kappa.ratio(n) - 1) < 1e-10);
      CHECK(std::abs(r.nD.ratio(n) - 1) < 1e-10);
    }
    CHECK(r.eta.converged_order == 2);
  }
}

TEST_CASE("Lucy 2D: converged eta and kappa at the Table 4 temperatures", "[sonine][lucy]") {
  const Potential lucy = parse_potential("lucy");
  CollisionOptions opt;
  opt.rel_tol = 1e-8, opt.threads = 2;
  const std::vector<double> T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};
  const auto table = sonine_transport(lucy, T, max_sonine_order, 1e-6, opt);
  for (std::size_t i = 0; i < T.size(); ++i) {
    const SonineTransportResult& r = table[i];
    INFO("T = " << T[i]);
    REQUIRE(r.status == Status::ok);
    CHECK(r.eta.converged_order > 0);
    CHECK(r.kappa.converged_order > 0);
    // Higher orders raise both (the first approximation is a variational lower bound).
    CHECK(r.eta.ratio(max_sonine_order) > 1);
    CHECK(r.kappa.ratio(max_sonine_order) > r.eta.ratio(max_sonine_order));
    CHECK(r.eta.at(1) == Approx(first_order_transport(lucy, T[i], opt).eta).epsilon(1e-7));
  }
  // The direct single-temperature path agrees with the table within the error estimates, and a
  // looser tolerance's error estimate covers its difference from a tight one.
  for (double t : {0.3, 3.0}) {
    const SonineTransportResult d = sonine_transport(lucy, t, 8, 1e-6, opt);
    CollisionOptions loose = opt;
    loose.rel_tol = 1e-5;
    const SonineTransportResult l = sonine_transport(lucy, t, 8, 1e-6, loose);
    const SonineTransportResult& tb = table[t == 0.3 ? 3 : 5];
    for (int n : {1, 4, 8}) {
      INFO("T = " << t << " order " << n);
      CHECK(std::abs(d.eta.at(n) - tb.eta.at(n)) <= d.eta.error[n - 1] + tb.eta.error[n - 1]);
      CHECK(std::abs(d.kappa.at(n) - tb.kappa.at(n)) <= d.kappa.error[n - 1] + tb.kappa.error[n - 1]);
      CHECK(std::abs(l.eta.at(n) - d.eta.at(n)) <= l.eta.error[n - 1]);
      CHECK(std::abs(l.kappa.at(n) - d.kappa.at(n)) <= l.kappa.error[n - 1]);
      CHECK(l.eta.error[n - 1] < 1e-5 * l.eta.at(n));
    }
  }
}

TEST_CASE("Lucy 2D: Sonine factors tend to the hard-disk values cold and to the small-angle values hot",
          "[sonine][lucy][limits]") {
  const int N = max_sonine_order;
  // Hot: χ → χ₁(b)/E, so Q^(l) → l·S/(2E²) and Ω^(l,s) ∝ l·Γ(s − 1/2): a closed-form set.
  CollisionIntegralResult small = hard_sphere_collision_integrals(2, 1.0, sonine_lmax(2, N), sonine_smax(2, N), 1.0);
  for (int l = 1; l <= small.lmax; ++l)
    for (int s = 1; s <= small.smax; ++s)
      small.value[static_cast<std::size_t>((l - 1) * small.smax + (s - 1))] = l * std::tgamma(s - 0.5);
  const SonineTransportResult hot = sonine_transport(small, N);
  const SonineTransportResult disks =
      sonine_transport(hard_sphere_collision_integrals(2, 1.0, sonine_lmax(2, N), sonine_smax(2, N), 1.0), N);
  const Potential lucy = parse_potential("lucy");
  CollisionOptions opt;
  opt.rel_tol = 1e-8;
  double prev_hot = 1, prev_cold = 1;
  for (double T : {30.0, 300.0, 3000.0}) {
    const SonineTransportResult r = sonine_transport(lucy, T, N, 1e-6, opt);
    const double d = std::abs(r.eta.ratio(N) - hot.eta.ratio(N)) + std::abs(r.kappa.ratio(N) - hot.kappa.ratio(N));
    CHECK(d < 0.5 * prev_hot);
    prev_hot = d;
  }
  CHECK(prev_hot < 3e-4);
  for (double T : {1e-3, 1e-5, 1e-7}) {
    const SonineTransportResult r = sonine_transport(lucy, T, N, 1e-6, opt);
    const double d = std::abs(r.eta.ratio(N) - disks.eta.ratio(N)) + std::abs(r.kappa.ratio(N) - disks.kappa.ratio(N));
    CHECK(d < 0.5 * prev_cold);
    prev_cold = d;
  }
  CHECK(prev_cold < 1e-4);
}

TEST_CASE("Sonine transport: bad input and an indefinite bracket matrix", "[sonine][errors]") {
  const CollisionIntegralResult hs = hard_sphere_collision_integrals(3, 1.0, 4, 8, 1.0);
  CHECK_THROWS_AS(sonine_transport(hs, 0), InvalidArgument);
  CHECK_THROWS_AS(sonine_transport(hs, 8), InvalidArgument);  // needs l ≤ 8, s ≤ 16
  CHECK_THROWS_AS(sonine_transport(hs, 2, -1.0), InvalidArgument);
  CHECK_THROWS_AS(SonineBrackets(4, SonineKind::viscosity, 2), InvalidArgument);
  CHECK_THROWS_AS(SonineBrackets(2, SonineKind::viscosity, SonineBrackets::max_order + 1), InvalidArgument);
  CHECK_THROWS_AS(sonine_brackets(2, SonineKind::viscosity, 3).terms(3, 0), InvalidArgument);
  CHECK_THROWS_AS(sonine_transport(parse_potential("lucy"), 1.0, max_sonine_order + 1), InvalidArgument);
  // A made-up Ω^(4,4) < 0 makes b_22 negative: orders ≥ 3 are reported, not inverted.
  CollisionIntegralResult bad = hard_sphere_collision_integrals(3, 1.0, sonine_lmax(3, 4), sonine_smax(3, 4), 1.0);
  bad.value[static_cast<std::size_t>(3 * bad.smax + 3)] = -1e6;
  const SonineTransportResult r = sonine_transport(bad, 4);
  CHECK(r.status == Status::degenerate);
  CHECK(std::isfinite(r.eta.at(2)));
  CHECK(std::isnan(r.eta.at(3)));
}

TEST_CASE("kinetic-model ratios (m/k) kappa/eta", "[sonine][models]") {
  CHECK(first_order_eucken_ratio(2) == 4);
  CHECK(bgk_eucken_ratio(2) == 2);
  CHECK(fokker_planck_eucken_ratio(2) == Approx(4.0 / 3));
  CHECK(bgk_eucken_ratio(3) == 2.5);
  CHECK(fokker_planck_eucken_ratio(3) == Approx(5.0 / 3));
  CHECK_THROWS_AS(bgk_eucken_ratio(1), InvalidArgument);
  // The Boltzmann value is exactly 4 only at first order: hard disks converge above it.
  const int N = 8;
  const SonineTransportResult r =
      sonine_transport(hard_sphere_collision_integrals(2, 1.0, sonine_lmax(2, N), sonine_smax(2, N), 1.0), N);
  CHECK(r.eucken_ratio(N) > 4.02);
  CHECK(r.eucken_ratio(N) == Approx(4 * r.kappa.ratio(N) / r.eta.ratio(N)).epsilon(1e-14));
}

// Issue 31: a limit reached by a sub-step (here the cross-section table's panel budget) is judged
// by its effect on each final value — ok when that value's propagated error still meets the
// tolerance, the stage's status when not — and checked against a tighter, independent computation
// (the direct path at 1e-13): every value judged ok is within its stated error of it. (Lucy's
// table needs a target near rounding, 3e-14, before three panels are too few.)
TEST_CASE("per-value status: a table that ran out of panels, judged against a tighter computation",
          "[sonine][status]") {
  const Potential lucy = Lucy(2, 1.0);
  const std::vector<double> T{0.01, 0.1, 1, 10};
  const int order = 4;
  CollisionOptions opt;
  opt.rel_tol = 3e-13;
  CrossSectionTableOptions to;
  to.rel_tol = 3e-14;
  to.max_panels = 3;  // too few: the table ends max_intervals
  const CrossSectionTable table(lucy, collision_energy_min(T.front(), opt.rel_tol), 
                                collision_energy_max(T.back(), sonine_smax(2, order), 2, opt.rel_tol),
                                sonine_lmax(2, order), to);
  REQUIRE(table.status() == Status::max_intervals);
  int ok = 0, not_ok = 0;
  for (double t : T) {
    CollisionIntegralResult om = collision_integrals(table, t, sonine_lmax(2, order), sonine_smax(2, order), opt,
                                                     sonine_omega_indices(2, order));
    om.status = worst(om.status, table.status());  // as the many-temperature path folds it
    const SonineTransportResult r = sonine_transport(om, order, 1e-6, opt);
    CollisionOptions tight = opt;
    tight.rel_tol = 1e-13;
    const SonineTransportResult ref = sonine_transport(lucy, t, order, 1e-6, tight);
    REQUIRE(ref.status == Status::ok);
    for (auto [seq, exact] : {std::pair{&r.eta, &ref.eta}, std::pair{&r.kappa, &ref.kappa}}) {
      const SonineValue v = sonine_value(*seq, order, r.first.status, opt.rel_tol);
      INFO("T = " << t << ": " << v.value << " +- " << v.error << " (" << to_string(v.status) << ") against " << exact->at(order));
      if (v.status == Status::ok) {
        ++ok;
        CHECK(v.error <= opt.rel_tol * v.value);
        CHECK(std::abs(v.value - exact->at(order)) <= v.error + exact->error.back());
      } else {
        ++not_ok;
        CHECK(v.status == Status::max_intervals);
        CHECK(v.error > opt.rel_tol * v.value);
      }
    }
  }
  CHECK(ok > 0);      // the limit did not matter for these values: ok, and they are right
  CHECK(not_ok > 0);  // and it did for these: not ok
}
