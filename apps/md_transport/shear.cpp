// ktc-md-transport shear: SLLOD at every --rate, and the zero-rate fit (docs/md_transport.md).
#include "md_options.hpp"
#include "method_options.hpp"

#include <ktc/core/parallel.hpp>
#include <ktc/core/suggest.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/md/sllod_method.hpp>

#include <limits>
#include <memory>

namespace mdt {
namespace {

struct ShearCli {
  std::string rates = "0.1,0.2,0.4", thermostat = ktc::to_string(ktc::SllodOptions{}.thermostat);
  ktc::SllodOptions method;  ///< the description's options (ktc::sllod_method())
  double exponent = 1;
  ktc::TargetRequest target;
};

/// --thermostat: the library's spellings; `none` (Newton, the SLLOD fluid heats) is the library's
/// and Python's, not this app's.
ktc::Thermostat parse_thermostat(const std::string& s) {
  const std::vector<std::string> words{ktc::to_string(ktc::Thermostat::gaussian), ktc::to_string(ktc::Thermostat::rescale)};
  if (const auto i = ktc::match_word(s, words)) return ktc::thermostat_from_string(words[*i]);
  throw BadInput("--thermostat: " + ktc::quote_input(s) + " " + ktc::unknown_word_reason(s, words));
}

/// A run's row: rho, T, the description's columns (ktc::sllod_method()), kind, chi2_dof.
std::vector<Cell> shear_row(const StatePoint& sp, const ktc::SllodResult& r, bool lammps) {
  std::vector<Cell> row{sp.rho, sp.T};
  for (Cell& c : ktc::app::method_cells(ktc::sllod_method(), r)) row.push_back(std::move(c));
  row.emplace_back(std::string(lammps ? "lammps-deform" : "sllod"));
  row.emplace_back(std::numeric_limits<double>::quiet_NaN());
  return row;
}

/// The zero-rate fit's row in the same columns: eta0 at rate 0, the fit's status, NaN elsewhere.
std::vector<Cell> fit_row(const StatePoint& sp, long particles, const ktc::ZeroRateFitResult& f) {
  std::vector<Cell> row{sp.rho, sp.T};
  for (const std::string& name : ktc::sllod_method().column_names()) {
    if (name == "N") row.emplace_back(particles);
    else if (name == "eta") row.emplace_back(f.eta0);
    else if (name == "eta_error") row.emplace_back(f.eta0_error);
    else if (name == "rate") row.emplace_back(0.0);
    else if (name == "steps") row.emplace_back(0L);
    else if (name == "status") row.emplace_back(std::string(ktc::to_string(f.status)));
    else if (name == "stop") row.emplace_back(std::string("fit"));
    else row.emplace_back(std::numeric_limits<double>::quiet_NaN());
  }
  row.emplace_back(std::string("zero-rate-fit"));
  row.emplace_back(f.chi2_dof);
  return row;
}

/// --rate, or its default in the run's units `u`; each > 0.
std::vector<double> shear_rates(const ShearCli& c, const CLI::App& sub, const ktc::app::DefaultUnits& u) {
  std::vector<double> rates = ktc::app::parse_list(c.rates, "--rate");
  for (double& r : rates) {
    if (!(r > 0)) throw BadInput("--rate: rates must be > 0");
    if (!sub.count("--rate")) r = ktc::app::in_units(r, u.rate, "--rate");
  }
  return rates;
}

int shear_main(StateOptions& o, const ShearCli& c, const CLI::App& sub) {
  const ktc::Potential pot = ktc::app::resolve_common_options(sub, o.co);
  const auto fmt = ktc::app::parse_format(o.format);
  const ktc::app::DefaultUnits units = in_run_units(o, sub, pot);
  const std::vector<StatePoint> points = state_points(o, sub, units);
  const std::vector<double> rates = shear_rates(c, sub, units);
  const ktc::Thermostat th = parse_thermostat(c.thermostat);
  ktc::LammpsOptions lo;
  const bool lammps = use_lammps(o, lo);
  if (lammps && th != ktc::Thermostat::gaussian) throw BadInput("--engine lammps thermostats by Nose-Hoover; --thermostat applies to native");
  if (!lammps) check_points(points, [&](const StatePoint& sp) { ktc::validate_run("sllod_shear", md_state(o, sp, 0), pot); });
  ktc::app::Table t;
  t.meta = meta(pot, o, "shear");
  t.meta.push_back({"thermostat", c.thermostat});
  t.keys = {"rho", "T", "N", "rate", "kind"};
  t.columns = {"rho", "T"};
  for (const std::string& name : ktc::sllod_method().column_names()) t.columns.push_back(name);
  t.columns.insert(t.columns.end(), {"kind", "chi2_dof"});
  ktc::app::Outcome outcome;
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size() * rates.size()), ktc::app::progress_wanted(o.co.quiet));
  const ktc::MdState first = md_state(o, points.front(), 0);
  StepCounter counter(progress, static_cast<double>(points.size() * rates.size()), first);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const StatePoint& sp = points[p];
    std::vector<ktc::SllodResult> res(rates.size());
    // A failed LAMMPS run stops its siblings (the loop's stop flag); the first failure is reported.
    ktc::parallel_for(rates.size(), o.co.threads, [&](std::size_t k, const std::atomic<bool>& stop) {
      ktc::SllodOptions so = c.method;
      so.state = md_state(o, sp, p * rates.size() + k);  // the run's index over (state point, rate)
      so.rate = rates[k], so.thermostat = th;
      attach_progress(c.target, progress, counter, so.state, so.target);
      ktc::LammpsOptions lk = lo;
      lk.cancel = &stop;
      if (!lk.workdir.empty()) lk.workdir += "/rate" + std::to_string(k);
      res[k] = lammps ? ktc::lammps_shear(pot, so, lk) : ktc::sllod_shear(pot, so);
    });
    bool all = true;
    for (const auto& r : res) {
      outcome.add(r.run.status, r.run.reason);
      all = all && r.run.status == ktc::Status::ok;
      t.rows.push_back(shear_row(sp, r, lammps));
    }
    if (rates.size() < 2 || !all) continue;  // no zero-rate fit through a failed run
    const ktc::ZeroRateFitResult f = ktc::zero_rate_viscosity(res, c.exponent);
    t.rows.push_back(fit_row(sp, o.particles, f));
    outcome.add(f.status, "zero-rate fit: chi2/dof " + ktc::format_value(f.chi2_dof));
  }
  return ktc::app::finish("ktc-md-transport", t, fmt, outcome.ok, outcome.warning());
}

struct ShearCommand {
  StateOptions state{ktc::SllodOptions{}.state};
  ShearCli cli;
};

}  // namespace

Subcommand add_shear(CLI::App& cli) {
  auto c = std::make_shared<ShearCommand>();
  ShearCli& sc = c->cli;
  CLI::App* sh = cli.add_subcommand("shear", "SLLOD shear flow with Lees-Edwards boundaries: eta(rate), N1, N2, zero-rate fit");
  add_state_options(*sh, c->state);
  ktc::app::option(*sh, "--rate", sc.rates, "shear rates (list; default " + sc.rates + ktc::app::si_default_help("1/tau") + ")");
  ktc::app::option(*sh, "--thermostat", sc.thermostat, "gaussian (default) | rescale");
  ktc::app::add_method_options(*sh, ktc::sllod_method(), sc.method);
  add_target_options(*sh, sc.target, "eta");
  ktc::app::option(*sh, "--fit-exponent", sc.exponent, "zero-rate fit eta0 + a rate^e (default e = 1)");
  add_engine_options(*sh, c->state);
  return {sh, [c, sh] { return shear_main(c->state, c->cli, *sh); }};
}

}  // namespace mdt
