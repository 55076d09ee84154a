#include <ktc/dilute/mixture_brackets.hpp>
#include <ktc/dilute/sonine.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <random>
#include <vector>

using namespace ktc;

namespace {

/// A table of arbitrary Ω^(l,s) (a coefficient-by-coefficient comparison: two lists of terms
/// agree on random Ω only if their coefficients do).
CollisionIntegralResult random_omega(int dim, int lmax, int smax, unsigned seed) {
  CollisionIntegralResult om;
  om.dim = dim, om.lmax = lmax, om.smax = smax, om.T = 1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (int i = 0; i < lmax * smax; ++i) om.value.push_back(u(rng)), om.error.push_back(0);
  return om;
}

double value(const std::vector<BracketTerm>& t, const CollisionIntegralResult& om) {
  return static_cast<double>(bracket_value(t, om).value);
}

double scale(const std::vector<BracketTerm>& t, const CollisionIntegralResult& om) {
  return static_cast<double>(bracket_value(t, om).magnitude);
}

}  // namespace

TEST_CASE("mixture brackets: equal masses give the single-species brackets", "[mixture]") {
  const int N = 5;
  for (int dim : {2, 3}) {
    const CollisionIntegralResult om = random_omega(dim, 12, 20, 7u + static_cast<unsigned>(dim));
    const MixtureBrackets& vec = mixture_brackets(dim, MixtureBracketKind::vector, N + 1, 0.5, 0.5);
    const MixtureBrackets& ten = mixture_brackets(dim, MixtureBracketKind::tensor, N, 0.5, 0.5);
    const SonineBrackets& a = sonine_brackets(dim, SonineKind::conductivity, N);
    const SonineBrackets& b = sonine_brackets(dim, SonineKind::viscosity, N);
    const SonineBrackets& d = sonine_brackets(dim, SonineKind::diffusion, N);
    // The single-species brackets are normalised (b_00 = a_00 = Ω^(2,2), d_00 = Ω^(1,1)); the
    // reduced mixture brackets are not: the ratio at 00 is the normalisation, the same for all p, q.
    const double na = 2 * value(vec.prime(1, 1), om) + 2 * value(vec.double_prime(1, 1), om);
    const double nb = 2 * value(ten.prime(0, 0), om) + 2 * value(ten.double_prime(0, 0), om);
    const double nd = value(vec.prime(0, 0), om);
    CHECK(na / om.omega(2, 2) == Approx(2.0).epsilon(1e-15));
    CHECK(nb / om.omega(2, 2) == Approx(2.0).epsilon(1e-15));
    CHECK(nd / om.omega(1, 1) == Approx(1.0).epsilon(1e-15));
    for (int p = 0; p < N; ++p)
      for (int q = 0; q < N; ++q) {
        const double full_a = 2 * value(vec.prime(p + 1, q + 1), om) + 2 * value(vec.double_prime(p + 1, q + 1), om);
        const double full_b = 2 * value(ten.prime(p, q), om) + 2 * value(ten.double_prime(p, q), om);
        const double tol_a = 1e-16 * 40 * (scale(vec.prime(p + 1, q + 1), om) + scale(vec.double_prime(p + 1, q + 1), om));
        const double tol_b = 1e-16 * 40 * (scale(ten.prime(p, q), om) + scale(ten.double_prime(p, q), om));
        CHECK(std::fabs(full_a - 2 * static_cast<double>(a.evaluate(p, q, om).value)) <= tol_a);
        CHECK(std::fabs(full_b - 2 * static_cast<double>(b.evaluate(p, q, om).value)) <= tol_b);
        CHECK(std::fabs(value(vec.prime(p, q), om) - static_cast<double>(d.evaluate(p, q, om).value)) <=
              1e-16 * 40 * scale(vec.prime(p, q), om));
      }
  }
}

TEST_CASE("mixture brackets: momentum conservation and the symmetry of the double-prime bracket", "[mixture]") {
  // m_i c_i + m_j c_j is conserved: √M_i [F_0, F_q]'_ij + √M_j [F_0(W_j), F_q(W_i)]''_ji = 0 for
  // every q (F_0 = W; the second bracket is the pair seen from j, masses swapped).
  const int n = 5;
  for (int dim : {2, 3})
    for (double mi : {0.5, 0.25, 0.9, 1.0 / 11}) {
      const double mj = 1 - mi;
      const CollisionIntegralResult om = random_omega(dim, 12, 20, 11u);
      const MixtureBrackets& ij = mixture_brackets(dim, MixtureBracketKind::vector, n, mi, mj);
      const MixtureBrackets& ji = mixture_brackets(dim, MixtureBracketKind::vector, n, mj, mi);
      for (int q = 0; q < n; ++q) {
        const double a = std::sqrt(mi) * value(ij.prime(0, q), om), b = std::sqrt(mj) * value(ji.double_prime(0, q), om);
        CHECK(std::fabs(a + b) <= 1e-15 * 40 * (std::fabs(a) + scale(ij.prime(0, q), om) + scale(ji.double_prime(0, q), om)));
      }
      for (MixtureBracketKind kind : {MixtureBracketKind::vector, MixtureBracketKind::tensor}) {
        const MixtureBrackets& u = mixture_brackets(dim, kind, n, mi, mj);
        const MixtureBrackets& w = mixture_brackets(dim, kind, n, mj, mi);
        for (int p = 0; p < n; ++p)
          for (int q = 0; q < n; ++q)
            CHECK(std::fabs(value(u.double_prime(p, q), om) - value(w.double_prime(q, p), om)) <=
                  1e-15 * 40 * scale(u.double_prime(p, q), om));
      }
    }
}

TEST_CASE("mixture brackets: Chapman and Cowling's first brackets in 3D", "[mixture]") {
  // Chapman & Cowling (1970) §9.8: with their bracket, half of ours, and Ω^(l)(r) of HCB,
  //   [W_1, W_1]'_12 = 8 M_2 Ω^(1,1),   [W_1, W_2]''_12 = −8 (M_1 M_2)^{1/2} Ω^(1,1),
  //   [S W_1, W_1]'_12 = −8 M_2² (Ω^(1,2) − 5/2 Ω^(1,1)),
  //   [S W_1, S W_1]'_12 = 8 M_2 (5/4 (6 M_1² + 5 M_2²) Ω^(1,1) − 5 M_2² Ω^(1,2) + M_2² Ω^(1,3) + 2 M_1 M_2 Ω^(2,2)),
  //   [S W_1, S W_2]''_12 = −8 (M_1 M_2)^{3/2} (55/4 Ω^(1,1) − 5 Ω^(1,2) + Ω^(1,3) − 2 Ω^(2,2)),
  //   [W°W_1, W°W_1]'_12 = 16/3 M_2 (5 M_1 Ω^(1,1) + 3/2 M_2 Ω^(2,2)),
  //   [W°W_1, W°W_2]''_12 = 16/3 M_1 M_2 (−5 Ω^(1,1) + 3/2 Ω^(2,2)),
  // S = S_{3/2}^(1)(W²) = 5/2 − W². Ours reduced (÷ 8) are those ÷ 4.
  const CollisionIntegralResult om = random_omega(3, 6, 6, 3u);
  auto O = [&](int l, int s) { return om.omega(l, s); };
  for (double m1 : {0.5, 0.2, 0.75}) {
    const double m2 = 1 - m1;
    const MixtureBrackets& v = mixture_brackets(3, MixtureBracketKind::vector, 2, m1, m2);
    const MixtureBrackets& t = mixture_brackets(3, MixtureBracketKind::tensor, 1, m1, m2);
    CHECK(value(v.prime(0, 0), om) == Approx(2 * m2 * O(1, 1)).epsilon(1e-14));
    CHECK(value(v.double_prime(0, 0), om) == Approx(-2 * std::sqrt(m1 * m2) * O(1, 1)).epsilon(1e-14));
    CHECK(value(v.prime(1, 0), om) == Approx(-2 * m2 * m2 * (O(1, 2) - 2.5 * O(1, 1))).epsilon(1e-14));
    CHECK(value(v.prime(1, 1), om) ==
          Approx(2 * m2 * (1.25 * (6 * m1 * m1 + 5 * m2 * m2) * O(1, 1) - 5 * m2 * m2 * O(1, 2) + m2 * m2 * O(1, 3) +
                           2 * m1 * m2 * O(2, 2)))
              .epsilon(1e-14));
    CHECK(value(v.double_prime(1, 1), om) ==
          Approx(-2 * std::pow(m1 * m2, 1.5) * (13.75 * O(1, 1) - 5 * O(1, 2) + O(1, 3) - 2 * O(2, 2))).epsilon(1e-14));
    CHECK(value(t.prime(0, 0), om) == Approx(4.0 / 3 * m2 * (5 * m1 * O(1, 1) + 1.5 * m2 * O(2, 2))).epsilon(1e-14));
    CHECK(value(t.double_prime(0, 0), om) == Approx(4.0 / 3 * m1 * m2 * (-5 * O(1, 1) + 1.5 * O(2, 2))).epsilon(1e-14));
  }
}

namespace {

/// The number after "key": in one record line of the reference file.
double field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stod(line.substr(at + key.size() + 4));
}

std::string text_field(const std::string& line, const std::string& key) {
  const std::size_t at = line.find("\"" + key + "\": \"");
  REQUIRE(at != std::string::npos);
  const std::size_t start = at + key.size() + 5;
  return line.substr(start, line.find('"', start) - start);
}

}  // namespace

TEST_CASE("mixture brackets: an independent quadrature over velocity space, hard disks and spheres", "[mixture]") {
  // tests/data/mixture_brackets_reference.json (scripts/mixture_brackets_reference.py): the brackets
  // of hard disks/spheres of unit diameter, kT = 1, by Gauss rules over the centre-of-mass and
  // relative velocities and the impact parameter — no Gaussian moments, no collision integrals —
  // 13 or more digits. Ours: c_D Σ c Ω^(l,s) with the closed-form Ω of the pair's reduced mass.
  std::ifstream in(std::string(KTC_TEST_DATA_DIR) + "/mixture_brackets_reference.json");
  REQUIRE(in);
  std::string line;
  int records = 0;
  while (std::getline(in, line)) {
    if (line.find("\"dim\"") == std::string::npos) continue;
    const int dim = static_cast<int>(field(line, "dim")), p = static_cast<int>(field(line, "p")), q = static_cast<int>(field(line, "q"));
    const double m1 = field(line, "m1"), m2 = field(line, "m2"), ref = field(line, "value");
    const MixtureBracketKind kind = text_field(line, "kind") == "vector" ? MixtureBracketKind::vector : MixtureBracketKind::tensor;
    const MixtureBrackets& br = mixture_brackets(dim, kind, 4, m1 / (m1 + m2), m2 / (m1 + m2));
    const CollisionIntegralResult om = hard_sphere_collision_integrals(dim, 1, br.lmax(), br.smax(), 1, 2 * m1 * m2 / (m1 + m2));
    const auto& terms = text_field(line, "bracket") == "prime" ? br.prime(p, q) : br.double_prime(p, q);
    const double ours = MixtureBrackets::reduction(dim) * value(terms, om);
    INFO(line);
    CHECK(std::fabs(ours - ref) <= 1e-13 * std::max(std::fabs(ref), MixtureBrackets::reduction(dim) * scale(terms, om)));
    ++records;
  }
  CHECK(records == 640);
}
