#pragma once
/// \file viscosity_fit.hpp
/// The two-term interpolation of the dilute-gas viscosity between its cold (hard-disk, T^{1/2}) and
/// hot (weak-scattering, T^{5/2}) limits, Hoover & Hess (1996) Eq. for η_LUCY and Fig. 3:
///
///     η_fit(T) = a (mkT)^{1/2}/h + c (mkT)^{1/2} (kT h²)²/h,   paper: a = 0.24, c = 0.94,
///
/// and a least-squares refit of (a, c) to computed η(T) in log η (Gauss–Newton, Eigen), and the two
/// limits of the first Chapman–Enskog viscosity:
///   - cold: a finite-range potential scatters like hard disks/spheres of diameter R = range as
///     T → 0, so η/(mkT)^{1/2} → 1/(2√π R) (2D) or 5/(16√π R²) (3D);
///   - hot: with the small-angle deflection χ ≈ χ₁(b)/E, sin²χ ≈ χ₁²/E², and
///     η/(m^{1/2}(kT)^{5/2}) → 2/(√π S) in 2D with S = ∫χ₁² db over the line, and
///     (5/4)√π / S in 3D with S = 2π∫χ₁² b db.
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>

#include <vector>

namespace ktc {

/// Hoover & Hess's coefficients of the interpolation formula (Lucy's potential, 2D).
inline constexpr double paper_fit_a = 0.24, paper_fit_c = 0.94;

/// The paper's interpolation formula with coefficients (a, c); k = 1, range h, mass m.
double eta_interpolation(double T, double h = 1.0, double a = paper_fit_a, double c = paper_fit_c, double m = 1.0);

/// The refit of (a, c) to points (T_i, η_i), minimising Σ [ln η_i − ln η_fit(T_i)]².
struct ViscosityRefitResult {
  double a = 0, c = 0;
  double rms_log_residual = 0;   ///< √(mean squared residual in ln η)
  double max_rel_residual = 0;   ///< max |η_i/η_fit(T_i) − 1|
  double T_min = 0, T_max = 0;
  int points = 0, iterations = 0;
  Status status = Status::ok;
};
/// Throws InvalidArgument for fewer than 2 points, sizes that differ, or non-positive values.
ViscosityRefitResult refit_eta_interpolation(const std::vector<double>& T, const std::vector<double>& eta,
                                             double h = 1.0);

/// Limit coefficients of the first-approximation viscosity (m = k = 1).
struct ViscosityLimits {
  double cold = 0;        ///< lim_{T→0} η/(mkT)^{1/2} (NaN for an infinite range)
  double hot = 0;         ///< lim_{T→∞} η/(m^{1/2}(kT)^{5/2}) (NaN if no small-angle limit)
  double hot_error = 0;   ///< quadrature error estimate of `hot`
  long evaluations = 0;
};
ViscosityLimits viscosity_limits(const Potential& p);

}  // namespace ktc
