// ktc-virial: second and third virial coefficients B2(T), B3(T) with error estimates, and with
// --rho the potential parts of PV/N and E/N from the two- and three-term virial series.
// Columns: T, those of ktc::virial_method() (B2,B2_error,B3,B3_error,dB2_dT,dB3_dT,status), then
// evaluations; with --rho one row per (T, rho), its status the series', and the extra columns
// rho,PV_pot_2,PV_pot_3,PV_pot_3_error,E_pot_2,E_pot_3,E_pot_3_error.
#include "app_support.hpp"
#include "method_options.hpp"
#include "temperatures.hpp"

#include <ktc/core/parallel.hpp>
#include <ktc/dilute/dilute_methods.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/virial.hpp>

#include <cmath>
#include <cstdio>

namespace {

/// The default temperatures: those of the paper's Table 3 (isokinetic, kT = 0.5, 3.5, 6.5, 9.5)
/// and Table 2 (isoenergetic; kT = the printed kinetic parts K/N at ρ = 1, 4, 7, 10).
constexpr const char* kPaperTemperatures =
    "0.34,0.5,0.56,0.62,0.65,1.66,1.87,1.97,2.02,3.10,3.28,3.38,3.44,3.5,4.58,4.73,4.82,4.88,6.5,9.5";

/// The options of a run besides the common ones.
struct VirialCli {
  ktc::app::TemperatureOptions temps;
  std::string rho_list, format = "table";
};

void add_options(CLI::App& cli, ktc::app::CommonOptions& co, VirialCli& o) {
  const ktc::MethodOption<ktc::VirialOptions>& rtol = *ktc::virial_method().option("rtol");
  co.rtol = ktc::option_value(rtol, ktc::VirialOptions{});
  ktc::app::add_common_options(cli, co, rtol.help + " (default " + ktc::app::help_value(co.rtol) + ")",
                               "particle mass (accepted for uniformity; B2, B3 do not depend on it)");
  ktc::app::add_budget_option(cli, co);
  ktc::app::add_units_option(cli, co);
  ktc::app::add_temperature_options(cli, o.temps,
                                    "temperatures: a,b,c | start:stop:n | log:start:stop:n (default: the paper's Tables 2 and 3)");
  ktc::app::option(cli, "--rho", o.rho_list,
                   "number densities: add the virial-series PV and E parts, one row per (T, rho)");
  ktc::app::option(cli, "--format", o.format, "table | csv | json");
  cli.footer(ktc::potential_help() +
             "\nColumns: T,B2,B2_error,B3,B3_error,dB2_dT,dB3_dT,status,evaluations; with --rho also rho,PV_pot_2,"
             "PV_pot_3,PV_pot_3_error,E_pot_2,E_pot_3,E_pot_3_error (per particle: PV_pot = kT(B2 rho + B3 rho^2),\n"
             "E_pot = -kT^2(B2' rho + B3' rho^2/2); _2 is the two-term series, _3 the three-term).\n"
             "Exit status: 0 ok, 2 bad input, 3 a value did not reach the tolerance (see status), 4 a computation failed with no result (reason on stderr).");
}

/// --rho when given (each >= 0), else none.
std::vector<double> densities(const CLI::App& cli, const VirialCli& o) {
  std::vector<double> rhos;
  if (!cli.count("--rho")) return rhos;
  rhos = ktc::app::parse_list(o.rho_list, "--rho");
  for (double r : rhos)
    if (!(r >= 0)) throw ktc::app::BadInput("--rho must be >= 0");
  return rhos;
}

/// B2 and B3 at every temperature, in parallel, on one work budget for the run.
std::vector<ktc::VirialResult> coefficients(const ktc::Potential& pot, const std::vector<double>& Ts,
                                            const ktc::app::CommonOptions& co) {
  ktc::VirialOptions opt;
  opt.rel_tol = co.rtol;
  opt.boltzmann = co.boltzmann();
  ktc::WorkBudget budget(co.max_evaluations);  // the run's, shared by every temperature
  opt.budget = &budget;
  std::vector<ktc::VirialResult> c(Ts.size());
  ktc::app::Progress progress("ktc-virial", static_cast<long>(Ts.size()), ktc::app::progress_wanted(co.quiet));
  ktc::parallel_for(Ts.size(), co.threads, [&](std::size_t i) {
    c[i] = ktc::virial_coefficients(pot, Ts[i], opt);
    progress.row_done();
  });
  return c;
}

/// The row of one temperature: T, the description's columns with `status` (the coefficients', or
/// with --rho the series'), then the work.
std::vector<ktc::app::Cell> coefficient_row(const ktc::VirialResult& r, ktc::Status status) {
  ktc::VirialResult shown = r;
  shown.status = status;
  std::vector<ktc::app::Cell> row{r.T};
  for (ktc::app::Cell& c : ktc::app::method_cells(ktc::virial_method(), shown)) row.push_back(std::move(c));
  row.emplace_back(r.B2.evaluations + r.B3.evaluations);
  return row;
}

/// The table: one row per T, or per (T, rho) with the virial series.
int virial_mode(const ktc::Potential& pot, const std::vector<double>& rhos,
                const std::vector<ktc::VirialResult>& c, const ktc::app::CommonOptions& co, ktc::app::Format fmt) {
  ktc::app::Table t;
  t.meta = {{"potential", pot.spec()}, {"units", ktc::app::units_description(co, pot.dim())}};
  t.columns = {"T"};
  for (const std::string& col : ktc::virial_method().column_names()) t.columns.push_back(col);
  t.columns.emplace_back("evaluations");
  if (!rhos.empty())
    for (const char* col : {"rho", "PV_pot_2", "PV_pot_3", "PV_pot_3_error", "E_pot_2", "E_pot_3", "E_pot_3_error"})
      t.columns.emplace_back(col);
  bool ok = true;
  for (const ktc::VirialResult& r : c) {
    if (rhos.empty()) {
      ok = ok && r.status == ktc::Status::ok;
      t.rows.push_back(coefficient_row(r, r.status));
    }
    for (double rho : rhos) {
      const ktc::VirialState s = ktc::virial_state(r.B2, r.B3, rho, co.boltzmann());
      ok = ok && s.status == ktc::Status::ok;
      auto row = coefficient_row(r, s.status);
      for (double v : {rho, s.PV_pot_2, s.PV_pot_3, s.PV_pot_3_error, s.E_pot_2, s.E_pot_3, s.E_pot_3_error})
        row.emplace_back(v);
      t.rows.push_back(std::move(row));
    }
  }
  return ktc::app::finish("ktc-virial", t, fmt, ok);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-virial: virial coefficients B2(T), B3(T) (per particle: PV/NkT = 1 + B2 rho + B3 rho^2)\n"
               "by deterministic quadrature, with error estimates; reduced units k = 1, range h = 1.\n"
               "Default: Lucy's 2D potential at the temperatures of Hoover & Hess (1996) Tables 2 and 3."};
  ktc::app::CommonOptions co;
  VirialCli o;
  add_options(cli, co, o);
  return ktc::app::run("ktc-virial", cli, argc, argv, [&]() {
    const ktc::Potential pot = ktc::app::resolve_common_options(cli, co);
    const auto fmt = ktc::app::parse_format(o.format);
    const auto Ts =
        ktc::app::resolve_temperatures(cli, o.temps, co.boltzmann(), ktc::app::parse_list(kPaperTemperatures, "--T"));
    const std::vector<double> rhos = densities(cli, o);
    const std::vector<ktc::VirialResult> c = coefficients(pot, Ts, co);
    return virial_mode(pot, rhos, c, co, fmt);
  });
}
