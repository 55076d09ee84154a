#include <ktc/dilute/sonine.hpp>
#include <ktc/dilute/mixture_brackets.hpp>

#include "dilute/sonine_algebra.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace ktc {

namespace {

using detail::binomial;
using detail::gaussian_moment;
using detail::Poly;
using Real = detail::Real;

/// The generator of one (dim, kind, order).
class Generator {
 public:
  Generator(int dim, SonineKind kind, int order) : dim_(dim), kind_(kind), order_(order) {
    alpha_ = 0.5L * dim + (kind == SonineKind::viscosity ? 1 : 0);
    first_ = kind == SonineKind::conductivity ? 1 : 0;
    pmax_ = first_ + order - 1;
    nE_ = 2 * pmax_ + 2;
    abE_ = pmax_ + 2;
    E_.resize(static_cast<std::size_t>((nE_ + 1) * (abE_ + 1) * (abE_ + 1)));
    for (int n = 0; n <= nE_; ++n)
      for (int a = 0; a <= abE_; ++a)
        for (int b = 0; b <= abE_; ++b) E_[eindex(n, a, b)] = make_E(n, a, b);
    R_.resize(static_cast<std::size_t>((2 * pmax_ + 1) * (pmax_ + 1) * (pmax_ + 1)));
    for (int n = 0; n <= 2 * pmax_; ++n)
      for (int a = 0; a <= pmax_; ++a)
        for (int b = 0; b <= pmax_; ++b) R_[rindex(n, a, b)] = make_R(n, a, b);
  }

  /// λ_p(a, r): the coefficient of h^r (γX)^a in L_p^{(α)}(h + γX).
  Real lambda(int p, int a, int r) const {
    return detail::laguerre_coefficient(p, a + r, alpha_) * binomial(a + r, a);
  }

  /// P_pq(x, t) = ⟨L_p(W_a²) L_q(W_b²) T(W_a, W_b)⟩ for Laguerre indices p, q.
  Poly P(int p, int q) const {
    // U(m, a) = Σ_{b, r'} λ_q(b, r') R(m + r', a, b)
    Poly out;
    for (int a = 0; a <= p; ++a)
      for (int r = 0; a + r <= p; ++r) {
        const Real lp = lambda(p, a, r);
        if (lp == 0) continue;
        for (int b = 0; b <= q; ++b)
          for (int r2 = 0; b + r2 <= q; ++r2) {
            const Real lq = lambda(q, b, r2);
            if (lq == 0) continue;
            out.add(R_[rindex(r + r2, a, b)], lp * lq);
          }
      }
    return out;
  }

  int first() const { return first_; }

 private:
  std::size_t eindex(int n, int a, int b) const {
    return static_cast<std::size_t>((n * (abE_ + 1) + a) * (abE_ + 1) + b);
  }
  std::size_t rindex(int n, int a, int b) const {
    return static_cast<std::size_t>((n * (pmax_ + 1) + a) * (pmax_ + 1) + b);
  }
  const Poly& E(int n, int a, int b) const { return E_[eindex(n, a, b)]; }

  /// E(n, a, b) = ⟨h^n (γX)^a (γY)^b⟩, h = (ρ + x)/2, γ^{a+b} = x^{(a+b)/2}.
  Poly make_E(int n, int a, int b) const {
    Poly out;
    if ((a + b) % 2) return out;
    const Real scale = std::pow(0.5L, n);
    for (int e = 0; e <= n; ++e) out.add(gaussian_moment(n - e, a, b, dim_), scale * binomial(n, e), e + (a + b) / 2);
    return out;
  }

  /// R(n, a, b) = ⟨h^n (γX)^a (γY)^b T⟩, T = C (conductivity, diffusion) or C² − AB/D (viscosity), with
  /// A = h + γX, B = h + γY, C = h + d + (γX + γY)/2, d = −x(1 − t)/2.
  Poly make_R(int n, int a, int b) const {
    Poly r;
    if (kind_ != SonineKind::viscosity) {
      r.add(E(n + 1, a, b), 1);
      r.add_times_d(E(n, a, b), 1);
      r.add(E(n, a + 1, b), 0.5L);
      r.add(E(n, a, b + 1), 0.5L);
      return r;
    }
    const Real invD = 1.0L / dim_;
    // C² = h² + 2hd + d² + (h + d)(γX + γY) + (γX + γY)²/4
    r.add(E(n + 2, a, b), 1 - invD);
    r.add_times_d(E(n + 1, a, b), 2);
    r.add_times_d2(E(n, a, b), 1);
    r.add(E(n + 1, a + 1, b), 1 - invD);
    r.add(E(n + 1, a, b + 1), 1 - invD);
    r.add_times_d(E(n, a + 1, b), 1);
    r.add_times_d(E(n, a, b + 1), 1);
    r.add(E(n, a + 2, b), 0.25L);
    r.add(E(n, a + 1, b + 1), 0.5L - invD);
    r.add(E(n, a, b + 2), 0.25L);
    return r;
  }

  int dim_;
  SonineKind kind_;
  int order_;
  Real alpha_ = 0;
  int first_ = 0, pmax_ = 0, nE_ = 0, abE_ = 0;
  std::vector<Poly> E_, R_;
};

}  // namespace

SonineBrackets::SonineBrackets(int dim, SonineKind kind, int order) : dim_(dim), order_(order), kind_(kind) {
  static const char* fn = "SonineBrackets";
  require_dimension(fn, dim);
  require_index(fn, "order", order, max_order);
  const Generator g(dim, kind, order);
  terms_.resize(static_cast<std::size_t>(order * order));
  // The full bracket keeps the even k ≥ 2 of 8 P_{s,k}; the labelled particle's every k ≥ 1 of
  // 2 P_{s,k} (see the file comment). The first approximation's term is (2, 2), resp. (1, 1).
  const bool self = kind == SonineKind::diffusion;
  const int l0 = self ? 1 : 2, dl = self ? 1 : 2;
  const Real factor = self ? 2 : 8;
  // Rounding residues of exact zeros are dropped against the largest term at Ω ~ Γ(s + (D+1)/2).
  auto weight = [dim](int s) { return std::tgamma(static_cast<Real>(s) + 0.5L * (dim + 1)); };
  Real norm = 0;
  for (int p = 0; p < order; ++p)
    for (int q = p; q < order; ++q) {
      const Poly P = g.P(g.first() + p, g.first() + q);
      Real biggest = 0;
      for (int s = 0; s < P.nx; ++s)
        for (int l = l0; l < P.nt; l += dl) biggest = std::max(biggest, std::fabs(P.at(s, l)) * weight(s));
      std::vector<BracketTerm> t;
      for (int s = 0; s < P.nx; ++s)
        for (int l = l0; l < P.nt; l += dl) {
          const Real c = factor * P.at(s, l);
          if (std::fabs(P.at(s, l)) * weight(s) <= 1e-15L * biggest) continue;
          t.push_back({l, s, c});
        }
      if (p == 0 && q == 0) {
        // b_00 (a_11) is a multiple of Ω^(2,2), d_00 of Ω^(1,1): normalise it to exactly that Ω.
        for (const BracketTerm& u : t)
          if (u.l == l0 && u.s == l0) norm = u.coefficient;
      }
      terms_[static_cast<std::size_t>(p * order + q)] = t;
    }
  for (int p = 0; p < order; ++p)
    for (int q = p; q < order; ++q) {
      auto& t = terms_[static_cast<std::size_t>(p * order + q)];
      for (BracketTerm& u : t) {
        u.coefficient /= norm;
        lmax_ = std::max(lmax_, u.l);
        smax_ = std::max(smax_, u.s);
      }
      terms_[static_cast<std::size_t>(q * order + p)] = t;
    }
}

const std::vector<BracketTerm>& SonineBrackets::terms(int p, int q) const {
  if (p < 0 || q < 0 || p >= order_ || q >= order_)
    throw InvalidArgument("SonineBrackets::terms", "(p, q)", "(" + std::to_string(p) + ", " + std::to_string(q) + ")",
                          "outside 0 … " + std::to_string(order_ - 1));
  return terms_[static_cast<std::size_t>(p * order_ + q)];
}

SonineBrackets::Value SonineBrackets::evaluate(int p, int q, const CollisionIntegralResult& omega) const {
  return bracket_value(terms(p, q), omega);
}

const SonineBrackets& sonine_brackets(int dim, SonineKind kind, int order) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int>, std::unique_ptr<const SonineBrackets>> cache;
  const auto key = std::make_tuple(dim, static_cast<int>(kind), order);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) return *it->second;
  }
  // Built outside the lock (validation throws from here); a concurrent duplicate is discarded.
  auto made = std::make_unique<const SonineBrackets>(dim, kind, order);
  const std::lock_guard<std::mutex> lock(mutex);
  auto [it, inserted] = cache.emplace(key, std::move(made));
  return *it->second;
}

}  // namespace ktc
