// The registry's potentials, all of them: Mie against Lennard-Jones, the generic truncation, and a
// catalogue-wide pass through χ, η and a short MD run — a potential added to the registry is
// tested here without a line of its own. The docs' catalogue (docs/apps.md) is checked against
// the registry.
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/scattering.hpp>

#include <catch2/catch.hpp>

#include "spec_error.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace ktc;

namespace {

using ktc_test::has;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

/// F(r) = φ + rφ′/2 of any potential, by its own φ and φ′.
double orbit_function(const Potential& p, double r) { return p.phi(r) + 0.5 * r * p.dphi(r); }

}  // namespace

TEST_CASE("Mie 12-6 is Lennard-Jones: phi, phi', the orbit maximum", "[potential][mie]") {
  const Potential mie = parse_potential("mie:n=12,m=6,eps=1,sigma=1,dim=3");
  const Potential lj = LennardJones(3, 1.0, 1.0);
  CHECK(std::get<Mie>(mie.variant()).prefactor() == 4);
  for (double r = 0.8; r < 5; r *= 1.07) {
    INFO("r = " << r);
    CHECK(rel(mie.phi(r), lj.phi(r)) <= 1e-13);  // pow against products: a few ulp, and the sum's cancellation near σ
    CHECK(rel(mie.dphi(r), lj.dphi(r)) <= 1e-13);
  }
  const OrbitMaxima a = mie.orbit_maxima(), b = lj.orbit_maxima();
  REQUIRE(a.size == 1);
  REQUIRE(b.size == 1);
  CHECK(rel(a.branch[0].r_max, b.branch[0].r_max) <= 1e-15);
  CHECK(rel(a.branch[0].F_max, b.branch[0].F_max) <= 1e-14);
  CHECK(mie.monotone() == false);
  CHECK(mie.spec() == "mie:dim=3,n=12,m=6,eps=1,sigma=1");
  CHECK(parse_potential("mie").dim() == 3);
}

TEST_CASE("Mie n-m: well depth eps at sigma (n/m)^(1/(n-m)); the orbit maximum agrees with a scan of F", "[potential][mie]") {
  for (const auto& [n, m] : std::vector<std::pair<double, double>>{{8, 4}, {20, 6}, {14, 7}, {9, 3.5}, {6, 2}, {4, 1}}) {
    INFO("n = " << n << ", m = " << m);
    const Mie p(3, n, m, 1.5, 1.2);
    const double r_min = 1.2 * std::pow(n / m, 1 / (n - m));
    CHECK(rel(p.phi(r_min), -1.5) <= 1e-14);
    CHECK(std::abs(p.dphi(r_min)) <= 1e-13);
    const OrbitMaxima scan = scan_orbit_maxima([&p](double r) { return p.phi(r) + 0.5 * r * p.dphi(r); }, 0.3, 30.0);
    const OrbitMaxima exact = p.orbit_maxima();
    REQUIRE(exact.size == (m > 2 ? 1 : 0));
    REQUIRE(scan.size == exact.size);
    if (exact.size == 1) {
      CHECK(rel(exact.branch[0].r_max, scan.branch[0].r_max) <= 1e-7);  // golden section: √ε in r
      CHECK(rel(exact.branch[0].F_max, scan.branch[0].F_max) <= 1e-13);
    }
  }
  using ktc_test::spec_error;
  CHECK(has(spec_error("mie:n=6,m=6"), "must be > m = 6"));
  CHECK(has(spec_error("mie:m=0"), "m = 0"));
}

TEST_CASE("truncation: energy, force and no shift at rc; range rc; spec() parses back", "[potential][truncation]") {
  const LennardJones lj(3, 1.0, 1.0);
  const double rc = 2.5, v = lj.phi(rc), d = lj.dphi(rc);
  const Potential e = parse_potential("lj:dim=3,rc=2.5,shift=energy");
  const Potential f = parse_potential("lj:dim=3,rc=2.5,shift=force");
  const Potential n = parse_potential("lj:dim=3,rc=2.5,shift=none");
  const Potential dflt = parse_potential("lj:dim=3,rc=2.5");
  for (const Potential* p : {&e, &f, &n, &dflt}) {
    CHECK(p->range() == rc);
    CHECK(p->phi(rc) == 0);
    CHECK(p->phi(3.0) == 0);
    CHECK(p->dphi(3.0) == 0);
    CHECK(p->reference_diameter() == 1);
    CHECK_FALSE(p->monotone());
    const Potential q = parse_potential(p->spec());
    CHECK(q.spec() == p->spec());
    for (double r : {0.9, 1.1, 1.7, 2.4}) CHECK(q.phi(r) == p->phi(r));
  }
  CHECK(dflt.spec() == "lennard-jones:dim=3,eps=1,sigma=1,rc=2.5,shift=energy");
  CHECK(n.spec() == "lennard-jones:dim=3,eps=1,sigma=1,rc=2.5,shift=none");
  for (double r : {0.95, 1.3, 2.0, 2.49}) {
    CHECK(e.phi(r) == lj.phi(r) - v);
    CHECK(e.dphi(r) == lj.dphi(r));
    CHECK(f.phi(r) == lj.phi(r) - v - (r - rc) * d);
    CHECK(f.dphi(r) == lj.dphi(r) - d);
    CHECK(n.phi(r) == lj.phi(r));
  }
  const double below = std::nextafter(rc, 0.0);
  CHECK(std::abs(e.phi(below)) <= 1e-16);  // continuous
  CHECK(e.dphi(below) == Approx(d));       // the force jumps
  CHECK(std::abs(f.dphi(below)) <= 1e-16);  // force-shifted: the force continuous too
  CHECK(n.phi(below) == Approx(v));         // not shifted: φ jumps
  // The increment the χ quadrature uses: the base's own, less dr φ′(rc); across rc, φ_t's values.
  CHECK(rel(f.phi_increment(1.5, 1e-9), ktc::phi_increment(lj, 1.5, 1e-9) - 1e-9 * d) <= 1e-15);
  CHECK(rel(f.phi_increment(2.0, 1.0), -f.phi(2.0)) <= 1e-15);
}

TEST_CASE("truncation: the orbit maxima of truncated Lennard-Jones, by a scan of F_t", "[potential][truncation]") {
  for (const char* spec : {"lj:rc=2.5", "lj:rc=2.5,shift=force", "lj:rc=2.5,shift=none", "lj:rc=1.5", "mie:n=20,m=10,rc=2"}) {
    INFO(spec);
    const Potential p = parse_potential(spec);
    const OrbitMaxima m = p.orbit_maxima();
    REQUIRE(m.size == 1);
    // F_t = F − (terms of the shift) below rc: its maximum by golden section on a fine bracket.
    double best_r = 0, best_F = -infinity;
    for (double r = 0.9; r < p.range(); r += 1e-4)
      if (orbit_function(p, r) > best_F) best_F = orbit_function(p, r), best_r = r;
    CHECK(std::abs(m.branch[0].r_max - best_r) <= 2e-4);
    CHECK(m.branch[0].F_max >= best_F);
    CHECK(m.branch[0].F_max - best_F <= 1e-7);
    CHECK(m.branch[0].r_end == p.range());
    CHECK(m.branch[0].F_end == Approx(orbit_function(p, std::nextafter(p.range(), 0.0))).margin(1e-15));
  }
}

TEST_CASE("truncation: chi of truncated Lennard-Jones against an independent 30-digit quadrature, every shift",
          "[potential][truncation][scattering]") {
  // Reference: mpmath (30 digits), χ = π − 2 asin(b/rc) − 2b ∫_{r0}^{rc} dr / (r² √(1 − b²/r² − φ_t/E)),
  // r0 the outermost root of r²(1 − φ_t/E) − b² by a scan down from rc and findroot; tanh-sinh
  // quadrature, unchanged under a different split and the substitution r − r0 ∝ s². Covers the
  // grazing collisions that dive into the well (E = 0.02, b = 2.4: r0 ≈ 1.005) and, for
  // shift=none, φ's jump at rc (a step the χ integral meets only at its end point rc = R).
  // force, E = 0.02, b = 2.38 … 2.43: near-orbiting collisions whose radicand G = 1 − b²/r² − φ_t/E
  // dips to a minimum G_min = 0.044 … 0.0016 at r ≈ 2.37 (a near-double root above r0 ≈ 1.0075),
  // which amplifies any offset of the radicand 15-fold and more. Their references by the same method
  // (mpmath at 40 digits, E and b the binary doubles, r0 by a scan down from rc and findroot, tanh-sinh
  // in r = r0 + s² split at the minimum of G; an unsplit 16-panel quadrature agrees to 1e-25). Before
  // the direct radicand there (scattering.cpp, `radicand`) χ was off by up to 2.5e-11 with
  // estimates 3 … 10 times too small (2.4e-12 against 2.5e-13 at b = 2.4); now to ≤ 2e-13.
  struct Ref {
    const char* shift;
    double E, b, chi;
  };
  const Ref refs[] = {
      {"energy", 1.0, 0.5, 2.1468283270976529}, {"energy", 1.0, 1.2, 0.38888520811045685},
      {"energy", 0.3, 2.0, -2.9367770191851854}, {"energy", 0.02, 2.4, -0.79542948592201356},
      {"energy", 2.0, 2.45, -0.010892325071668338}, {"force", 1.0, 0.5, 2.1403689163390469},
      {"force", 1.0, 1.2, 0.35460355331600714}, {"force", 0.3, 2.0, -1.463347110575308},
      {"force", 2.0, 2.45, -0.00095719434966930071}, {"force", 0.02, 2.38, -1.4613248067744938},
      {"force", 0.02, 2.39, -1.5812119746493514}, {"force", 0.02, 2.4, -1.7287250057187821},
      {"force", 0.02, 2.41, -1.9246157870760283}, {"force", 0.02, 2.43, -3.1053627094964198},
      {"none", 1.0, 0.5, 2.1501197585210922},
      {"none", 1.0, 1.2, 0.40484940224897265}, {"none", 0.3, 2.0, -2.4557143006631468},
      {"none", 0.02, 2.4, -0.46268502641379141}, {"none", 2.0, 2.45, -0.050179917631952393}};
  for (const Ref& r : refs) {
    const Potential p = parse_potential(std::string("lj:dim=3,rc=2.5,shift=") + r.shift);
    const DeflectionResult d = deflection(p, r.E, r.b);
    INFO(r.shift << " E = " << r.E << " b = " << r.b << ": chi = " << d.chi << " +- " << d.error);
    CHECK(d.status == Status::ok);
    CHECK(std::abs(d.chi - r.chi) <= d.error + 1e-15);
    CHECK(d.error <= 2e-12);  // an honest estimate, not an inflated one (the largest: 1.1e-12 at b = 2.43)
  }
}

TEST_CASE("truncation: bad cuts are refused, naming rc or shift", "[potential][truncation][errors]") {
  using ktc_test::spec_error;
  CHECK(has(spec_error("lj:shift=energy"), "shift = \"energy\" (needs rc= (the cut radius))"));
  CHECK(has(spec_error("lj:rc=2.5,shift=yes"), "shift = \"yes\" (must be one of energy, force, none)"));
  CHECK(parse_potential("lj:rc=2.5,shift=Force").spec() == parse_potential("lj:rc=2.5,shift=force").spec());  // any case
  CHECK(has(spec_error("lj:rc=0"), "rc = 0"));
  CHECK(has(spec_error("lucy:rc=1"), "must be below the range 1 of lucy"));
  CHECK(has(spec_error("lucy:rc=2"), "must be below the range 1 of lucy"));
  CHECK(has(spec_error("hard-sphere:rc=0.5"), "must lie beyond the hard core 1"));
  CHECK(has(spec_error("ipl:n=12,rc=1e-30"), "not finite"));
  CHECK(has(spec_error("lucy:rc=0.5,rc=0.6"), "key given twice"));
  CHECK(has(spec_error("lucy:foo=1"), "keys: dim, h, rc, shift"));
  CHECK_THROWS_AS(TruncatedPotential(parse_potential("lj:rc=2.5"), 2.0), InvalidArgument);  // truncated twice
  // A force-shifted kernel cut inside its range is not monotone any more (φ_t′ > 0 near 0).
  CHECK(parse_potential("lucy:rc=0.5,shift=energy").monotone());
  CHECK_FALSE(parse_potential("lucy:rc=0.5,shift=force").monotone());
}

TEST_CASE("catalogue: every registry potential through chi, eta and (finite range) a short MD run",
          "[potential][catalogue]") {
  // Each entry's bare name is its default spec (table needs a file: test_tabulated_potential.cpp).
  // Infinite-range entries are also cut at 2.5 reference diameters (energy-shifted) and the
  // finite-range ones at 0.8 ranges, so that the truncation is exercised on every type; the MD run
  // needs a finite range and a soft core.
  int checked = 0, md_runs = 0;
  for (const PotentialInfo& info : potential_catalogue()) {
    if (info.takes("file")) continue;
    const Potential plain = parse_potential(info.name);
    const double d = plain.reference_diameter();
    const double rc = std::isfinite(plain.range()) ? 0.8 * plain.range() : 2.5 * d;
    std::vector<std::string> specs{plain.spec()};
    if (plain.core() < rc) specs.push_back(plain.spec() + ",rc=" + format_value(rc));
    for (const std::string& spec : specs) {
      INFO(spec);
      const Potential p = parse_potential(spec);
      const DeflectionResult chi = deflection(p, 1.0, 0.5 * d);
      CHECK(chi.status == Status::ok);
      CHECK(std::isfinite(chi.chi));
      CollisionOptions co;
      co.rel_tol = 1e-5;
      const TransportResult t = first_order_transport(p, 1.5, co);
      CHECK(t.status == Status::ok);
      CHECK(t.eta > 0);
      CHECK(std::isfinite(t.eta_error));
      ++checked;
      if (!std::isfinite(p.range()) || p.core() > 0) continue;
      EosOptions mo;
      mo.state.particles = 64;
      mo.state.density = 64 / std::pow(2.2 * p.range(), p.dim());  // a box of 2.2 ranges
      mo.state.dt = 0.002 * d;
      mo.state.steps = 300;
      mo.state.equilibration = 100;
      mo.blocks = 4;
      const EosResult r = md_eos(p, mo);
      CHECK(r.run.status == Status::ok);
      CHECK(std::isfinite(r.E_pot));
      CHECK(std::isfinite(r.PV_pot));
      CHECK(r.run.temperature == Approx(1).epsilon(0.05));
      ++md_runs;
    }
  }
  CHECK(checked >= 2 * static_cast<int>(potential_catalogue().size()) - 4);
  CHECK(md_runs >= 10);
}

namespace {

/// The docs' catalogue, generated from the registry: one row per entry.
std::string catalogue_markdown() {
  std::ostringstream os;
  os << "<!-- potential-catalogue: generated from the registry; tests/test_potential_catalogue.cpp checks it -->\n"
     << "| spec (aliases) | keys | default dim | soft core | description |\n|---|---|---|---|---|\n";
  for (const PotentialInfo& e : potential_catalogue()) {
    os << "| `" << e.name << "`";
    for (const auto& a : e.aliases) os << " (`" << a << "`)";
    os << " | ";
    const std::size_t own = e.keys.size() - truncation_keys().size();  // rc, shift: every entry's, said below
    for (std::size_t i = 0; i < own; ++i) os << (i ? ", " : "") << "`" << e.keys[i].name << "`";
    os << " | " << (e.default_dim ? std::to_string(e.default_dim) : std::string("caller's")) << " | "
       << (e.soft ? "yes" : "no") << " | " << e.description << " |\n";
  }
  os << "\nEvery potential also takes";
  for (const PotentialKey& k : truncation_keys()) os << " `" << k.name << "` (" << k.help << ")";
  os << ".\n";
  return os.str();
}

}  // namespace

TEST_CASE("docs: the potential catalogue in docs/apps.md is the registry's", "[potential][catalogue][docs]") {
  // KTC_UPDATE_DOCS=1 rewrites the block in place (then review the diff and commit it).
  const std::string path = std::string(KTC_DATA_DIR) + "/../docs/apps.md";
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string doc = buf.str();
  const std::string begin = "<!-- potential-catalogue:", end = "<!-- /potential-catalogue -->";
  const auto a = doc.find(begin), b = doc.find(end);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  const std::string expected = catalogue_markdown();
  if (std::getenv("KTC_UPDATE_DOCS") != nullptr) {
    doc.replace(a, b - a, expected);
    std::ofstream(path) << doc;
  }
  INFO("expected (KTC_UPDATE_DOCS=1 writes it):\n" << expected);
  CHECK(doc.substr(a, b - a) == expected);
}
