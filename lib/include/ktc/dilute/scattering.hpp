#pragma once
/// \file scattering.hpp
/// Classical two-body scattering in a central potential: the turning point r0(E, b) and the
/// deflection angle
///
///     χ(E, b) = π − 2b ∫_{r0}^∞ dr / (r² √(1 − b²/r² − φ(r)/E)),
///
/// E the centre-of-mass energy μg²/2 and b the impact parameter (Hirschfelder, Curtiss & Bird
/// 1954, Eq. 1.5-5; Hoover & Hess 1996, Sec. 5). χ does not depend on the space dimension.
///
/// Method. With A = b²(1/r0² − 1/r²) and D = (φ(r0) − φ(r))/E the radicand is A + D, and the free
/// motion with the same closest approach is subtracted in closed form:
///     χ = 2[arccos(b/R) − arccos(r0/R)] + 2b ∫_{r0}^{R} D / (r² √A √(A+D) (√A + √(A+D))) dr,
/// R the range (for R = ∞ the bracket is 0 and u = r0/r = 1 − t² is used). On [r0, R] the map
/// r − r0 ∝ s² (quadratic, or r = r0 exp(T s²) when r0 < R/4, which resolves the scales r0 and R
/// alike) makes the integrand regular; adaptive Gauss–Kronrod G15/K31 (ktc/core/quadrature.hpp) is split
/// at the potential's knots and at a near-double turning point. D is computed without
/// cancellation from offsets r − r0, so an r0 that is off by an ulp perturbs χ by O(ulp).
/// Close to orbiting the radicand A + D is a small difference of O(1) terms, and it is the radicand
/// of a problem offset by r0's rounding (and φ(r0)'s), which a near-double root amplifies; there
/// (A + D < (A + |D|)/4, r − r0 > r0/100) it is taken directly as 1 − b²/r² − φ(r)/E instead. The
/// rounding noise of the radicand, ∫|f|·4ε s/g (s the size of the terms g was formed from), is a
/// floor under the quadrature's target and is part of the error.
///
/// Limits: b = 0 gives χ = π for E < φ(0) (head-on bounce) and χ = 0 for E > φ(0) (the pair
/// passes through); at E = φ(0) exactly with b = 0 the angle is undefined (status degenerate,
/// χ = π/2 ± π/2). b ≥ range gives χ = 0. For attractive potentials an exact double turning
/// point is reported as Status::orbiting; close to it the quadrature refines around the
/// near-double root.
#include <ktc/core/budget.hpp>
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>

namespace ktc {

/// Tolerance and budget for χ.
struct ScatteringOptions {
  double abs_tol = 1e-13;   ///< absolute error target on χ (radians)
  int max_intervals = 200;  ///< quadrature subinterval budget
  WorkBudget* budget = nullptr;  ///< charged with the evaluations spent (ktc/core/budget.hpp); may be null
};

/// The distance of closest approach.
struct TurningPoint {
  double r0 = 0;         ///< 0 when the pair passes through (b = 0, E > φ(0))
  long evaluations = 0;  ///< potential evaluations (φ and φ' each count one)
  Status status = Status::ok;
};

/// A deflection angle with its error estimate.
struct DeflectionResult {
  double chi = 0;        ///< radians; in (−∞, π]
  double error = 0;      ///< estimated absolute error of chi
  double r0 = 0;         ///< turning point used
  long evaluations = 0;  ///< potential evaluations (turning point + quadrature)
  Status status = Status::ok;
};

/// r0(E, b): the outermost root of 1 − b²/r² − φ(r)/E. Throws InvalidArgument for E ≤ 0, b < 0, NaN.
TurningPoint turning_point(const Potential& p, double E, double b);

/// χ(E, b) with an error estimate. Throws InvalidArgument for E ≤ 0, b < 0, NaN or a bad option.
DeflectionResult deflection(const Potential& p, double E, double b, const ScatteringOptions& opt = {});

/// The small-angle (high-energy) limit χ ≈ −(b/E) ∫_b^∞ φ'(r) dr / √(r² − b²) (first order in
/// φ/E; Landau & Lifshitz, Mechanics §20, Eq. 20.4 in 3D form). Evaluated with r² = b² + y².
/// Not defined for a hard core (throws InvalidArgument).
DeflectionResult small_angle_deflection(const Potential& p, double E, double b, const ScatteringOptions& opt = {});

}  // namespace ktc
