#pragma once
// Private: what the export writers share (lib/src/export/*.cpp) and their declarations for the
// registry (export.cpp).
#include <ktc/export/export.hpp>
#include <ktc/core/suggest.hpp>

#include <string>
#include <vector>

namespace ktc::detail {

/// One coefficient (&SonineOrderResult::eta, ::kappa, ::nD) at every temperature of the data.
std::vector<double> values(const TransportData& d, SonineValue SonineOrderResult::*coefficient);

/// Fits `y` in `form` at the fitted points, measures it at every point (the midpoints too) and
/// returns the report; FitRefused (naming the format, the quantity, the relative error, where it is
/// reached, the tolerance and what to do: fit_advice) when the fit misses the tolerance. `instead`
/// names the format to use when a form with a fixed number of parameters misses (sutherland:
/// openfoam-polynomial).
FitReport fit_or_refuse(const std::string& format, const std::string& quantity, FitForm form, const TransportData& d,
                        const std::vector<double>& y, int coefficients, double tolerance, const std::string& note = "",
                        const std::string& instead = "");

/// What to do about a fit above the tolerance: for a form with free coefficients a narrower range,
/// more coefficients or a larger tolerance; for a fixed form (fixed_coefficient_count) a narrower
/// range or the format `instead` — more coefficients cannot help it.
std::string fit_advice(FitForm form, const std::string& instead, int used = 0, int most = 0);

/// The comment block every file opens with: the generator, potential, units, the mass, order,
/// range and every fit's largest error, each line starting with `comment` ("//", "#"). `masses`
/// replaces d's one mass for a file of several species ("masses He 4.0026, Ar 39.948").
std::string provenance(const std::string& format, const TransportData& d, const ExportOptions& o,
                       const std::vector<FitReport>& fits, const std::string& comment, const std::string& masses = "");

/// The units of η, κ, n·D and T for the data (SI in `dim` dimensions, or reduced).
std::string eta_unit(const TransportData& d);
std::string kappa_unit(const TransportData& d);
std::string temperature_unit(const TransportData& d);

/// Ω*(l,s) = Ω(l,s)/Ω_HS(l,s), hard spheres (disks) of the data's reference diameter.
double omega_star(const TransportData& d, const CollisionIntegralResult& r, int l, int s);
/// A* = Ω*22/Ω*11, B* = (5Ω*12 − 4Ω*13)/Ω*11, C* = Ω*12/Ω*11 (Hirschfelder's ratios).
struct OmegaRatios {
  double A, B, C;
};
OmegaRatios omega_ratios(const TransportData& d, const CollisionIntegralResult& r);


Export write_openfoam_polynomial(const TransportData& d, const ExportOptions& o);
Export write_openfoam_log_polynomial(const TransportData& d, const ExportOptions& o);
Export write_openfoam_sutherland(const TransportData& d, const ExportOptions& o);

Export write_cantera(const TransportData& d, const ExportOptions& o);
Export write_cantera_mixture(const MixtureTransportData& m, const ExportOptions& o);
Export write_sparta(const TransportData& d, const ExportOptions& o);
Export write_collision_table(const TransportData& d, const ExportOptions& o);
Export write_collision_json(const TransportData& d, const ExportOptions& o);
Export write_cross_section_table(const TransportData& d, const ExportOptions& o);
Export write_cross_section_json(const TransportData& d, const ExportOptions& o);
Export write_mutationpp(const TransportData& d, const ExportOptions& o);

}  // namespace ktc::detail
