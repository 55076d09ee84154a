#pragma once
// A state-point MD method of the registry (ktc/methods.hpp) as a ktc-md-transport
// subcommand, all from its entry (ktc/md/state_point_method.hpp): the subcommand's name (the
// method's, '_' written '-') and summary, the shared state options with the method's defaults, the
// method's options, --target-error when it has a target, the engine options when LAMMPS runs it,
// and a table of rho, T and the method's columns. State point k runs on the seeds
// ktc::state_point_seed(--seed, k, streams), as Python's element k.
#include "md_options.hpp"
#include "method_options.hpp"
#include "side_outputs.hpp"

#include <ktc/core/parallel.hpp>
#include <ktc/md/state_point_method.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mdt {

/// One method's subcommand: its entry and the options it parsed into.
template <class O, class R>
struct StatePointCommand {
  explicit StatePointCommand(const ktc::StatePointMethod<O, R>& m) : method(m), state(O{}.*m.state) {}
  const ktc::StatePointMethod<O, R>& method;
  StateOptions state;
  O options;  ///< the method's options (their defaults O{}'s)
  ktc::TargetRequest target;
  SideOutputs<R> side;

  /// State point k's options: the method's, its state (seeds over the method's streams), the
  /// thread count and the target request where the options hold them.
  O at(const StatePoint& sp, std::size_t k) const {
    O o = options;
    const std::uint64_t streams = method.streams ? method.streams(options) : 1;
    o.*method.state = md_state(state, sp, k, streams);
    if (method.threads) o.*method.threads = state.co.threads;
    if (method.target) o.*method.target = target;
    return o;
  }
  /// The time options' defaults (not given on the command line) in the run's time unit.
  void time_in_units(const CLI::App& sub, const ktc::app::DefaultUnits& u) {
    for (const ktc::MethodOption<O>& opt : method.description.options) {
      const std::string& name = opt.app_option;
      if (!opt.time || sub.count(name)) continue;
      if (const auto* ref = std::get_if<std::function<double&(O&)>>(&opt.ref)) (*ref)(options) = ktc::app::in_units((*ref)(options), u.time, name);
    }
  }
  /// The table's header: rho, T and the method's columns; the meta with its option values.
  ktc::app::Table table(const ktc::Potential& pot) const {
    ktc::app::Table t;
    t.meta = meta(pot, state, ktc::subcommand_name(method));
    for (const ktc::MethodOption<O>& opt : method.description.options)
      t.meta.push_back({opt.key, ktc::format_value(ktc::option_value(opt, options))});
    t.keys = {"rho", "T", "N"};
    t.columns = {"rho", "T"};
    for (const std::string& c : method.description.column_names()) t.columns.push_back(c);
    return t;
  }
};

template <class O, class R>
int run_state_point_command(StatePointCommand<O, R>& c, const CLI::App& sub);

/// The subcommand of `m` on `cli`.
template <class O, class R>
Subcommand add_state_point_command(CLI::App& cli, const ktc::StatePointMethod<O, R>& m) {
  auto c = std::make_shared<StatePointCommand<O, R>>(m);
  CLI::App* sub = cli.add_subcommand(ktc::subcommand_name(m), m.description.summary);
  add_state_options(*sub, c->state);
  ktc::app::add_method_options(*sub, m.description, c->options);
  if (m.target) add_target_options(*sub, c->target, m.target_what);
  c->side.add(*sub);
  if (m.lammps) add_engine_options(*sub, c->state);
  return {sub, [c, sub] { return run_state_point_command(*c, *sub); }};
}

/// The run of state point `k` of `points` with the chosen engine (`lo` when LAMMPS; with several
/// points each in its own work directory, point<k>).
template <class O, class R>
R run_point(const StatePointCommand<O, R>& c, O opt, const ktc::Potential& pot, const ktc::LammpsOptions* lo, std::size_t k,
            std::size_t points, const std::atomic<bool>* stop) {
  if (!lo) return c.method.run(pot, opt);
  ktc::LammpsOptions lk = *lo;
  lk.cancel = stop;
  if (points > 1 && !lk.workdir.empty()) lk.workdir += "/point" + std::to_string(k);  // each point keeps its files
  return c.method.lammps(pot, opt, lk);
}

template <class O, class R>
int run_state_point_command(StatePointCommand<O, R>& c, const CLI::App& sub) {
  StateOptions& o = c.state;
  const ktc::Potential pot = ktc::app::resolve_common_options(sub, o.co);
  const auto fmt = ktc::app::parse_format(o.format);
  const ktc::app::DefaultUnits units = in_run_units(o, sub, pot);
  c.time_in_units(sub, units);
  const std::vector<StatePoint> points = state_points(o, sub, units);
  ktc::LammpsOptions lo;
  const bool lammps = c.method.lammps && use_lammps(o, lo);
  check_points(points, [&](const StatePoint& sp) { ktc::validate_state_point(c.method, c.at(sp, 0), pot, lammps); });
  ktc::app::Table t = c.table(pot);
  c.side.open();
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size()), ktc::app::progress_wanted(o.co.quiet));
  const std::uint64_t streams = c.method.streams ? c.method.streams(c.options) : 1;
  StepCounter counter(progress, static_cast<double>(points.size() * streams), md_state(o, points.front(), 0));
  std::vector<R> results(points.size());
  auto one = [&](std::size_t k, const std::atomic<bool>* stop) {
    O opt = c.at(points[k], k);
    if (c.method.target) attach_progress(c.target, progress, counter, opt.*c.method.state, opt.*c.method.target);
    else (opt.*c.method.state).progress = counter.hook();
    results[k] = run_point(c, std::move(opt), pot, lammps ? &lo : nullptr, k, points.size(), stop);
  };
  if (c.method.threads) {
    for (std::size_t k = 0; k < points.size(); ++k) one(k, nullptr);
  } else {  // a failed LAMMPS run stops its siblings (the loop's stop flag)
    ktc::parallel_for(points.size(), o.co.threads, [&](std::size_t k, const std::atomic<bool>& stop) { one(k, &stop); });
  }
  ktc::app::Outcome outcome;
  for (std::size_t k = 0; k < points.size(); ++k) {
    outcome.add(results[k].run.status, results[k].run.reason);
    std::vector<Cell> row{points[k].rho, points[k].T};
    for (Cell& cell : ktc::app::method_cells(c.method.description, results[k])) row.push_back(std::move(cell));
    t.rows.push_back(std::move(row));
    c.side.write(points[k], results[k]);
  }
  ktc::app::print(t, fmt);  // the table first: it is not lost when a side file fails
  c.side.close();
  return ktc::app::conclude("ktc-md-transport", outcome.ok, outcome.warning());
}

}  // namespace mdt
