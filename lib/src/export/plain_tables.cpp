// Plain tables, as CSV (a '#' header with the units, then one header line and rows) or JSON
// ({"meta": …, "units": …, "columns": […], "rows": [[…], …]}): the reduced collision integrals
// Ω*(l,s)(T) with A*, B*, C*, and the transport cross sections Q^(l)(E), l = 1, 2, 3. Tables carry
// ktc's values with their errors; there is no fit.
#include "export_detail.hpp"

#include <ktc/core/json.hpp>

#include <sstream>

namespace ktc::detail {
namespace {

struct PlainTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<std::string, std::string>> units;  ///< column → unit
  std::string definition;                                  ///< what the columns mean, one line
};

std::string csv(const std::string& format, const TransportData& d, const ExportOptions& o, const PlainTable& t) {
  std::ostringstream s;
  s << provenance(format, d, o, {}, "#") << "# " << t.definition << "\n# units:";
  for (const auto& [column, unit] : t.units) s << " " << column << " [" << unit << "]";
  s << "\n";
  for (std::size_t j = 0; j < t.columns.size(); ++j) s << (j ? "," : "") << t.columns[j];
  s << "\n";
  for (const auto& row : t.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) s << (j ? "," : "") << format_value(row[j]);
    s << "\n";
  }
  return s.str();
}

std::string json(const std::string& format, const TransportData& d, const ExportOptions& o, const PlainTable& t) {
  std::ostringstream s;
  s << "{\"meta\": {\"format\": " << json_string(format) << ", \"generator\": \"ktc\", \"potential\": " << json_string(d.potential)
    << ", \"dim\": " << d.dim << ", \"units\": " << json_string(d.si ? "SI" : "reduced") << ", \"mass\": " << format_value(d.mass)
    << ", \"k_B\": " << format_value(d.boltzmann) << ", \"sigma\": " << format_value(d.sigma) << ", \"definition\": " << json_string(t.definition)
    << ", \"command\": " << json_string(o.command) << "},\n \"units\": {";
  for (std::size_t j = 0; j < t.units.size(); ++j) s << (j ? ", " : "") << json_string(t.units[j].first) << ": " << json_string(t.units[j].second);
  s << "},\n \"columns\": [";
  for (std::size_t j = 0; j < t.columns.size(); ++j) s << (j ? ", " : "") << json_string(t.columns[j]);
  s << "],\n \"rows\": [";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    s << (i ? ",\n  [" : "\n  [");
    for (std::size_t j = 0; j < t.rows[i].size(); ++j) s << (j ? ", " : "") << format_value(t.rows[i][j]);
    s << "]";
  }
  s << "]}\n";
  return s.str();
}

PlainTable collision_table(const TransportData& d) {
  PlainTable t;
  t.columns = {"T", "omega11_star", "omega12_star", "omega13_star", "omega22_star", "A_star", "B_star", "C_star",
               "omega11_error", "omega22_error"};
  t.definition = "Omega*(l,s) = Omega(l,s)/Omega_HS(l,s), hard " + std::string(d.dim == 3 ? "spheres" : "disks") +
                 " of the reference diameter sigma = " + format_value(d.sigma) +
                 "; A* = Omega*(2,2)/Omega*(1,1), B* = (5 Omega*(1,2) - 4 Omega*(1,3))/Omega*(1,1), C* = Omega*(1,2)/Omega*(1,1)";
  const std::string omega_unit = !d.si ? "reduced" : d.dim == 3 ? "m^3/s" : "m^2/s";
  t.units = {{"T", temperature_unit(d)}, {"omega*", "1"}, {"omega_error", omega_unit}};
  for (const auto& r : d.collision) {
    const OmegaRatios q = omega_ratios(d, r);
    t.rows.push_back({r.T, omega_star(d, r, 1, 1), omega_star(d, r, 1, 2), omega_star(d, r, 1, 3), omega_star(d, r, 2, 2),
                      q.A, q.B, q.C, r.omega_error(1, 1), r.omega_error(2, 2)});
  }
  return t;
}

PlainTable cross_section_table(const TransportData& d) {
  PlainTable t;
  t.columns = {"E", "Q1", "Q1_error", "Q2", "Q2_error", "Q3", "Q3_error", "Q1_star", "Q2_star"};
  t.definition = "Q^(l)(E) = integral of (1 - cos^l chi(E, b)) d sigma(b), E the centre-of-mass energy; Q*(l) = Q(l)/Q_HS(l), hard " +
                 std::string(d.dim == 3 ? "spheres" : "disks") + " of the reference diameter sigma = " + format_value(d.sigma);
  const std::string q_unit = !d.si ? "reduced" : d.dim == 3 ? "m^2" : "m";
  t.units = {{"E", d.si ? "J" : "reduced"}, {"Q", q_unit}, {"Q*", "1"}};
  for (const auto& r : d.cross_sections)
    t.rows.push_back({r.energy, r.Q[1], r.error[1], r.Q[2], r.error[2], r.Q[3], r.error[3],
                      r.Q[1] / hard_sphere_cross_section(d.dim, 1, d.sigma), r.Q[2] / hard_sphere_cross_section(d.dim, 2, d.sigma)});
  return t;
}

}  // namespace

Export write_collision_table(const TransportData& d, const ExportOptions& o) {
  return {"collision-table", {{"", csv("collision-table", d, o, collision_table(d))}}, {}};
}
Export write_collision_json(const TransportData& d, const ExportOptions& o) {
  return {"collision-json", {{"", json("collision-json", d, o, collision_table(d))}}, {}};
}
Export write_cross_section_table(const TransportData& d, const ExportOptions& o) {
  return {"cross-section-table", {{"", csv("cross-section-table", d, o, cross_section_table(d))}}, {}};
}
Export write_cross_section_json(const TransportData& d, const ExportOptions& o) {
  return {"cross-section-json", {{"", json("cross-section-json", d, o, cross_section_table(d))}}, {}};
}

}  // namespace ktc::detail
