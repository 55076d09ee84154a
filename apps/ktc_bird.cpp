// ktc-bird: Bird's stochastic estimators of the dilute-gas viscosity (Hoover & Hess 1996, methods 2
// and 3). `ktc-bird equilibrium`: the equilibrium collision chain, η = P/(Γ₁⟨δ²⟩) and the
// analogous κ (expectation: the first Chapman–Enskog values). `ktc-bird shear`: homogeneous shear
// at the rate 2ε̇/Γ₁, η(ε̇) = −P_xy/ε̇ (tends to the converged Boltzmann value as ε̇ → 0).
// Columns (docs/design.md): equilibrium T,eta,eta_error,collisions (then kappa,kappa_error,exact_chi,
// status); shear T,rate,eta,eta_error,collisions (then pxy_over_p,normal_stress,
// relaxation_collisions,block_relaxation_times,exact_chi,status,steps). Rows run in parallel; row k
// uses the seed ktc::state_point_seed(--seed, k), so the output does not depend on --threads.
// Each subcommand's --N, --collisions, --seed (shear's --step) and the common --rtol, --m are its
// description's (ktc/bird/bird_method.hpp: help and defaults); --blocks and --equilibration the app's.
#include "app_support.hpp"
#include "method_options.hpp"
#include "parallel_rows.hpp"
#include "temperatures.hpp"

#include <ktc/bird/bird.hpp>
#include <ktc/bird/bird_method.hpp>
#include <ktc/bird/chi_table.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/seeds.hpp>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace {

/// Hoover & Hess (1996) Table 4: its temperatures (--T's default) and the strain rate of each
/// (shear's default --rate).
const std::vector<double> kTable4T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};
const std::vector<double> kTable4Rate{0.2, 0.1, 0.05, 0.03, 0.01, 0.001, 0.0001};

/// The library's defaults of the equilibrium chain (the shear's own N and collisions: BirdShearOptions{}).
const ktc::BirdEquilibriumMethodOptions kEquilibrium{};

/// The options of a run besides the common ones: each subcommand's described options (its --N,
/// --collisions, --seed; shear's --step) and the app's own, which both subcommands share.
struct BirdCli {
  ktc::app::TemperatureOptions temps;
  std::string rate_list, format = "table";
  std::optional<long> equilibration;
  int blocks = kEquilibrium.estimator.blocks;
  ktc::BirdEquilibriumMethodOptions equilibrium;
  ktc::BirdShearMethodOptions shear;
};

/// --rtol (the χ table's tolerance) and --m among the common options, with the descriptions' help
/// and defaults (the two estimators' agree on them: tests/test_bird_method.cpp).
void add_described_common_options(CLI::App& cli, ktc::app::CommonOptions& co) {
  const auto& method = ktc::bird_equilibrium_method();
  co.rtol = ktc::option_value(*method.option("rtol"), kEquilibrium);
  co.mass = ktc::option_value(*method.option("m"), kEquilibrium);
  ktc::app::add_common_options(cli, co, method.option("rtol")->help + " (default " + ktc::app::help_value(co.rtol) + ")",
                               method.option("m")->help + " (default " + ktc::app::help_value(co.mass) +
                                   "; with --units si in kg)");
}

/// Registers the options and the two subcommands; returns `shear`.
CLI::App* add_options(CLI::App& cli, ktc::app::CommonOptions& co, BirdCli& o) {
  cli.require_subcommand(1);
  cli.fallthrough();
  add_described_common_options(cli, co);
  ktc::app::add_units_option(cli, co);
  ktc::app::add_temperature_options(cli, o.temps, "temperatures: a,b,c | start:stop:n | log:start:stop:n (default: Table 4's)");
  ktc::app::option(cli, "--equilibration", o.equilibration,
                   "collisions discarded first (default: 10 per particle / 10 relaxation times)");
  ktc::app::option(cli, "--blocks", o.blocks,
                   "coarsest blocking level of the standard error (default " + std::to_string(o.blocks) + ")");
  ktc::app::option(cli, "--format", o.format, "table | csv | json");
  auto* eq = cli.add_subcommand("equilibrium", "the equilibrium collision chain (first Chapman-Enskog eta and kappa)");
  ktc::app::add_method_options(*eq, ktc::bird_equilibrium_method(), o.equilibrium);
  auto* sh = cli.add_subcommand("shear", "nonequilibrium homogeneous shear, eta at the strain rate 2 edot / Gamma1");
  ktc::app::option(*sh, "--rate", o.rate_list,
                   "rates 2 edot/Gamma1 (a list: every T at every rate; default: Table 4's rate for each T)");
  ktc::app::add_method_options(*sh, ktc::bird_shear_method(), o.shear);
  cli.footer(ktc::potential_help() +
             "\nColumns: equilibrium T,eta,eta_error,collisions,kappa,kappa_error,exact_chi,status,collision_rate;\n"
             "shear T,rate,eta,eta_error,collisions,pxy_over_p,normal_stress,relaxation_collisions,"
             "block_relaxation_times,exact_chi,status,steps. collisions: those counted (equilibrium: at least\n"
             "--collisions; shear: random, its production steps long enough to expect at least --collisions);\n"
             "steps: shear's, equilibration included.\n"
             "Exit status: 0 ok, 2 bad input, 3 a row is unreliable (see status), 4 a computation failed with no "
             "result (reason on stderr).");
  return sh;
}

/// The rows, (T, rate) pairs: every T at rate 0 (equilibrium); for shear every T at every --rate,
/// or Table 4's rate for each of Table 4's temperatures.
std::vector<std::pair<double, double>> state_rows(bool shear, bool temperatures_given, const std::vector<double>& Ts,
                                                  const std::string& rate_list) {
  std::vector<std::pair<double, double>> rows;
  if (!shear) {
    for (double T : Ts) rows.emplace_back(T, 0.0);
    return rows;
  }
  if (rate_list.empty()) {
    if (temperatures_given && Ts != kTable4T) throw ktc::app::BadInput("--rate is needed unless the temperatures are Table 4's (give --rate, or no --T)");
    for (std::size_t i = 0; i < Ts.size(); ++i) rows.emplace_back(Ts[i], kTable4Rate[i]);
    return rows;
  }
  const auto rates = ktc::app::parse_list(rate_list, "--rate");
  for (double r : rates)
    if (!(r > 0)) throw ktc::app::BadInput("--rate: rates must be > 0");
  for (double T : Ts)
    for (double r : rates) rows.emplace_back(T, r);
  return rows;
}

/// --T or --kT (Table 4's when neither is given), checked.
std::vector<double> temperatures(const CLI::App& cli, const BirdCli& o, const ktc::app::CommonOptions& co) {
  if (co.units == "si" && !ktc::app::temperatures_given(cli))
    throw ktc::app::BadInput("--units si needs --T or --kT (Table 4's temperatures are reduced)");
  return ktc::app::resolve_temperatures(cli, o.temps, co.boltzmann(), kTable4T);
}

/// The app's own checks (before the rows' and the library's).
void check_app_options(const BirdCli& o, bool shear) {
  if (o.equilibration && *o.equilibration < 0) throw ktc::app::BadInput("--equilibration must be >= 0");
  if (shear && !(o.shear.estimator.step > 0)) throw ktc::app::BadInput("--step must be > 0");
}

/// The checked library options of every row: the subcommand's, with --equilibration, --blocks, --m
/// and --units (row k's seed is --seed + k).
ktc::BirdOptions checked_options(const BirdCli& o, const ktc::app::CommonOptions& co, bool shear) {
  ktc::BirdOptions options = shear ? o.shear.estimator.bird : o.equilibrium.estimator;
  options.equilibration = o.equilibration.value_or(ktc::automatic_equilibration);
  options.blocks = o.blocks, options.mass = co.mass, options.boltzmann = co.boltzmann();
  ktc::validate("ktc-bird", options);
  return options;
}

/// One χ table for every row (exact χ outside its energies).
ktc::ChiTable chi_table(const ktc::Potential& pot, const std::vector<double>& Ts, const ktc::app::CommonOptions& co) {
  const auto [t_lo, t_hi] = std::minmax_element(Ts.begin(), Ts.end());
  ktc::ChiTableOptions to;
  to.abs_tol = co.rtol;
  to.threads = co.threads;
  return ktc::bird_chi_table(pot, *t_lo, *t_hi, co.boltzmann(), to);
}

/// The header of either mode's table.
ktc::app::Table bird_table(const ktc::Potential& pot, const ktc::BirdOptions& options, const ktc::app::CommonOptions& co,
                           bool shear, const ktc::ChiTable& table) {
  ktc::app::Table t;
  t.meta = {{"potential", pot.spec()},
            {"method", shear ? "homogeneous shear" : "equilibrium collision chain"},
            {"particles", std::to_string(options.particles)},
            {"seed", std::to_string(options.seed)},
            {"mass", ktc::format_value(co.mass)},
            {"units", ktc::app::units_description(co, pot.dim())},
            {"chi_table_error_bound", ktc::format_value(table.error_bound())},
            {"chi_table_exact_cells", ktc::format_value(table.exact_cell_fraction())}};
  return t;
}

/// Row k's options: the run's, with the seed of state point k (ktc/core/seeds.hpp: --seed + k).
ktc::BirdOptions row_options(const ktc::BirdOptions& options, std::size_t k) {
  ktc::BirdOptions bo = options;
  bo.seed = ktc::state_point_seed(options.seed, k);
  return bo;
}

/// The warning of a run with a row whose status is not ok.
constexpr const char* kUnreliable = "some rows are unreliable (see the status column)";

/// `ktc-bird equilibrium`: the collision chain at every T.
int equilibrium_mode(const ktc::ChiTable& table, const std::vector<std::pair<double, double>>& rows,
                     const ktc::BirdOptions& options, const ktc::app::CommonOptions& co, ktc::app::Table& t,
                     ktc::app::Format fmt) {
  t.columns = ktc::bird_equilibrium_method().column_names();
  const bool ok =
      ktc::app::parallel_rows(t, "ktc-bird", rows.size(), co.threads, co.quiet, [&](std::size_t k) {
        const double T = rows[k].first;
        const ktc::BirdEquilibriumResult r = ktc::bird_equilibrium(table, T, row_options(options, k));
        return ktc::app::ComputedRow{ktc::app::method_cells(ktc::bird_equilibrium_method(), r), r.status};
      });
  return ktc::app::finish("ktc-bird", t, fmt, ok, kUnreliable);
}

/// `ktc-bird shear`: homogeneous shear at every (T, rate).
int shear_mode(const ktc::ChiTable& table, const std::vector<std::pair<double, double>>& rows,
               const ktc::BirdOptions& options, const BirdCli& o, const ktc::app::CommonOptions& co, ktc::app::Table& t,
               ktc::app::Format fmt) {
  t.keys = {"T", "rate"};
  t.columns = ktc::bird_shear_method().column_names();
  const bool ok =
      ktc::app::parallel_rows(t, "ktc-bird", rows.size(), co.threads, co.quiet, [&](std::size_t k) {
        const auto [T, rate] = rows[k];
        ktc::BirdShearOptions so;
        so.bird = row_options(options, k);
        so.step = o.shear.estimator.step;
        const ktc::BirdShearResult r = ktc::bird_shear(table, T, rate, so);
        return ktc::app::ComputedRow{ktc::app::method_cells(ktc::bird_shear_method(), r), r.status};
      });
  return ktc::app::finish("ktc-bird", t, fmt, ok, kUnreliable);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-bird: Bird's stochastic estimators of the dilute-gas shear viscosity (and heat conductivity)\n"
               "by simulated binary collisions. Default: Lucy's 2D potential at the temperatures (and, for shear,\n"
               "the strain rates) of Hoover & Hess (1996) Table 4."};
  ktc::app::CommonOptions co;
  BirdCli o;
  const CLI::App* shear_command = add_options(cli, co, o);
  return ktc::app::run("ktc-bird", cli, argc, argv, [&]() {
    const ktc::Potential pot = ktc::app::resolve_common_options(cli, co);
    const auto fmt = ktc::app::parse_format(o.format);
    const bool shear = shear_command->parsed();
    const std::vector<double> Ts = temperatures(cli, o, co);
    check_app_options(o, shear);
    const std::vector<std::pair<double, double>> rows = state_rows(shear, ktc::app::temperatures_given(cli), Ts, o.rate_list);
    const ktc::BirdOptions options = checked_options(o, co, shear);  // before the χ table (seconds)
    const ktc::ChiTable table = chi_table(pot, Ts, co);
    ktc::app::Table t = bird_table(pot, options, co, shear, table);
    if (shear) return shear_mode(table, rows, options, o, co, t, fmt);
    return equilibrium_mode(table, rows, options, co, t, fmt);
  });
}
