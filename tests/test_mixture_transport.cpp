#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dense/enskog.hpp>
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_transport.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace ktc;

namespace {

int omega_lmax(int dim, int order) {
  int l = 0;
  for (const OmegaIndex& o : mixture_omega_indices(dim, order)) l = std::max(l, o.l);
  return std::max(l, sonine_lmax(dim, order));
}
int omega_smax(int dim, int order) {
  int s = 0;
  for (const OmegaIndex& o : mixture_omega_indices(dim, order)) s = std::max(s, o.s);
  return std::max(s, sonine_smax(dim, order));
}

/// Hard disks/spheres of diameters sigma[i][j] and masses m: every pair's Ω in closed form.
MixtureOmega hard_mixture(int dim, double T, const std::vector<double>& m, const std::vector<std::vector<double>>& sigma,
                          int order) {
  MixtureOmega om;
  om.T = T, om.dim = dim, om.mass = m;
  const int S = static_cast<int>(m.size());
  for (int i = 0; i < S; ++i)
    for (int j = i; j < S; ++j)
      om.pairs.push_back(hard_sphere_collision_integrals(dim, T, omega_lmax(dim, order), omega_smax(dim, order),
                                                         sigma[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)],
                                                         2 * m[static_cast<std::size_t>(i)] * m[static_cast<std::size_t>(j)] /
                                                             (m[static_cast<std::size_t>(i)] + m[static_cast<std::size_t>(j)])));
  return om;
}

bool close(double a, double b, double rel) { return std::fabs(a - b) <= rel * std::fabs(b); }

}  // namespace

TEST_CASE("mixture: identical species are the pure fluid at every order", "[mixture]") {
  const int order = 8;
  for (int dim : {2, 3})
    for (double x1 : {0.5, 0.13}) {
      const double m = 1.7, sigma = 1.3, T = 0.8;
      const MixtureOmega om = hard_mixture(dim, T, {m, m}, {{sigma, sigma}, {sigma, sigma}}, order);
      const MixtureTransportResult mix = mixture_transport(om, {x1, 1 - x1}, order);
      const CollisionIntegralResult pure_om =
          hard_sphere_collision_integrals(dim, T, omega_lmax(dim, order), omega_smax(dim, order), sigma, m);
      CollisionOptions opt;
      opt.mass = m;
      const SonineTransportResult pure = sonine_transport(pure_om, order, 1e-6, opt);
      CHECK(mix.status == Status::ok);
      for (int N = 1; N <= order; ++N) {
        INFO("dim " << dim << " x1 " << x1 << " order " << N);
        CHECK(close(mix.eta.at(N), pure.eta.at(N), 1e-12));
        CHECK(close(mix.kappa.at(N), pure.kappa.at(N), 1e-12));
        CHECK(close(mix.kappa_prime.at(N), pure.kappa.at(N), 1e-12));
        CHECK(close(mix.nD(0, 1).at(N), pure.nD.at(N), 1e-12));
        CHECK(close(mix.nD(1, 0).at(N), pure.nD.at(N), 1e-12));
        CHECK(close(mix.fick(0, 1).at(N), pure.nD.at(N), 1e-12));
        CHECK(std::fabs(mix.thermal_diffusion_ratio[0].at(N)) <= 1e-13);
        CHECK(std::fabs(mix.thermal_diffusion[0].at(N)) <= 1e-13 * pure.eta.at(N));
      }
    }
}

TEST_CASE("mixture: hard spheres and disks, first approximations in closed form", "[mixture]") {
  // [𝒟_12]_1 = 3/(8σ²) (kT/2πμ)^{1/2} (3D, Chapman & Cowling §10.3); 1/(2σ) (kT/2πμ)^{1/2} for
  // hard disks (the same algebra with the 2D Ω^(1,1) = (kT/2πμ)^{1/2} √π σ).
  const double m1 = 1, m2 = 6.5, s11 = 1, s22 = 2.2, s12 = 1.6, T = 1.3;
  const double mu = m1 * m2 / (m1 + m2), pi = M_PI;
  for (int dim : {2, 3}) {
    const MixtureOmega om = hard_mixture(dim, T, {m1, m2}, {{s11, s12}, {s12, s22}}, 3);
    for (double x1 : {0.2, 0.9}) {
      const MixtureTransportResult r = mixture_transport(om, {x1, 1 - x1}, 3);
      const double expect = (dim == 3 ? 3 / (8 * s12 * s12) : 1 / (2 * s12)) * std::sqrt(T / (2 * pi * mu));
      CHECK(close(r.nD(0, 1).at(1), expect, 1e-14));
      CHECK(close(r.nD(1, 0).at(1), expect, 1e-14));
      for (int N = 1; N <= 3; ++N) CHECK(close(r.fick(0, 1).at(N), r.nD(0, 1).at(N), 1e-12));  // two species: D_12 = 𝒟_12
    }
  }
  // The viscosity of a binary at first order, Hirschfelder, Curtiss & Bird (1954) Eqs. 8.2-22 to
  // 8.2-25: η = Xᵀ H⁻¹ X with H_ii = x_i²/η_i + (2 x_i x_j/η_ij) M_i M_j (5/(3A*_ij) + m_j/m_i),
  // H_12 = −(2 x_1 x_2/η_12) M_1 M_2 (5/(3A*_12) − 1), η_ij = 5kT/(8Ω_ij^(2,2)), A* = Ω^(2,2)/(2Ω^(1,1)).
  const MixtureOmega om = hard_mixture(3, T, {m1, m2}, {{s11, s12}, {s12, s22}}, 2);
  const double x1 = 0.35, x2 = 1 - x1, M1 = m1 / (m1 + m2), M2 = m2 / (m1 + m2);
  auto eta = [&](int i, int j) { return 5 * T / (8 * om.at(i, j).omega(2, 2)); };
  const double A = om.at(0, 1).omega(2, 2) / (2 * om.at(0, 1).omega(1, 1));
  const double H11 = x1 * x1 / eta(0, 0) + 2 * x1 * x2 / eta(0, 1) * M1 * M2 * (5 / (3 * A) + m2 / m1);
  const double H22 = x2 * x2 / eta(1, 1) + 2 * x1 * x2 / eta(0, 1) * M1 * M2 * (5 / (3 * A) + m1 / m2);
  const double H12 = -2 * x1 * x2 / eta(0, 1) * M1 * M2 * (5 / (3 * A) - 1);
  const double hcb = (x1 * x1 * H22 - 2 * x1 * x2 * H12 + x2 * x2 * H11) / (H11 * H22 - H12 * H12);
  CHECK(close(mixture_transport(om, {x1, x2}, 2).eta.at(1), hcb, 1e-13));
}

TEST_CASE("mixture: thermal diffusion and the Fick coefficients agree with one another", "[mixture]") {
  // Without diffusion velocities (n = 1): (n²/(n_1 ρ)) m_2 D_12 d_2 = D_1^T ∇ln T/(n_1 m_1), so
  // k_T = ρ D_1^T/(m_1 m_2 nD_12) with D_12 of the same truncation: order N + 1 (p = 0 … N).
  const double m1 = 2, m2 = 0.7;
  for (int dim : {2, 3}) {
    const MixtureOmega om = hard_mixture(dim, 1, {m1, m2}, {{1, 1.2}, {1.2, 1.5}}, 6);
    const double x1 = 0.4, rho = x1 * m1 + (1 - x1) * m2;
    const MixtureTransportResult r = mixture_transport(om, {x1, 1 - x1}, 6);
    for (int N = 1; N < 6; ++N) {
      CHECK(close(r.thermal_diffusion_ratio[0].at(N), rho * r.thermal_diffusion[0].at(N) / (m1 * m2 * r.fick(0, 1).at(N + 1)), 1e-11));
      CHECK(std::fabs(r.thermal_diffusion_ratio[0].at(N) + r.thermal_diffusion_ratio[1].at(N)) <= 1e-14);
      CHECK(std::fabs(r.thermal_diffusion[0].at(N) + r.thermal_diffusion[1].at(N)) <= 1e-14 * std::fabs(r.thermal_diffusion[0].at(N)));
      CHECK(r.kappa.at(N) < r.kappa_prime.at(N));  // κ = κ' − (the part carried by thermal diffusion)
    }
  }
}

TEST_CASE("mixture: three species, Maxwell-Stefan coefficients symmetric and binary at first order", "[mixture]") {
  const std::vector<double> m{1, 3, 10};
  const std::vector<std::vector<double>> s{{1, 1.3, 1.1}, {1.3, 1.6, 1.4}, {1.1, 1.4, 1.2}};
  for (int dim : {2, 3}) {
    const MixtureOmega om = hard_mixture(dim, 1, m, s, 4);
    const MixtureOmega pair = hard_mixture(dim, 1, {m[0], m[2]}, {{s[0][0], s[0][2]}, {s[0][2], s[2][2]}}, 4);
    const MixtureTransportResult a = mixture_transport(om, {0.2, 0.5, 0.3}, 4), b = mixture_transport(om, {0.6, 0.1, 0.3}, 4);
    const MixtureTransportResult binary = mixture_transport(pair, {0.5, 0.5}, 4);
    CHECK(a.status == Status::ok);
    CHECK(close(a.nD(0, 2).at(1), binary.nD(0, 1).at(1), 1e-14));  // first order: independent of composition
    CHECK(close(b.nD(0, 2).at(1), binary.nD(0, 1).at(1), 1e-14));
    for (int N = 1; N <= 4; ++N)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (i != j) CHECK(close(a.nD(i, j).at(N), a.nD(j, i).at(N), 1e-12));
    double sum = 0;
    for (int i = 0; i < 3; ++i) sum += a.thermal_diffusion_ratio[static_cast<std::size_t>(i)].at(4);
    CHECK(std::fabs(sum) <= 1e-14);
  }
}

TEST_CASE("mixture: the Lorentz and Rayleigh limits of hard spheres and disks", "[mixture]") {
  // A light tracer (m_1/m_2 = 1e-4, x_1 = 1e-5) in heavy scatterers: the Lorentz gas, exactly
  // D = (λ/D)⟨v⟩ with λ = 1/(n Q^(1)), Q^(1) = πσ² (3D) and 8σ/3 (2D); its first approximation
  // is 9π/32 (3D), 8/(3π) (2D) of it, and the sequence rises towards it. Without diffusion flux
  // ∇ln n_1 = −∇ln T/2 (⟨v w⟩/⟨v⟩ − D/2 = 1/2 in either dimension), so α_T = −1/2.
  const int order = 11;
  for (int dim : {2, 3}) {
    const double m1 = 1e-4, x1 = 1e-5;
    const MixtureOmega om = hard_mixture(dim, 1, {m1, 1}, {{1, 1}, {1, 1}}, order);
    const MixtureTransportResult r = mixture_transport(om, {x1, 1 - x1}, order);
    const double lorentz = dim == 3 ? 1 / (3 * M_PI) * std::sqrt(8 / (M_PI * m1)) : 3.0 / 16 * std::sqrt(M_PI / (2 * m1));
    CHECK(r.nD(0, 1).at(1) / lorentz == Approx(dim == 3 ? 9 * M_PI / 32 : 8 / (3 * M_PI)).epsilon(1e-4));
    for (int N = 2; N <= order; ++N) {
      CHECK(r.nD(0, 1).at(N) > r.nD(0, 1).at(N - 1));
      CHECK(r.thermal_diffusion_ratio[0].at(N) < r.thermal_diffusion_ratio[0].at(N - 1));
    }
    CHECK(std::fabs(r.nD(0, 1).at(order) / lorentz - 1) < 0.007);
    CHECK(std::fabs(r.thermal_diffusion_ratio[0].at(order) / (x1 * (1 - x1)) + 0.5) < 0.01);
    // A heavy tracer (m_1/m_2 = 1e4): the first approximation is already the answer.
    const MixtureOmega heavy = hard_mixture(dim, 1, {1e4, 1}, {{1, 1}, {1, 1}}, order);
    const MixtureTransportResult h = mixture_transport(heavy, {x1, 1 - x1}, order);
    CHECK(std::fabs(h.nD(0, 1).at(order) / h.nD(0, 1).at(1) - 1) < 1e-5);
  }
}

TEST_CASE("mixture: hard spheres at the first two levels against the Dixon-Lewis matrix formulas", "[mixture]") {
  // Binary rigid spheres, k = T = n = 1: [𝒟12]_1, [𝒟12]_2, [η]_1, [λ]_1 (no diffusion flux), λ' (no
  // diffusion force) and α_T (Sonine indices 0, 1 for D^T and D alike: Chapman & Cowling's [k_T]_1)
  // from the L-matrix of Dixon-Lewis (1968) and Kee, Coltrin & Glarborg (2003) §12.7, as Cantera's
  // MultiTransport writes it, and HCB's H-matrix for η — evaluated exactly by an independent script
  // (not ktc's brackets) and quoted to 9 digits. The last row is He–Ar-like (σ in Å, m in u).
  struct Row {
    double m1, m2, s1, s2, x1, D1, D2, eta, lambda, lambda_prime, alpha;
  };
  const Row rows[] = {
      {1, 10, 1, 1, 0.5, 0.156905323, 0.164350625, 0.427933048, 0.325474363, 0.335882300, -0.503299664},
      {1, 10, 1, 2, 0.5, 0.0697356989, 0.0738186935, 0.151892830, 0.155474392, 0.162493853, -0.616735147},
      {1, 10, 1, 1, 0.1, 0.156905323, 0.167584797, 0.537690727, 0.221921759, 0.224413210, -0.406431807},
      {1, 10, 1, 1, 0.9, 0.156905323, 0.158924413, 0.241557041, 0.563576204, 0.570118463, -0.676312373},
      {1, 2, 1, 1, 0.25, 0.183225942, 0.188848683, 0.233191081, 0.491541979, 0.494003053, -0.263636020},
      {1, 1, 1, 2, 0.5, 0.0940315973, 0.0956985476, 0.0803231184, 0.294716788, 0.295006346, -0.110013242},
      {4, 40, 2.576, 3.418, 0.5, 0.00873442248, 0.00918943348, 0.0857587786, 0.0186535557, 0.0193519083, -0.551344468},
  };
  for (const Row& r : rows) {
    const double s12 = 0.5 * (r.s1 + r.s2);
    const MixtureOmega om = hard_mixture(3, 1, {r.m1, r.m2}, {{r.s1, s12}, {s12, r.s2}}, 2);
    const MixtureTransportResult t = mixture_transport(om, {r.x1, 1 - r.x1}, 2);
    INFO("m " << r.m1 << " " << r.m2 << " sigma " << r.s1 << " " << r.s2 << " x1 " << r.x1);
    CHECK(close(t.nD(0, 1).at(1), r.D1, 5e-9));
    CHECK(close(t.nD(0, 1).at(2), r.D2, 5e-9));
    CHECK(close(t.eta.at(1), r.eta, 5e-9));
    CHECK(close(t.kappa.at(1), r.lambda, 5e-9));
    CHECK(close(t.kappa_prime.at(1), r.lambda_prime, 5e-9));
    CHECK(close(t.thermal_diffusion_ratio[0].at(1) / (r.x1 * (1 - r.x1)), r.alpha, 5e-9));
  }
  // Isotopes (equal diameters, m1/m2 → 1): α_T → (105/118)(m1 − m2)/(m1 + m2) (Chapman & Cowling §10.3).
  const double m1 = 1 + 1e-6, m2 = 1;
  const MixtureOmega iso = hard_mixture(3, 1, {m1, m2}, {{1, 1}, {1, 1}}, 1);
  const MixtureTransportResult t = mixture_transport(iso, {0.5, 0.5}, 1);
  CHECK(t.thermal_diffusion_ratio[0].at(1) / 0.25 / ((m1 - m2) / (m1 + m2)) == Approx(105.0 / 118).epsilon(1e-5));
}

TEST_CASE("Enskog mixtures: contact values, pressure and the equivalent hard-body mixture", "[mixture]") {
  for (int dim : {2, 3})
    for (double phi : {0.05, 0.3, 0.6}) {
      // Equal diameters: the one-species Henderson (2D) and Carnahan–Starling (3D) values.
      const double n = phi / (dim == 2 ? M_PI / 4 : M_PI / 6);
      const std::vector<double> chi = mixture_contact_values(dim, {1, 1}, {0.3 * n, 0.7 * n});
      for (double c : chi) CHECK(c == Approx(contact_value(dim, phi)).epsilon(1e-14));
      const EquivalentHardBodyResult one =
          equivalent_hard_body(dim, 2.0, 1 + (dim == 2 ? 2 : 4) * phi * contact_value(dim, phi));
      const EquivalentHardMixture two = equivalent_hard_mixture(dim, 2.0, {0.4, 0.6}, {1.5, 1.5}, 1 + (dim == 2 ? 2 : 4) * phi * contact_value(dim, phi));
      CHECK(two.sigma[0] == Approx(one.sigma).epsilon(1e-12));
      CHECK(two.diffusion_ratio[1] == Approx(1 / one.chi).epsilon(1e-12));
    }
  // Unequal diameters: the pressure the bisection was asked for, and χ_12 between χ_11 and χ_22.
  const EquivalentHardMixture m = equivalent_hard_mixture(2, 4.0, {0.5, 0.5}, {1, 1.5}, 3.2);
  REQUIRE(m.status == Status::ok);
  CHECK(hard_mixture_excess_pressure(2, m.sigma, {2.0, 2.0}) == Approx(2.2).epsilon(1e-12));
  CHECK(m.sigma[1] / m.sigma[0] == Approx(1.5).epsilon(1e-14));
  CHECK(m.chi[1] > std::min(m.chi[0], m.chi[3]));
  CHECK(m.chi[1] < std::max(m.chi[0], m.chi[3]));
  CHECK(equivalent_hard_mixture(3, 1.0, {0.5, 0.5}, {1, 2}, 0.9).status == Status::degenerate);
  CHECK_THROWS_AS(mixture_contact_values(3, {1, 1}, {10, 10}), InvalidArgument);  // φ ≥ 1
  CHECK_THROWS_AS(mixture_contact_values(3, {1, -1}, {0.1, 0.1}), InvalidArgument);
}

TEST_CASE("mixture rules: the mean of two equal kernels is the kernel, mean-range of equal ranges too", "[mixture]") {
  // Through the many-temperature table path, every (l, s) controlled (odd l included): the
  // mean-kernel potential carries the kernels' own cancellation-free increments.
  const Potential lucy = parse_potential("lucy");
  CollisionOptions opt;
  opt.rel_tol = 1e-8;
  SonineOrderOptions so;
  so.order = 2;
  const std::vector<double> T{0.5, 2};
  opt.threads = 2;
  const std::vector<SonineOrderResult> pure = transport_at_order(lucy, T, so, opt);
  for (MixingRule rule : {MixingRule::mean_kernel, MixingRule::mean_range}) {
    const Mixture mix({{"A", 1, lucy}, {"B", 1, lucy}}, rule);
    const std::vector<MixtureCoefficientsResult> m = mixture_transport(mix, T, {{0.3, 0.7}}, so, opt);
    for (std::size_t i = 0; i < T.size(); ++i) {
      INFO(to_string(rule) << " T " << T[i]);
      CHECK(m[i].status == Status::ok);
      CHECK(close(m[i].eta.value, pure[i].eta.value, 1e-9));
      CHECK(close(m[i].kappa.value, pure[i].kappa.value, 1e-9));
      CHECK(close(m[i].binary_diffusion[1].value, pure[i].nD.value, 1e-7));
    }
  }
  // The strengths: a kernel of twice the amplitude and one of unit amplitude mix to (2·1)^{1/2}.
  const Potential a = HooverPosch(2, 1.0, 2.0), b = HooverPosch(2, 1.0, 1.0);
  const Potential ab = mix_potentials(a, b, MixingRule::mean_range);
  CHECK(ab.phi(0.3) == Approx(std::sqrt(2.0) * b.phi(0.3)).epsilon(1e-14));
  const Potential mk = mix_potentials(a, b, MixingRule::mean_kernel);
  CHECK(mk.phi(0.3) == Approx(std::sqrt(2.0) * b.phi(0.3)).epsilon(1e-14));
  CHECK(mk.phi_increment(0.3, 1e-9) == Approx(mk.phi(0.3 + 1e-9) - mk.phi(0.3)).epsilon(1e-6));
}

TEST_CASE("mixture columns: every value names its species, D_A_B at a pressure beside nD_A_B", "[mixture]") {
  const Mixture mix = parse_mixture({"He=hard-sphere;m=4", "Ar=hard-sphere:sigma=1.4;m=40"}, {}, "lorentz-berthelot");
  SonineOrderOptions so;
  so.order = 2;
  const MixtureCoefficientsResult v = mixture_transport(mix, {2.0}, {{0.3, 0.7}}, so).at(0);
  std::vector<std::string> names;
  for (const NamedValue& n : mixture_columns(mix, v)) names.push_back(n.name);
  CHECK(std::count(names.begin(), names.end(), "alphaT_He_Ar") == 1);
  CHECK(std::count(names.begin(), names.end(), "alphaT") == 0);
  CHECK(std::count(names.begin(), names.end(), "D_He_Ar") == 0);
  // with a pressure: 𝒟 = n𝒟 k_B T / p, right after nD_He_Ar_error, its error likewise
  MixtureColumnOptions at_p;
  at_p.pressure = 0.25, at_p.boltzmann = 1.5;
  const std::vector<NamedValue> c = mixture_columns(mix, v, at_p);
  const auto find = [&c](const std::string& n) {
    return static_cast<std::size_t>(std::find_if(c.begin(), c.end(), [&n](const NamedValue& x) { return x.name == n; }) - c.begin());
  };
  REQUIRE(find("D_He_Ar") == find("nD_He_Ar_error") + 1);
  CHECK(c[find("D_He_Ar")].value == Approx(c[find("nD_He_Ar")].value * 1.5 * 2.0 / 0.25).epsilon(1e-15));
  CHECK(c[find("D_He_Ar_error")].value == Approx(c[find("nD_He_Ar_error")].value * 1.5 * 2.0 / 0.25).epsilon(1e-15));
  CHECK(c.size() == names.size() + 2);
  // the sign: the light species goes to the hot side (hard spheres), and alphaT of the other order is its negative
  const double alpha = c[find("alphaT_He_Ar")].value;
  CHECK(alpha < 0);
  CHECK(alpha == Approx(v.thermal_diffusion_ratio[0].value / (0.3 * 0.7)).epsilon(1e-15));
  CHECK(diffusion_at_pressure(2.0, 3.0, 4.0, 5.0) == Approx(7.5).epsilon(1e-15));
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) CHECK_THROWS_AS(diffusion_at_pressure(1, 1, bad), InvalidArgument);
}

TEST_CASE("mixture text: species with masses, the pairs given and the rule read back to the same mixture", "[mixture]") {
  const Mixture mix = parse_mixture({"A=lucy:h=1", "B=lucy:h=1.5;m=0.1", "C=lucy:h=0.8;m=3.25"}, {"C-A=lucy:h=0.7"}, "mean-range");
  const MixtureText t = mixture_text(mix);
  CHECK(t.species == std::vector<std::string>{"A=lucy:dim=2,h=1;m=1", "B=lucy:dim=2,h=1.5;m=0.1", "C=lucy:dim=2,h=0.8;m=3.25"});
  CHECK(t.pairs == std::vector<std::string>{"A-C=lucy:dim=2,h=0.7"});
  CHECK(t.rule == "mean-range");
  const Mixture back = parse_mixture(t.species, t.pairs, t.rule);
  for (int i = 0; i < 3; ++i) {
    CHECK(back.mass(i) == mix.mass(i));
    for (int j = 0; j < 3; ++j) {
      CHECK(back.pair(i, j).spec() == mix.pair(i, j).spec());
      CHECK(back.by_rule(i, j) == mix.by_rule(i, j));
    }
  }
}
