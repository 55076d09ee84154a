// ktc-md-transport: η, κ and D of the dense fluid by molecular dynamics (docs/md_transport.md).
// Subcommands:
//   green-kubo  equilibrium MD, Green–Kubo integrals with a multiple-tau correlator;
//   shear       SLLOD with Lees–Edwards boundaries at --rate LIST, and the zero-rate fit;
//   heat        Müller-Plathe's heat flow between a hot and a cold layer in an elongated box;
//   enskog      Enskog theory with the equivalent hard body from the thermal pressure (MD) and the
//               converged dilute Chapman–Enskog values.
// Every row is one state point (every --rho at every --T); columns begin rho,T,N,eta,eta_error.
// State point k runs on its own seeds, ktc::state_point_seed(--seed, k, streams) (ktc/core/seeds.hpp),
// as Python's element k.
// green-kubo, shear and heat also run in LAMMPS (--engine lammps; ktc/md/lammps/lammps.hpp), same columns.
#include "app_support.hpp"
#include "method_options.hpp"
#include "default_units.hpp"
#include "temperatures.hpp"
#include "threads.hpp"

#include <ktc/dense/enskog.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/seeds.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/core/suggest.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

using ktc::app::BadInput;
using ktc::app::Cell;

/// The options every subcommand shares, their defaults the method's library state (`method`), in
/// reduced units until in_run_units makes them the run's.
struct StateOptions {
  explicit StateOptions(const ktc::MdState& method)
      : rho(method.density), T(method.temperature), particles(method.particles), steps(method.steps), dt(method.dt),
        skin(method.skin), elongation(method.elongation), seed(method.seed) {}
  ktc::app::CommonOptions co;
  double rho, T;  ///< the defaults of --rho and --T (one state point)
  std::string rho_list, format = "table";
  ktc::app::TemperatureOptions temps;
  long particles, steps;
  std::optional<long> equilibration;  ///< default steps/10
  double dt, skin, elongation;
  std::uint64_t seed;
  std::string engine = "native", lmp = "lmp", lammps_dir;
  int ranks = 1;
  double lmp_timeout = ktc::default_lammps_timeout;  ///< --lmp-timeout: seconds per LAMMPS process, 0 none
};

/// --engine lammps|native and the LAMMPS options (green-kubo, shear, heat).
void add_engine_options(CLI::App& sub, StateOptions& o) {
  ktc::app::option(sub, "--engine", o.engine, "native (default) | lammps: run the same state and method in LAMMPS (lmp)");
  ktc::app::option(sub, "--ranks", o.ranks, "MPI ranks for --engine lammps (mpirun -np; default 1)");
  ktc::app::option(sub, "--lmp", o.lmp, "the LAMMPS executable (default lmp)");
  ktc::app::option(sub, "--lmp-timeout", o.lmp_timeout,
                   "seconds one LAMMPS process may run before it is stopped and the run fails (default " +
                       std::to_string(static_cast<long>(ktc::default_lammps_timeout)) + "; 0: no limit)");
  ktc::app::option(sub, "--lammps-dir", o.lammps_dir, "keep LAMMPS' input and output files in this directory");
}

/// True for --engine lammps (checked to be runnable), false for native.
bool use_lammps(const StateOptions& o, ktc::LammpsOptions& lo) {
  lo.executable = o.lmp, lo.ranks = o.ranks, lo.workdir = o.lammps_dir, lo.timeout = o.lmp_timeout;
  ktc::validate("ktc-md-transport", lo);  // with either engine: --ranks or --lmp-timeout is never ignored
  const std::vector<std::string> engines{"native", "lammps"};
  const auto engine = ktc::match_word(o.engine, engines);
  if (!engine) throw BadInput("--engine: " + ktc::quote_input(o.engine) + " " + ktc::unknown_word_reason(o.engine, engines));
  if (*engine == 0) return false;
  if (o.co.units == "si") throw BadInput("--engine lammps runs in LAMMPS' lj units: use --units reduced");
  if (!ktc::lammps_available(lo)) throw BadInput("--engine lammps: `" + o.lmp + "`" + (o.ranks > 1 ? " or mpirun" : "") + " not found (apt-get install lammps)");
  return true;
}

/// The run's state point and length (every subcommand, binary included).
void add_run_options(CLI::App& sub, StateOptions& o) {
  ktc::app::option(sub, "--rho", o.rho_list,
                   "number densities N h^D/V (list; default " + ktc::app::help_value(o.rho) + ktc::app::si_default_help("1/L^D") + ")")
      ->type_name("LIST");
  ktc::app::add_temperature_options(
      sub, o.temps, "temperatures kT/ε (list; default " + ktc::app::help_value(o.T) + ktc::app::si_default_help("E/k_B") + ")");
  ktc::app::option(sub, "--N", o.particles, "particles (default " + std::to_string(o.particles) + ")");
  ktc::app::option(sub, "--steps", o.steps, "production steps (default " + std::to_string(o.steps) + ")");
  ktc::app::option(sub, "--equilibration", o.equilibration, "thermostatted steps first (default steps/10)");
  ktc::app::option(sub, "--dt", o.dt, "time step (default " + ktc::format_value(o.dt) + ktc::app::si_default_help("tau = L (m/E)^1/2") + ")");
  ktc::app::option(sub, "--skin", o.skin, "neighbour-list skin in ranges (default " + ktc::format_value(o.skin) + ")");
  ktc::app::option(sub, "--seed", o.seed,
                   "random seed: state point k (shear: run k over state points x rates) uses seed + k, times the runs of "
                   "green-kubo and binary, times 2 in enskog (default " + std::to_string(o.seed) + ")");
}

void add_state_options(CLI::App& sub, StateOptions& o) {
  ktc::app::add_common_options(sub, o.co, "tolerance of the dilute Chapman–Enskog values (enskog; default 1e-8)",
                               "particle mass (default 1; k = 1)");
  add_run_options(sub, o);
  ktc::app::option(sub, "--elongation", o.elongation, "box Lx/Ly (Ly = Lz; default " + ktc::format_value(o.elongation) + ")");
  ktc::app::option(sub, "--format", o.format, "table | csv | json");
  ktc::app::add_units_option(sub, o.co);
}

struct StatePoint {
  double rho, T;
};

/// The run's units (default_units.hpp), and its time step in them when --dt is not given.
ktc::app::DefaultUnits in_run_units(StateOptions& o, const CLI::App& sub, const ktc::Potential& pot) {
  const ktc::app::DefaultUnits u = ktc::app::default_units(o.co, pot);
  if (!sub.count("--dt")) o.dt = ktc::app::in_units(o.dt, u.time, "--dt");
  return u;
}

/// Every --rho at every --T (or --kT), the defaults in the run's units `u`.
std::vector<StatePoint> state_points(const StateOptions& o, const CLI::App& sub, const ktc::app::DefaultUnits& u) {
  const std::vector<double> rhos =
      sub.count("--rho") ? ktc::app::parse_list(o.rho_list, "--rho") : std::vector<double>{ktc::app::in_units(o.rho, u.density, "--rho")};
  const std::vector<double> Ts = ktc::app::resolve_temperatures(
      sub, o.temps, o.co.boltzmann(),
      ktc::app::temperatures_given(sub) ? std::vector<double>{} : std::vector<double>{ktc::app::in_units(o.T, u.temperature, "--T")});
  std::vector<StatePoint> out;
  for (double r : rhos) {
    if (!(r > 0)) throw BadInput("--rho: " + ktc::format_value(r) + " is not > 0 (every density must be)");
    for (double t : Ts) out.push_back({r, t});
  }
  return out;
}

/// Every state point's refusals before the first run, in one message (ktc::check_all): a time step
/// too long at the last temperature is not heard of after the first point's minutes.
void check_points(const std::vector<StatePoint>& points, const std::function<void(const StatePoint&)>& check) {
  std::vector<std::function<void()>> checks;
  for (const StatePoint& sp : points) checks.emplace_back([&check, &sp] { check(sp); });
  ktc::check_all(checks);
}

/// Counts MD steps across runs and threads into the progress line.
class StepCounter {
 public:
  /// `runs` runs of `per_run` steps each (counted in double: a product of counts may not fit a long).
  StepCounter(ktc::app::Progress& p, double runs, const ktc::MdState& per_run)
      : progress_(p),
        total_(static_cast<long>(std::min(9e18, runs * (static_cast<double>(per_run.equilibration) + static_cast<double>(per_run.steps))))) {}
  std::function<void(long)> hook() {
    return [this](long n) { progress_.steps(done_ += n, total_); };
  }

 private:
  ktc::app::Progress& progress_;
  long total_;
  std::atomic<long> done_{0};
};

/// State point `index`'s state: its seed ktc::state_point_seed(--seed, index, streams), `streams`
/// the seeds one state point takes (Green–Kubo's runs, Enskog's two EOS runs; ktc/core/seeds.hpp).
ktc::MdState md_state(const StateOptions& o, const StatePoint& sp, std::size_t index, std::uint64_t streams = 1) {
  if (o.particles < 2) throw BadInput("--N must be >= 2");
  if (!(o.dt > 0)) throw BadInput("--dt must be > 0");
  ktc::MdState s;
  s.particles = o.particles, s.density = sp.rho, s.temperature = sp.T, s.dt = o.dt, s.steps = o.steps;
  s.equilibration = o.equilibration.value_or(o.steps / 10);
  s.seed = ktc::state_point_seed(o.seed, index, streams), s.mass = o.co.mass, s.skin = o.skin, s.boltzmann = o.co.boltzmann();
  if (!(o.elongation > 0)) throw BadInput("--elongation must be > 0");
  s.elongation = o.elongation;
  ktc::validate("ktc-md-transport", s);  // the library's rules, before any count is multiplied
  return s;
}

std::vector<std::pair<std::string, std::string>> meta(const ktc::Potential& p, const StateOptions& o, const std::string& method) {
  return {{"potential", p.spec()}, {"method", method}, {"engine", o.engine}, {"dt", ktc::format_value(o.dt)},
          {"steps", std::to_string(o.steps)}, {"seed", std::to_string(o.seed)}, {"units", ktc::app::units_description(o.co, p.dim())}};
}

// ---- green-kubo ----------------------------------------------------------------------------

/// The run's signs of life: with a target the errors against it after each round (the request
/// `cli` with its progress hook set), without one the step counter.
void attach_progress(const ktc::TargetRequest& cli, ktc::app::Progress& progress, StepCounter& counter,
                     ktc::MdState& state, ktc::TargetRequest& target) {
  target = cli;
  if (cli.error == 0) state.progress = counter.hook();
  else target.progress = [&progress](const std::string& line) { progress.note(line); };
}

/// --target-error and --max-steps on a method's subcommand (defaults: the library's TargetRequest).
void add_target_options(CLI::App& sub, ktc::TargetRequest& t, const std::string& what) {
  CLI::Option* target = ktc::app::option(
      sub, "--target-error", t.error,
      "relative error to reach for " + what + ": blocks are added until every error <= it·|value| (default " +
          ktc::format_value(ktc::TargetRequest{}.error) + ": no target, the run is --steps long); exit 3 when not reached");
  ktc::app::option(sub, "--max-steps", t.max_steps,
                   "with --target-error: the production steps, over all runs, it may take (default " +
                       std::to_string(ktc::TargetRequest{}.max_steps) + ")")
      ->needs(target);
  sub.add_option("--target-coefficients", t.coefficients,
                 "with --target-error: the coefficients it applies to (list; default all: " + what + ")")
      ->delimiter(',')
      ->needs(target);
}

/// green-kubo's options: the method's (ktc::green_kubo_method(), bound into `method`) and the app's.
struct GkOptions {
  ktc::GreenKuboOptions method;
  bool no_diffusion = false;
  std::string running;
  ktc::TargetRequest target;
};

/// --running's file, opened before the computation so that a bad path fails at once.
std::ofstream open_running(const std::string& file) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw BadInput("--running: cannot write " + file + " (" + std::strerror(errno) + ")");
  out.precision(10);
  out << "rho,T,t,eta,eta_error,kappa,kappa_error,D,D_error,eta_acf,kappa_acf,vacf\n";
  return out;
}

void write_running(std::ofstream& out, const StatePoint& sp, const ktc::GreenKuboResult& r) {
  for (std::size_t k = 0; k < r.eta_t.t.size(); ++k) {
    const bool d = !r.D_t.t.empty();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out << sp.rho << ',' << sp.T << ',' << r.eta_t.t[k] << ',' << r.eta_t.integral[k] << ',' << r.eta_t.integral_error[k] << ','
        << r.kappa_t.integral[k] << ',' << r.kappa_t.integral_error[k] << ',' << (d ? r.D_t.integral[k] : nan) << ','
        << (d ? r.D_t.integral_error[k] : nan) << ',' << r.eta_t.acf[k] << ',' << r.kappa_t.acf[k] << ',' << (d ? r.D_t.acf[k] : nan) << '\n';
  }
}

/// The options of the Green–Kubo run at `sp` (its progress attached by the caller).
/// State point k's options (its seeds: ktc::state_point_seed over the runs).
ktc::GreenKuboOptions gk_options(const StateOptions& o, const GkOptions& g, const StatePoint& sp, std::size_t k, bool lammps) {
  ktc::GreenKuboOptions opt = g.method;  // runs: not the thread count (the result depends on the seed and the options only)
  opt.state = md_state(o, sp, k, static_cast<std::uint64_t>(g.method.runs));
  opt.target = g.target;
  opt.threads = o.co.threads, opt.diffusion = !g.no_diffusion && !lammps;
  return opt;
}

int green_kubo_main(StateOptions o, GkOptions g, const CLI::App& sub) {
  const ktc::Potential pot = ktc::app::resolve_common_options(sub, o.co);
  const auto fmt = ktc::app::parse_format(o.format);
  const ktc::app::DefaultUnits units = in_run_units(o, sub, pot);
  if (!sub.count("--t-max")) g.method.t_max = ktc::app::in_units(g.method.t_max, units.time, "--t-max");
  const std::vector<StatePoint> points = state_points(o, sub, units);
  ktc::LammpsOptions lo;
  const bool lammps = use_lammps(o, lo);
  if (!lammps) check_points(points, [&](const StatePoint& sp) { ktc::validate_green_kubo(gk_options(o, g, sp, 0, lammps), pot); });
  ktc::app::Table t;
  t.meta = meta(pot, o, "green-kubo");
  t.meta.insert(t.meta.begin() + 4, {"t_max", ktc::format_value(g.method.t_max)});  // after dt
  t.keys = {"rho", "T", "N"};
  t.columns = {"rho", "T"};
  for (const std::string& c : ktc::green_kubo_method().description.column_names()) t.columns.push_back(c);
  ktc::app::Outcome outcome;
  std::optional<std::ofstream> running;
  if (!g.running.empty()) running = open_running(g.running);
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size()), ktc::app::progress_wanted(o.co.quiet));
  StepCounter counter(progress, static_cast<double>(points.size()) * g.method.runs, md_state(o, points.front(), 0));
  for (std::size_t k = 0; k < points.size(); ++k) {
    ktc::GreenKuboOptions opt = gk_options(o, g, points[k], k, lammps);
    attach_progress(g.target, progress, counter, opt.state, opt.target);
    const ktc::GreenKuboResult r = lammps ? ktc::lammps_green_kubo(pot, opt, lo) : ktc::green_kubo(pot, opt);
    outcome.add(r.run.status, r.run.reason);
    std::vector<Cell> row{points[k].rho, points[k].T};
    for (Cell& c : ktc::app::method_cells(ktc::green_kubo_method().description, r)) row.push_back(std::move(c));
    t.rows.push_back(std::move(row));
    if (running) write_running(*running, points[k], r);
  }
  ktc::app::print(t, fmt);  // the table first: it is not lost when the side file fails
  if (running && !running->flush()) ktc::app::fail_write("--running " + g.running);  // then no warning line
  return ktc::app::conclude("ktc-md-transport", outcome.ok, outcome.warning());
}

// ---- shear ---------------------------------------------------------------------------------

struct ShearCli {
  std::string rates = "0.1,0.2,0.4", thermostat = ktc::to_string(ktc::SllodOptions{}.thermostat);
  int blocks = ktc::SllodOptions{}.blocks;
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

std::vector<Cell> shear_row(const StatePoint& sp, const ktc::SllodResult& r, bool lammps) {
  return {sp.rho, sp.T, r.particles, r.eta, r.eta_error, r.rate, std::string(lammps ? "lammps-deform" : "sllod"), std::numeric_limits<double>::quiet_NaN(),
          r.N1, r.N1_error, r.N2, r.N2_error, r.run.temperature, r.PV_pot, r.run.momentum, r.run.steps,
          std::string(ktc::to_string(r.run.status)), std::string(ktc::stop_name(r.target))};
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

int shear_main(StateOptions o, const ShearCli& c, const CLI::App& sub) {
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
  t.columns = {"rho", "T", "N", "eta", "eta_error", "rate", "kind", "chi2_dof", "N1", "N1_error", "N2", "N2_error", "T_measured",
               "PV_pot", "momentum", "steps", "status", "stop"};
  ktc::app::Outcome outcome;
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size() * rates.size()), ktc::app::progress_wanted(o.co.quiet));
  const ktc::MdState first = md_state(o, points.front(), 0);
  StepCounter counter(progress, static_cast<double>(points.size() * rates.size()), first);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const StatePoint& sp = points[p];
    std::vector<ktc::SllodResult> res(rates.size());
    // A failed LAMMPS run stops its siblings (the loop's stop flag); the first failure is reported.
    ktc::parallel_for(rates.size(), o.co.threads, [&](std::size_t k, const std::atomic<bool>& stop) {
      ktc::SllodOptions so;
      so.state = md_state(o, sp, p * rates.size() + k);  // the run's index over (state point, rate)
      so.rate = rates[k], so.thermostat = th, so.blocks = c.blocks;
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
    const double nan = std::numeric_limits<double>::quiet_NaN();
    t.rows.push_back({sp.rho, sp.T, o.particles, f.eta0, f.eta0_error, 0.0, std::string("zero-rate-fit"), f.chi2_per_dof, nan,
                      nan, nan, nan, nan, nan, nan, 0L, std::string(ktc::to_string(f.status)), std::string("fit")});
    outcome.add(f.status, "zero-rate fit: chi2/dof " + ktc::format_value(f.chi2_per_dof));
  }
  return ktc::app::finish("ktc-md-transport", t, fmt, outcome.ok, outcome.warning());
}

// ---- heat ----------------------------------------------------------------------------------

struct HeatCli {
  int slabs = ktc::HeatFlowOptions{}.slabs, blocks = ktc::HeatFlowOptions{}.blocks;
  long swap_every = ktc::HeatFlowOptions{}.swap_every;
  ktc::TargetRequest target;
};

int heat_main(StateOptions o, const HeatCli& c, const CLI::App& sub) {
  const ktc::Potential pot = ktc::app::resolve_common_options(sub, o.co);
  const auto fmt = ktc::app::parse_format(o.format);
  const std::vector<StatePoint> points = state_points(o, sub, in_run_units(o, sub, pot));
  ktc::LammpsOptions lo;
  const bool lammps = use_lammps(o, lo);
  if (!lammps) check_points(points, [&](const StatePoint& sp) { ktc::validate_run("heat_flow", md_state(o, sp, 0), pot); });
  ktc::app::Table t;
  t.meta = meta(pot, o, "heat (Muller-Plathe)");
  t.meta.push_back({"elongation", ktc::format_value(o.elongation)});
  t.keys = {"rho", "T", "N"};
  t.columns = {"rho", "T", "N", "eta", "eta_error", "kappa", "kappa_error", "flux", "flux_error", "gradient", "gradient_error",
               "T_hot", "T_cold", "T_measured", "swaps", "energy_drift", "steps", "status", "stop"};
  std::vector<std::vector<Cell>> rows(points.size());
  std::vector<std::string> reasons(points.size());
  std::vector<ktc::Status> statuses(points.size(), ktc::Status::ok);
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size()), ktc::app::progress_wanted(o.co.quiet));
  const ktc::MdState first = md_state(o, points.front(), 0);
  StepCounter counter(progress, static_cast<double>(points.size()), first);
  // A failed LAMMPS run stops its siblings (the loop's stop flag); the first failure is reported.
  ktc::parallel_for(points.size(), o.co.threads, [&](std::size_t k, const std::atomic<bool>& stop) {
    ktc::HeatFlowOptions h;
    h.state = md_state(o, points[k], k);
    h.slabs = c.slabs, h.swap_every = c.swap_every, h.blocks = c.blocks;
    attach_progress(c.target, progress, counter, h.state, h.target);
    ktc::LammpsOptions lk = lo;
    lk.cancel = &stop;
    if (!lk.workdir.empty()) lk.workdir += "/point" + std::to_string(k);
    const ktc::HeatFlowResult r = lammps ? ktc::lammps_heat_flow(pot, h, lk) : ktc::heat_flow(pot, h);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    reasons[k] = r.run.reason;
    statuses[k] = r.run.status;
    rows[k] = {points[k].rho, points[k].T, r.particles, nan, nan, r.kappa, r.kappa_error, r.flux, r.flux_error, r.gradient,
               r.gradient_error, r.T_hot, r.T_cold, r.run.temperature, r.swaps, r.run.energy_drift, r.run.steps,
               std::string(ktc::to_string(r.run.status)), std::string(ktc::stop_name(r.target))};
  });
  t.rows = rows;
  ktc::app::Outcome outcome;
  for (std::size_t k = 0; k < points.size(); ++k) outcome.add(statuses[k], reasons[k]);
  return ktc::app::finish("ktc-md-transport", t, fmt, outcome.ok, outcome.warning());
}

// ---- enskog --------------------------------------------------------------------------------

struct EnskogCli {
  double dT = 0.25;  ///< relative temperature step of the thermal-pressure difference
};

/// (1/ρk)(∂P/∂T)_V = 1 + (1/k) ∂(PV_pot/N)/∂T by a central difference of two isokinetic MD runs.
std::pair<double, double> thermal_pressure_ratio(const ktc::Potential& pot, const ktc::MdState& s, double rel) {
  double pv[2], err[2];
  for (int k = 0; k < 2; ++k) {
    ktc::EosOptions m;
    m.state = s;
    m.state.temperature = s.temperature * (1 + (k ? rel : -rel)), m.state.seed = s.seed + static_cast<std::uint64_t>(k);
    m.integrator = ktc::Integrator::verlet;
    const ktc::EosResult r = ktc::molecular_dynamics(pot, m);
    pv[k] = r.PV_pot, err[k] = r.PV_pot_error;
  }
  const double h = 2 * rel * s.temperature * s.boltzmann;  // k ΔT
  return {1 + (pv[1] - pv[0]) / h, std::hypot(err[0], err[1]) / h};
}

int enskog_main(StateOptions o, const EnskogCli& c, const CLI::App& sub) {
  const ktc::Potential pot = ktc::app::resolve_common_options(sub, o.co);
  const auto fmt = ktc::app::parse_format(o.format);
  if (!(c.dT > 0 && c.dT < 1)) throw BadInput("--dT must be in (0, 1)");
  const std::vector<StatePoint> points = state_points(o, sub, in_run_units(o, sub, pot));
  ktc::app::Table t;
  t.meta = meta(pot, o, "enskog");
  t.keys = {"rho", "T", "N"};
  t.columns = {"rho", "T", "N", "eta", "eta_error", "kappa", "kappa_error", "D", "D_error", "eta0", "kappa0", "D0", "sigma",
               "packing", "chi", "thermal_pressure_ratio", "thermal_pressure_error", "status"};
  std::vector<std::vector<Cell>> rows(points.size());
  std::vector<char> ok(points.size(), 1);
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size()), ktc::app::progress_wanted(o.co.quiet));
  ktc::parallel_for(points.size(), o.co.threads, [&](std::size_t k) {
    const StatePoint& sp = points[k];
    ktc::CollisionOptions copt;
    copt.rel_tol = o.co.rtol, copt.mass = o.co.mass, copt.boltzmann = o.co.boltzmann();
    const ktc::SonineTransportResult st = ktc::sonine_transport(pot, sp.T, ktc::max_sonine_order, 1e-6, copt);
    const ktc::SonineValue e0 = ktc::sonine_value(st.eta), k0 = ktc::sonine_value(st.kappa), d0 = ktc::sonine_value(st.nD);
    const double D0 = d0.value / sp.rho;
    const auto [ratio, ratio_error] = thermal_pressure_ratio(pot, md_state(o, sp, k, 2), c.dT);
    const ktc::EquivalentHardBody h = ktc::equivalent_hard_body(pot.dim(), sp.rho, ratio);
    // The thermal-pressure error carried through the hard body (half the spread at ±1σ).
    const ktc::EquivalentHardBody hi = ktc::equivalent_hard_body(pot.dim(), sp.rho, ratio + ratio_error),
                                  lo = ktc::equivalent_hard_body(pot.dim(), sp.rho, ratio - ratio_error);
    auto err = [](double a, double b, double x0, double dx0, double ratio0) { return 0.5 * std::abs(a - b) * x0 + dx0 * ratio0; };
    ok[k] = h.status == ktc::Status::ok && e0.converged && k0.converged && d0.converged;
    rows[k] = {sp.rho, sp.T, o.particles, e0.value * h.ratios.eta, err(hi.ratios.eta, lo.ratios.eta, e0.value, e0.error, h.ratios.eta),
               k0.value * h.ratios.kappa, err(hi.ratios.kappa, lo.ratios.kappa, k0.value, k0.error, h.ratios.kappa),
               D0 * h.ratios.D, err(hi.ratios.D, lo.ratios.D, D0, d0.error / sp.rho, h.ratios.D), e0.value, k0.value, D0,
               h.sigma, h.packing, h.chi,
               ratio, ratio_error, std::string(ktc::to_string(h.status == ktc::Status::ok ? st.status : h.status))};
    progress.row_done();
  });
  t.rows = rows;
  bool all = true;
  for (char x : ok) all = all && x;
  return ktc::app::finish("ktc-md-transport", t, fmt, all,
                          "some rows have no equivalent hard body or an unconverged dilute value (see the status column)");
}

}  // namespace

// ---- binary --------------------------------------------------------------------------------

/// A two-species mixture (ktc/mixture/mixture_spec.hpp) and the Green–Kubo options of `binary`.
struct BinaryCli {
  std::vector<std::string> species, pairs;
  std::string rule = "none", x = "0.5,0.5";
  int dim = ktc::default_mixture_dim;
  GkOptions gk;
};

/// The state options a mixture takes (no --potential, --h, --m: the species carry them).
void add_binary_options(CLI::App& sub, StateOptions& o, BinaryCli& b) {
  sub.add_option("--species", b.species, "a species NAME=POTENTIAL[;m=MASS] (exactly two; see ktc-mixture)")->required()->type_name("SPEC");
  sub.add_option("--pair", b.pairs, "the unlike potential NAME-NAME=POTENTIAL (else --rule)")->type_name("SPEC");
  ktc::app::option(sub, "--rule", b.rule, "none (default) | lorentz-berthelot | mean-range | mean-kernel");
  ktc::app::option(sub, "--x", b.x, "mole fractions x1,x2 (default 0.5,0.5; the counts are round(x N), each >= 1)");
  ktc::app::option(sub, "--dim", b.dim, "dimension of species specs without dim= (default 2)");
  add_run_options(sub, o);
  ktc::app::add_threads_option(sub, o.co.threads);
  ktc::app::option(sub, "--format", o.format, "table | csv | json");
  sub.add_flag("--quiet", o.co.quiet, "no progress line");
  ktc::app::add_method_options(sub, ktc::green_kubo_method().description, b.gk.method);  // green_kubo_binary takes GreenKuboOptions
  sub.add_flag("--no-diffusion", b.gk.no_diffusion, "skip the species' self-diffusion (VACF)");
}

int binary_main(const StateOptions& o, const BinaryCli& b, const CLI::App& sub) {
  const ktc::Mixture mix = ktc::parse_mixture(b.species, b.pairs, b.rule, b.dim);
  if (mix.size() != 2) throw BadInput("--species: binary takes exactly two species, not " + std::to_string(mix.size()));
  ktc::app::check_species_scales(mix, o.co);  // reduced units: SI-sized species are refused
  const std::vector<double> x = ktc::app::parse_list(b.x, "--x");
  ktc::check_mole_fractions("ktc-md-transport binary", x, mix.size());
  ktc::validate_threads("--threads", o.co.threads);
  const auto fmt = ktc::app::parse_format(o.format);
  const std::vector<StatePoint> points = state_points(o, sub, ktc::app::DefaultUnits{});  // reduced units only
  const ktc::PairTable table = ktc::pair_table(mix);
  const ktc::MdMixture counts = ktc::md_mixture(mix, x, o.particles);
  const std::string A = mix.species(0).name, B = mix.species(1).name;
  ktc::app::Table t;
  t.meta = {{"species " + A, mix.species(0).potential.spec() + "; m=" + ktc::format_value(mix.mass(0))},
            {"species " + B, mix.species(1).potential.spec() + "; m=" + ktc::format_value(mix.mass(1))},
            {"pair " + A + "-" + B, mix.pair(0, 1).spec()}, {"method", "green-kubo binary"}, {"dt", ktc::format_value(o.dt)},
            {"steps", std::to_string(o.steps)}, {"seed", std::to_string(o.seed)}, {"units", ktc::app::units_description(o.co, mix.dim())}};
  t.columns = {"rho", "T", "N"};
  t.keys = t.columns;
  for (const ktc::NamedValue& n : ktc::binary_columns(ktc::BinaryGreenKuboResult{}, A, B)) t.columns.push_back(n.name);
  t.columns.emplace_back("status");
  ktc::app::Outcome outcome;
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size()), ktc::app::progress_wanted(o.co.quiet));
  StepCounter counter(progress, static_cast<double>(points.size()) * b.gk.method.runs, md_state(o, points.front(), 0));
  for (std::size_t k = 0; k < points.size(); ++k) {
    const StatePoint& sp = points[k];
    ktc::GreenKuboOptions opt = b.gk.method;
    opt.state = md_state(o, sp, k, static_cast<std::uint64_t>(b.gk.method.runs));
    opt.threads = o.co.threads, opt.diffusion = !b.gk.no_diffusion;
    opt.state.progress = counter.hook();
    const ktc::BinaryGreenKuboResult r = ktc::green_kubo_binary(table, counts, opt);
    outcome.add(r.run.status, r.run.reason);
    std::vector<ktc::app::Cell> row{sp.rho, sp.T, r.particles};
    for (const ktc::NamedValue& n : ktc::binary_columns(r, A, B))
      n.count ? row.emplace_back(static_cast<long>(n.value)) : row.emplace_back(n.value);
    row.emplace_back(std::string(ktc::to_string(r.run.status)));
    t.rows.push_back(std::move(row));
  }
  return ktc::app::finish("ktc-md-transport", t, fmt, outcome.ok, outcome.warning());
}

int main(int argc, char** argv) {
  CLI::App cli{"ktc-md-transport: shear viscosity, heat conductivity and self-diffusion of the dense fluid by molecular\n"
               "dynamics (Lucy 2D by default; units h = m = ε = k = 1), with standard errors."};
  cli.require_subcommand(1);
  StateOptions gs(ktc::GreenKuboOptions{}.state), ss(ktc::SllodOptions{}.state), es(ktc::MdState{});
  GkOptions g;
  ShearCli sc;
  EnskogCli ec;
  CLI::App* gk = cli.add_subcommand("green-kubo", "equilibrium MD and the Green-Kubo integrals (eta, kappa, D)");
  add_state_options(*gk, gs);
  ktc::app::add_method_options(*gk, ktc::green_kubo_method().description, g.method);
  gk->add_flag("--no-diffusion", g.no_diffusion, "skip the VACF and MSD");
  add_target_options(*gk, g.target, "eta and kappa");
  ktc::app::option(*gk, "--running", g.running, "write the running integrals against the cut-off time to this csv file");
  CLI::App* sh = cli.add_subcommand("shear", "SLLOD shear flow with Lees-Edwards boundaries: eta(rate), N1, N2, zero-rate fit");
  add_state_options(*sh, ss);
  ktc::app::option(*sh, "--rate", sc.rates, "shear rates (list; default " + sc.rates + ktc::app::si_default_help("1/tau") + ")");
  ktc::app::option(*sh, "--thermostat", sc.thermostat, "gaussian (default) | rescale");
  ktc::app::option(*sh, "--blocks", sc.blocks, "coarsest blocking level of the errors (default " + std::to_string(sc.blocks) + ")");
  add_target_options(*sh, sc.target, "eta");
  ktc::app::option(*sh, "--fit-exponent", sc.exponent, "zero-rate fit eta0 + a rate^e (default e = 1)");
  add_engine_options(*gk, gs);
  add_engine_options(*sh, ss);
  StateOptions hs(ktc::HeatFlowOptions{}.state);
  HeatCli hc;
  CLI::App* he = cli.add_subcommand("heat", "heat flow between a hot and a cold layer (Muller-Plathe exchange): kappa");
  add_state_options(*he, hs);
  ktc::app::option(*he, "--slabs", hc.slabs, "layers across x (even, >= 12; default " + std::to_string(hc.slabs) + ")");
  ktc::app::option(*he, "--swap-every", hc.swap_every, "steps between velocity exchanges (default " + std::to_string(hc.swap_every) + ")");
  ktc::app::option(*he, "--blocks", hc.blocks, "coarsest blocking level of the errors (default " + std::to_string(hc.blocks) + ")");
  add_target_options(*he, hc.target, "kappa");
  add_engine_options(*he, hs);
  CLI::App* en = cli.add_subcommand("enskog", "Enskog theory with the hard body of the same thermal pressure (MD)");
  add_state_options(*en, es);
  ktc::app::option(*en, "--dT", ec.dT, "relative temperature step of the thermal pressure (default 0.25)");
  es.co.rtol = 1e-8;
  StateOptions bs(ktc::GreenKuboOptions{}.state);
  BinaryCli bc;
  CLI::App* bi = cli.add_subcommand("binary", "a two-species mixture by Green-Kubo: Maxwell-Stefan D12 (interdiffusion), eta, kappa (at zero diffusion flux), D of each species");
  add_binary_options(*bi, bs, bc);
  cli.footer(ktc::potential_help() + "\nExit status: 0 ok, 2 bad input, 3 a run failed (see status), 4 a computation failed with no result (reason on stderr).");
  return ktc::app::run("ktc-md-transport", cli, argc, argv, [&]() {
    if (gk->parsed()) return green_kubo_main(gs, g, *gk);
    if (sh->parsed()) return shear_main(ss, sc, *sh);
    if (he->parsed()) return heat_main(hs, hc, *he);
    if (bi->parsed()) return binary_main(bs, bc, *bi);
    return enskog_main(es, ec, *en);
  });
}
