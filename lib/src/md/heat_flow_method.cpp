// The heat flow's description (ktc/md/heat_flow_method.hpp): its options and columns as data.
#include <ktc/md/heat_flow_method.hpp>
#include <ktc/md/lammps/lammps.hpp>

namespace ktc {
namespace {

using O = HeatFlowOptions;
using R = HeatFlowResult;

std::vector<MethodOption<O>> heat_flow_options() {
  return {
      {"slabs", "layers across x, even and >= 12", OptionKind::count, field(&O::slabs)},
      {"swap_every", "steps between velocity exchanges", OptionKind::count, field(&O::swap_every)},
      {"blocks", "coarsest blocking level of the errors", OptionKind::count, field(&O::blocks)},
  };
}

std::vector<MethodColumn<R>> heat_flow_columns() {
  return {
      {"N", "particles", +[](const R& r) { return r.particles; }},
      {"kappa", "heat conductivity J/|dT/dx|", +[](const R& r) { return r.kappa; }},
      {"kappa_error", "its standard error", +[](const R& r) { return r.kappa_error; }},
      {"flux", "the heat flux J", +[](const R& r) { return r.flux; }},
      {"flux_error", "its standard error", +[](const R& r) { return r.flux_error; }},
      {"gradient", "|dT/dx| in the linear region", +[](const R& r) { return r.gradient; }},
      {"gradient_error", "its standard error", +[](const R& r) { return r.gradient_error; }},
      {"T_hot", "the hot layer's mean temperature", +[](const R& r) { return r.T_hot; }},
      {"T_cold", "the cold layer's mean temperature", +[](const R& r) { return r.T_cold; }},
      {"T_measured", "the measured temperature", +[](const R& r) { return r.run.temperature; }},
      {"swaps", "velocity exchanges", +[](const R& r) { return r.swaps; }},
      {"energy_drift", "relative energy drift", +[](const R& r) { return r.run.energy_drift; }},
      {"steps", "steps run", +[](const R& r) { return r.run.steps; }},
      {"status", "the run's status", +[](const R& r) { return r.run.status; }},
      {"stop", "what ended the run", +[](const R& r) { return stop_name(r.target); }, stop_names()},
  };
}

/// heat_flow's own checks and the run's (time step, memory), before any run.
void validate_heat_flow_run(const O& o, const Potential& p) {
  validate_heat_flow(o);
  validate_run("heat_flow", o.state, p);
}

}  // namespace

const StatePointMethod<HeatFlowOptions, HeatFlowResult>& heat_flow_method() {
  static const Method<O, R> description{"heat_flow", "heat flow between a hot and a cold layer (Muller-Plathe exchange): kappa",
                                        heat_flow_options(), heat_flow_columns()};
  static const StatePointMethod<O, R> m{description, &heat_flow,        &validate_heat_flow_run, &O::state, nullptr,
                                        &O::target,  "kappa",           &lammps_heat_flow,       nullptr,   "heat"};
  return m;
}

}  // namespace ktc
