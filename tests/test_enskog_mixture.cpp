// Enskog's η and κ of hard-body mixtures (ktc/dense/enskog_mixture.hpp, enskog_mixture_transport)
// against an independent derivation and script (tools/enskog_mixture_reference.py: closed forms in
// D dimensions and an exact bracket engine built from the collision rule, written without reading
// ktc's code; docs/enskog_mixture_derivation.md), the one-species Enskog constants, and the dilute
// limit of ktc's multicomponent Chapman–Enskog.
#include <ktc/core/constants.hpp>
#include <ktc/dense/enskog.hpp>
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/dense/enskog_mixture_columns.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_transport.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace ktc;

namespace {

/// The reference's binary: m = (1, 2), σ = (1, 1.5), n = (0.1, 0.1), kT = 1.
HardMixtureTransportResult reference_binary(int dim, int order, const std::vector<double>& chi = {1.3, 1.2, 1.2, 1.1}) {
  return enskog_mixture_transport(dim, {1, 1.5}, {1, 2}, {0.1, 0.1}, 1.0, order, 1.0, chi);
}

}  // namespace

TEST_CASE("enskog mixture: eta and kappa equal the independent reference, 2D and 3D, orders 1 and 2", "[enskog][mixture]") {
  // tools/enskog_mixture_reference.py, §7.2–7.3 of docs/enskog_mixture_derivation.md (30-digit mpmath)
  const HardMixtureTransportResult d3 = reference_binary(3, 2), d2 = reference_binary(2, 2);
  CHECK(d3.eta.at(1) == Approx(0.2995214230177).epsilon(1e-12));
  CHECK(d3.kappa.at(1) == Approx(0.810640562559805).epsilon(1e-13));
  CHECK(d3.eta.at(2) == Approx(0.302875420506024).epsilon(1e-13));
  CHECK(d3.kappa.at(2) == Approx(0.827710266367312).epsilon(1e-13));
  CHECK(d3.eta_maxwellian == Approx(0.0753468961847372).epsilon(1e-13));
  CHECK(d3.kappa_maxwellian == Approx(0.115188820094565).epsilon(1e-13));
  CHECK(d2.eta.at(1) == Approx(0.436959738520089).epsilon(1e-13));
  CHECK(d2.kappa.at(1) == Approx(1.19400396426947).epsilon(1e-13));
  CHECK(d2.eta.at(2) == Approx(0.443892979032975).epsilon(1e-13));
  CHECK(d2.kappa.at(2) == Approx(1.22343606406434).epsilon(1e-13));
  CHECK(d2.K_kappa[0] == Approx(1.34950218271186).epsilon(1e-13));
  CHECK(d2.K_kappa[1] == Approx(1.48792860901066).epsilon(1e-13));
  // with the contact values of the library (BMCSL 3D, Jenkins–Mancini 2D)
  CHECK(reference_binary(3, 1, {}).eta.at(1) == Approx(0.322190427568201).epsilon(1e-13));
  CHECK(reference_binary(3, 1, {}).kappa.at(1) == Approx(0.839458588669053).epsilon(1e-13));
  CHECK(reference_binary(2, 1, {}).eta.at(1) == Approx(0.408239393375802).epsilon(1e-13));
  CHECK(reference_binary(2, 1, {}).kappa.at(1) == Approx(1.11701721707357).epsilon(1e-13));
  CHECK(d3.diffusion_ratio[1] == Approx(1 / 1.2).epsilon(1e-15));
  CHECK(d3.eta.error[0] < 1e-13 * d3.eta.at(1));
}

TEST_CASE("enskog mixture: identical species are the one-species Enskog fluid (first approximation constants)", "[enskog][mixture]") {
  // η/η0 = 1/χ + (4/(D+2)) bn + c_η (bn)²χ, κ/κ0 = 1/χ + (6/(D+2)) bn + c_κ (bn)²χ with η0, κ0 the
  // first approximations and c_η = (4 + 16D/π)/(D+2)², c_κ = (9 + 16(D−1)/π)/(D+2)² (the derivation's
  // §6; relative to the improved η0, κ0 these give Chapman & Cowling's and Gass's constants, docs/mixtures.md).
  for (int dim : {2, 3}) {
    const double sigma = 1, n = 0.3, chi = 1.7, D = dim;
    const double b = (dim == 2 ? pi / 2 : 2 * pi / 3) * std::pow(sigma, dim), bn = b * n;
    const double c_eta = (4 + 16 * D / pi) / ((D + 2) * (D + 2)), c_kappa = (9 + 16 * (D - 1) / pi) / ((D + 2) * (D + 2));
    const HardMixtureTransportResult dense =
        enskog_mixture_transport(dim, {sigma, sigma}, {1, 1}, {0.3 * n, 0.7 * n}, 1.0, 3, 1.0, {chi, chi, chi, chi});
    const HardMixtureTransportResult dilute =
        enskog_mixture_transport(dim, {sigma, sigma}, {1, 1}, {0.3e-20, 0.7e-20}, 1.0, 3, 1.0, {1, 1, 1, 1});
    CHECK(dense.eta.at(1) / dilute.eta.at(1) == Approx(1 / chi + 4 / (D + 2) * bn + c_eta * bn * bn * chi).epsilon(1e-13));
    CHECK(dense.kappa.at(1) / dilute.kappa.at(1) == Approx(1 / chi + 6 / (D + 2) * bn + c_kappa * bn * bn * chi).epsilon(1e-13));
    // at higher orders the kinetic part is the one-species sequence times K²/χ: η_N − η_c = (η0_N/χ) K²
    const double K_eta = 1 + 2 * bn * chi / (D + 2), K_kappa = 1 + 3 * bn * chi / (D + 2);
    CHECK(dense.eta.at(3) - dense.eta_maxwellian == Approx(dilute.eta.at(3) * K_eta * K_eta / chi).epsilon(1e-13));
    CHECK(dense.kappa.at(3) - dense.kappa_maxwellian == Approx(dilute.kappa.at(3) * K_kappa * K_kappa / chi).epsilon(1e-13));
  }
}

TEST_CASE("enskog mixture: identical species are the one-species Enskog fluid of ktc/dense/enskog.hpp (contact value, D, converged eta and kappa)",
          "[enskog][mixture]") {
  // The one-species theory's χ (Henderson, Carnahan–Starling), D/D0 = 1/χ and η/η0, κ/κ0 with the
  // literature's constants relative to the converged dilute values (docs/mixtures.md): the mixture of
  // two identical species, split 0.4/0.6, at the converged Sonine order, through the entry the app
  // and Python use (enskog_mixture_columns). The constants' four digits (Gass's κ one derived with f =
  // 1.029, the converged Sonine factor is 1.0297) bound the difference by 2e-4 (bρ)²χ.
  for (int dim : {2, 3}) {
    const double packing = 0.3;
    const double n = dim == 2 ? 4 * packing / pi : 6 * packing / pi, b_rho = dim == 2 ? 2 * packing : 4 * packing;
    const double chi = contact_value(dim, packing);
    const EnskogResult one = enskog_ratios(dim, b_rho, chi);
    const auto run = [&](double density) {
      return enskog_mixture_transport(dim, {1, 1}, {1, 1}, {0.4 * density, 0.6 * density}, 1.0, max_mixture_order);
    };
    const HardMixtureTransportResult dense = run(n), dilute = run(1e-20 * n);
    const EnskogMixtureColumns c = enskog_mixture_columns(dense, {"A", "B"}, 0), c0 = enskog_mixture_columns(dilute, {"A", "B"}, 0);
    REQUIRE(c.status == Status::ok);
    REQUIRE(c0.status == Status::ok);
    const auto value = [](const EnskogMixtureColumns& v, const std::string& name) {
      for (const NamedValue& x : v.values)
        if (x.name == name) return x.value;
      FAIL("no column " << name);
      return 0.0;
    };
    INFO("dim " << dim << ", chi " << chi << ", b rho " << b_rho);
    for (const char* pair : {"chi_A_A", "chi_A_B", "chi_B_B"}) CHECK(value(c, pair) == Approx(chi).epsilon(1e-14));
    CHECK(value(c, "Dratio_A_B") == Approx(one.D).epsilon(1e-14));
    CHECK(hard_mixture_excess_pressure(dim, {1, 1}, {0.4 * n, 0.6 * n}) == Approx(b_rho * chi).epsilon(1e-14));
    const double bound = 2e-4 * b_rho * b_rho * chi;
    CHECK(std::abs(value(c, "eta") / value(c0, "eta") - one.eta) < bound);
    CHECK(std::abs(value(c, "kappa") / value(c0, "kappa") - one.kappa) < bound);
  }
}

TEST_CASE("enskog mixture columns: hard bodies only, distinct names, one per species", "[enskog][mixture]") {
  const std::vector<MixtureSpecies> hard{parse_species("A=hard-disk:sigma=1"), parse_species("B=hard-disk:sigma=1.5;m=2")};
  CHECK(hard_body_diameters(hard) == std::vector<double>{1, 1.5});
  CHECK_THROWS_WITH(hard_body_diameters({parse_species("A=hard-disk"), parse_species("B=lucy")}),
                    Catch::Matchers::Contains("species B") && Catch::Matchers::Contains("hard body"));
  CHECK_THROWS_AS(hard_body_diameters({parse_species("A=hard-disk"), parse_species("A=hard-disk:sigma=2")}), InvalidArgument);
  CHECK_THROWS_AS(hard_body_diameters({parse_species("A=hard-disk"), parse_species("B=hard-sphere")}), InvalidArgument);
  const HardMixtureTransportResult r = enskog_mixture_transport(2, {1, 1.5}, {1, 2}, {0.1, 0.1}, 1.0, 2);
  CHECK_THROWS_AS(enskog_mixture_columns(r, {"A"}, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_columns(r, {"A", "B"}, 3), InvalidArgument);
  const EnskogMixtureColumns c = enskog_mixture_columns(r, {"A", "B"}, 2);
  CHECK(c.values.front().name == "eta");
  CHECK(c.values.front().value == r.eta.at(2));
  CHECK(c.values.back().name == "kappa_order");
  CHECK(c.values.back().count);
}

TEST_CASE("enskog mixture: the dilute limit is ktc's multicomponent Chapman-Enskog at every order", "[enskog][mixture]") {
  for (int dim : {2, 3}) {
    const Mixture mix({{"A", 1.0, HardSphere(dim, 1.0)}, {"B", 2.0, HardSphere(dim, 1.5)}}, MixingRule::none,
                      {{{0, 1}, HardSphere(dim, 1.25)}});
    SonineOrderOptions order;
    const std::vector<double> T{1.0};
    const std::vector<std::vector<double>> x{{0.25, 0.75}};
    const HardMixtureTransportResult e = enskog_mixture_transport(dim, {1, 1.5}, {1, 2}, {0.25e-20, 0.75e-20}, 1.0, 4);
    for (int N = 1; N <= 4; ++N) {
      order.order = N;
      const MixtureCoefficientsResult ce = mixture_transport(mix, T, x, order).at(0);
      CHECK(e.eta.at(N) == Approx(ce.eta.value).epsilon(1e-13));
      CHECK(e.kappa.at(N) == Approx(ce.kappa.value).epsilon(1e-13));
    }
  }
}

TEST_CASE("enskog mixture: bad input is refused", "[enskog][mixture]") {
  const std::vector<double> s{1, 1.5}, m{1, 2}, n{0.1, 0.1};
  CHECK_THROWS_AS(enskog_mixture_transport(4, s, m, n, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, {1}, m, n, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, {1, -2}, n, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, {0, 0}, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, {-0.1, 0.1}, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, n, 0, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, n, 1, 0), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, n, 1, 12), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, n, 1, 1, 1, {1.2, 1.1, 1.3, 1.0}), InvalidArgument);  // not symmetric
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, n, 1, 1, 1, {1.2, 1.1}), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, s, m, n, 1, 1, 1, {1.2, -1, -1, 1.0}), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, {1, 0}, m, n, 1, 1), InvalidArgument);
  CHECK_THROWS_AS(enskog_mixture_transport(3, {10, 10}, m, {1, 1}, 1, 1), InvalidArgument);  // packing ≥ 1: no contact value
}
