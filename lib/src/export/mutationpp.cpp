// Mutation++'s collision database entry (data/transport/collisions.xml): Q̄(l,s) =
// π σ² Ω*(l,s) in Å² as `type="table"` rows, which Mutation++ interpolates linearly in T. A table
// carries values only at its points, so its error is that of the interpolation: the table is
// written at the temperatures given and checked at the geometric midpoints between them.
#include "export_detail.hpp"

#include <ktc/core/si_units.hpp>

#include <algorithm>
#include <sstream>

namespace ktc::detail {
namespace {

/// The quantities of Mutation++'s pair entry at one temperature: Q11, Q12, Q13, Q22 (Å²), B*, C*.
std::vector<double> mutation_row(const TransportData& d, const CollisionIntegralResult& r) {
  const double area = pi * d.sigma * d.sigma / (angstrom_si * angstrom_si);
  const OmegaRatios q = omega_ratios(d, r);
  return {area * omega_star(d, r, 1, 1), area * omega_star(d, r, 1, 2), area * omega_star(d, r, 1, 3),
          area * omega_star(d, r, 2, 2), q.B, q.C};
}

const std::vector<std::string> mutation_tags{"Q11", "Q12", "Q13", "Q22", "Bst", "Cst"};

/// The table of the caller's temperatures, measured at every point (the midpoints between them too).
FitReport interpolation_error(const std::string& tag, const TransportData& d, const std::vector<double>& y) {
  const std::vector<double> T = d.temperatures();
  std::vector<double> table;
  for (std::size_t i = 0; i < T.size(); ++i)
    if (d.fitted[i]) table.push_back(T[i]), table.push_back(y[i]);
  FitReport f{tag, measure_fit(FitForm::table, table, T, y),
              "Mutation++ interpolates the table linearly in T; the error is measured at the geometric midpoints"};
  f.fit.points = static_cast<int>(table.size() / 2);
  return f;
}

}  // namespace

Export write_mutationpp(const TransportData& d, const ExportOptions& o) {
  const std::string format = "mutationpp";
  const auto T = d.temperatures();
  if (!std::is_sorted(T.begin(), T.end()) || d.fitted.size() != T.size())
    throw InvalidArgument(format, "T", "the temperatures", "must be ascending with their midpoints (compute_transport_data does it)");
  std::vector<std::vector<double>> columns(mutation_tags.size());
  for (const auto& r : d.collision) {
    const auto row = mutation_row(d, r);
    for (std::size_t j = 0; j < row.size(); ++j) columns[j].push_back(row[j]);
  }
  std::vector<FitReport> fits;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    fits.push_back(interpolation_error(mutation_tags[j], d, columns[j]));
    if (!(fits.back().fit.max_rel_error <= o.rel_tol))
      throw FitRefused(
          format, mutation_tags[j],
          format_value(fits.back().fit.max_rel_error) + " at T = " + format_value(fits.back().fit.T_at_max_error),
          "is the table's linear-interpolation error, above the tolerance " + format_value(o.rel_tol) +
              " (give more temperatures); nothing is written");
  }
  std::ostringstream s;
  std::string head = provenance(format, d, o, fits, "  ");
  for (std::size_t at = head.find("--"); at != std::string::npos; at = head.find("--", at)) head.replace(at, 2, "- -");  // "--" ends an XML comment
  s << "<!--\n" << head << "-->\n<pair s1=\"" << o.name << "\" s2=\"" << o.name << "\">\n";
  for (std::size_t j = 0; j < columns.size(); ++j) {
    s << "    <" << mutation_tags[j] << " type=\"table\"" << (j < 4 ? " units=\"K,Å-Å\"" : "") << " ref=\"ktc\">\n       ";
    for (std::size_t i = 0; i < T.size(); ++i)
      if (d.fitted[i]) s << " " << format_value(T[i]);
    s << ",\n       ";
    for (std::size_t i = 0; i < T.size(); ++i)
      if (d.fitted[i]) s << " " << format_value(columns[j][i]);
    s << "\n    </" << mutation_tags[j] << ">\n";
  }
  s << "</pair>\n";
  return {format, {{"", s.str()}}, fits};
}

}  // namespace ktc::detail
