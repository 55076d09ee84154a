// A potential's own scales (ktc/potential/unit_scales.hpp): the length and energy its registry entry names,
// a kernel's energy against an independent quadrature of its integral, and the catalogue's keys.
#include <ktc/core/constants.hpp>
#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/quadrature.hpp>
#include <ktc/potential/unit_scales.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

/// ∫ φ(|x|) d^D x over the ball of the range, by adaptive Gauss–Kronrod split at the knots.
double integral(const ktc::Potential& p) {
  std::vector<double> breaks{0};
  const ktc::Knots k = p.knots();
  for (int i = 0; i < k.size; ++i) breaks.push_back(k.r[static_cast<std::size_t>(i)]);
  breaks.push_back(p.range());
  const double shell = p.dim() == 2 ? 2 * ktc::pi : 4 * ktc::pi;
  auto f = [&p, shell](double r) { return shell * std::pow(r, p.dim() - 1) * p.phi(r); };
  const ktc::QuadratureResult q = ktc::integrate(f, breaks.data(), breaks.size());
  REQUIRE(q.status == ktc::Status::ok);
  return q.value;
}

}  // namespace

TEST_CASE("potential_scales: sigma and eps of the molecular potentials, and their time", "[units]") {
  for (const char* spec : {"lj:sigma=2,eps=3", "mie:n=14,m=7,sigma=2,eps=3", "ipl:n=9,sigma=2,eps=3", "lj:sigma=2,eps=3,rc=5"}) {
    INFO(spec);
    const ktc::PotentialScales s = ktc::potential_scales(ktc::parse_potential(spec));
    CHECK(s.length == 2);
    CHECK(s.energy == 3);
    CHECK(s.time(5) == 2 * std::sqrt(5.0 / 3));  // L (m/E)^1/2, as computed: bit for bit
  }
  const ktc::PotentialScales hs = ktc::potential_scales(ktc::parse_potential("hard-sphere:sigma=2"));
  CHECK(hs.length == 2);
  CHECK(std::isnan(hs.energy));  // a hard core has no energy, so no time
  CHECK(std::isnan(hs.time(1)));
}

TEST_CASE("potential_scales: a kernel's energy is its integral over h^D (1/h^D unit-integral)", "[units][kernels]") {
  for (const ktc::PotentialInfo& e : ktc::potential_catalogue()) {
    if (e.length_key != "h") continue;  // the kernels
    for (int dim : {2, 3}) {
      const std::string spec = e.name + ":h=1.5,dim=" + std::to_string(dim);
      INFO(spec);
      const ktc::Potential p = ktc::parse_potential(spec);
      const ktc::PotentialScales s = ktc::potential_scales(p);
      CHECK(s.length == 1.5);
      CHECK(s.energy == Approx(integral(p) / std::pow(1.5, dim)).epsilon(1e-12));
      CHECK(s.energy == Approx(1 / std::pow(1.5, dim)).epsilon(4 * std::numeric_limits<double>::epsilon()));
      // at h = 1 exactly 1: the reduced units of a unit-integral kernel are its scales
      CHECK(ktc::potential_scales(ktc::parse_potential(e.name + ":dim=" + std::to_string(dim))).energy == 1);
    }
  }
  // hoover-posch's eps= is an amplitude, not the energy: the integral is eps times its norm
  const ktc::Potential hp = ktc::parse_potential("hp:sigma=2,eps=3,dim=2");
  CHECK(ktc::potential_scales(hp).energy == Approx(integral(hp) / 4).epsilon(1e-12));
  CHECK(ktc::potential_scales(hp).energy != Approx(3));
}

TEST_CASE("catalogue: every scale key an entry names is one of its keys", "[units][catalogue]") {
  for (const ktc::PotentialInfo& e : ktc::potential_catalogue()) {
    INFO(e.name);
    CHECK((e.length_key.empty() || e.takes(e.length_key)));
    CHECK((e.energy_key.empty() || e.takes(e.energy_key)));
  }
}
