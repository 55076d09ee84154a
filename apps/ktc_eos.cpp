// ktc-eos: the equation of state of the fluid by molecular dynamics (periodic box, cell lists,
// RK4 or velocity Verlet), isokinetic at --T or isoenergetic at --E (total energy per particle).
// Columns (docs/design.md): rho,N,ensemble,E_pot,E_pot_error,E_kin,PV_pot,PV_pot_error,PV_kin, then
// T,E_total,E_kin_error,energy_drift,steps,status, and with --table the paper's E_pot, E_kin,
// PV_pot; with --virial the two- and three-term virial series PV_pot_2, PV_pot_3 (Fig. 1).
// Defaults: the 16 state points of Hoover & Hess (1996) Table 3; --table 2 gives Table 2's.
// Rows run in parallel; row k uses the seed ktc::state_point_seed(--seed, k) = --seed + k.
#include "app_support.hpp"
#include "default_units.hpp"
#include "method_options.hpp"
#include "parallel_rows.hpp"
#include "temperatures.hpp"

#include <ktc/md/eos.hpp>
#include <ktc/md/eos_method.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/seeds.hpp>
#include <ktc/dilute/virial.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

struct StatePoint {
  double rho, x;                 ///< x = T (isokinetic) or E/N (isoenergetic)
  double paper_pot, paper_kin, paper_pv;  ///< the paper's Φ/N, K/N, PV_pot/N (NaN if none)
};

// Hoover & Hess (1996) Tables 2 and 3 (data/table2_hoover_hess_1996.csv, data/table3_...).
const std::vector<StatePoint> kTable2{
    {1, 0.50, 0.16, 0.34, 0.32}, {1, 2.00, 0.34, 1.66, 0.42}, {1, 3.50, 0.40, 3.10, 0.45}, {1, 5.00, 0.42, 4.58, 0.46},
    {4, 2.00, 1.44, 0.56, 1.83}, {4, 3.50, 1.63, 1.87, 1.85}, {4, 5.00, 1.72, 3.28, 1.87}, {4, 6.50, 1.77, 4.73, 1.89},
    {7, 3.50, 2.88, 0.62, 3.35}, {7, 5.00, 3.03, 1.97, 3.34}, {7, 6.51, 3.13, 3.38, 3.35}, {7, 8.00, 3.18, 4.82, 3.36},
    {10, 5.00, 4.35, 0.65, 4.86}, {10, 6.50, 4.48, 2.02, 4.83}, {10, 8.00, 4.56, 3.44, 4.84}, {10, 9.50, 4.62, 4.88, 4.84}};
const std::vector<StatePoint> kTable3{
    {1, 0.50, 0.20, 0.50, 0.35}, {1, 3.50, 0.41, 3.50, 0.45}, {1, 6.50, 0.44, 6.50, 0.47}, {1, 9.50, 0.46, 9.50, 0.48},
    {4, 0.50, 1.43, 0.50, 1.84}, {4, 3.50, 1.73, 3.50, 1.88}, {4, 6.50, 1.81, 6.50, 1.91}, {4, 9.50, 1.85, 9.50, 1.92},
    {7, 0.50, 2.86, 0.50, 3.36}, {7, 3.50, 3.13, 3.50, 3.35}, {7, 6.50, 3.23, 6.50, 3.37}, {7, 9.50, 3.28, 9.50, 3.39},
    {10, 0.50, 4.32, 0.50, 4.87}, {10, 3.50, 4.57, 3.50, 4.84}, {10, 6.50, 4.66, 6.50, 4.85}, {10, 9.50, 4.72, 9.50, 4.87}};

/// The library's EOS run unless told otherwise (N, steps, Δt, integrator, blocks, seed).
const ktc::EosOptions kDefaults{};

/// The options of a run besides the common ones; the defaults are the library's (kDefaults).
struct EosCli {
  std::string rho_list, e_list, integrator = ktc::to_string(kDefaults.integrator), format = "table";
  ktc::app::TemperatureOptions temps;
  long particles = kDefaults.state.particles, steps = kDefaults.state.steps;
  std::optional<long> equilibration;
  double dt = kDefaults.state.dt;
  std::optional<int> table;  ///< --table 2 | 3 (none: the default, Table 3)
  ktc::EosOptions method;  ///< the description's options (ktc::eos_method(): --blocks)
  std::uint64_t seed = kDefaults.state.seed;
  bool virial = false;
};

/// "rk4 (default) | verlet": the library's spellings, its default marked.
std::string integrator_help() {
  std::string text;
  for (ktc::Integrator i : {ktc::Integrator::rk4, ktc::Integrator::verlet})
    text +=
        (text.empty() ? "" : " | ") + std::string(ktc::to_string(i)) + (i == kDefaults.integrator ? " (default)" : "");
  return text;
}

void add_options(CLI::App& cli, ktc::app::CommonOptions& co, EosCli& o) {
  co.rtol = ktc::virial_series_rel_tol;
  ktc::app::add_common_options(
      cli, co, "relative tolerance of B2, B3 for --virial (default " + ktc::app::help_value(co.rtol) + ")",
      "particle mass (default " + ktc::app::help_value(co.mass) + "; k = 1)");
  ktc::app::option(cli, "--rho", o.rho_list, "number densities N/V (with --T or --E: every density at every T or E)");
  ktc::app::add_temperature_options(cli, o.temps, "temperatures: isokinetic runs (K/N = (D/2) kT)");
  ktc::app::option(cli, "--E", o.e_list, "total energies per particle: isoenergetic runs");
  ktc::app::option(cli, "--table", o.table,
                   "2 or 3: the state points of the paper's Table 2 (isoenergetic) or 3 (isokinetic)");
  ktc::app::option(cli, "--N", o.particles, "particles (default " + std::to_string(o.particles) + ")");
  ktc::app::option(cli, "--steps", o.steps, "production steps (default " + std::to_string(o.steps) + ")");
  ktc::app::option(cli, "--equilibration", o.equilibration, "steps discarded first (default steps/10)");
  ktc::app::option(cli, "--dt", o.dt,
                   "time step (default " + ktc::app::help_value(o.dt) + ktc::app::si_default_help("tau = L (m/E)^1/2") + ")");
  ktc::app::option(cli, "--integrator", o.integrator, integrator_help());
  ktc::app::add_method_options(cli, ktc::eos_method(), o.method);
  ktc::app::option(cli, "--seed", o.seed, "random seed (row k uses seed + k; default " + std::to_string(o.seed) + ")");
  ktc::app::option(cli, "--format", o.format, "table | csv | json");
  cli.add_flag("--virial", o.virial, "add the two- and three-term virial series of PV_pot/N (the paper's Fig. 1)");
  ktc::app::add_units_option(cli, co);
  cli.footer(ktc::potential_help() +
             "\nColumns: rho,N,ensemble,E_pot,E_pot_error,E_kin,PV_pot,PV_pot_error,PV_kin,T,E_total,E_kin_error,"
             "energy_drift,steps,status[,paper_E_pot,paper_E_kin,paper_PV_pot][,PV_pot_2,PV_pot_3,PV_pot_3_error,virial_status].\n"
             "Exit status: 0 ok, 2 bad input, 3 a run failed (see status), 4 a computation failed with no result (reason on stderr).");
}

/// The app's checks of its own options (BadInput); the integrator is the library's to parse.
ktc::Integrator check_options(const CLI::App& cli, const EosCli& o) {
  const bool temperatures = ktc::app::temperatures_given(cli);
  if (temperatures && !o.e_list.empty())
    throw ktc::app::BadInput(ktc::app::temperature_option(cli) + " and --E exclude each other");
  if (o.table && (temperatures || !o.e_list.empty() || !o.rho_list.empty()))
    throw ktc::app::BadInput("--table takes no --rho, --T, --kT or --E");
  if (o.table && *o.table != 2 && *o.table != 3) throw ktc::app::BadInput("--table must be 2 or 3");
  ktc::Integrator integrator{};
  try {
    integrator = ktc::integrator_from_string(o.integrator);
  } catch (const ktc::InvalidArgument& e) {
    throw ktc::app::BadInput(std::string("--integrator: ") + e.what());
  }
  if (o.particles < 2) throw ktc::app::BadInput("--N must be >= 2");
  if (o.steps < o.method.blocks || o.method.blocks < 2) throw ktc::app::BadInput("--steps must be >= --blocks >= 2");
  if (!(o.dt > 0)) throw ktc::app::BadInput("--dt must be > 0");
  return integrator;
}

/// The rows to run: --rho × (--T or --E), or a table of the paper (with its values).
struct StatePoints {
  std::vector<StatePoint> points;
  bool isokinetic = true, with_paper = false;
};

StatePoints state_points(const CLI::App& cli, const EosCli& o, double boltzmann) {
  StatePoints s;
  if (ktc::app::temperatures_given(cli) || !o.e_list.empty()) {
    if (o.rho_list.empty()) throw ktc::app::BadInput(ktc::app::temperature_option(cli) + " or --E needs --rho");
    s.isokinetic = o.e_list.empty();
    const auto rhos = ktc::app::parse_list(o.rho_list, "--rho");
    const auto xs = s.isokinetic ? ktc::app::resolve_temperatures(cli, o.temps, boltzmann, {}) : ktc::app::parse_list(o.e_list, "--E");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double r : rhos)
      for (double x : xs) s.points.push_back({r, x, nan, nan, nan});
  } else if (!o.rho_list.empty()) {
    throw ktc::app::BadInput("--rho needs --T, --kT or --E");
  } else {
    s.isokinetic = o.table.value_or(3) != 2;
    s.points = s.isokinetic ? kTable3 : kTable2;
    s.with_paper = true;
  }
  for (const auto& sp : s.points)
    if (!(sp.rho > 0)) throw ktc::app::BadInput("--rho: densities must be > 0");
  return s;
}

/// The library's options of row k at state point `sp`.
ktc::EosOptions row_options(const EosCli& o, const ktc::app::CommonOptions& co, ktc::Integrator integrator,
                            bool isokinetic, const StatePoint& sp, std::size_t k) {
  ktc::EosOptions r;
  r.state.particles = o.particles;
  r.state.density = sp.rho;
  r.ensemble = isokinetic ? ktc::Ensemble::isokinetic : ktc::Ensemble::isoenergetic;
  if (isokinetic)
    r.state.temperature = sp.x;
  else
    r.energy = sp.x;
  r.integrator = integrator;
  r.state.dt = o.dt;
  r.state.steps = o.steps;
  r.state.equilibration = o.equilibration.value_or(ktc::default_equilibration(o.steps));
  r.blocks = o.method.blocks;
  r.state.seed = ktc::state_point_seed(o.seed, k);
  r.state.mass = co.mass;
  r.state.boltzmann = co.boltzmann();
  return r;
}

/// The row of one run: the simulation's columns, then the paper's and the virial series if asked.
/// The row's status is the worst of its values' (a value is never printed without it, --columns);
/// the series' own is virial_status.
ktc::app::ComputedRow eos_row(const ktc::Potential& pot, const EosCli& o, const ktc::app::CommonOptions& co,
                              const StatePoint& sp, bool with_paper, const ktc::EosResult& r) {
  ktc::VirialState vs;
  if (o.virial) {
    ktc::VirialOptions vo;
    vo.rel_tol = co.rtol;
    vo.boltzmann = co.boltzmann();
    vs = ktc::virial_state(ktc::second_virial(pot, r.run.temperature, vo), ktc::third_virial(pot, r.run.temperature, vo),
                           sp.rho, co.boltzmann());
  }
  ktc::EosResult shown = r;  // the row's status: the worse of the run's and the series' (virial_status)
  shown.run.status = ktc::worst(r.run.status, vs.status);
  std::vector<ktc::app::Cell> row{sp.rho};
  for (ktc::app::Cell& c : ktc::app::method_cells(ktc::eos_method(), shown)) row.push_back(std::move(c));
  if (with_paper) row.insert(row.end(), {sp.paper_pot, sp.paper_kin, sp.paper_pv});
  if (o.virial)
    row.insert(row.end(), {vs.PV_pot_2, vs.PV_pot_3, vs.PV_pot_3_error, std::string(ktc::to_string(vs.status))});
  return {row, shown.run.status};
}

/// The header and columns of the table.
ktc::app::Table eos_table(const ktc::Potential& pot, const EosCli& o, const ktc::app::CommonOptions& co,
                          bool with_paper) {
  ktc::app::Table t;
  t.meta = {{"potential", pot.spec()},          {"units", ktc::app::units_description(co, pot.dim())},
            {"integrator", o.integrator},       {"dt", ktc::format_value(o.dt)},
            {"steps", std::to_string(o.steps)}, {"seed", std::to_string(o.seed)}};
  t.keys = {"rho", "T"};
  t.columns = {"rho"};
  for (const std::string& c : ktc::eos_method().column_names()) t.columns.push_back(c);
  if (with_paper) t.columns.insert(t.columns.end(), {"paper_E_pot", "paper_E_kin", "paper_PV_pot"});
  if (o.virial) t.columns.insert(t.columns.end(), {"PV_pot_2", "PV_pot_3", "PV_pot_3_error", "virial_status"});
  return t;
}

/// The one mode: every state point, one simulation each, in parallel.
int run_eos(const CLI::App& cli, const ktc::Potential& pot, EosCli o, const ktc::app::CommonOptions& co) {
  const auto fmt = ktc::app::parse_format(o.format);
  const ktc::Integrator integrator = check_options(cli, o);
  if (!cli.count("--dt")) o.dt = ktc::app::in_units(o.dt, ktc::app::default_units(co, pot).time, "--dt");
  const StatePoints s = state_points(cli, o, co.boltzmann());
  if (s.with_paper && co.units == "si")
    throw ktc::app::BadInput("--units si needs --rho with --T or --E (the paper's tables are reduced)");
  ktc::app::Table t = eos_table(pot, o, co, s.with_paper);
  const bool ok = ktc::app::parallel_rows(t, "ktc-eos", s.points.size(), co.threads, co.quiet, [&](std::size_t k) {
    const ktc::EosResult r = ktc::md_eos(pot, row_options(o, co, integrator, s.isokinetic, s.points[k], k));
    return eos_row(pot, o, co, s.points[k], s.with_paper, r);
  });
  return ktc::app::finish("ktc-eos", t, fmt, ok, "some runs failed (see the status column)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-eos: equation of state by molecular dynamics, E/N and PV/N as potential + kinetic parts,\n"
               "with block-averaged standard errors. Default: the 16 isokinetic state points of Hoover & Hess (1996)\n"
               "Table 3 (Lucy 2D, N = " + std::to_string(kDefaults.state.particles) + ", " + ktc::to_string(kDefaults.integrator) +
               ", dt = " + ktc::app::help_value(kDefaults.state.dt) + ")."};
  ktc::app::CommonOptions co;
  EosCli o;
  add_options(cli, co, o);
  return ktc::app::run("ktc-eos", cli, argc, argv, [&]() {
    const ktc::Potential pot = ktc::app::resolve_common_options(cli, co);
    return run_eos(cli, pot, o, co);
  });
}
