#pragma once
/// \file transport_fit.hpp
/// Fits of a transport coefficient y(T) — η, κ, a diffusion coefficient — in the forms other
/// programs evaluate (docs/exports.md): OpenFOAM's `polynomial` and `logPolynomial`, Sutherland's
/// law, Cantera's polynomials in ln T, and the power law of the VHS/VSS models (SPARTA).
///
/// Every form is linear in its coefficients after a change of variable z(y, T) (a power of y, ln y
/// or √T/y), so the fit is a weighted linear least-squares problem in the relative error of y,
/// solved by a rank-revealing QR in a scaled variable and converted to the coefficients the
/// consumer reads (lowest power first). The fit's error is then measured the way its consumer
/// computes the value — the written coefficients, its own evaluation rule — against the data.
#include <ktc/core/error.hpp>

#include <string>
#include <vector>

namespace ktc {

enum class FitForm {
  power_series,          ///< y = Σ a_k T^k (OpenFOAM `polynomial`)
  log_power_series,      ///< y = exp(Σ a_k (ln T)^k) (OpenFOAM `logPolynomial`)
  sutherland,            ///< y = A √T / (1 + T_s/T); coefficients {A, T_s} (OpenFOAM `sutherland`)
  cantera_viscosity,     ///< y = √T (Σ a_k (ln T)^k)² (Cantera's viscosity fit)
  cantera_conductivity,  ///< y = √T Σ a_k (ln T)^k (Cantera's conductivity fit)
  cantera_diffusion,     ///< y = T^{3/2} Σ a_k (ln T)^k (Cantera's binary-diffusion fit, at unit pressure)
  power_law,             ///< y = a T^ω; coefficients {a, ω} (the VHS/VSS viscosity law)
  table,                 ///< y linear in T between points, constant beyond; coefficients {T_0, y_0, T_1, y_1, …} (Mutation++ tables)
  last = table,
};

/// The form's name ("power_series", …) and its evaluation rule as a formula in T and a_k.
const char* to_string(FitForm f) noexcept;
/// The form spelled `name` by to_string (any case, where unambiguous); InvalidArgument otherwise.
FitForm fit_form_from_string(const std::string& name);
const char* fit_rule(FitForm f) noexcept;
/// The number of coefficients a form has when it is not free (sutherland, power_law: 2), else 0.
int fixed_coefficient_count(FitForm f) noexcept;

/// A fitted form and how well it carries the data.
struct TransportFitResult {
  FitForm form = FitForm::power_series;
  std::vector<double> coefficients;  ///< the consumer's coefficients (lowest power first)
  double max_rel_error = 0;          ///< max |y_fit/y − 1| over the points, y_fit as the consumer evaluates it
  double T_at_max_error = 0;         ///< where it is reached
  double T_min = 0, T_max = 0;
  int points = 0;          ///< the points fitted
  int checked_points = 0;  ///< the points the error is measured at (the fitted ones and any others)
};

/// A fit the data cannot give: a rank-deficient basis, a Sutherland A ≤ 0.
class DegenerateFit : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

/// The fitted value at T by the consumer's rule (fit_rule): powers by repeated multiplication,
/// lowest coefficient first, in double.
double evaluate_fit(FitForm form, const std::vector<double>& coefficients, double T);
inline double evaluate_fit(const TransportFitResult& f, double T) { return evaluate_fit(f.form, f.coefficients, T); }

/// Fits `form` (not `table`, which is written, not fitted: measure_fit gives its error) with `coefficients` terms (a degree + 1; the fixed count for sutherland and
/// power_law, where 0 means that count) to the points (T_i, y_i), minimising the relative
/// error in y (in ln y for the logarithmic forms). Throws InvalidArgument for sizes that differ,
/// fewer points than coefficients, non-positive or non-finite T or y, repeated temperatures, a
/// count outside 1 … 8 (the fixed count for the fixed forms); DegenerateFit for a rank-deficient
/// basis or a Sutherland A ≤ 0.
TransportFitResult fit_transport(FitForm form, const std::vector<double>& T, const std::vector<double>& y,
                                 int coefficients = 0);

/// The error of given coefficients against the points: max_rel_error and where, the range and
/// the counts (points = checked_points = the points given; sizes must agree, T and y positive).
TransportFitResult measure_fit(FitForm form, std::vector<double> coefficients, const std::vector<double>& T,
                               const std::vector<double>& y);

/// The largest number of coefficients fit_transport takes (OpenFOAM's 8).
inline constexpr int max_fit_coefficients = 8;

}  // namespace ktc
