#pragma once
// ktc-md-transport's shared options (docs/md_transport.md): the state point, the run's length and
// units, the engine, the target error, the progress line — what every subcommand takes.
#include "app_support.hpp"
#include "default_units.hpp"
#include "progress.hpp"
#include "temperatures.hpp"

#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>
#include <ktc/potential/potential.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mdt {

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
void add_engine_options(CLI::App& sub, StateOptions& o);

/// True for --engine lammps (checked to be runnable), false for native.
bool use_lammps(const StateOptions& o, ktc::LammpsOptions& lo);

/// The run's state point and length (every subcommand, binary included).
void add_run_options(CLI::App& sub, StateOptions& o);

void add_state_options(CLI::App& sub, StateOptions& o);

struct StatePoint {
  double rho, T;
};

/// The run's units (default_units.hpp), and its time step in them when --dt is not given.
ktc::app::DefaultUnits in_run_units(StateOptions& o, const CLI::App& sub, const ktc::Potential& pot);

/// Every --rho at every --T (or --kT), the defaults in the run's units `u`.
std::vector<StatePoint> state_points(const StateOptions& o, const CLI::App& sub, const ktc::app::DefaultUnits& u);

/// Every state point's refusals before the first run, in one message (ktc::check_all): a time step
/// too long at the last temperature is not heard of after the first point's minutes.
void check_points(const std::vector<StatePoint>& points, const std::function<void(const StatePoint&)>& check);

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
ktc::MdState md_state(const StateOptions& o, const StatePoint& sp, std::size_t index, std::uint64_t streams = 1);

std::vector<std::pair<std::string, std::string>> meta(const ktc::Potential& p, const StateOptions& o, const std::string& method);

/// The run's signs of life: with a target the errors against it after each round (the request
/// `cli` with its progress hook set), without one the step counter.
void attach_progress(const ktc::TargetRequest& cli, ktc::app::Progress& progress, StepCounter& counter,
                     ktc::MdState& state, ktc::TargetRequest& target);

/// --target-error and --max-steps on a method's subcommand (defaults: the library's TargetRequest).
void add_target_options(CLI::App& sub, ktc::TargetRequest& t, const std::string& what);

/// One subcommand: its CLI11 node and what it runs when parsed.
struct Subcommand {
  CLI::App* app;
  std::function<int()> run;
};

}  // namespace mdt
