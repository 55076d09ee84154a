#pragma once
/// \file sonine_algebra.hpp (internal)
/// The exact algebra behind the bracket integrals of ktc/dilute/sonine.hpp and ktc/dilute/mixture_brackets.hpp:
/// polynomials in (x, t) = (γ², cos∠(γ_a, γ_b)) with long-double coefficients, and the Gaussian
/// moments ⟨ρ^m X^a Y^b⟩ over the centre-of-mass velocity u (weight π^{−D/2} e^{−u²}), ρ = u²,
/// X = u·γ̂_a, Y = u·γ̂_b, as polynomials in t.
#include <algorithm>
#include <cmath>
#include <vector>

namespace ktc::detail {

using Real = long double;

/// A polynomial Σ c[i][k] x^i t^k, dense.
struct Poly {
  int nx = 0, nt = 0;
  std::vector<Real> c;

  Poly() = default;
  Poly(int nx_, int nt_) : nx(nx_), nt(nt_), c(static_cast<std::size_t>(nx_ * nt_), 0) {}
  Real& at(int i, int k) { return c[static_cast<std::size_t>(i * nt + k)]; }
  Real at(int i, int k) const { return i < nx && k < nt ? c[static_cast<std::size_t>(i * nt + k)] : 0; }
  bool empty() const { return nx == 0 || nt == 0; }

  void grow(int nx_, int nt_) {
    if (nx_ <= nx && nt_ <= nt) return;
    Poly g(std::max(nx, nx_), std::max(nt, nt_));
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nt; ++k) g.at(i, k) = at(i, k);
    *this = std::move(g);
  }
  /// *this += s · x^xs · o
  void add(const Poly& o, Real s, int xs = 0) {
    if (o.empty() || s == 0) return;
    grow(o.nx + xs, o.nt);
    for (int i = 0; i < o.nx; ++i)
      for (int k = 0; k < o.nt; ++k) at(i + xs, k) += s * o.at(i, k);
  }
  /// *this += s · d · o with d = −x(1 − t)/2
  void add_times_d(const Poly& o, Real s) {
    if (o.empty() || s == 0) return;
    grow(o.nx + 1, o.nt + 1);
    for (int i = 0; i < o.nx; ++i)
      for (int k = 0; k < o.nt; ++k) {
        const Real v = 0.5L * s * o.at(i, k);
        at(i + 1, k) -= v;
        at(i + 1, k + 1) += v;
      }
  }
  /// *this += s · d² · o
  void add_times_d2(const Poly& o, Real s) {
    Poly t;
    t.add_times_d(o, 1);
    add_times_d(t, s);
  }
};

inline Real factorial(int n) {
  Real f = 1;
  for (int k = 2; k <= n; ++k) f *= k;
  return f;
}

inline Real binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  Real b = 1;
  for (int j = 1; j <= k; ++j) b = b * (n - k + j) / j;
  return b;
}

/// The Gaussian moment ⟨ρ^m X^a Y^b⟩ as a polynomial in t (x-degree 0).
inline Poly gaussian_moment(int m, int a, int b, int dim) {
  Poly out(1, std::min(a, b) + 1);
  if ((a + b) % 2) return out;
  const int n = (a + b) / 2;
  Real pre = std::ldexp(factorial(a) * factorial(b), -2 * n);  // ÷ 4^n, exactly
  for (int j = 0; j < m; ++j) pre *= 0.5L * dim + n + j;
  for (int k = a % 2; k <= std::min(a, b); k += 2)
    out.at(0, k) = std::ldexp(pre, k) / (factorial((a - k) / 2) * factorial((b - k) / 2) * factorial(k));
  return out;
}

/// ℓ_{p,i}: the coefficient of y^i in the associated Laguerre polynomial L_p^{(α)}(y),
/// (−1)^i C(p + α, p − i) / i!.
inline Real laguerre_coefficient(int p, int i, Real alpha) {
  if (i < 0 || i > p) return 0;
  Real c = 1;
  for (int k = 1; k <= p - i; ++k) c = c * (alpha + i + k) / k;
  return (i % 2 ? -c : c) / factorial(i);
}

}  // namespace ktc::detail
