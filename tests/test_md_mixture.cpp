// Species in ktc's MD engine and simulation (ktc/md/pair_table.hpp, ktc/md/mixture.hpp): the
// table's forces against all pairs, one potential through the table bit for bit, the integrator
// with per-particle masses (energy and momentum under Newton, the Gaussian constraint,
// equipartition between species), the per-species measurements, and bad input.
#include <ktc/md/engine.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/mixture.hpp>
#include <ktc/md/pair_table.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/potential/potential_spec.hpp>

#include "md_particles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace ktc;

namespace {

/// Species A = Lucy h = 1, B = Lucy h = 1.5, unlike pairs Lucy h = 1.25 (the mean range).
PairTable lucy_binary(int dim) {
  const Potential aa = Lucy(dim, 1.0), ab = Lucy(dim, 1.25), bb = Lucy(dim, 1.5);
  return PairTable(2, {aa, ab, ab, bb});
}

MdState small_state(long N, double density) {
  MdState s;
  s.particles = N, s.density = density, s.temperature = 1, s.dt = 0.01, s.steps = 1, s.equilibration = 0;
  return s;
}

/// Σ m_i v_i and Σ m_i |v_i| of a simulation.
void momentum_sums(const Simulation& sim, double P[3], double& scale) {
  const Particles& s = sim.particles();
  P[0] = P[1] = P[2] = 0, scale = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double m = sim.species_masses()[s.species[i]];
    for (std::size_t c = 0; c < 3; ++c) P[c] += m * s.v[3 * i + c], scale += m * std::abs(s.v[3 * i + c]);
  }
}

/// The kinetic temperature of each species, averaged per block of the production.
class SpeciesTemperature : public Sampler {
 public:
  explicit SpeciesTemperature(long per_block) : per_(per_block) {}
  void sample(Simulation& sim, long k) override {
    const Particles& s = sim.particles();
    double K[2] = {0, 0}, n[2] = {0, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::size_t a = s.species[i];
      const double* v = &s.v[3 * i];
      K[a] += 0.5 * sim.species_masses()[a] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), n[a] += 1;
    }
    for (std::size_t a = 0; a < 2; ++a) sum_[a] += 2 * K[a] / (sim.dim() * n[a]);
    if ((k + 1) % per_ == 0) {
      difference.push_back((sum_[0] - sum_[1]) / static_cast<double>(per_));
      sum_[0] = sum_[1] = 0;
    }
  }
  std::vector<double> difference;  ///< T_A − T_B per block

 private:
  long per_;
  double sum_[2] = {0, 0};
};

}  // namespace

TEST_CASE("md mixture: the table's list forces equal all pairs", "[md_mixture]") {
  const Potential w2 = WendlandC2(2, 1.2);
  // One kernel type (the specialised loop) in 2D and 3D, and mixed types (the dispatch per pair).
  const std::vector<PairTable> tables = {lucy_binary(2), lucy_binary(3),
                                         PairTable(2, {Lucy(2, 1.0), w2, w2, parse_potential("lucy:dim=2,h=0.8")})};
  for (const PairTable& t : tables) {
    const int dim = t.dim();
    const std::size_t n = dim == 2 ? 300 : 400;
    const double L = std::pow(static_cast<double>(n) / 2.0, 1.0 / dim);
    for (double delta : {0.0, 1.7}) {
      Particles s = testing::random_particles(n, dim, L, 11, t.species());
      const std::vector<double> x0 = s.x;
      const std::vector<std::uint8_t> species0 = s.species;
      std::vector<double> fd;
      const PairSums ref = direct_pair_forces(t, species0, x0, Box{L, L, L}, delta, fd);
      PairEngine e(t, Box{L, L, L}, 0.3);
      e.set_offset(delta);
      PairSums got;
      const std::vector<double> f = testing::list_forces(e, s, got);
      INFO(t.potential(0, 1).spec() << " delta " << delta);
      REQUIRE(ref.pairs > static_cast<long>(n));  // the test sees pairs of every kind
      CHECK(got.pairs == ref.pairs);
      CHECK(got.potential == Approx(ref.potential).epsilon(1e-12));
      for (int c = 0; c < 6; ++c) CHECK(got.virial[c] == Approx(ref.virial[c]).epsilon(1e-12).margin(1e-10));
      double worst = 0;
      for (std::size_t k = 0; k < f.size(); ++k) worst = std::max(worst, std::abs(f[k] - fd[k]));
      CHECK(worst < 1e-11);
      for (std::size_t k = 0; k < s.size(); ++k) CHECK(s.species[k] == species0[s.id[k]]);  // species moved with the particles
    }
  }
}

TEST_CASE("md mixture: a table of one potential gives that potential's forces, bit for bit", "[md_mixture]") {
  for (int dim : {2, 3}) {
    const Potential p = Lucy(dim, 1.0);
    const PairTable t(2, {p, p, p, p});
    const double L = std::pow(300 / 4.0, 1.0 / dim);
    Particles a = testing::random_particles(300, dim, L, 5, 2), b = a;
    PairEngine ea(p, Box{L, L, L}), eb(t, Box{L, L, L});
    PairSums sa, sb;
    const std::vector<double> fa = testing::list_forces(ea, a, sa), fb = testing::list_forces(eb, b, sb);
    CHECK(fa == fb);
    CHECK(sa.potential == sb.potential);
    CHECK(sa.pairs == sb.pairs);
  }
}

TEST_CASE("md mixture: Newton with unequal masses conserves energy and momentum", "[md_mixture]") {
  for (int dim : {2, 3}) {
    const PairTable t = lucy_binary(dim);
    const MdMixture m{{150, 106}, {1.0, 2.0}};
    Dynamics d;
    d.thermostat = Thermostat::none;
    MdState st = small_state(256, 2);
    st.dt = 0.005;
    Simulation sim(t, st, m, d);
    double P0[3], scale0;
    momentum_sums(sim, P0, scale0);
    for (int k = 0; k < 2000; ++k) sim.step();
    double P[3], scale;
    momentum_sums(sim, P, scale);
    INFO("dim " << dim);
    // Velocity Verlet's energy error is O(dt²) and bounded; at dt = 0.005 for Lucy's fluid at
    // kT = 1 it stays near 1e-5 of the energy (the single-species runs'), far from its 5 % bound.
    CHECK(sim.energy_drift() < 1e-4);
    for (int c = 0; c < 3; ++c) CHECK(std::abs(P[c]) < 1e-12 * scale);  // Newton's third law and Σ m v = 0 at the start
    CHECK(std::abs(P0[0]) < 1e-12 * scale0);
  }
}

TEST_CASE("md mixture: the Gaussian thermostat holds K, and the species share it equally", "[md_mixture]") {
  const PairTable t = lucy_binary(2);
  const MdMixture m{{128, 128}, {1.0, 3.0}};
  MdState st = small_state(256, 2);
  st.dt = 0.01;
  Simulation sim(t, st, m);
  const double K0 = sim.kinetic();
  CHECK(K0 == Approx(0.5 * 2 * 256).epsilon(1e-12));
  sim.step();
  CHECK(sim.kinetic() == Approx(K0).epsilon(1e-12));  // exactly isokinetic for the force held over each half kick
  // Equipartition: T_A − T_B vanishes on average; the block means' spread is the error.
  SpeciesTemperature temps(500);
  const RunInfo info = sim.run(1000, 20 * 500, temps);
  REQUIRE(info.status == Status::ok);
  double mean = 0, ss = 0;
  for (double x : temps.difference) mean += x;
  mean /= static_cast<double>(temps.difference.size());
  for (double x : temps.difference) ss += (x - mean) * (x - mean);
  const double error = std::sqrt(ss / static_cast<double>(temps.difference.size() - 1) / static_cast<double>(temps.difference.size()));
  INFO("T_A - T_B = " << mean << " +- " << error);
  CHECK(error > 0);
  CHECK(std::abs(mean) < 4 * error);
  CHECK(std::abs(info.temperature - 1) < 1e-9);
}

TEST_CASE("md mixture: the kinetic tensor and the heat flux weigh each particle by its species' mass", "[md_mixture]") {
  Particles s;
  s.x.assign(6, 0.0), s.unwrap = s.x;
  s.v = {1, 2, 0, -3, 0.5, 0};
  s.id = {0, 1};
  s.species = {1, 0};
  const std::vector<double> masses = {2.0, 5.0};
  double K[6];
  kinetic_tensor(s, masses, K);
  CHECK(K[0] == 5 * 1 + 2 * 9);
  CHECK(K[1] == 5 * 4 + 2 * 0.25);
  CHECK(K[3] == 5 * 2 + 2 * (-1.5));
  AtomSums a;
  a.energy = {0, 0}, a.virial.assign(12, 0.0);
  double J[3];
  heat_flux(s, a, masses, J);
  const double e0 = 0.5 * 5 * 5, e1 = 0.5 * 2 * 9.25;
  CHECK(J[0] == Approx(e0 * 1 + e1 * -3));
  CHECK(J[1] == Approx(e0 * 2 + e1 * 0.5));
}

TEST_CASE("md mixture: the species are spread over the lattice from the seed", "[md_mixture]") {
  const MdMixture m{{30, 70}, {1, 1}};
  const std::vector<std::uint8_t> a = species_labels(m, 1), b = species_labels(m, 1), c = species_labels(m, 2);
  CHECK(a == b);
  CHECK(a != c);
  long ones = 0, first_half = 0;
  for (std::size_t k = 0; k < a.size(); ++k) ones += a[k], first_half += k < 50 ? a[k] : 0;
  CHECK(ones == 70);
  CHECK(first_half > 0);
  CHECK(first_half < 70);  // not in the order of the counts
  CHECK(m.fraction(0) == 0.3);
}

TEST_CASE("md mixture: bad input is refused", "[md_mixture]") {
  const PairTable t = lucy_binary(2);
  const MdState st = small_state(100, 2);
  const Potential lucy = Lucy(2, 1.0);
  CHECK_THROWS_AS(PairTable(2, {lucy, lucy, lucy}), InvalidArgument);
  CHECK_THROWS_AS(PairTable(2, {lucy, Lucy(2, 1.25), Lucy(2, 1.3), lucy}), InvalidArgument);  // not symmetric
  CHECK_THROWS_AS(PairTable(2, {lucy, parse_potential("lj:dim=2"), parse_potential("lj:dim=2"), lucy}), InvalidArgument);
  CHECK_THROWS_AS(PairTable(2, {lucy, Lucy(3, 1.0), Lucy(3, 1.0), lucy}), InvalidArgument);  // mixed dimensions
  CHECK_THROWS_AS(PairTable(0, {}), InvalidArgument);
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{50, 49}, {1, 1}}), InvalidArgument);  // counts ≠ N
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{100, 0}, {1, 1}}), InvalidArgument);  // an empty species
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{50, 50}, {1, 0}}), InvalidArgument);
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{50, 50}, {1, -2}}), InvalidArgument);
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{50, 50}, {1, NAN}}), InvalidArgument);
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{100}, {1}}), InvalidArgument);  // S ≠ the table's
  Dynamics rk4;
  rk4.integrator = Integrator::rk4;
  CHECK_THROWS_AS(Simulation(t, st, MdMixture{{50, 50}, {1, 1}}, rk4), InvalidArgument);
  CHECK_NOTHROW(Simulation(t, st, MdMixture{{50, 50}, {1, 1}}));
  MdState fast = st;
  fast.dt = 0.4;  // beyond the light species' crossing time's half; the heavy one alone would pass
  CHECK_THROWS_AS(validate_run("test", fast, MdMixture{{50, 50}, {0.1, 100}}, t), InvalidArgument);
  GreenKuboOptions o;
  o.state = st, o.state.steps = 1000, o.t_max = 1;
  CHECK_THROWS_AS(green_kubo_binary(PairTable(lucy), MdMixture{{100}, {1}}, o), InvalidArgument);
  o.target.error = 0.05;
  CHECK_THROWS_AS(green_kubo_binary(t, MdMixture{{50, 50}, {1, 1}}, o), InvalidArgument);
  Particles no_species;
  no_species.x.assign(3, 0.0), no_species.v = no_species.x, no_species.id = {0};
  double K[6];
  CHECK_THROWS_AS(kinetic_tensor(no_species, std::vector<double>{1.0}, K), InvalidArgument);
}
