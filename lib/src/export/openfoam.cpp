// OpenFOAM's `transport` sub-dictionaries (thermophysicalProperties): polynomial and
// logPolynomial (8 coefficients each, lowest power first) and sutherland (As, Ts).
#include "export_detail.hpp"

#include <sstream>

namespace ktc::detail {
namespace {

/// OpenFOAM's universal gas constant, 1000 N_A k with its own N_A = 6.0221417930e23 and
/// etc/controlDict's k = 1.38065e-23 (1912; 1/(psi T) of a perfectGas shows it), for the molWeight
/// that makes its R = k_B/m.
constexpr double openfoam_RR = 1000 * 6.0221417930e23 * 1.38065e-23;

/// `keyword<8> ( a0 … a7 );` — OpenFOAM reads exactly eight numbers: shorter fits are padded with 0.
std::string coefficient_line(const std::string& keyword, std::vector<double> a) {
  a.resize(8, 0.0);
  std::string line = "    " + keyword + "<8> (";
  for (double x : a) line += " " + format_value(x);
  return line + " );\n";
}

/// The thermo a user pairs the dictionary with: the gas constant OpenFOAM's κ and ρ depend on.
std::string specie_hint(const TransportData& d) {
  std::ostringstream s;
  s << "// OpenFOAM's R = RR/molWeight (RR = " << format_value(openfoam_RR) << " J/(kmol K)) is k_B/m with molWeight "
    << format_value(openfoam_RR * d.mass / d.boltzmann) << "; a monatomic gas has Cp = " << format_value((d.dim / 2.0 + 1) * d.boltzmann / d.mass)
    << (d.si ? " J/(kg K)" : " (reduced: k_B/m = 1)") << "\n";
  return s.str();
}

/// `keyword` is the coefficients' name before "<8>": muCoeffs (polynomial) or muLogCoeffs (logPolynomial).
Export polynomial_export(const std::string& format, FitForm form, const std::string& keyword, const TransportData& d,
                         const ExportOptions& o) {
  const int n = o.coefficients ? o.coefficients : 8;
  std::vector<FitReport> fits{
      fit_or_refuse(format, "mu", form, d, values(d, &SonineOrderResult::eta), n, o.rel_tol),
      fit_or_refuse(format, "kappa", form, d, values(d, &SonineOrderResult::kappa), n, o.rel_tol)};
  std::string text = provenance(format, d, o, fits, "//") + specie_hint(d);
  text += "transport\n{\n";
  text += coefficient_line("mu" + keyword, fits[0].fit.coefficients);
  text += coefficient_line("kappa" + keyword, fits[1].fit.coefficients);
  text += "}\n";
  return {format, {{"", text}}, fits};
}

}  // namespace

Export write_openfoam_polynomial(const TransportData& d, const ExportOptions& o) {
  return polynomial_export("openfoam-polynomial", FitForm::power_series, "Coeffs", d, o);
}

Export write_openfoam_log_polynomial(const TransportData& d, const ExportOptions& o) {
  return polynomial_export("openfoam-logpolynomial", FitForm::log_power_series, "LogCoeffs", d, o);
}

/// μ by Sutherland's law; OpenFOAM computes κ from it, κ = μ Cv (1.32 + 1.77 R/Cv), which for a
/// monatomic gas (Cv = (D/2) k/m) is κ = μ (k/m)(1.32 D/2 + 1.77): the same law with A scaled,
/// whose error against ktc's κ is reported and held to the tolerance like μ's.
Export write_openfoam_sutherland(const TransportData& d, const ExportOptions& o) {
  const std::string format = "openfoam-sutherland";
  FitReport mu;
  try {
    mu = fit_or_refuse(format, "mu", FitForm::sutherland, d, values(d, &SonineOrderResult::eta), 2, o.rel_tol, "",
                       "openfoam-polynomial");
  } catch (const DegenerateFit&) {  // the least-squares line gives A <= 0: no Sutherland law fits
    throw FitRefused(format, "mu", "the range", "has no Sutherland law with A > 0 that fits it (eta rises too fast for "
                     "sqrt(T)/(1 + Ts/T): narrow the range or use openfoam-polynomial); nothing is written");
  }
  const double eucken = d.boltzmann / d.mass * (1.32 * d.dim / 2.0 + 1.77);
  const std::vector<double> kappa_coefficients{mu.fit.coefficients[0] * eucken, mu.fit.coefficients[1]};
  FitReport kappa{"kappa", measure_fit(FitForm::sutherland, kappa_coefficients, d.temperatures(), values(d, &SonineOrderResult::kappa)),
                  "kappa is OpenFOAM's mu Cv (1.32 + 1.77 R/Cv) with the monatomic Cv = " + format_value(d.dim / 2.0) + " k_B/m"};
  if (!(kappa.fit.max_rel_error <= o.rel_tol))
    throw FitRefused(
        format, "kappa", format_value(kappa.fit.max_rel_error) + " at T = " + format_value(kappa.fit.T_at_max_error),
        "is the largest relative error of OpenFOAM's Eucken kappa from the Sutherland mu, above the tolerance " +
            format_value(o.rel_tol) +
            " (sutherland cannot carry ktc's kappa closer; use openfoam-polynomial); nothing is written");
  kappa.fit.points = mu.fit.points;
  if (mu.fit.coefficients[1] < 0)
    mu.note = "Ts < 0: OpenFOAM's mu has a pole at T = -Ts = " + format_value(-mu.fit.coefficients[1]) + " K; do not use it below the range";
  std::vector<FitReport> fits{mu, kappa};
  std::string text = provenance(format, d, o, fits, "//") + specie_hint(d);
  text += "transport\n{\n    As " + format_value(mu.fit.coefficients[0]) + ";\n    Ts " + format_value(mu.fit.coefficients[1]) + ";\n}\n";
  return {format, {{"", text}}, fits};
}

}  // namespace ktc::detail
