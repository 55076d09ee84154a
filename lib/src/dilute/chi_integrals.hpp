#pragma once
// The deflection angle's integral (private to dilute/scattering.cpp): the radicand of the χ
// integrand taken without cancellation and its rounding noise, and χ by quadrature from the
// turning point out, for a finite and for an infinite range.
#include <ktc/core/constants.hpp>
#include <ktc/core/quadrature.hpp>
#include <ktc/potential/potential.hpp>

#include "dilute/turning_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace ktc::detail {

/// The χ integrand's radicand g = A + D and D, where A = b²(1/r0² − 1/r²) and D = (φ(r0) − φ(r))/E,
/// with `scale`, the size of the terms g was formed from (its rounding is ~4ε scale).
struct Radicand {
  double D, g, scale;
};

/// The subtracted radicand A + D vanishes at the computed r0 by construction, but it is the
/// radicand of a slightly different problem: r0 is a double, up to half an ulp off the root, and
/// φ(r0)'s rounding enters every D, so A + D = G(r) − δ with δ ~ |G′(r0)| ulp(r0) + ε|φ(r0)|/E
/// (1e-13 for truncated Lennard-Jones at E = 0.02, where φ(r0)/E ≈ −4.7 and G′(r0) ≈ 1e3). Away
/// from r0 that offset costs O(δ), but across a near-double root, where G ≪ A + |D|, χ is
/// amplified by 1/G_min: at E = 0.02, b = 2.4 (G_min = 0.027) χ moved by 15δ = 1.6e-12, outside
/// the error estimate. There the radicand is taken directly, G(r) = (r − b)(r + b)/r² − φ(r)/E,
/// whose terms are O(1) and which does not depend on r0 (one more φ evaluation per such node);
/// D = G − A. Next to r0 (r − r0 ≤ r0/100), where G comes out ≤ 0 and where G's own terms are
/// the larger the subtracted form stays.
template <class P>
Radicand radicand(Counted<P>& c, double E, double b, double r0, double dr, double A, double D) {
  const double g = A + D, scale = A + std::abs(D);
  if (g >= 0.25 * scale || dr <= 0.01 * r0) return {D, g, scale};
  const double r = r0 + dr, phi_r = c.phi(r);
  const double G = (r - b) * (r + b) / (r * r) - phi_r / E;
  const double scale_G = 1 + (b * b) / (r * r) + std::abs(phi_r) / E;
  if (!(G > 0) || scale_G > scale) return {D, g, scale};
  return {G - A, G, scale_G};
}

/// Rounding noise of the χ integrand f ∝ D/(√A √g (√A + √g)): the radicand is known to ~4ε of
/// the terms it was formed from, δg ≈ 4ε scale, and |∂ ln f/∂ ln g| ≤ 1. Near a near-double
/// turning point (b close to an orbiting b_c) g ≪ scale and this noise, not the quadrature, limits
/// χ: the quadrature stops at it instead of spending its interval budget on rounding. Where the
/// radicand is not a small difference (g ≥ scale/4) its noise, ≤ 16ε|f|, is below the
/// quadrature's own rounding floor (50ε ∫|f| per segment), and the division is skipped (it is
/// the hot loop of every χ).
inline double radicand_noise(double f, const Radicand& rad) {
  return rad.g >= 0.25 * rad.scale ? 0.0 : std::abs(f) * 4 * epsilon * rad.scale / rad.g;
}

/// Insertion sort for the handful of quadrature break points (std::sort trips a GCC 12
/// -Warray-bounds false positive on tiny arrays).
inline void sort_small(double* x, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = i; j > 0 && x[j] < x[j - 1]; --j) std::swap(x[j], x[j - 1]);
}

/// The part of χ a quadrature needs, and the closed-form free-motion part.
struct ChiParts {
  QuadratureResult q;
  double chi_free = 0;
  bool missed = false;  ///< the radicand went negative beyond rounding: a turning point was missed
};

/// Finite range R: χ = 2[arccos(b/R) − arccos(r0/R)] + the subtracted integral over [r0, R].
template <class P>
ChiParts finite_range_chi(Counted<P>& c, const RootInfo& ri, double E, double b, const QuadratureOptions& qo) {
  const P& p = c.p;
  const double R = p.range(), r0 = ri.r0, b2 = b * b, inv_r0sq = 1 / (r0 * r0);
  ChiParts out;
  bool& missed = out.missed;
  double& chi_free = out.chi_free;
  // r = r0 exp(T s²), s ∈ [0, 1]; dr = 2 T s r ds.
  // Two maps of s ∈ [0, 1] onto [r0, R], both with r − r0 ∝ s² near the turning point:
  // geometric r = r0 exp(T s²) when r0 ≪ R (it resolves the scales r0 and R alike), and the
  // cheaper quadratic r = r0 + (R − r0) s² otherwise.
  const double L = R - r0;
  const bool geometric = r0 < 0.25 * R;
  const double T = geometric ? std::log1p(L / r0) : 0.0;
  auto map = [&](double s, double& dr, double& jac) {  // r − r0 and (dr/ds)/s
    if (geometric) {
      dr = r0 * std::expm1(T * s * s);
      jac = 2 * T * (r0 + dr);
    } else {
      dr = L * s * s;
      jac = 2 * L;
    }
  };
  auto inverse_map = [&](double r) {
    return geometric ? std::sqrt(std::log(r / r0) / T) : std::sqrt((r - r0) / L);
  };
  auto integrand = [&](double s) {
    double dr, jac;
    map(s, dr, jac);
    const double r = r0 + dr;
    const double A = b2 * dr * (r + r0) * inv_r0sq / (r * r);  // b²(1/r0² − 1/r²)
    const double D0 = -c.increment(r0, dr) / E;                // (φ(r0) − φ(r))/E
    if (A + D0 < -1e-12 * (A + std::abs(D0))) missed = true;
    const Radicand rad = radicand(c, E, b, r0, dr, A, D0);
    const double D = rad.D, g = rad.g;
    if (!(g > 0) || !(A > 0)) return Sample{};
    const double sa = std::sqrt(A), sg = std::sqrt(g);
    const double f = 2 * b * jac * s / (r * r) * D / (sa * sg * (sa + sg));
    return Sample{f, radicand_noise(f, rad)};
  };
  double br[8];
  std::size_t nb = 0;
  br[nb++] = 0;
  const Knots k = p.knots();
  for (int i = 0; i < k.size; ++i)
    if (k.r[i] > r0 && k.r[i] < R) br[nb++] = inverse_map(k.r[i]);
  if (ri.r_near_double > r0 && ri.r_near_double < R) br[nb++] = inverse_map(ri.r_near_double);
  br[nb++] = 1;
  sort_small(br, nb);
  out.q = integrate<31>(integrand, br, nb, qo);
  // 2[acos(b/R) − acos(r0/R)] in a cancellation-free form (x = b/R < y = r0/R):
  // asin((y − x)(y + x) / (y √(1 − x²) + x √(1 − y²))).
  const double x = b / R, y = r0 / R;
  const double num = (ri.r0_minus_b / R) * (y + x);
  const double den = y * std::sqrt((1 - x) * (1 + x)) + x * std::sqrt((1 - y) * (1 + y));
  chi_free = 2 * std::asin(std::min(1.0, num / den));
  return out;
}

/// Infinite range: u = r0/r, the whole of χ by quadrature (the free part vanishes).
template <class P>
ChiParts infinite_range_chi(Counted<P>& c, const RootInfo& ri, double E, double b, const QuadratureOptions& qo) {
  const double r0 = ri.r0, phi_r0 = c.phi(r0);
  ChiParts out;
  bool& missed = out.missed;
  // u = r0 / r = 1 − t², t ∈ [0, 1]; du = −2t dt; 1 − u² = t²(2 − t²).
  const double beta = b / r0;
  auto integrand = [&](double t) {
    const double t2 = t * t, u = 1 - t2;
    const double A = beta * beta * t2 * (2 - t2);  // β²(1 − u²)
    // r = r0/u, so r − r0 = r0 t²/u; at u = 0 (r = ∞) φ = 0.
    const double dr = u > 0 ? r0 * t2 / u : infinity;
    const double D0 = u > 0 ? -c.increment(r0, dr) / E : phi_r0 / E;
    if (A + D0 < -1e-12 * (A + std::abs(D0))) missed = true;
    const Radicand rad = u > 0 ? radicand(c, E, b, r0, dr, A, D0) : Radicand{D0, A + D0, A + std::abs(D0)};
    const double D = rad.D, g = rad.g;
    if (!(g > 0) || !(A > 0)) return Sample{};
    const double sa = std::sqrt(A), sg = std::sqrt(g);
    const double f = 4 * beta * t * D / (sa * sg * (sa + sg));
    return Sample{f, radicand_noise(f, rad)};
  };
  double br[3];
  std::size_t nb = 0;
  br[nb++] = 0;
  if (ri.r_near_double > r0) br[nb++] = std::sqrt(1 - r0 / ri.r_near_double);
  br[nb++] = 1;
  out.q = integrate<31>(integrand, br, nb, qo);
  return out;
}

}  // namespace ktc::detail
