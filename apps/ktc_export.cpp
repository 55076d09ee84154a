// ktc-export: ktc's transport coefficients in the formats of the programs that use them —
// OpenFOAM transport dictionaries, Cantera's polynomial fits, SPARTA's species and VSS files,
// Mutation++'s collision-integral tables (docs/exports.md). Each fit states its largest relative
// error over the temperatures given and the midpoints between them; a fit that misses --fit-tol is
// refused (exit 2) and nothing is written. The file goes to --output (via temporaries) or stdout; the fits'
// report is printed as a table (to stderr when the file goes to stdout).
#include "app_support.hpp"
#include "columns.hpp"
#include "method_options.hpp"
#include "temperatures.hpp"

#include <ktc/export/export.hpp>
#include <ktc/export/export_method.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/potential/potential_registry.hpp>
#include <ktc/dilute/sonine.hpp>

#include <cstdio>
#include <iostream>

namespace {

struct ExportAppOptions {
  ktc::app::TemperatureOptions temps;
  std::string format_name, e_list, output, report_format = "table",
              order_text = ktc::default_export_order == 0 ? "converged" : std::to_string(ktc::default_export_order);
  std::vector<std::string> species, pairs;  ///< a mixture (ktc-mixture's --species, --pair, --rule)
  std::string rule = "none";
  ktc::ExportMethodOptions method;  ///< the description's options (ktc::export_method())
  bool list = false;
};

std::string format_list() {
  std::string s = "Formats:\n";
  for (const auto& f : ktc::export_formats()) {
    s += "  " + f.name + "\n      " + f.description;
    if (f.max_coefficients) s += " [" + std::to_string(f.default_coefficients) + " coefficients]";
    s += "\n";
  }
  return s;
}

/// The report's columns, the description's (--columns chooses among them; checked before anything is computed).
std::vector<std::string> report_columns() { return ktc::export_method().column_names(); }

std::string report_column_list() {
  std::string text;
  for (const std::string& c : report_columns()) text += (text.empty() ? "" : ",") + c;
  return text;
}

void add_options(CLI::App& cli, ktc::app::CommonOptions& co, ExportAppOptions& o) {
  cli.add_option("format", o.format_name, "the format to write (see Formats below)")->type_name("FORMAT");
  cli.add_flag("--list", o.list, "print the formats and exit");
  const auto& m = ktc::export_method();
  auto common_help = [&](const char* key) {  // the description's help and default for a common option
    const ktc::MethodOption<ktc::ExportMethodOptions>& opt = *m.option(key);
    return opt.help + " (default " + ktc::app::help_value(ktc::option_value(opt, o.method)) + ")";
  };
  co.rtol = o.method.collision.rel_tol, co.mass = o.method.collision.mass;
  co.max_evaluations = o.method.collision.max_evaluations;
  ktc::app::add_common_options(cli, co, common_help("rtol"), common_help("m"));
  ktc::app::add_budget_option(cli, co);
  ktc::app::add_units_option(cli, co);
  ktc::app::add_temperature_options(cli, o.temps, "the temperatures fitted (the error is measured there and at the geometric midpoints between them): a,b,c | start:stop:n | log:start:stop:n (required; at least 2)");
  ktc::app::option(cli, "--E", o.e_list, "the energies of the cross-section tables (instead of --T): same forms as --T");
  ktc::app::option(cli, "--order", o.order_text,
                   "Sonine order of eta, kappa, D: converged (default: per coefficient, successive orders agree to --order-tol) or 1 … " +
                       std::to_string(ktc::max_sonine_order));
  ktc::app::add_method_options(cli, m, o.method);  // --order-tol, --fit-tol, --coefficients, --T-ref, --name
  cli.add_option("--species", o.species, "a mixture's species NAME=POTENTIAL[;m=MASS] (repeat; instead of --potential/--m; cantera)")
      ->type_name("SPEC");
  cli.add_option("--pair", o.pairs, "a mixture's unlike potential NAME-NAME=POTENTIAL (as ktc-mixture)")->type_name("SPEC");
  ktc::app::option(cli, "--rule", o.rule, "a mixture's unlike potentials not given by --pair: " + ktc::mixing_rule_choices());
  ktc::app::option(cli, "--output", o.output, "write the file(s) here (PATH, PATH.species, ...) instead of stdout, each via a temporary renamed into place (-: stdout)");
  ktc::app::option(cli, "--format", o.report_format, "the fit report: table | csv | json");
  cli.footer(format_list() + "\n" + ktc::potential_help() +
             "\nReport columns: " + report_column_list() + "\n"
             "(points: the temperatures fitted; checked: those and the geometric midpoints between them, where the error is measured too).\n"
             "Exit status: 0 written, 2 bad input or a fit above --fit-tol (nothing written), 3 values did not reach their "
             "tolerance (nothing written), 4 a write failed.");
}

ktc::app::Table report(const ktc::Export& e, const ktc::TransportData& d, const ExportAppOptions& o,
                       const ktc::app::CommonOptions& co) {
  ktc::app::Table t;
  std::string what = d.potential;
  if (!o.species.empty()) {
    what = "mixture";
    for (const auto& s : o.species) what += " " + s;
  }
  t.meta = {{"format", e.format}, {"potential", what}, {"order", o.order_text},
            {"units", ktc::app::units_description(co, d.dim)}};
  t.columns = report_columns();
  for (const auto& f : e.fits)
    t.rows.push_back(ktc::app::method_cells(ktc::export_method(), ktc::ExportReportRow{&f, o.method.fit.rel_tol}));
  return t;
}

/// Exit 3: the temperatures and their statuses on stdout, nothing written.
/// The refusal of doubtful data: every point with each value's status, and what to try.
int unconverged(const ktc::TransportData& d, const std::string& why, const ktc::app::CommonOptions& co, ktc::app::Format fmt) {
  ktc::app::Table t;
  t.whole = true;  // the statuses of a refusal, whatever --columns chose of the report
  t.meta = {{"potential", d.potential}};
  auto name = [](ktc::Status s) { return std::string(ktc::to_string(s)); };
  if (!d.transport.empty()) t.columns = {"T", "eta_status", "kappa_status", "nD_status"};
  else t.columns = {d.cross_sections.empty() ? "T" : "E", "status"};
  for (const auto& r : d.transport) t.rows.push_back({r.T, name(r.eta.status), name(r.kappa.status), name(r.nD.status)});
  for (const auto& r : d.collision) t.rows.push_back({r.T, name(r.status)});
  for (const auto& r : d.cross_sections) t.rows.push_back({r.energy, name(r.status)});
  return ktc::app::finish("ktc-export", t, fmt, false,
                          why + " did not reach its tolerance: nothing is written (a looser --rtol than " +
                              ktc::format_value(co.rtol) + " or a larger --max-evaluations may reach it)");
}

/// The points of the fits: --E for the cross-section tables, else --T or --kT; the other refused.
void check_points_given(const CLI::App& cli, const ktc::ExportFormatInfo& format, bool energies) {
  const bool temperatures = ktc::app::temperatures_given(cli), given = energies ? cli.count("--E") > 0 : temperatures;
  if (energies ? temperatures : cli.count("--E") > 0)
    throw ktc::app::BadInput((energies ? ktc::app::temperature_option(cli) : std::string("--E")) + " does not apply to " +
                             format.name + " (give " + (energies ? "--E" : "--T") + ")");
  if (!given)
    throw ktc::app::BadInput(std::string(energies ? "--E" : "--T (or --kT)") + " is required: the " +
                             (energies ? "energies" : "temperatures") + " of " + format.name);
}

std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}


/// --output: the files and the report table; else the files on stdout and the errors on stderr.
int write_or_print(const ktc::Export& e, const ktc::TransportData& data, const ExportAppOptions& o,
                   const ktc::app::CommonOptions& co, ktc::app::Format fmt) {
  if (!o.output.empty()) {
    ktc::write_export(e, o.output);
    ktc::app::print(report(e, data, o, co), fmt);
    return ktc::app::exit_ok;
  }
  for (const auto& f : e.files) std::cout << f.text;
  std::cout.flush();
  if (!std::cout) ktc::app::fail_stdout();
  for (const auto& f : e.fits)
    std::cerr << "ktc-export: " << f.quantity << ": largest relative error " << ktc::format_value(f.fit.max_rel_error) << " at T = "
              << ktc::format_value(f.fit.T_at_max_error) << "\n";
  return ktc::app::exit_ok;
}

/// A mixture: every species and the unlike pairs (first approximation), written by the format's mixture form.
int mixture_export(const ktc::ExportFormatInfo& format, const CLI::App& cli, const ktc::app::CommonOptions& co,
                   ExportAppOptions& o, const std::vector<double>& Ts, ktc::CollisionOptions opt, ktc::app::Format fmt) {
  for (const char* single : {"--potential", "--m", "--h", "--name"})
    if (cli.count(single)) throw ktc::app::BadInput(std::string(single) + " does not apply to a mixture (--species gives each species)");
  ktc::require_mixture_form(format);
  const ktc::Mixture mix = ktc::parse_mixture(o.species, o.pairs, o.rule, co.dim ? co.dim : ktc::default_mixture_dim);
  ktc::app::check_species_scales(mix, co);
  ktc::check_export_request(format, o.method.fit, mix.dim(), co.units == "si", Ts.size());
  const ktc::MixtureTransportData data = ktc::compute_mixture_transport_data(mix, Ts, o.method.sonine, opt, co.units == "si");
  for (std::size_t i = 0; i < data.species.size(); ++i)
    if (const std::string why = ktc::unconverged_values(data.species[i], format); !why.empty())
      return unconverged(data.species[i], data.names[i] + ": " + why, co, fmt);
  ktc::app::Table t;
  t.whole = true;
  t.columns = {"T", "pairs_status"};
  bool ok = true;
  for (std::size_t k = 0; k < data.pair_status.size(); ++k) {
    ok = ok && data.pair_status[k] == ktc::Status::ok;
    t.rows.push_back({data.species.front().transport.at(k).T, std::string(ktc::to_string(data.pair_status[k]))});
  }
  if (!ok) return ktc::app::finish("ktc-export", t, fmt, false, "the pairs' diffusion did not reach its tolerance: nothing is written");
  const ktc::Export e = ktc::export_mixture(format.name, data, o.method.fit);
  return write_or_print(e, data.species.front(), o, co, fmt);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-export: ktc's transport coefficients as the files of OpenFOAM, Cantera, SPARTA and Mutation++,\n"
               "fitted over the temperatures --T, each fit with its largest relative error against ktc's values."};
  ktc::app::CommonOptions co;
  ExportAppOptions o;
  add_options(cli, co, o);
  return ktc::app::run("ktc-export", cli, argc, argv, [&]() {
    if (o.list) return std::cout << format_list(), ktc::app::exit_ok;
    if (o.format_name.empty()) throw ktc::app::BadInput("a FORMAT is required (--list prints them)");
    if (o.output == "-") o.output.clear();  // the usual spelling of stdout (it wrote a file named "-")
    const ktc::ExportFormatInfo& format = ktc::find_export_format(o.format_name);
    const bool energies = format.needs == ktc::ExportNeeds::cross_sections;
    check_points_given(cli, format, energies);
    const ktc::Potential pot = ktc::app::resolve_common_options(cli, co);
    const auto fmt = ktc::app::parse_format(o.report_format);
    ktc::app::check_columns(report_columns());
    if (cli.count("--columns") && o.output.empty())
      throw ktc::app::BadInput("--columns chooses the report's columns, which is printed with --output (without it the file goes to stdout)");
    o.method.sonine.order = ktc::app::parse_sonine_order(o.order_text, ktc::max_sonine_order);
    const auto Ts = energies ? ktc::app::parse_list(o.e_list, "--E") : ktc::app::resolve_temperatures(cli, o.temps, co.boltzmann(), {});
    ktc::CollisionOptions opt;
    opt.rel_tol = co.rtol, opt.mass = co.mass, opt.boltzmann = co.boltzmann(), opt.max_evaluations = co.max_evaluations;
    opt.threads = co.threads;
    ktc::WorkBudget budget(co.max_evaluations);
    opt.budget = &budget;
    o.method.fit.command = command_line(argc, argv);
    if (!o.species.empty()) return mixture_export(format, cli, co, o, Ts, opt, fmt);
    if (!o.pairs.empty() || cli.count("--rule")) throw ktc::app::BadInput("--pair and --rule need --species (a mixture)");
    ktc::check_export_request(format, o.method.fit, pot.dim(), co.units == "si", Ts.size());  // before anything is computed
    const ktc::TransportData data =
        ktc::compute_transport_data(pot, Ts, format.needs, o.method.sonine, opt, co.units == "si", format.checked_between);
    if (const std::string why = ktc::unconverged_values(data, format); !why.empty()) return unconverged(data, why, co, fmt);
    const ktc::Export e = ktc::export_transport(format.name, data, o.method.fit);
    return write_or_print(e, data, o, co, fmt);
  });
}
