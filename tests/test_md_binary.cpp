// Green–Kubo mutual diffusion of a binary mixture (ktc/md/green_kubo_binary.hpp) against two
// independent references: the dilute Chapman–Enskog 𝒟_12 at low density (ktc's multicomponent
// Chapman–Enskog, ktc/mixture/mixture_transport.hpp, converged in the Sonine order; its first
// approximation, from the collision integral alone, beside it), and for two species that differ
// only in name the exact Đ_12 = N/(N − 1) D from the same run's velocity autocorrelation.
#include <ktc/dilute/collision.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/mixture/mixture_transport.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ktc;

namespace {

/// The dilute n𝒟_12 in its first Chapman–Enskog approximation: 3kT/(16 μ Ω_12^(1,1)) in 3D,
/// kT/(4√π μ Ω_12^(1,1)) in 2D (Chapman & Cowling, Sec. 9.81; the 2D form as ktc's nD),
/// μ = m1 m2/(m1 + m2); collision_integrals' `mass` is the m of reduced mass m/2, i.e. 2μ.
double first_approximation_nD12(const Potential& unlike, double m1, double m2, double kT) {
  const double mu = m1 * m2 / (m1 + m2);
  CollisionOptions opt;
  opt.mass = 2 * mu;
  const CollisionIntegralResult om = collision_integrals(unlike, kT, 1, 1, opt);
  REQUIRE(om.status == Status::ok);
  const double omega = om.omega(1, 1);
  return unlike.dim() == 3 ? 3 * kT / (16 * mu * omega) : kT / (4 * std::sqrt(pi) * mu * omega);
}

/// The Lucy binary of these tests: A = Lucy h = 1, m = 1; B = Lucy h = 1.5, m = 2; unlike pairs
/// Lucy h = 1.25 (the mean range).
Mixture lucy_binary_theory(int dim) {
  return Mixture({{"A", 1.0, Lucy(dim, 1.0)}, {"B", 2.0, Lucy(dim, 1.5)}}, MixingRule::none, {{{0, 1}, Lucy(dim, 1.25)}});
}

PairTable lucy_binary_table(int dim) {
  const Potential aa = Lucy(dim, 1.0), ab = Lucy(dim, 1.25), bb = Lucy(dim, 1.5);
  return PairTable(2, {aa, ab, ab, bb});
}

/// The dilute Chapman–Enskog values at kT = 1 and x = (1/2, 1/2) converged in the Sonine order,
/// with n𝒟_12's first order.
MixtureCoefficientsResult converged_values(int dim, double& first_order_nD12) {
  SonineOrderOptions order;
  order.order = 0;
  const Mixture mix = lucy_binary_theory(dim);
  const std::vector<MixtureCoefficientsResult> v = mixture_transport(mix, {1.0}, {{0.5, 0.5}}, order);
  REQUIRE(v.at(0).status == Status::ok);
  order.order = 1;
  first_order_nD12 = mixture_transport(mix, {1.0}, {{0.5, 0.5}}, order).at(0).binary_diffusion.at(1).value;
  return v[0];
}

/// A dilute 2D Lucy binary: N = 64 at nh² = 0.2, kT = 1 (mean free time about 10).
GreenKuboOptions dilute_options(double t_max) {
  GreenKuboOptions o;
  o.state.particles = 64, o.state.density = 0.2, o.state.temperature = 1;
  o.state.dt = 0.04, o.state.skin = 1;  // a dilute gas: a wide skin, few list builds
  o.state.steps = 300'000, o.state.equilibration = 30'000;
  o.runs = 2, o.blocks = 8, o.t_max = t_max, o.t_cut = t_max;
  return o;
}

/// |GK − CE| of D12 (and with `kappa` of κ) within three standard errors plus `allowance` of CE;
/// the numbers in the message.
void check_against_chapman_enskog(const BinaryGreenKuboResult& r, int dim, double allowance, bool kappa = false) {
  double first = 0;
  const MixtureCoefficientsResult ce = converged_values(dim, first);
  const SonineValue nD12 = ce.binary_diffusion.at(1);
  REQUIRE(nD12.converged);
  const double n = r.density;
  // The two first approximations — the collision integral's closed form and the order-1 solution
  // of the multicomponent equations — are one number by two codes.
  CHECK(first == Approx(first_approximation_nD12(Lucy(dim, 1.25), 1.0, 2.0, 1.0)).epsilon(1e-8));
  INFO("D12 " << r.D12.value << " +- " << r.D12.error << " at t_cut " << r.D12.t_cut << "; Chapman-Enskog " << nD12.value / n
              << " (order " << nD12.order << "), first approximation " << first / n);
  INFO("kappa " << r.kappa.value << " +- " << r.kappa.error << "; Chapman-Enskog " << ce.kappa.value << " (kappa' "
                << ce.kappa_prime.value << "); c = " << r.energy_per_current);
  CHECK(r.D12.error > 0);
  CHECK(r.D12.error < 0.1 * r.D12.value);
  CHECK(std::abs(r.D12.value - nD12.value / n) < 3 * r.D12.error + allowance * nD12.value / n);
  if (!kappa) return;
  REQUIRE(ce.kappa.converged);
  CHECK(r.kappa.error < 0.1 * r.kappa.value);
  CHECK(std::abs(r.kappa.value - ce.kappa.value) < 3 * r.kappa.error + allowance * ce.kappa.value);
}

}  // namespace

TEST_CASE("md binary green-kubo: D12 of a dilute Lucy mixture is Chapman-Enskog's, 2D", "[green_kubo][md_binary]") {
  const MdMixture mixture{{32, 32}, {1.0, 2.0}};
  const GreenKuboOptions o = dilute_options(60);
  const BinaryGreenKuboResult r = green_kubo_binary(lucy_binary_table(2), mixture, o);
  REQUIRE(r.run.status == Status::ok);
  // 5 % beside the statistics: the integral to t_cut = 56 misses the slow tail of the current's
  // correlation (it relaxes with the heat current, τ ≈ 30: −4 % measured, 13.41 at t = 61 against
  // 13.98 ± 0.35 at 164, docs/md_transport.md "Mixtures"), and the density correction (nB2 ≈ 0.07).
  // The long test below takes the integral to t = 200.
  check_against_chapman_enskog(r, 2, 0.05);
  CHECK(r.kappa.value > 0);
  CHECK(r.kappa.error > 0);
  CHECK(r.D1.value > 0);
  CHECK(r.D2.value > 0);
  CHECK(r.run.steps == 2 * (o.state.steps + o.state.equilibration));
}

TEST_CASE("md binary green-kubo: D12 and kappa of a dilute Lucy mixture are Chapman-Enskog's, 2D, to t = 200",
          "[green_kubo][md_binary][long]") {
  const MdMixture mixture{{32, 32}, {1.0, 2.0}};
  GreenKuboOptions o = dilute_options(200);  // the heat current relaxes with τ ≈ 30: seven of them
  o.state.steps = 1'500'000, o.state.equilibration = 50'000, o.runs = 4;
  const BinaryGreenKuboResult r = green_kubo_binary(lucy_binary_table(2), mixture, o);
  REQUIRE(r.run.status == Status::ok);
  // 10 %: the density correction at nh² = 0.2 (the wide B–B pairs see nh_B² = 0.45). Five seeds of
  // this run: D12 +6.9 ± 1.7 %, κ −7.2 ± 0.8 %, η +1.2 ± 1.4 % of dilute Chapman–Enskog, the
  // same at N = 256 (docs/md_transport.md, "Mixtures"). Without the coupling term L_QJ²/L_JJ κ
  // would be 30 % above.
  check_against_chapman_enskog(r, 2, 0.10, true);
}

TEST_CASE("md binary green-kubo: D12 of a dilute Lucy mixture is Chapman-Enskog's, 3D", "[green_kubo][md_binary][long]") {
  const MdMixture mixture{{32, 32}, {1.0, 2.0}};
  GreenKuboOptions o = dilute_options(80);  // nh³ = 0.2: the current decays in about 12
  o.state.steps = 400'000, o.state.equilibration = 40'000;
  const BinaryGreenKuboResult r = green_kubo_binary(lucy_binary_table(3), mixture, o);
  REQUIRE(r.run.status == Status::ok);
  check_against_chapman_enskog(r, 3, 0.05);  // as in 2D: the density correction and N
}

TEST_CASE("md binary green-kubo: species that differ only in name give D12 = N/(N-1) D", "[green_kubo][md_binary][long]") {
  const Potential p = Lucy(2, 1.0);
  const PairTable table(2, {p, p, p, p});
  const MdMixture mixture{{24, 40}, {1.0, 1.0}};
  const BinaryGreenKuboResult r = green_kubo_binary(table, mixture, dilute_options(30));  // decay time about 5
  REQUIRE(r.run.status == Status::ok);
  // D from both species' VACFs; with Σ v = 0 the distinct-particle part of ⟨J·J⟩ is exactly
  // −(N_1 − 1)/(N − 1) of the self part, whence the factor (Hansen & McDonald, Sec. 8.2).
  const double N = 64, D = r.x1 * r.D1.value + r.x2 * r.D2.value, D_error = std::hypot(r.x1 * r.D1.error, r.x2 * r.D2.error);
  const double expected = N / (N - 1) * D;
  INFO("D12 " << r.D12.value << " +- " << r.D12.error << ", N/(N-1) D " << expected << " +- " << D_error);
  CHECK(r.D12.error < 0.1 * r.D12.value);
  CHECK(std::abs(r.D12.value - expected) < 3 * std::hypot(r.D12.error, N / (N - 1) * D_error));
  // κ of the labelled fluid is the pure fluid's (⟨Q·J⟩ = 0 by symmetry: c is noise), from an
  // independent run of the one-species engine (both the integral to t = 30).
  const GreenKuboResult pure = green_kubo(p, dilute_options(30));
  REQUIRE(pure.run.status == Status::ok);
  INFO("kappa " << r.kappa.value << " +- " << r.kappa.error << ", pure " << pure.kappa.value << " +- " << pure.kappa.error
                << "; c = " << r.energy_per_current);
  CHECK(r.kappa.error < 0.1 * r.kappa.value);
  CHECK(std::abs(r.kappa.value - pure.kappa.value) < 3 * std::hypot(r.kappa.error, pure.kappa.error));
}
