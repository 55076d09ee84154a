// SPARTA's species and VSS collision files (DSMC): the variable-soft-sphere parameters d_ref, ω,
// T_ref, α whose first-order Chapman–Enskog viscosity and self-diffusion (Bird 1994, ch. 4)
//   η = 5(α+1)(α+2) (m k T_ref/π)^{1/2} / [4α(5−2ω)(7−2ω) d_ref²] (T/T_ref)^ω,
//   n D = 3(α+1) / [4(5−2ω) d_ref²] (k T/(π m))^{1/2} (T/T_ref)^{ω−1/2},
// i.e. Sc = η/(m n D) = 5(α+2)/[3α(7−2ω)], follow ktc's: ω from the slope of ln η, α from the
// Schmidt number, d_ref from η(T_ref).
#include "export_detail.hpp"

#include <ktc/core/constants.hpp>
#include <ktc/core/si_units.hpp>

#include <cmath>
#include <sstream>

namespace ktc::detail {
namespace {

struct VssParameters {
  double d_ref = 0, omega = 0, T_ref = 0, alpha = 0;
};

double vss_eta(const VssParameters& v, double m, double k, double T) {
  const double w = v.omega, a = v.alpha;
  return 5 * (a + 1) * (a + 2) * std::sqrt(m * k * v.T_ref / pi) / (4 * a * (5 - 2 * w) * (7 - 2 * w) * v.d_ref * v.d_ref) *
         std::pow(T / v.T_ref, w);
}

double vss_nD(const VssParameters& v, double m, double k, double T) {
  const double w = v.omega;
  return 3 * (v.alpha + 1) / (4 * (5 - 2 * w) * v.d_ref * v.d_ref) * std::sqrt(k * T / (pi * m)) * std::pow(T / v.T_ref, w - 0.5);
}

/// The Schmidt number η/(m n D) that best carries ktc's n D with the fitted η (least squares in ln).
double schmidt_number(const TransportData& d, const TransportFitResult& eta) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < d.transport.size(); ++i)
    if (d.is_fitted(i))
      sum += std::log(evaluate_fit(eta, d.transport[i].T) / (d.mass * d.transport[i].nD.value)), ++n;
  return std::exp(sum / n);
}

VssParameters vss_parameters(const std::string& format, const TransportData& d, const TransportFitResult& eta,
                             double T_ref) {
  VssParameters v;
  v.omega = eta.coefficients[1], v.T_ref = T_ref;
  if (!(v.omega < 2.5))
    throw FitRefused(format, "omega", format_value(v.omega), "must be below 5/2 (the VSS cross-section's Gamma(5/2 - omega) has its pole there)");
  const double Sc = schmidt_number(d, eta), denominator = (21 - 6 * v.omega) * Sc - 5;
  if (!(denominator > 0))
    throw FitRefused(format, "Sc", format_value(Sc), "has no VSS alpha > 0 for omega = " + format_value(v.omega) + " (Sc must exceed 5/(3(7 - 2 omega)))");
  v.alpha = 10 / denominator;
  const double eta_ref = evaluate_fit(eta, T_ref), w = v.omega, a = v.alpha;
  v.d_ref = std::sqrt(5 * (a + 1) * (a + 2) * std::sqrt(d.mass * d.boltzmann * T_ref / pi) / (4 * a * (5 - 2 * w) * (7 - 2 * w) * eta_ref));
  return v;
}

/// The VSS model's η and n D over the data, from the parameters as written, against ktc's.
std::vector<FitReport> vss_errors(const TransportData& d, const VssParameters& v) {
  const auto T = d.temperatures();
  const double eta_a = vss_eta(v, d.mass, d.boltzmann, 1.0), nD_a = vss_nD(v, d.mass, d.boltzmann, 1.0);
  FitReport eta{"eta", measure_fit(FitForm::power_law, {eta_a, v.omega}, T, values(d, &SonineOrderResult::eta)), "Bird's VSS viscosity from d_ref, omega, T_ref, alpha"};
  FitReport nD{"nD", measure_fit(FitForm::power_law, {nD_a, v.omega}, T, values(d, &SonineOrderResult::nD)), "Bird's VSS self-diffusion n D from the same"};
  return {eta, nD};
}

void require_within(const std::string& format, const FitReport& f, double tolerance) {
  if (!(f.fit.max_rel_error <= tolerance))
    throw FitRefused(format, f.quantity, "relative error " + format_value(f.fit.max_rel_error) + " at T = " + format_value(f.fit.T_at_max_error),
                     "the VSS model's largest over the range, above the tolerance " + format_value(tolerance) + "; " +
                         fit_advice(FitForm::power_law, "", 2, 2) + "; nothing is written");
}

}  // namespace

Export write_sparta(const TransportData& d, const ExportOptions& o) {
  const std::string format = "sparta";
  const TransportFitResult eta =
      fit_or_refuse(format, "eta", FitForm::power_law, d, values(d, &SonineOrderResult::eta), 2, 1.0)
          .fit;  // ω, η_ref: judged below
  const double T_ref = o.T_ref > 0 ? o.T_ref : std::sqrt(eta.T_min * eta.T_max);
  const VssParameters v = vss_parameters(format, d, eta, T_ref);  // written exactly (format_value())
  std::vector<FitReport> fits = vss_errors(d, v);
  for (FitReport& f : fits) f.fit.points = eta.points, require_within(format, f, o.rel_tol);
  if (v.omega > 1)
    fits[0].note += "; WARNING: omega > 1 makes the VSS collision rate singular at c_r = 0 (SPARTA issue #604; "
                    "SPARTA before commit c4468f63, 2026-03, can fail)";
  const std::string head = provenance(format, d, o, fits, "#");
  std::ostringstream species, vss;
  species << head << "# ID molwt(amu) mass(kg) rotdof rotrel vibdof vibrel vibtemp specwt charge\n"
          << o.name << " " << format_value(d.mass / atomic_mass_unit_si) << " " << format_value(d.mass) << " 0 0 0 0 0 1 0\n";
  vss << head << "# ID diam(m) omega tref(K) alpha   (Sc = " << format_value(5 * (v.alpha + 2) / (3 * v.alpha * (7 - 2 * v.omega))) << ")\n"
      << o.name << " " << format_value(v.d_ref) << " " << format_value(v.omega) << " " << format_value(v.T_ref) << " " << format_value(v.alpha) << "\n";
  return {format, {{".species", species.str()}, {".vss", vss.str()}}, fits};
}

}  // namespace ktc::detail
