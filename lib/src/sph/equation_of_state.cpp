// The SPH equations of state and their energies (ktc/sph/equation_of_state.hpp).
#include <ktc/sph/equation_of_state.hpp>

#include <ktc/core/error.hpp>

#include "core/enum_names.hpp"

#include <cmath>

namespace ktc {

const char* to_string(EosForm f) noexcept {
  switch (f) {
    case EosForm::quadratic: return "quadratic";
    case EosForm::tait: return "tait";
    case EosForm::isothermal: return "isothermal";
  }
  return "?";
}

EosForm eos_form_from_string(const std::string& name) {
  return detail::enum_from_string("eos_form_from_string", name, {EosForm::quadratic, EosForm::tait, EosForm::isothermal},
                                  "eos");
}

namespace {

/// Tait's B = ρ₀c₀²/γ.
double tait_b(const EquationOfState& e) { return e.rho0 * e.c0 * e.c0 / e.gamma; }

/// ((1 + x)^a − 1)/a, exact as a → 0 (log1p(x)) and without cancellation for small x.
double power_increment(double x, double a) {
  const double L = std::log1p(x);
  return a == 0 ? L : std::expm1(a * L) / a;
}

}  // namespace

double EquationOfState::pressure(double rho) const {
  switch (form) {
    case EosForm::quadratic: return K * rho * rho;
    case EosForm::tait: return tait_b(*this) * (std::pow(rho / rho0, gamma) - 1) + background;
    case EosForm::isothermal: return c0 * c0 * rho;
  }
  return 0;
}

// u = Kρ (quadratic); B ρ^{γ−1}/((γ−1)ρ₀^γ) + (B − p_b)/ρ (Tait; (B/ρ₀) ln ρ at γ = 1); c₀² ln ρ
// (isothermal): each term's increment written so that a small dρ loses no digits.
double EquationOfState::energy_increment(double rho, double drho) const {
  const double x = drho / rho;
  switch (form) {
    case EosForm::quadratic: return K * drho;
    case EosForm::tait: {
      const double B = tait_b(*this);
      return B / rho0 * std::pow(rho / rho0, gamma - 1) * power_increment(x, gamma - 1) -
             (B - background) * drho / (rho * (rho + drho));
    }
    case EosForm::isothermal: return c0 * c0 * std::log1p(x);
  }
  return 0;
}

double EquationOfState::sound_speed_squared(double rho) const {
  switch (form) {
    case EosForm::quadratic: return 2 * K * rho;
    case EosForm::tait: return c0 * c0 * std::pow(rho / rho0, gamma - 1);
    case EosForm::isothermal: return c0 * c0;
  }
  return 0;
}

// Every parameter, whichever form reads it: a bad value is refused, not ignored because another
// form was chosen (each has a valid default).
void validate(const char* function, const EquationOfState& eos) {
  require_positive(function, "eos.K", eos.K);
  require_positive(function, "eos.rho0", eos.rho0);
  require_positive(function, "eos.c0", eos.c0);
  require_finite(function, "eos.background", eos.background);
  if (!(eos.gamma >= 1) || !std::isfinite(eos.gamma))
    throw InvalidArgument(function, "eos.gamma", format_value(eos.gamma),
                          "must be >= 1 (Tait's exponent: below 1 the sound speed falls as the fluid is compressed)");
}

}  // namespace ktc
