#pragma once
/// \file virial.hpp
/// Second and third virial coefficients in D = 2 and 3, and the virial equation of state
/// PV/NkT = 1 + B2 ρ + B3 ρ² (per-particle convention), deterministic, with error estimates.
///
///     B2 = −(1/2) ∫ f(r) d^D r,                       f = e^{−φ/kT} − 1 (formed with expm1),
///     B3 = −(1/3) ∫∫ f(r12) f(r13) f(r23) d^D r2 d^D r3
///        = −(1/3) S_D ∫ r^{D−1} f(r) o(r) dr,  o(r) = C_D ∫ s^{D−1} f(s) ∫₀^π f(t) sin^{D−2}θ dθ ds,
///
/// t² = r² + s² − 2rs cos θ, S_2 = 2π, S_3 = 4π, C_2 = 2, C_3 = 2π (o is the overlap ∫f(x)f(x − r)dx).
/// Method: nested adaptive Gauss–Kronrod (ktc/core/quadrature.hpp) with break points wherever an
/// integrand is only piecewise smooth: at the core, the range and the knots ρ_k of the potential
/// (in r and s), at s = |r ± ρ_k| (where the θ-integral changes shape) and at θ where t = ρ_k; an
/// infinite range is mapped by r = r_s/u. Inner integrals get absolute targets a hundredth of the
/// outer one's. The temperature derivatives (for the potential energy) come from the same nodes:
/// ∂f/∂T = (φ/kT²) e^{−φ/kT}, and ∂B3/∂T = −S_D ∫ r^{D−1} ∂f/∂T(r) o(r) dr by symmetry.
///
/// The equation of state from the series: the potential parts
///     PV_pot/N = kT (B2 ρ + B3 ρ²),   E_pot/N = −kT² (B2' ρ + B3' ρ²/2)   (' = d/dT),
/// to two terms (B2 only) and three (B2 and B3).
#include <ktc/core/budget.hpp>
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>

namespace ktc {

struct VirialOptions {
  double rel_tol = 1e-10;   ///< relative target (B3: relative to max(|B3|, 1e-3 B2²))
  int max_intervals = 400;  ///< per quadrature level
  double boltzmann = 1;
  /// Work budget of one B2 or B3 call in Mayer-function evaluations (ktc/core/budget.hpp; ≤ 0:
  /// unlimited). When spent, the quadratures stop with status budget_exhausted.
  long max_evaluations = default_max_evaluations;
  /// A budget shared with other calls (as CollisionOptions::budget); when set it is used instead
  /// of max_evaluations, so that one budget bounds a whole run of many temperatures.
  WorkBudget* budget = nullptr;
};

/// A virial coefficient and its temperature derivative, with error estimates.
struct VirialCoefficient {
  double T = 0;
  double value = 0, error = 0;
  double dT = 0, dT_error = 0;  ///< dB/dT
  long evaluations = 0;         ///< potential evaluations
  Status status = Status::ok;
};

/// B2(T). Throws InvalidArgument for T ≤ 0, NaN or bad options.
VirialCoefficient second_virial(const Potential& p, double T, const VirialOptions& opt = {});

/// B3(T). Throws InvalidArgument for T ≤ 0, NaN or bad options.
VirialCoefficient third_virial(const Potential& p, double T, const VirialOptions& opt = {});

/// B2 and B3 at one temperature (ktc.virial's element; ktc::virial_method() describes it).
struct VirialResult {
  double T = 0;
  VirialCoefficient B2, B3;
  Status status = Status::ok;  ///< the worse of B2's and B3's
};

/// B2(T) and B3(T) with the same options (second_virial, third_virial). Throws as they do.
inline VirialResult virial_coefficients(const Potential& p, double T, const VirialOptions& opt = {}) {
  VirialResult r{T, second_virial(p, T, opt), third_virial(p, T, opt)};
  r.status = worst(r.B2.status, r.B3.status);
  return r;
}

/// Potential parts of the virial equation of state at number density ρ.
struct VirialState {
  double rho = 0, T = 0;
  double PV_pot_2 = 0, PV_pot_3 = 0;  ///< per particle: kT B2 ρ, and + kT B3 ρ²
  double E_pot_2 = 0, E_pot_3 = 0;    ///< per particle: −kT² B2' ρ, and − kT² B3' ρ²/2
  double PV_pot_3_error = 0, E_pot_3_error = 0;
  /// The worse of B2's and B3's, made inaccurate by check_error when a series value or its error
  /// is not finite (ρ = 1e300 overflowed PV to inf with status ok).
  Status status = Status::ok;
};
VirialState virial_state(const VirialCoefficient& B2, const VirialCoefficient& B3, double rho, double boltzmann = 1);

/// The relative target of B2, B3 when they only enter the virial series set beside a simulated
/// equation of state (ktc-eos --virial, the paper's Fig. 1), whose standard errors are far larger;
/// VirialOptions::rel_tol is the target of the coefficients themselves.
inline constexpr double virial_series_rel_tol = 1e-8;

}  // namespace ktc
