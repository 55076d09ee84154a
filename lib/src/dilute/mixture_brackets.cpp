#include <ktc/dilute/mixture_brackets.hpp>

#include "dilute/sonine_algebra.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace ktc {

namespace {

using detail::Poly;
using detail::Real;

/// c ρ^m A^a B^b x^e t^k, with ρ = u², A = u·γ_a, B = u·γ_b, x = γ², t = cos∠(γ_a, γ_b).
struct Monomial {
  Real c = 0;
  int m = 0, a = 0, b = 0, e = 0, k = 0;
};
using Polynomial = std::vector<Monomial>;

Polynomial combine(const std::map<std::tuple<int, int, int, int, int>, Real>& sum) {
  Polynomial out;
  for (const auto& [key, c] : sum)
    if (c != 0) out.push_back({c, std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), std::get<4>(key)});
  return out;
}

Polynomial multiply(const Polynomial& f, const Polynomial& g) {
  std::map<std::tuple<int, int, int, int, int>, Real> sum;
  for (const Monomial& u : f)
    for (const Monomial& v : g) sum[{u.m + v.m, u.a + v.a, u.b + v.b, u.e + v.e, u.k + v.k}] += u.c * v.c;
  return combine(sum);
}

/// sf·f + sg·g.
Polynomial linear_combination(const Polynomial& f, Real sf, const Polynomial& g, Real sg) {
  std::map<std::tuple<int, int, int, int, int>, Real> sum;
  for (const Monomial& u : f) sum[{u.m, u.a, u.b, u.e, u.k}] += sf * u.c;
  for (const Monomial& u : g) sum[{u.m, u.a, u.b, u.e, u.k}] += sg * u.c;
  return combine(sum);
}

/// The velocities of one bracket as W_a², W_b², W_a·W_b: W_a is species i's (in F), W_b is in G.
/// Prime: both species i's, W = √M_i u + √M_j γ_{a,b}; double prime: W_b = √M_j u − √M_i γ_b.
struct Velocities {
  Polynomial wa2, wb2, dot;
};

Velocities velocities(Real mi, Real mj, bool prime) {
  const Real a = std::sqrt(mi), b = std::sqrt(mj), ab = a * b;
  Velocities v;
  v.wa2 = {{mi, 1, 0, 0, 0, 0}, {mj, 0, 0, 0, 1, 0}, {2 * ab, 0, 1, 0, 0, 0}};
  if (prime) {
    v.wb2 = {{mi, 1, 0, 0, 0, 0}, {mj, 0, 0, 0, 1, 0}, {2 * ab, 0, 0, 1, 0, 0}};
    v.dot = {{mi, 1, 0, 0, 0, 0}, {ab, 0, 1, 0, 0, 0}, {ab, 0, 0, 1, 0, 0}, {mj, 0, 0, 0, 1, 1}};
  } else {
    v.wb2 = {{mj, 1, 0, 0, 0, 0}, {mi, 0, 0, 0, 1, 0}, {-2 * ab, 0, 0, 1, 0, 0}};
    v.dot = {{ab, 1, 0, 0, 0, 0}, {mj, 0, 1, 0, 0, 0}, {-mi, 0, 0, 1, 0, 0}, {-ab, 0, 0, 0, 1, 1}};
  }
  return v;
}

/// ⟨(W_a²)^i (W_b²)^j T⟩_u as polynomials in (x, t), T = W_a·W_b (vector) or W_a°W_a : W_b°W_b =
/// (W_a·W_b)² − W_a² W_b²/D (tensor); then their Laguerre combinations P_pq.
class MixtureGenerator {
 public:
  MixtureGenerator(int dim, MixtureBracketKind kind, int size, Real mi, Real mj, bool prime) : dim_(dim), size_(size) {
    const Velocities v = velocities(mi, mj, prime);
    const Polynomial T = kind == MixtureBracketKind::vector
                             ? v.dot
                             : linear_combination(multiply(v.dot, v.dot), 1, multiply(v.wa2, v.wb2), -1.0L / dim);
    alpha_ = 0.5L * dim + (kind == MixtureBracketKind::tensor ? 1 : 0);
    span_ = static_cast<std::size_t>(2 * size + 4);
    moments_table_.resize(static_cast<std::size_t>(2 * size + 6) * span_ * span_);
    std::vector<Polynomial> pa{{{1}}}, pb{{{1}}};
    for (int i = 1; i < size; ++i) {
      pa.push_back(multiply(pa.back(), v.wa2));
      pb.push_back(multiply(pb.back(), v.wb2));
    }
    moments_.resize(static_cast<std::size_t>(size * size));
    for (int i = 0; i < size; ++i) {
      const Polynomial paT = multiply(pa[static_cast<std::size_t>(i)], T);
      for (int j = 0; j < size; ++j) moments_[static_cast<std::size_t>(i * size + j)] = average(paT, pb[static_cast<std::size_t>(j)]);
    }
  }

  /// P_pq(x, t) = ⟨L_p(W_a²) L_q(W_b²) T⟩_u.
  Poly P(int p, int q) const {
    Poly out;
    for (int i = 0; i <= p; ++i)
      for (int j = 0; j <= q; ++j)
        out.add(moments_[static_cast<std::size_t>(i * size_ + j)],
                detail::laguerre_coefficient(p, i, alpha_) * detail::laguerre_coefficient(q, j, alpha_));
    return out;
  }

 private:
  /// ⟨f g⟩_u: ρ^m A^a B^b → x^{(a+b)/2} ⟨ρ^m X^a Y^b⟩(t).
  Poly average(const Polynomial& f, const Polynomial& g) {
    int e_max = 0, k_max = 0;
    for (const Monomial& u : f) e_max = std::max(e_max, u.e + u.a / 2 + u.b / 2 + 2), k_max = std::max(k_max, u.k + std::min(u.a, u.b));
    int ge = 0, gk = 0;
    for (const Monomial& w : g) ge = std::max(ge, w.e + w.a / 2 + w.b / 2 + 1), gk = std::max(gk, w.k + w.a + w.b);
    Poly out(e_max + ge + 1, k_max + gk + 2);
    for (const Monomial& u : f)
      for (const Monomial& w : g) {
        const int a = u.a + w.a, b = u.b + w.b;
        if ((a + b) % 2) continue;
        const Poly& gm = moment(u.m + w.m, a, b);
        const int e = u.e + w.e + (a + b) / 2, k = u.k + w.k;
        const Real c = u.c * w.c;
        Real* row = &out.at(e, k);
        for (int n = 0; n < gm.nt; ++n) row[n] += c * gm.c[static_cast<std::size_t>(n)];
      }
    return out;
  }

  /// ⟨ρ^m X^a Y^b⟩, kept in a dense table (m, a, b bounded by the size).
  const Poly& moment(int m, int a, int b) {
    const std::size_t i = (static_cast<std::size_t>(m) * span_ + static_cast<std::size_t>(a)) * span_ + static_cast<std::size_t>(b);
    if (i >= moments_table_.size()) moments_table_.resize(i + 1);
    Poly& p = moments_table_[i];
    if (p.empty()) p = detail::gaussian_moment(m, a, b, dim_);
    return p;
  }

  int dim_, size_;
  Real alpha_ = 0;
  std::vector<Poly> moments_;
  std::size_t span_ = 0;              ///< bound on a and b + 1
  std::vector<Poly> moments_table_;  ///< index (m·span + a)·span + b
};

/// 2 Σ_{s, k ≥ 1} P_{s,k} Ω^(k,s); rounding residues of exact zeros (below 1e-16 of the largest
/// term at Ω ~ Γ(s + (D+1)/2)) dropped.
std::vector<BracketTerm> bracket_terms(const Poly& P, const std::vector<Real>& weight, int dim) {
  auto w = [&](int s) {
    return s < static_cast<int>(weight.size()) ? weight[static_cast<std::size_t>(s)] : std::tgamma(static_cast<Real>(s) + 0.5L * (dim + 1));
  };
  Real biggest = 0;
  for (int s = 0; s < P.nx; ++s)
    for (int k = 1; k < P.nt; ++k) biggest = std::max(biggest, std::fabs(P.at(s, k)) * w(s));
  std::vector<BracketTerm> t;
  for (int s = 0; s < P.nx; ++s)
    for (int k = 1; k < P.nt; ++k)
      if (std::fabs(P.at(s, k)) * w(s) > 1e-16L * biggest) t.push_back({k, s, 2 * P.at(s, k)});
  return t;
}

/// Γ(s + (D+1)/2), the size of Ω^(l,s) against which residues are judged, for s < n (n ≥ 1).
std::vector<Real> omega_weights(int dim, int n) {
  std::vector<Real> w;
  for (int s = 0; s < n; ++s) w.push_back(std::tgamma(static_cast<Real>(s) + 0.5L * (dim + 1)));
  return w;
}

void check_index(const char* fn, int p, int q, int size) {
  if (p < 0 || q < 0 || p >= size || q >= size)
    throw InvalidArgument(fn, "(p, q)", "(" + std::to_string(p) + ", " + std::to_string(q) + ")",
                          "outside 0 … " + std::to_string(size - 1));
}

}  // namespace

MixtureBrackets::MixtureBrackets(int dim, MixtureBracketKind kind, int size, double mass_fraction_i, double mass_fraction_j,
                                 const MixtureBrackets* swapped)
    : dim_(dim), kind_(kind), size_(size), mi_(mass_fraction_i), mj_(mass_fraction_j) {
  static const char* fn = "MixtureBrackets";
  require_dimension(fn, dim);
  require_index(fn, "size", size, max_size);
  require_positive(fn, "mass_fraction_i", mass_fraction_i);
  require_positive(fn, "mass_fraction_j", mass_fraction_j);
  if (!(std::fabs(mass_fraction_i + mass_fraction_j - 1) <= 1e-14))
    throw InvalidArgument(fn, "mass_fraction_i + mass_fraction_j", format_value(mass_fraction_i + mass_fraction_j),
                          "must be 1");
  if (swapped && (swapped->dim_ != dim || swapped->kind_ != kind || swapped->size_ != size || swapped->mi_ != mass_fraction_j ||
                  swapped->mj_ != mass_fraction_i))
    throw InvalidArgument(fn, "swapped", "another pair", "must be the brackets of (j, i) with the same dim, kind and size");
  const MixtureGenerator g1(dim, kind, size, mass_fraction_i, mass_fraction_j, true);
  const std::unique_ptr<const MixtureGenerator> g2 =
      swapped ? nullptr : std::make_unique<const MixtureGenerator>(dim, kind, size, mass_fraction_i, mass_fraction_j, false);
  const std::vector<Real> weight = omega_weights(dim, 4 * size + 8);
  prime_.resize(static_cast<std::size_t>(size * size));
  double_prime_.resize(static_cast<std::size_t>(size * size));
  for (int p = 0; p < size; ++p)
    for (int q = 0; q < size; ++q) {
      const std::size_t i = static_cast<std::size_t>(p * size + q);
      prime_[i] = q >= p ? bracket_terms(g1.P(p, q), weight, dim) : prime_[static_cast<std::size_t>(q * size + p)];
      double_prime_[i] = g2 ? bracket_terms(g2->P(p, q), weight, dim) : swapped->double_prime(q, p);
      for (const auto* list : {&prime_[i], &double_prime_[i]})
        for (const BracketTerm& t : *list) lmax_ = std::max(lmax_, t.l), smax_ = std::max(smax_, t.s);
    }
}

double MixtureBrackets::reduction(int dim) {
  require_dimension("MixtureBrackets::reduction", dim);
  return dim == 3 ? 8.0 : 4.0 * std::sqrt(3.14159265358979323846);
}

const std::vector<BracketTerm>& MixtureBrackets::prime(int p, int q) const {
  check_index("MixtureBrackets::prime", p, q, size_);
  return prime_[static_cast<std::size_t>(p * size_ + q)];
}

const std::vector<BracketTerm>& MixtureBrackets::double_prime(int p, int q) const {
  check_index("MixtureBrackets::double_prime", p, q, size_);
  return double_prime_[static_cast<std::size_t>(p * size_ + q)];
}

const MixtureBrackets& mixture_brackets(int dim, MixtureBracketKind kind, int size, double mi, double mj) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int, double, double>, std::unique_ptr<const MixtureBrackets>> cache;
  const auto key = std::make_tuple(dim, static_cast<int>(kind), size, mi, mj);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) return *it->second;
  }
  // Built outside the lock (validation throws from here); a concurrent duplicate is discarded.
  const MixtureBrackets* swapped = nullptr;
  if (mi != mj) {
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(std::make_tuple(dim, static_cast<int>(kind), size, mj, mi));
    if (it != cache.end()) swapped = it->second.get();
  }
  auto made = std::make_unique<const MixtureBrackets>(dim, kind, size, mi, mj, swapped);
  const std::lock_guard<std::mutex> lock(mutex);
  auto [it, inserted] = cache.emplace(key, std::move(made));
  return *it->second;
}

SonineBrackets::Value bracket_value(const std::vector<BracketTerm>& terms, const CollisionIntegralResult& omega) {
  SonineBrackets::Value v;
  const double* value = omega.value.data();
  const double* error = omega.error.data();
  for (const BracketTerm& t : terms) {
    if (t.l < 1 || t.s < 1 || t.l > omega.lmax || t.s > omega.smax) (void)omega.omega(t.l, t.s);  // throws, naming it
    const std::size_t i = static_cast<std::size_t>((t.l - 1) * omega.smax + (t.s - 1));
    const long double term = t.coefficient * static_cast<long double>(value[i]);
    v.value += term;
    v.magnitude += std::fabs(term);
    v.error += std::fabs(t.coefficient) * static_cast<long double>(error[i]);
  }
  return v;
}

}  // namespace ktc
