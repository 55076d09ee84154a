#include "export_detail.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace ktc::detail {

std::vector<double> values(const TransportData& d, SonineValue SonineOrderResult::*coefficient) {
  std::vector<double> y;
  for (const auto& r : d.transport) y.push_back((r.*coefficient).value);
  return y;
}

double omega_star(const TransportData& d, const CollisionIntegralResult& r, int l, int s) {
  return r.omega(l, s) / hard_sphere_omega(d.dim, l, s, r.T, d.sigma, d.mass, d.boltzmann);
}

OmegaRatios omega_ratios(const TransportData& d, const CollisionIntegralResult& r) {
  const double q11 = omega_star(d, r, 1, 1), q12 = omega_star(d, r, 1, 2), q13 = omega_star(d, r, 1, 3);
  return {omega_star(d, r, 2, 2) / q11, (5 * q12 - 4 * q13) / q11, q12 / q11};
}

namespace {
/// A number for people (a comment): `digits` significant digits, no padding.
std::string readable(double x, int digits = 6) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}
}  // namespace

std::string fit_advice(FitForm form, const std::string& instead, int used, int most) {
  const int fixed = fixed_coefficient_count(form);
  if (fixed == 0 && used < most)
    return "narrow the range of T, give more coefficients (now " + std::to_string(used) + ", its consumer reads up to " +
           std::to_string(most) + "), more temperatures or a larger tolerance";
  if (fixed == 0)  // already the most its consumer reads: more coefficients is no advice
    return "narrow the range of T, give more temperatures (the fit is made at them and checked between them; " +
           std::to_string(used) + " coefficients are the most its consumer reads) or a larger tolerance";
  return std::string(to_string(form)) + " is a " + std::to_string(fixed) +
         "-parameter law, so more coefficients cannot help: narrow the range of T" + (instead.empty() ? "" : ", use " + instead) +
         " or give a larger tolerance";
}

FitReport fit_or_refuse(const std::string& format, const std::string& quantity, FitForm form, const TransportData& d,
                        const std::vector<double>& y, int coefficients, double tolerance, const std::string& note,
                        const std::string& instead) {
  const std::vector<double> T = d.temperatures();
  std::vector<double> T_fit, y_fit;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (d.is_fitted(i)) T_fit.push_back(T[i]), y_fit.push_back(y[i]);
  FitReport r{quantity, measure_fit(form, fit_transport(form, T_fit, y_fit, coefficients).coefficients, T, y), note};
  r.fit.points = static_cast<int>(T_fit.size());
  if (!(r.fit.max_rel_error <= tolerance))
    throw FitRefused(format, quantity, "relative error " + readable(r.fit.max_rel_error, 2) + " at T = " + readable(r.fit.T_at_max_error),
                     "the largest of the " + std::string(to_string(form)) + " fit against ktc's values at the temperatures and their midpoints over " +
                         readable(r.fit.T_min) + " … " + readable(r.fit.T_max) + ", above the tolerance " + readable(tolerance) + "; " +
                         fit_advice(form, instead, coefficients, find_export_format(format).max_coefficients) +
                         "; nothing is written");
  return r;
}

std::string temperature_unit(const TransportData& d) { return d.si ? "K" : "reduced (k_B = 1)"; }
std::string eta_unit(const TransportData& d) { return d.si ? (d.dim == 3 ? "Pa s" : "kg/s (2-D)") : "reduced"; }
std::string kappa_unit(const TransportData& d) { return d.si ? (d.dim == 3 ? "W/(m K)" : "W/K (2-D)") : "reduced"; }

std::string provenance(const std::string& format, const TransportData& d, const ExportOptions& o,
                       const std::vector<FitReport>& fits, const std::string& comment, const std::string& masses) {
  std::ostringstream s;
  std::vector<double> T = d.temperatures();
  for (const auto& r : d.cross_sections) T.push_back(r.energy);
  const auto [lo, hi] = std::minmax_element(T.begin(), T.end());
  const std::string points = d.cross_sections.empty() ? " temperatures " : " energies ";
  const std::string unit = d.cross_sections.empty() ? temperature_unit(d) : d.si ? "J" : "(reduced)";
  s << comment << " " << format << ", written by ktc from " << d.potential << " (" << d.dim << "-D)\n";
  s << comment << " units: " << (d.si ? "SI" : "reduced: m = k_B = 1, lengths in the potential's range")
    << "; " << (masses.empty() ? "mass " + format_value(d.mass) : masses) << ", k_B " << format_value(d.boltzmann) << "\n";
  s << comment;
  if (!d.transport.empty()) s << " Sonine order " << (d.order == 0 ? std::string("converged") : std::to_string(d.order)) << ";";
  const std::size_t given = d.cross_sections.empty() ? d.fitted_temperatures().size() : T.size();
  s << " values at " << given << points << readable(*lo) << " … " << readable(*hi) << " " << unit;
  if (given < T.size()) s << ", checked there and at the " << T.size() - given << " geometric midpoints";
  s << "\n";
  for (const FitReport& f : fits) {
    s << comment << " " << f.quantity << ": " << fit_rule(f.fit.form) << "; largest relative error against ktc "
      << readable(f.fit.max_rel_error, 2) << " (at T = " << readable(f.fit.T_at_max_error) << ", tolerance "
      << readable(o.rel_tol) << ")\n";
    if (!f.note.empty()) s << comment << "   " << f.note << "\n";
  }
  if (!o.command.empty()) s << comment << " command: " << o.command << "\n";
  return s.str();
}

}  // namespace ktc::detail
