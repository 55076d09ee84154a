#pragma once
/// \file export.hpp
/// ktc's transport coefficients written in the formats of the programs that use them
/// (docs/exports.md): OpenFOAM's `transport` dictionaries, Cantera's polynomial fits, SPARTA's
/// species and VSS files, and tables of the collision integrals. Every fit states its largest
/// relative error against ktc's values over the temperatures given, and an export whose fit
/// misses the tolerance is refused (FitRefused), never written.
///
/// The formats are a registry (export_formats()): a new format is one entry and one writer
/// (lib/src/export/), and the app `ktc-export`, Python's `ktc.export` and the docs read it.
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/core/error.hpp>
#include <ktc/mixture/mixture.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/export/transport_fit.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ktc {

/// The largest relative error a fit may have unless the caller says otherwise.
inline constexpr double default_fit_tolerance = 1e-3;
/// The Sonine order of an export unless the caller says otherwise: 0, converged (per coefficient).
inline constexpr int default_export_order = 0;

/// The data an export is written from: ktc's values at every temperature, in the caller's units.
struct TransportData {
  std::string potential;  ///< the potential's spec
  int dim = 3;
  double mass = 1, boltzmann = 1;  ///< m and k_B (SI: kg and J/K; reduced: 1)
  bool si = false;                 ///< SI units (T in K, η in Pa s, …); else reduced (m = k = 1)
  int order = 1;                   ///< the Sonine order asked for (0: converged)
  double sigma = 1;                ///< the potential's reference diameter (of Ω* and the Q tables)
  std::vector<SonineOrderResult> transport;       ///< η, κ, nD at every T
  std::vector<CollisionIntegralResult> collision;  ///< Ω(l,s) up to (2,3), for the collision tables
  std::vector<CrossSectionResult> cross_sections;  ///< Q^(l)(E), l ≤ 3, for the cross-section tables
  /// Per transport or collision value: true at the caller's temperatures (a fit's points), false
  /// at the geometric midpoints between them, where fits and tables are only checked.
  std::vector<bool> fitted;
  std::vector<double> temperatures() const;         ///< of every transport or collision value
  std::vector<double> fitted_temperatures() const;  ///< the caller's
  /// Value i is at one of the caller's temperatures (all are, when `fitted` is empty).
  bool is_fitted(std::size_t i) const { return i >= fitted.size() || fitted[i]; }
};

/// What an export computes: a format declares which of TransportData's parts it reads.
enum class ExportNeeds { transport, collision_integrals, cross_sections };

/// ktc's values at the points `T` — temperatures, or for the cross-section tables the energies:
/// transport coefficients at `order` (transport_at_order), the collision integrals (one shared
/// cross-section table either way) or Q^(l)(E) (CrossSectionOptions with opt's tolerance and
/// budget). With `midpoints` (the formats that fit or tabulate) also at the geometric midpoints
/// √(T_i T_{i+1}) of the sorted temperatures, so that a fit's stated error covers the range between
/// its points, not only the points. Throws InvalidArgument for fewer than 2 points or a repeated one.
TransportData compute_transport_data(const Potential& p, const std::vector<double>& T, ExportNeeds needs,
                                     const SonineOrderOptions& order, const CollisionOptions& opt, bool si,
                                     bool midpoints = true);

/// The sorted temperatures with the geometric midpoints between neighbours (2n − 1 points);
/// InvalidArgument for fewer than 2, a repeated or a non-positive one.
std::vector<double> with_midpoints(const std::vector<double>& T);

/// The data of a mixture export: every species' own transport (its like potential and mass, at
/// the order asked for) and every unlike pair's binary diffusion n𝒟_ij at the first Chapman–Enskog
/// approximation — the one order at which 𝒟_ij does not depend on the composition (Cantera's
/// binary coefficients are these).
struct MixtureTransportData {
  std::string spec;  ///< the species (NAME=POTENTIAL;m=MASS) and pairs (A-B=POTENTIAL), for the files' comments
  std::vector<std::string> names;
  std::vector<TransportData> species;
  std::vector<std::pair<int, int>> pairs;          ///< (i, j), i < j
  std::vector<std::vector<SonineValue>> pair_nD;   ///< [pair][temperature]
  std::vector<Status> pair_status;                 ///< [temperature]
};

/// The mixture's data at the temperatures T (one multicomponent run for the pairs, one run per
/// species). Throws InvalidArgument for fewer than 2 temperatures.
MixtureTransportData compute_mixture_transport_data(const Mixture& mix, const std::vector<double>& T,
                                                    const SonineOrderOptions& order, const CollisionOptions& opt,
                                                    bool si);

/// One transport coefficient a format's file carries: its name and the member of SonineOrderResult.
struct CarriedValue {
  std::string name;
  SonineValue SonineOrderResult::*value;
};

struct ExportFormatInfo;

/// The first value the format carries that did not reach its tolerance, as "eta at T = x
/// (status)"; "" when all did. An export refuses such data (it never carries a value ktc doubts)
/// and judges only the values its file carries: a doubtful nD does not stop an OpenFOAM file of
/// η and κ. The collision integrals and cross sections are judged per point.
std::string unconverged_values(const TransportData& d, const ExportFormatInfo& format);

/// The caller's choices; 0 and "" mean the format's own default.
struct ExportOptions {
  double rel_tol = default_fit_tolerance;    ///< the largest relative error a fit may have
  int coefficients = 0;                      ///< terms of the polynomial fits (0: the format's)
  double T_ref = 0;                          ///< SPARTA's reference temperature (0: the range's geometric mean)
  std::string name = "ktc";                  ///< the species' name in the files (one-species exports)
  std::string command;                       ///< the command that made the data (a provenance comment)
};

/// One fitted quantity and its error.
struct FitReport {
  std::string quantity;  ///< "eta", "kappa", "D", …
  TransportFitResult fit;
  std::string note;  ///< how the quantity is carried (e.g. κ by OpenFOAM's Eucken rule), or ""
};

/// One file of an export: the text and the suffix its name takes ("" for single-file formats).
struct ExportFile {
  std::string suffix;
  std::string text;
};

struct Export {
  std::string format;
  std::vector<ExportFile> files;
  std::vector<FitReport> fits;
};

/// Thrown when a fit cannot meet the tolerance over the range (nothing is written).
class FitRefused : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

/// One export format: its name, a one-line description, what it needs and its writer.
struct ExportFormatInfo {
  std::string name;
  std::string description;
  ExportNeeds needs = ExportNeeds::transport;
  std::function<Export(const TransportData&, const ExportOptions&)> write;
  /// The mixture writer, for the formats that carry mixtures (empty otherwise).
  std::function<Export(const MixtureTransportData&, const ExportOptions&)> write_mixture = nullptr;
  int default_coefficients = 0;  ///< terms of its fits unless the caller says (0: the format has no free count)
  int max_coefficients = 0;      ///< the most its consumer reads (0: --coefficients does not apply)
  bool uses_T_ref = false;       ///< reads ExportOptions::T_ref (SPARTA)
  bool si_3d_only = false;       ///< its consumer's model is three-dimensional and reads SI units
  bool checked_between = true;   ///< fits or tables whose error is checked at the midpoints (plain tables: false)
  std::vector<CarriedValue> carries;  ///< the transport coefficients its file carries (needs == transport)
};

/// Every format, in the order of the docs.
const std::vector<ExportFormatInfo>& export_formats();
/// The format named `name`; InvalidArgument listing the formats for an unknown one.
const ExportFormatInfo& find_export_format(const std::string& name);

/// Writes `data` in `format`. Throws FitRefused when a fit misses options.tolerance,
/// InvalidArgument for data the format cannot carry (e.g. SPARTA's 3-D model and a 2-D fluid).
Export export_transport(const std::string& format, const TransportData& data, const ExportOptions& options = {});

/// Writes a mixture in `format` (FitRefused, InvalidArgument as export_transport; InvalidArgument
/// for a format without a mixture form).
Export export_mixture(const std::string& format, const MixtureTransportData& data, const ExportOptions& options = {});

/// Refuses a format without a mixture form for a mixture (InvalidArgument), saying what to do
/// instead: one file per species, or a format that has a mixture form (cantera).
void require_mixture_form(const ExportFormatInfo& format);

/// Refuses what `format` cannot take before anything is computed: options it does not read
/// (--coefficients, --T-ref), more coefficients than its consumer reads, fewer points than
/// coefficients, a 2-D fluid or reduced units for an SI 3-D format, a bad name (InvalidArgument).
void check_export_request(const ExportFormatInfo& format, const ExportOptions& options, int dim, bool si, std::size_t points);

/// Writes the export's files to `path` + suffix: every file to a temporary beside it first, then
/// renamed into place, so that no file is ever half-written and a failure while writing the
/// temporaries leaves every target untouched (a rename failing between two renames of a
/// multi-file set could still leave the set mixed). Throws Error naming the file and the reason.
void write_export(const Export& e, const std::string& path);

}  // namespace ktc
