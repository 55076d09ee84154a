#pragma once
/// \file mixture_brackets.hpp
/// The partial bracket integrals of a gas mixture (Chapman & Cowling ch. 9, in D = 2 and 3, any
/// Sonine order), as exact linear combinations of the pair's collision integrals Ω_ij^(l,s)
/// (ktc/dilute/collision.hpp with the reduced mass μ_ij = m_i m_j/(m_i + m_j)):
///
///     [F, G]'_ij  = (n_i n_j)^{−1} ∫ f_i f_j g (F(W_i') − F(W_i)) · (G(W_i') − G(W_i)) dσ dc_i dc_j,
///     [F, G]''_ij = (n_i n_j)^{−1} ∫ f_i f_j g (F(W_i') − F(W_i)) · (G(W_j') − G(W_j)) dσ dc_i dc_j,
///
/// W_k = c_k (m_k/2kT)^{1/2}, f the Maxwellians, and the Sonine functions
///
///     vector:  F_p(W) = L_p^{(D/2)}(W²) W              (diffusion, thermal diffusion, heat flow),
///     tensor:  F_p(W) = L_p^{(D/2+1)}(W²) W°W           (viscosity; W°W = WW − W²I/D),
///
/// contracted over every index. Derivation (no tables copied): with the centre-of-mass and
/// relative velocities scaled to u and γ (Maxwell weight π^{−D} e^{−u²−γ²}, unit Jacobian),
/// W_i = √M_i u + √M_j γ and W_j = √M_j u − √M_i γ, M_i = m_i/(m_i + m_j); a collision turns γ into
/// γ'. The average of F(W_a)·G(W_b) over u depends on x = γ² and t = cos∠(γ_a, γ_b) only,
/// P(x, t), so both brackets have the kernel 2[P(x, 1) − P(x, cos χ)] and integrate to
///
///     [F, G] = c_D · 2 Σ_{s, k ≥ 1} P_{s,k} Ω^(k,s),   c_D = 2√π S_D π^{−D/2} (8 in 3D, 4√π in 2D),
///
/// S_D the area of the unit sphere. P follows from the Gaussian moments of ktc/dilute/sonine.hpp's
/// derivation with the masses' weights in place of 1/√2; it is computed once per (D, kind, size,
/// M_i) in long double and kept. This class returns the brackets divided by c_D ("reduced"), so
/// that equal masses give back the single-species brackets: [F, G]_full = 2([F, G]' + [F, G]'').
/// Momentum conservation appears as √m_i [F_0, F_q]'_ij + √m_j [F_0(W_j), F_q(W_i)]''_ji = 0.
#include <ktc/dilute/sonine.hpp>

#include <vector>

namespace ktc {

/// The two families of Sonine functions a mixture's transport coefficients are expanded in.
enum class MixtureBracketKind { vector, tensor };

/// The reduced partial brackets of one ordered pair (i, j), p, q = 0 … size − 1.
class MixtureBrackets {
 public:
  /// dim 2 or 3; 1 ≤ size ≤ max_size; mass fractions M_i, M_j > 0 with M_i + M_j = 1 (both given,
  /// so that neither loses digits when the other is near 1). `swapped`, if given, is the pair seen
  /// from j (M_j, M_i; same dim, kind, size): its double-prime brackets transposed are these',
  /// which saves a third of the work. Throws InvalidArgument.
  MixtureBrackets(int dim, MixtureBracketKind kind, int size, double mass_fraction_i, double mass_fraction_j,
                  const MixtureBrackets* swapped = nullptr);

  static constexpr int max_size = 17;

  int dim() const { return dim_; }
  MixtureBracketKind kind() const { return kind_; }
  int size() const { return size_; }
  double mass_fraction_i() const { return mi_; }
  int lmax() const { return lmax_; }
  int smax() const { return smax_; }

  /// [F_p, F_q]'_ij (symmetric in p, q) and [F_p(W_i), F_q(W_j)]''_ij, reduced (÷ c_D).
  const std::vector<BracketTerm>& prime(int p, int q) const;
  const std::vector<BracketTerm>& double_prime(int p, int q) const;

  /// c_D: the reduced brackets times c_D are the brackets above.
  static double reduction(int dim);

 private:
  int dim_;
  MixtureBracketKind kind_;
  int size_;
  double mi_, mj_;
  int lmax_ = 0, smax_ = 0;
  std::vector<std::vector<BracketTerm>> prime_, double_prime_;  ///< index p·size + q
};

/// The brackets of (dim, kind, size, M_i, M_j), built on first use and then shared (immutable;
/// a mutex guards the cache).
const MixtureBrackets& mixture_brackets(int dim, MixtureBracketKind kind, int size, double mass_fraction_i,
                                        double mass_fraction_j);

/// Σ c Ω^(l,s) over `terms` in long double, with the sum of |c Ω| and the propagated Σ |c| δΩ.
SonineBrackets::Value bracket_value(const std::vector<BracketTerm>& terms, const CollisionIntegralResult& omega);

}  // namespace ktc
