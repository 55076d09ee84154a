#pragma once
/// \file sonine.hpp
/// Bracket integrals of the Sonine (associated Laguerre) polynomials, in D = 2 and D = 3, as exact
/// linear combinations of the collision integrals Ω^(l,s) of ktc/dilute/collision.hpp:
///
///     viscosity:     b_pq = [L_p^{(D/2+1)}(W²) W°W, L_q^{(D/2+1)}(W²) W°W],   p, q = 0 … N−1,
///     conductivity:  a_pq = [L_p^{(D/2)}(W²) W,     L_q^{(D/2)}(W²) W],       p, q = 1 … N,
///     self-diffusion: d_pq = [L_p^{(D/2)}(W²) W,    L_q^{(D/2)}(W²) W]_1,     p, q = 0 … N−1,
///
///     [F, G] ∝ ∫ f₀(c₁) f₀(c₂) g (F₁' + F₂' − F₁ − F₂)(G₁' + G₂' − G₁ − G₂) dσ dc₁ dc₂,
///     [F, G]_1 ∝ ∫ f₀(c₁) f₀(c₂) g (F₁' − F₁)(G₁' − G₁) dσ dc₁ dc₂   (a labelled particle among
///                its equals: only its own velocity changes the labelled distribution),
///
/// W = c (m/2kT)^{1/2}, W°W the traceless tensor WW − W²I/D. Each bracket is Σ c_{l,s} Ω^(l,s) with
/// even l ≤ min(p, q) + 2 and s ≤ p + q + 2.
///
/// Derivation (no tables copied). With W₁,₂ = (u ± γ)/√2 and γ' the rotated relative velocity, the
/// Maxwell weight is e^{−u²−γ²}. The average over u of F(W_a)·G(W_b) depends only on γ² = x and
/// t = cos∠(γ_a, γ_b), so the four-by-four expansion of ΔF·ΔG gives
/// K(x, cos χ) = 4[P(x, 1) + P(x, −1) − P(x, cos χ) − P(x, −cos χ)], P(x, t) = ⟨F(W_a)·G(W_b)⟩_u,
/// and ∫ K dσ = Σ_{even k ≥ 2} 8 P_{s,k} x^s Q^(k); for [F, G]_1, K = 2[P(x, 1) − P(x, cos χ)] and
/// ∫ K dσ = Σ_{k ≥ 1} 2 P_{s,k} x^s Q^(k) (odd k too: D needs Ω^(1,s)). P follows from the Gaussian moments
/// ⟨ρ^m X^a Y^b⟩ = a! b! (D/2 + n)_m 4^{−n} Σ_k (2t)^k / (((a−k)/2)! ((b−k)/2)! k!), n = (a+b)/2,
/// of ρ = u², X = u·γ̂_a, Y = u·γ̂_b (from the generating function (1−s)^{−D/2} e^{v²/4(1−s)}), with
/// W_a² = (ρ + x)/2 + γX, W_b² = (ρ + x)/2 + γY, W_a·W_b = (ρ + x t)/2 + γ(X + Y)/2. The algebra is
/// done once per (D, N) in long double and kept (see sonine_brackets).
///
/// The overall normalisation is that of the first approximation: b_00 and a_11 are multiples of
/// Ω^(2,2) fixed by the dimension (normalised to Ω^(2,2)), d_00 a multiple of Ω^(1,1) (normalised
/// to Ω^(1,1)), and the transport coefficients of ktc/dilute/sonine_transport.hpp use only ratios of
/// brackets times the first-order values of ktc/dilute/chapman_enskog.hpp.
#include <ktc/dilute/collision.hpp>

#include <vector>

namespace ktc {

/// Which transport coefficient a bracket matrix belongs to.
enum class SonineKind { viscosity, conductivity, diffusion };

/// One term c · Ω^(l,s) of a bracket integral.
struct BracketTerm {
  int l = 2, s = 2;
  long double coefficient = 0;
};

/// The bracket matrix of order N as coefficient lists, p, q = 0 … N−1 (index 0 is the first
/// Sonine polynomial: L_0 for viscosity and self-diffusion, L_1 for conductivity).
class SonineBrackets {
 public:
  /// Builds the coefficients: dim 2 or 3, 1 ≤ order ≤ max_order. Costs O(N⁶) long-double
  /// operations (≈ 10 ms at N = 10); prefer sonine_brackets(), which keeps them.
  SonineBrackets(int dim, SonineKind kind, int order);

  static constexpr int max_order = 16;

  int dim() const { return dim_; }
  SonineKind kind() const { return kind_; }
  int order() const { return order_; }
  /// The largest l and s any term uses.
  int lmax() const { return lmax_; }
  int smax() const { return smax_; }

  /// The terms of bracket (p, q), 0 ≤ p, q < order (symmetric).
  const std::vector<BracketTerm>& terms(int p, int q) const;

  /// Σ c Ω^(l,s) in long double, and the sum of |c Ω^(l,s)| (the scale against which rounding
  /// and the Ω errors act). omega must contain l ≤ lmax(), s ≤ smax().
  struct Value {
    long double value = 0, magnitude = 0, error = 0;  ///< error: Σ |c|·δΩ
  };
  Value evaluate(int p, int q, const CollisionIntegralResult& omega) const;
  /// The same with Ω^(l,s) supplied by a callable omega(l, s) -> double (error taken as zero).
  template <class F>
  long double evaluate_with(int p, int q, F&& omega) const {
    long double v = 0;
    for (const BracketTerm& t : terms(p, q)) v += t.coefficient * static_cast<long double>(omega(t.l, t.s));
    return v;
  }

 private:
  int dim_, order_;
  SonineKind kind_;
  int lmax_ = 0, smax_ = 0;
  std::vector<std::vector<BracketTerm>> terms_;  ///< index p·order + q
};

/// The brackets of (dim, kind, order), built on first use and then shared (immutable; the
/// cache is guarded by a mutex, so concurrent calls are safe). Throws InvalidArgument for a bad
/// dim or order.
const SonineBrackets& sonine_brackets(int dim, SonineKind kind, int order);

}  // namespace ktc
