#pragma once
/// \file sph/equation_of_state.hpp
/// The equations of state of weakly compressible SPH, P(ρ), and the specific internal energy u(ρ)
/// they imply (P = ρ² du/dρ), which makes the particle system conservative: E = Σ ½mv² + Σ_a m u(ρ_a)
/// with the summation density ρ_a = Σ_b m W(r_ab) (self included) has the symmetric SPH momentum
/// equation as its forces (docs/sph.md, issue 33). P = Kρ² is the paper's: u = Kρ, the energy a sum
/// over pairs. Every other form is many-body.
#include <string>

namespace ktc {

enum class EosForm {
  quadratic,   ///< P = K ρ² (Hoover & Hess 1996: the exact pair fluid)
  tait,        ///< Tait/Cole: P = B[(ρ/ρ₀)^γ − 1] + p_b, B = ρ₀c₀²/γ
  isothermal,  ///< P = c₀² ρ
};
const char* to_string(EosForm f) noexcept;
EosForm eos_form_from_string(const std::string& name);

/// An equation of state: its form and the parameters that form reads (the others are ignored).
struct EquationOfState {
  EosForm form = EosForm::quadratic;
  double K = 1;             ///< quadratic: P = Kρ²
  double rho0 = 1;          ///< tait: the reference density ρ₀
  double c0 = 1;            ///< tait: the reference sound speed c₀ (B = ρ₀c₀²/γ); isothermal: c₀
  double gamma = 7;         ///< tait: the exponent γ ≥ 1
  double background = 0;    ///< tait: the background pressure p_b

  /// P(ρ), ρ > 0.
  double pressure(double rho) const;
  /// du/dρ = P/ρ².
  double energy_derivative(double rho) const { return pressure(rho) / (rho * rho); }
  /// u(ρ + dρ) − u(ρ) without the cancellation of subtracting two energies (ρ > 0, ρ + dρ > 0).
  double energy_increment(double rho, double drho) const;
  /// The sound speed squared dP/dρ at ρ.
  double sound_speed_squared(double rho) const;
};

/// Throws InvalidArgument unless every parameter is valid (whichever form reads it: each has a
/// valid default): K, ρ₀, c₀ > 0, γ ≥ 1 (below 1 the sound speed falls under compression), p_b finite.
void validate(const char* function, const EquationOfState& eos);

}  // namespace ktc
