// The transport-MD pair engine: list forces against all pairs over the Lees–Edwards images,
// Newton's third law across the sliding boundary, the correlator against direct sums.
#include <ktc/md/correlator.hpp>
#include <ktc/md/engine.hpp>
#include <ktc/potential/potential_spec.hpp>

#include "md_particles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace ktc;

using testing::list_forces;
using testing::random_particles;

TEST_CASE("md engine: list forces equal all pairs over the Lees-Edwards images", "[md_engine]") {
  for (const char* spec : {"lucy:dim=2", "lucy:dim=3", "wendland-c4:dim=2"}) {
    const Potential p = parse_potential(spec);
    const int dim = p.dim();
    const std::size_t n = dim == 2 ? 300 : 400;
    const double L = std::pow(static_cast<double>(n) / 4.0, 1.0 / dim);
    for (double delta : {0.0, 1.7, -0.49 * L, 2.3 * L}) {
      Particles s = random_particles(n, dim, L, 7);
      const std::vector<double> x0 = s.x;
      std::vector<double> fd;
      const PairSums ref = direct_pair_forces(p, x0, L, delta, fd);
      PairEngine e(p, L, 0.3);
      e.set_offset(delta);
      PairSums got;
      const std::vector<double> f = list_forces(e, s, got);
      INFO(spec << " delta " << delta);
      CHECK(got.pairs == ref.pairs);
      CHECK(got.potential == Approx(ref.potential).epsilon(1e-12));
      for (int c = 0; c < 6; ++c) CHECK(got.virial[c] == Approx(ref.virial[c]).epsilon(1e-12).margin(1e-10));
      double worst = 0, sum[3] = {0, 0, 0};
      for (std::size_t k = 0; k < f.size(); ++k) worst = std::max(worst, std::abs(f[k] - fd[k])), sum[k % 3] += f[k];
      CHECK(worst < 1e-11);
      for (double q : sum) CHECK(std::abs(q) < 1e-10);  // Newton's third law, images included
    }
  }
}

TEST_CASE("md engine: a rectangular box, sheared, equals all pairs", "[md_engine]") {
  for (const char* spec : {"lucy:dim=2", "lucy:dim=3"}) {
    const Potential p = parse_potential(spec);
    const int dim = p.dim();
    const Box box = dim == 2 ? Box{24, 6, 0} : Box{12, 4.5, 5};
    const std::size_t n = dim == 2 ? 500 : 900;
    std::mt19937_64 rng(9);
    Particles s = random_particles(n, dim, 1, 1);
    for (std::size_t k = 0; k < s.x.size(); ++k) s.x[k] *= box[k % 3];
    std::vector<double> fd;
    const std::vector<double> x0 = s.x;
    const PairSums ref = direct_pair_forces(p, x0, box, 2.9, fd);
    PairEngine e(p, box, 0.3);
    e.set_offset(2.9);
    e.rebuild(s);
    std::vector<double> f;
    const PairSums got = e.compute(s, f);
    INFO(spec);
    CHECK(got.pairs == ref.pairs);
    CHECK(got.potential == Approx(ref.potential).epsilon(1e-12));
    double worst = 0;
    for (std::size_t k = 0; k < s.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(f[3 * k + c] - fd[3 * s.id[k] + c]));
    CHECK(worst < 1e-11);
  }
}

TEST_CASE("md engine: a pair across the sliding boundary sees one force, both ways", "[md_engine]") {
  const Potential p = parse_potential("lucy:dim=2");
  const double L = 6, delta = 2.2;
  // a just below the top; b just above the bottom, so its image above sits at x_b + δ.
  Particles s;
  s.x = {3.0, L - 0.2, 0, 3.0 - delta + 0.3, 0.25, 0};
  s.v.assign(6, 0.0), s.unwrap.assign(6, 0.0), s.id = {0, 1};
  PairEngine e(p, L, 0.3);
  e.set_offset(delta);
  PairSums sums;
  const std::vector<double> f = list_forces(e, s, sums);
  REQUIRE(sums.pairs == 1);
  // The separation a − image(b) = (−0.3, −0.45): the force on a is −φ'(r) r̂.
  const double dx = -0.3, dy = -0.45, r = std::hypot(dx, dy), fr = -p.dphi(r) / r;
  CHECK(f[0] == Approx(fr * dx).epsilon(1e-13));
  CHECK(f[1] == Approx(fr * dy).epsilon(1e-13));
  CHECK(f[3] == Approx(-fr * dx).epsilon(1e-13));
  CHECK(f[4] == Approx(-fr * dy).epsilon(1e-13));
  // Without the offset the same two particles are out of range of each other's images.
  e.set_offset(0);
  list_forces(e, s, sums);
  CHECK(sums.pairs == 0);
}

TEST_CASE("md engine: refresh rebuilds before a listed pair can be missed under shear", "[md_engine]") {
  const Potential p = parse_potential("lucy:dim=2");
  const double L = 8;
  Particles s = random_particles(256, 2, L, 3);
  PairEngine e(p, L, 0.3);
  e.rebuild(s);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 0.01);
  double delta = 0;
  for (int step = 0; step < 400; ++step) {  // random walk plus an affine shear of the images
    delta += 0.02 * L;
    for (std::size_t k = 0; k < s.x.size(); k += 3) s.x[k] += g(rng) + 0.02 * s.x[k + 1], s.x[k + 1] += g(rng);
    e.set_offset(delta);
    e.refresh(s);
    std::vector<double> f, fd, xs = s.x;
    const PairSums a = e.compute(s, f), b = direct_pair_forces(p, xs, L, e.offset(), fd);
    REQUIRE(a.pairs == b.pairs);
    REQUIRE(a.potential == Approx(b.potential).epsilon(1e-11));
  }
  CHECK(e.builds() > 5);
  CHECK(e.builds() < 400);
}

TEST_CASE("md engine: bad input is refused", "[md_engine]") {
  CHECK_THROWS_AS(PairEngine(parse_potential("lj"), 10), InvalidArgument);
  CHECK_THROWS_AS(PairEngine(parse_potential("hard-disk"), 10), InvalidArgument);
  CHECK_THROWS_AS(PairEngine(parse_potential("lucy"), 1.5), InvalidArgument);
  CHECK_THROWS_AS(PairEngine(parse_potential("lucy"), 4, -0.1), InvalidArgument);
}

TEST_CASE("correlator: level 0 equals the direct sum, coarse levels follow an exponential", "[correlator]") {
  // AR(1): a_{k+1} = ρ a_k + sqrt(1 − ρ²) ξ has ⟨a_0 a_τ⟩ = ρ^τ.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  const double rho = 0.95;
  const std::size_t n = 2000000;
  std::vector<double> a(n);
  a[0] = g(rng);
  for (std::size_t k = 1; k < n; ++k) a[k] = rho * a[k - 1] + std::sqrt(1 - rho * rho) * g(rng);
  MultipleTauCorrelator c(1, 200), m(1, 200, MultipleTauCorrelator::Kind::squared_difference);
  for (double x : a) c.add(&x), m.add(&x);
  const std::vector<double> lag = c.lags(), val = c.values(), msd = m.values();
  REQUIRE(lag.size() == val.size());
  REQUIRE(lag.back() >= 200);
  for (std::size_t k = 0; k < 16; ++k) {  // level 0: exactly the direct average over origins
    double s = 0, d = 0;
    for (std::size_t i = 0; i + k < n; ++i) s += a[i] * a[i + k], d += (a[i + k] - a[i]) * (a[i + k] - a[i]);
    CHECK(val[k] == Approx(s / static_cast<double>(n - k)).epsilon(1e-12));
    CHECK(msd[k] == Approx(d / static_cast<double>(n - k)).epsilon(1e-12).margin(1e-14));
  }
  for (std::size_t k = 16; k < lag.size(); ++k) {  // statistical error ~ 0.01; averaging error small for τ ≫ 2^level
    INFO("lag " << lag[k]);
    CHECK(val[k] == Approx(std::pow(rho, lag[k])).margin(0.03));
  }
  // The trapezoid on the lag grid up to lag 120 (six correlation times): Σ ρ^τ − 1/2 − tail.
  const std::vector<double> I = running_integral(lag, val);
  std::size_t k120 = 0;
  while (lag[k120] < 120) ++k120;
  const double expect = (1 - std::pow(rho, lag[k120])) / (1 - rho) - 0.5 * (1 + std::pow(rho, lag[k120]));
  CHECK(I[k120] == Approx(expect).epsilon(0.03));
  CHECK_THROWS_AS(MultipleTauCorrelator(0, 10), InvalidArgument);
  CHECK_THROWS_AS(MultipleTauCorrelator(1, 10, MultipleTauCorrelator::Kind::product, 15), InvalidArgument);
}
