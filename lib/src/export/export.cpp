#include "export_detail.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ktc {

std::vector<double> TransportData::temperatures() const {
  std::vector<double> T;
  for (const auto& r : transport) T.push_back(r.T);
  for (const auto& r : collision) T.push_back(r.T);
  return T;
}

std::vector<double> TransportData::fitted_temperatures() const {
  std::vector<double> all = temperatures(), T;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (is_fitted(i)) T.push_back(all[i]);
  return T;
}

namespace {

using N = ExportNeeds;

/// A registry entry: the writer, what it computes, and what its consumer reads.
/// The transport coefficients a file can carry (ExportFormatInfo::carries).
const CarriedValue eta{"eta", &SonineOrderResult::eta}, kappa{"kappa", &SonineOrderResult::kappa},
    nD{"nD", &SonineOrderResult::nD};

ExportFormatInfo entry(std::string name, std::string description, N needs, decltype(ExportFormatInfo::write) write,
                       std::vector<CarriedValue> carries = {}, int coefficients = 0, bool si_3d = false) {
  ExportFormatInfo f;
  f.name = std::move(name), f.description = std::move(description), f.needs = needs, f.write = std::move(write);
  f.carries = std::move(carries);
  f.default_coefficients = f.max_coefficients = coefficients, f.si_3d_only = si_3d;
  return f;
}

std::vector<ExportFormatInfo> make_formats() {
  std::vector<ExportFormatInfo> f{
      entry("openfoam-polynomial", "OpenFOAM transport polynomial: muCoeffs<8>, kappaCoeffs<8> in T (OpenFOAM 1912 and later)",
            N::transport, detail::write_openfoam_polynomial, {eta, kappa}, 8),
      entry("openfoam-logpolynomial", "OpenFOAM transport logPolynomial: muLogCoeffs<8>, kappaLogCoeffs<8>: ln mu, ln kappa in ln T (newer OpenFOAM)",
            N::transport, detail::write_openfoam_log_polynomial, {eta, kappa}, 8),
      entry("openfoam-sutherland", "OpenFOAM transport sutherland: As, Ts (kappa then by OpenFOAM's modified Eucken rule)",
            N::transport, detail::write_openfoam_sutherland, {eta, kappa}),
      entry("cantera", "Cantera GasTransport polynomials: sqrt(eta) = T^1/4 P(ln T), lambda = sqrt(T) P(ln T), D p = T^3/2 P(ln T), degree 4 (YAML; mixtures too)",
            N::transport, detail::write_cantera, {eta, kappa, nD}, 5),
      entry("sparta", "SPARTA species and VSS files (d_ref, omega, T_ref, alpha) carrying eta(T) and D(T); SI, 3-D",
            N::transport, detail::write_sparta, {eta, nD}, 0, true),
      entry("mutationpp", "Mutation++ collision-database pair: Q11, Q12, Q13, Q22 (A^2) and B*, C* as tables in T; SI, 3-D",
            N::collision_integrals, detail::write_mutationpp, {}, 0, true),
      entry("collision-table", "CSV of Omega*(l,s)(T), A*, B*, C* (reduced by hard spheres/disks of the reference diameter)",
            N::collision_integrals, detail::write_collision_table),
      entry("collision-json", "the same as JSON (meta, units, columns, rows)", N::collision_integrals, detail::write_collision_json),
      entry("cross-section-table", "CSV of the transport cross sections Q(l)(E), l = 1, 2, 3, and Q*(l); the points are energies (--E)",
            N::cross_sections, detail::write_cross_section_table),
      entry("cross-section-json", "the same as JSON (meta, units, columns, rows)", N::cross_sections, detail::write_cross_section_json),
  };
  f[3].write_mixture = detail::write_cantera_mixture;
  f[4].uses_T_ref = true;
  for (auto& e : f) e.checked_between = e.needs != N::cross_sections && e.name.find("collision-") != 0;
  return f;
}

}  // namespace

const std::vector<ExportFormatInfo>& export_formats() {
  static const std::vector<ExportFormatInfo> formats = make_formats();
  return formats;
}

std::vector<double> with_midpoints(const std::vector<double>& T) {
  if (T.size() < 2) throw InvalidArgument("export", "T", std::to_string(T.size()) + " temperatures", "a fit needs at least 2");
  std::vector<double> sorted = T;
  for (double t : sorted) require_positive("export", "T", t);
  std::sort(sorted.begin(), sorted.end());
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
    throw InvalidArgument("export", "T", format_value(*twice), "appears twice");
  std::vector<double> out{sorted[0]};
  for (std::size_t i = 1; i < sorted.size(); ++i) out.push_back(std::sqrt(sorted[i - 1] * sorted[i])), out.push_back(sorted[i]);
  return out;
}

const ExportFormatInfo& find_export_format(const std::string& name) {
  const auto& all = export_formats();
  const auto it = std::find_if(all.begin(), all.end(), [&](const ExportFormatInfo& f) { return f.name == name; });
  if (it != all.end()) return *it;
  std::vector<std::string> names;
  for (const auto& f : all) names.push_back(f.name);
  const std::string hint = did_you_mean(name, names);
  throw InvalidArgument("export", "format", name, "is not a format (" + word_list(names) + ")" + (hint.empty() ? "" : "; " + hint));
}

TransportData compute_transport_data(const Potential& p, const std::vector<double>& given, ExportNeeds needs,
                                     const SonineOrderOptions& order, const CollisionOptions& opt, bool si,
                                     bool midpoints) {
  if (given.size() < 2) throw InvalidArgument("export", "T", std::to_string(given.size()) + " points", "an export needs at least 2");
  const std::vector<double> T = midpoints ? with_midpoints(given) : given;
  require_positive("export", "order_tol", order.order_tol);  // checked whether or not the order uses it
  TransportData d;
  d.potential = p.spec(), d.dim = p.dim(), d.mass = opt.mass, d.boltzmann = opt.boltzmann, d.si = si, d.order = order.order;
  d.sigma = reference_diameter(p);
  for (std::size_t i = 0; i < T.size(); ++i) d.fitted.push_back(!midpoints || i % 2 == 0);
  if (needs == ExportNeeds::transport) {
    d.transport = transport_at_order(p, T, order, opt);
  } else if (needs == ExportNeeds::collision_integrals) {
    d.collision = collision_integrals(p, T, 2, 3, opt, {{1, 1}, {1, 2}, {1, 3}, {2, 2}});
  } else {
    WorkBudget own(opt.max_evaluations);  // the caller's budget, else one of opt's size
    CrossSectionOptions q;
    q.rel_tol = opt.rel_tol, q.budget = opt.budget ? opt.budget : &own;
    for (double E : T) d.cross_sections.push_back(cross_sections(p, E, 3, q));
  }
  return d;
}

std::string unconverged_values(const TransportData& d, const ExportFormatInfo& f) {
  for (const auto& r : d.transport)
    for (const CarriedValue& c : f.carries)
      if (const Status s = (r.*c.value).status; s != Status::ok)
        return c.name + " at T = " + format_value(r.T) + " (" + to_string(s) + ")";
  for (const auto& r : d.collision)
    if (r.status != Status::ok) return "T = " + format_value(r.T) + " (" + to_string(r.status) + ")";
  for (const auto& r : d.cross_sections)
    if (r.status != Status::ok) return "E = " + format_value(r.energy) + " (" + to_string(r.status) + ")";
  return "";
}

namespace {

/// A name every format can carry: 1 … 15 characters (SPARTA's limit) of letters, digits and _ + - . (no
/// blanks, which split SPARTA's and OpenFOAM's words, no quotes or <>& which XML and YAML would need escaped).
void require_species_name(const std::string& name) {
  const bool ok = !name.empty() && name.size() <= 15 && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '+' || c == '-' || c == '.';
  });
  if (!ok) throw InvalidArgument("export", "species", "\"" + name + "\"", "must be 1 to 15 letters, digits or _ + - .");
}

}  // namespace

void check_export_request(const ExportFormatInfo& f, const ExportOptions& o, int dim, bool si, std::size_t points) {
  const std::string& name = f.name;
  require_relative_tolerance("export", "fit.rel_tol", o.rel_tol);  // the fit's (ExportMethodOptions::fit): fit_tol
  require_nonnegative("export", "T_ref", o.T_ref);
  require_species_name(o.name);
  if (o.T_ref > 0 && !f.uses_T_ref) throw InvalidArgument(name, "T_ref", format_value(o.T_ref), "does not apply to this format");
  if (o.coefficients != 0 && f.max_coefficients == 0)
    throw InvalidArgument(name, "coefficients", std::to_string(o.coefficients), "does not apply to this format (its form is fixed)");
  if (o.coefficients < 0 || o.coefficients > f.max_coefficients)
    throw InvalidArgument(name, "coefficients", std::to_string(o.coefficients),
                          "must be in 1 … " + std::to_string(f.max_coefficients) + " (what its consumer reads; 0: " +
                              std::to_string(f.default_coefficients) + ")");
  const std::size_t terms = static_cast<std::size_t>(o.coefficients ? o.coefficients : f.default_coefficients);
  if (points < std::max<std::size_t>(2, terms))
    throw InvalidArgument(name, "T", std::to_string(points) + " points",
                          "must be at least " + std::to_string(std::max<std::size_t>(2, terms)) +
                              " (the fit's coefficients; give more temperatures or fewer --coefficients)");
  if (f.si_3d_only && dim != 3) throw InvalidArgument(name, "dim", std::to_string(dim), "must be 3: the format's model is three-dimensional");
  if (f.si_3d_only && !si) throw InvalidArgument(name, "units", "reduced", "must be si: the format's files are read in SI units");
}

Export export_transport(const std::string& format, const TransportData& data, const ExportOptions& options) {
  const ExportFormatInfo& f = find_export_format(format);
  const std::size_t points = f.needs == ExportNeeds::transport             ? data.transport.size()
                             : f.needs == ExportNeeds::collision_integrals ? data.collision.size()
                                                                           : data.cross_sections.size();
  const std::size_t given = f.needs == ExportNeeds::cross_sections ? points : data.fitted_temperatures().size();
  check_export_request(f, options, data.dim, data.si, given);
  if (const std::string why = unconverged_values(data, f); !why.empty())
    throw InvalidArgument("export", "data", why, "did not reach its tolerance: nothing is exported");
  Export e = f.write(data, options);
  e.format = f.name;
  return e;
}

Export export_mixture(const std::string& format, const MixtureTransportData& data, const ExportOptions& options) {
  const ExportFormatInfo& f = find_export_format(format);
  require_mixture_form(f);
  if (data.species.empty()) throw InvalidArgument("export", "data", "no species", "a mixture export needs its species");
  const TransportData& first = data.species.front();
  check_export_request(f, options, first.dim, first.si, first.fitted_temperatures().size());
  for (std::size_t t = 0; t < data.pair_status.size(); ++t)
    if (data.pair_status[t] != Status::ok)
      throw InvalidArgument("export", "data", "T = " + format_value(first.transport.at(t).T),
                            std::string("has pair values that did not reach their tolerance (") + to_string(data.pair_status[t]) + "): nothing is exported");
  for (const TransportData& d : data.species)
    if (const std::string why = unconverged_values(d, f); !why.empty())
      throw InvalidArgument("export", "data", why, "did not reach its tolerance: nothing is exported");
  for (const std::string& name : data.names) require_species_name(name);
  Export e = f.write_mixture(data, options);
  e.format = f.name;
  return e;
}

namespace {

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error("cannot write " + path + " (" + std::strerror(errno != 0 ? errno : EIO) + ")");
}

}  // namespace

void write_export(const Export& e, const std::string& path) {
  if (path.empty()) throw InvalidArgument("write_export", "path", "\"\"", "must name a file");
  std::vector<std::string> temporaries;
  try {
    for (const ExportFile& f : e.files) {
      temporaries.push_back(path + f.suffix + ".ktc-partial");
      errno = 0;
      write_file(temporaries.back(), f.text);
    }
    for (std::size_t i = 0; i < e.files.size(); ++i) {
      const std::string target = path + e.files[i].suffix;
      if (std::rename(temporaries[i].c_str(), target.c_str()) != 0)
        throw Error("cannot write " + target + " (" + std::strerror(errno) + ")");
    }
  } catch (...) {
    for (const std::string& t : temporaries) std::remove(t.c_str());
    throw;
  }
}

}  // namespace ktc
