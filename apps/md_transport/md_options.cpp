// ktc-md-transport's shared options (md_options.hpp).
#include "md_options.hpp"

#include <ktc/core/error.hpp>
#include <ktc/core/seeds.hpp>
#include <ktc/core/suggest.hpp>

#include <algorithm>

namespace mdt {

void add_engine_options(CLI::App& sub, StateOptions& o) {
  ktc::app::option(sub, "--engine", o.engine, "native (default) | lammps: run the same state and method in LAMMPS (lmp)");
  ktc::app::option(sub, "--ranks", o.ranks, "MPI ranks for --engine lammps (mpirun -np; default 1)");
  ktc::app::option(sub, "--lmp", o.lmp, "the LAMMPS executable (default lmp)");
  ktc::app::option(sub, "--lmp-timeout", o.lmp_timeout,
                   "seconds one LAMMPS process may run before it is stopped and the run fails (default " +
                       std::to_string(static_cast<long>(ktc::default_lammps_timeout)) + "; 0: no limit)");
  ktc::app::option(sub, "--lammps-dir", o.lammps_dir, "keep LAMMPS' input and output files in this directory");
}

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
                   "random seed: state point k (shear: run k over state points x rates) uses seed + k times the "
                   "method's seeds per point (its runs, or 2 in enskog; docs/method_reference.md) (default " + std::to_string(o.seed) + ")");
}

void add_state_options(CLI::App& sub, StateOptions& o) {
  ktc::app::add_common_options(sub, o.co, "", "particle mass (default 1; k = 1)");  // no --rtol: a method with a tolerance describes it
  add_run_options(sub, o);
  ktc::app::option(sub, "--elongation", o.elongation, "box Lx/Ly (Ly = Lz; default " + ktc::format_value(o.elongation) + ")");
  ktc::app::option(sub, "--format", o.format, "table | csv | json");
  ktc::app::add_units_option(sub, o.co);
}

ktc::app::DefaultUnits in_run_units(StateOptions& o, const CLI::App& sub, const ktc::Potential& pot) {
  const ktc::app::DefaultUnits u = ktc::app::default_units(o.co, pot);
  if (!sub.count("--dt")) o.dt = ktc::app::in_units(o.dt, u.time, "--dt");
  return u;
}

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

void check_points(const std::vector<StatePoint>& points, const std::function<void(const StatePoint&)>& check) {
  std::vector<std::function<void()>> checks;
  for (const StatePoint& sp : points) checks.emplace_back([&check, &sp] { check(sp); });
  ktc::check_all(checks);
}

ktc::MdState md_state(const StateOptions& o, const StatePoint& sp, std::size_t index, std::uint64_t streams) {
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

void attach_progress(const ktc::TargetRequest& cli, ktc::app::Progress& progress, StepCounter& counter,
                     ktc::MdState& state, ktc::TargetRequest& target) {
  target = cli;
  if (cli.error == 0) state.progress = counter.hook();
  else target.progress = [&progress](const std::string& line) { progress.note(line); };
}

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

}  // namespace mdt
