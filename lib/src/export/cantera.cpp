// Cantera's transport polynomials (GasTransport, the mixture-averaged and multicomponent models):
// √η = T^{1/4} Σ a_n (ln T)^n, λ = √T Σ b_n (ln T)^n, D_ij = (T^{3/2}/p) Σ c_n (ln T)^n, degree
// 4, lowest power first. Cantera's YAML has no key for them (it refits from Lennard-Jones
// parameters on load), so the file is YAML of ktc's own layout that names the setters a
// Cantera user loads them with.
#include "export_detail.hpp"

#include <algorithm>
#include <sstream>

namespace ktc::detail {
namespace {

/// Cantera's setters take exactly five coefficients (degree 4): a shorter fit is padded with 0.
constexpr int cantera_terms = 5;

std::string flow_list(std::vector<double> a) {
  a.resize(std::max<std::size_t>(a.size(), cantera_terms), 0.0);
  std::string s = "[";
  for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + format_value(a[i]);
  return s + "]";
}

std::string fit_entry(const std::string& key, const FitReport& f, const std::string& unit) {
  std::ostringstream s;
  s << "  " << key << ":\n"
    << "    rule: \"" << fit_rule(f.fit.form) << "\"\n"
    << "    unit: \"" << unit << "\"\n"
    << "    coefficients: " << flow_list(f.fit.coefficients) << "\n"
    << "    max-rel-error: " << format_value(f.fit.max_rel_error) << "\n"
    << "    T-at-max-error: " << format_value(f.fit.T_at_max_error) << "\n";
  return s.str();
}

/// D·p at p = 1 (Cantera's fitted quantity): n·D k_B T.
std::vector<double> diffusion_at_unit_pressure(const TransportData& d) {
  std::vector<double> y = values(d, &SonineOrderResult::nD);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] *= d.boltzmann * d.transport[i].T;
  return y;
}


/// `text` with every line after the first indented by two more spaces (a nested YAML block).
std::string nested(std::string text) {
  for (std::size_t at = text.find('\n'); at != std::string::npos && at + 1 < text.size(); at = text.find('\n', at + 1))
    text.insert(at + 1, "  ");
  return text;
}

/// One species' entries (viscosity, conductivity, self-diffusion) and their fits.
std::vector<FitReport> species_fits(const std::string& format, const TransportData& d, const ExportOptions& o, int n) {
  return {fit_or_refuse(format, "viscosity", FitForm::cantera_viscosity, d, values(d, &SonineOrderResult::eta), n,
                        o.rel_tol),
          fit_or_refuse(format, "thermal-conductivity", FitForm::cantera_conductivity, d,
                        values(d, &SonineOrderResult::kappa), n, o.rel_tol),
          fit_or_refuse(format, "binary-diffusion", FitForm::cantera_diffusion, d, diffusion_at_unit_pressure(d), n,
                        o.rel_tol, "the self-diffusion coefficient at unit pressure, D p = (n D) k_B T")};
}

std::string diffusion_unit(const TransportData& d) {
  return d.si ? (d.dim == 3 ? "m^2/s at p = 1 Pa" : "m^2/s at p = 1 N/m (2-D)") : "reduced, at p = 1";
}

std::string loading_comment() {
  return "# Cantera's YAML cannot carry fitted polynomials; load these with its setters (species indices k, l):\n"
         "#   gas.set_viscosity_polynomial(k, viscosity.coefficients)\n"
         "#   gas.set_thermal_conductivity_polynomial(k, thermal-conductivity.coefficients)\n"
         "#   gas.set_binary_diff_coeffs_polynomial(k, l, binary-diffusion.coefficients)\n";
}

std::string header(const TransportData& d, const FitReport& f) {
  std::ostringstream s;
  s << "ktc-transport-fits:\n"
    << "  generator: ktc\n"
    << "  dimension: " << d.dim << "\n"
    << "  units: " << (d.si ? "SI" : "reduced") << "\n"
    << "  T-range: [" << format_value(f.fit.T_min) << ", " << format_value(f.fit.T_max) << "]\n"
    << "  points: " << f.fit.points << "\n";
  return s.str();
}

/// A mixture's pair D_ij p = (n𝒟_ij) k_B T at the first approximation.
std::vector<double> pair_diffusion(const MixtureTransportData& m, std::size_t p) {
  std::vector<double> y;
  const TransportData& d = m.species.front();
  for (std::size_t t = 0; t < m.pair_nD[p].size(); ++t) y.push_back(m.pair_nD[p][t].value * d.boltzmann * d.transport[t].T);
  return y;
}

}  // namespace

Export write_cantera(const TransportData& d, const ExportOptions& o) {
  const std::string format = "cantera";
  const std::vector<FitReport> fits = species_fits(format, d, o, o.coefficients ? o.coefficients : cantera_terms);
  std::ostringstream s;
  s << provenance(format, d, o, fits, "#") << loading_comment() << header(d, fits[0])
    << "  potential: \"" << d.potential << "\"\n"
    << "  species: " << o.name << "\n"
    << fit_entry("viscosity", fits[0], eta_unit(d))
    << fit_entry("thermal-conductivity", fits[1], kappa_unit(d))
    << fit_entry("binary-diffusion", fits[2], diffusion_unit(d));
  return {format, {{"", s.str()}}, fits};
}

/// Every species' entries, then the unlike pairs' binary diffusion (first approximation).
Export write_cantera_mixture(const MixtureTransportData& m, const ExportOptions& o) {
  const std::string format = "cantera";
  const int n = o.coefficients ? o.coefficients : cantera_terms;
  std::vector<FitReport> all;
  std::ostringstream body;
  body << "  species:\n";
  for (std::size_t i = 0; i < m.species.size(); ++i) {
    const TransportData& d = m.species[i];
    std::vector<FitReport> fits = species_fits(format, d, o, n);
    body << "  - name: " << m.names[i] << "\n    potential: \"" << d.potential << "\"\n    mass: " << format_value(d.mass) << "\n";
    body << "  " << nested(fit_entry("viscosity", fits[0], eta_unit(d)) + fit_entry("thermal-conductivity", fits[1], kappa_unit(d)) +
                           fit_entry("binary-diffusion", fits[2], diffusion_unit(d)));
    for (FitReport& f : fits) f.quantity = m.names[i] + ":" + f.quantity, all.push_back(f);
  }
  const TransportData& first = m.species.front();
  body << "  pairs:\n";
  for (std::size_t p = 0; p < m.pairs.size(); ++p) {
    const std::string names = m.names[static_cast<std::size_t>(m.pairs[p].first)] + "-" + m.names[static_cast<std::size_t>(m.pairs[p].second)];
    FitReport f =
        fit_or_refuse(format, names + ":binary-diffusion", FitForm::cantera_diffusion, first, pair_diffusion(m, p), n,
                      o.rel_tol, "first Chapman-Enskog approximation (free of the composition, as Cantera's)");
    body << "  - species: [" << m.names[static_cast<std::size_t>(m.pairs[p].first)] << ", "
         << m.names[static_cast<std::size_t>(m.pairs[p].second)] << "]\n  " << nested(fit_entry("binary-diffusion", f, diffusion_unit(first)));
    all.push_back(f);
  }
  TransportData described = first;  // the comment names the whole mixture and every mass, not the first species'
  described.potential = "the mixture " + m.spec;
  std::string masses = "masses";
  for (std::size_t i = 0; i < m.species.size(); ++i) masses += (i ? ", " : " ") + m.names[i] + " " + format_value(m.species[i].mass);
  std::ostringstream s;
  s << provenance(format, described, o, all, "#", masses) << loading_comment() << header(first, all[0]) << body.str();
  return {format, {{"", s.str()}}, all};
}

}  // namespace ktc::detail
