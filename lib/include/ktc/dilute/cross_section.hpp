#pragma once
/// \file cross_section.hpp
/// Transport cross sections
///
///     Q^(l)(E) = ∫ (1 − cos^l χ(E, b)) dσ(b),   dσ = db over the whole line (D = 2: 2∫₀^∞ db),
///                                                dσ = 2π b db (D = 3),
///
/// (Hirschfelder, Curtiss & Bird 1954, Eq. 8.2-3 in 3D; in 2D Q is a length). Q^(l) for l = 1 … lmax
/// share one b-quadrature: one χ per node serves every l. 1 − cos^l χ is formed as
/// 2 sin²(χ/2)(1 + c + … + c^{l−1}), free of cancellation at small χ.
///
/// Method. Adaptive Gauss–Kronrod in b (ktc/core/quadrature.hpp), split where the integrand turns fast:
///   - at b where the turning point crosses a knot of the potential;
///   - for a soft core (finite φ(0)) near E = φ(0), at multiples of the width
///     s = (2|E − φ(0)|/k)^{1/2}, k = −φ''(0), over which χ(b) changes from its head-on value;
///   - for attractive potentials, at each orbiting impact parameter b_c(E) (the barrier tops of
///     φ + E b²/r², i.e. descending roots of F(r) = φ(r) + rφ'(r)/2 = E). χ diverges
///     logarithmically there, so next to b_c the map b = b_c ∓ Δe^{−u} makes the oscillation
///     uniform; the bounded integrand (0 ≤ 1 − cos^l χ ≤ 2) makes the truncated remainder a strict
///     bound, added to the error. Above the orbiting energy a break sits at the glory ridge.
///   - an infinite range is mapped by b = b_s/u beyond b_s.
/// The χ tolerance is set relative to the typical deflection at this E, so Q keeps its relative
/// accuracy at high energy where χ ∝ 1/E; χ's own error is propagated into the error of Q.
#include <ktc/core/budget.hpp>
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/dilute/scattering.hpp>

#include <array>
#include <vector>

namespace ktc {

/// The largest l for which Q^(l) is available.
inline constexpr int max_cross_section_order = 12;

/// Tolerances and budget of the b-quadrature.
struct CrossSectionOptions {
  double rel_tol = 1e-12;   ///< relative error target on each Q^(l)
  int max_intervals = 600;  ///< b-quadrature subinterval budget
  int max_chi_intervals = 200;  ///< per-χ quadrature budget (see ScatteringOptions)
  WorkBudget* budget = nullptr;  ///< shared work budget (ktc/core/budget.hpp), charged by every χ; may be null
};

/// Q^(l)(E) for l = 1 … lmax (index l; index 0 unused) with error estimates.
struct CrossSectionResult {
  int lmax = 0;
  double energy = 0;
  std::array<double, max_cross_section_order + 1> Q{};
  std::array<double, max_cross_section_order + 1> error{};
  long chi_evaluations = 0;  ///< deflection angles computed
  long evaluations = 0;      ///< potential evaluations (all χ, the orbit search)
  Status status = Status::ok;
};

/// One Q^(l)(E) with its error (ktc.cross_section's element; ktc::cross_section_method() describes it).
struct CrossSectionValueResult {
  int l = 0;
  double energy = 0;
  double Q = 0, error = 0;
  long chi_evaluations = 0, evaluations = 0;  ///< as CrossSectionResult's (the work of Q^(1) … Q^(l))
  Status status = Status::ok;
};

/// The orbiting geometry of an attractive potential at energy E.
struct Orbits {
  std::vector<double> b_orbit;  ///< impact parameters of exact orbiting (χ → −∞), ascending
  std::vector<double> b_ridge;  ///< near-orbiting ridges (barrier maxima of F just below E)
  long evaluations = 0;
};

/// Orbiting impact parameters at E (empty for monotone potentials).
Orbits orbits(const Potential& p, double E);

/// Q^(l)(E), l = 1 … lmax. Throws InvalidArgument for E ≤ 0 or NaN, lmax outside
/// [1, max_cross_section_order], or bad options.
CrossSectionResult cross_sections(const Potential& p, double E, int lmax = 2, const CrossSectionOptions& opt = {});

/// Q^(l)(E) alone: the element l of cross_sections(p, E, l, opt). Throws as it does.
CrossSectionValueResult cross_section(const Potential& p, double E, int l, const CrossSectionOptions& opt = {});

/// Energies where Q^(l)(E) is not smooth: φ(0) of a soft core, and the orbiting onsets (the
/// values F_max > 0 of the potential's `orbit_maxima`). Ascending.
std::vector<double> cross_section_breaks(const Potential& p);

/// Closed form for hard disks (D = 2, a length) or hard spheres (D = 3, an area) of diameter σ:
/// with cos χ = 2b²/σ² − 1, Q^(l) = σ ∫_{−1}^{1} (1 − (2x² − 1)^l) dx in 2D and
/// πσ² [1 − (1 + (−1)^l)/(2(l + 1))] in 3D.
double hard_sphere_cross_section(int dim, int l, double sigma);

}  // namespace ktc
