// Enskog's theory with the hard body of the MD thermal pressure (ktc/dense/enskog_md.hpp), and its
// description.
#include <ktc/dense/enskog.hpp>
#include <ktc/dense/enskog_md.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/md/eos.hpp>

#include <cmath>
#include <string>

namespace ktc {
namespace {

using O = EnskogMdOptions;
using R = EnskogMdResult;

/// The Enskog values from the dilute ones and the hard body of `ratio` ± `ratio_error`.
void apply_hard_body(R& r, int dim, const SonineValue& e0, const SonineValue& k0, const SonineValue& d0, double ratio,
                     double ratio_error) {
  const EquivalentHardBodyResult h = equivalent_hard_body(dim, r.density, ratio);
  const EquivalentHardBodyResult hi = equivalent_hard_body(dim, r.density, ratio + ratio_error),
                           lo = equivalent_hard_body(dim, r.density, ratio - ratio_error);
  // The thermal-pressure error carried through the hard body (half the spread at ±1σ), plus the dilute value's.
  auto err = [](double a, double b, double x0, double dx0, double ratio0) { return 0.5 * std::abs(a - b) * x0 + dx0 * ratio0; };
  r.eta = e0.value * h.ratios.eta, r.eta_error = err(hi.ratios.eta, lo.ratios.eta, e0.value, e0.error, h.ratios.eta);
  r.kappa = k0.value * h.ratios.kappa, r.kappa_error = err(hi.ratios.kappa, lo.ratios.kappa, k0.value, k0.error, h.ratios.kappa);
  r.D = r.D0 * h.ratios.D, r.D_error = err(hi.ratios.D, lo.ratios.D, r.D0, d0.error / r.density, h.ratios.D);
  r.sigma = h.sigma, r.packing = h.packing, r.chi = h.chi;
  if (worst(r.run.status, h.status) != r.run.status) r.run.status = h.status, r.run.reason = "no equivalent hard body";
}

}  // namespace

std::pair<double, double> thermal_pressure_ratio(const Potential& p, const MdState& s, double dT, RunInfo runs[2]) {
  double pv[2], err[2];
  for (int k = 0; k < 2; ++k) {
    EosOptions m;
    m.state = s;
    m.state.temperature = s.temperature * (1 + (k ? dT : -dT)), m.state.seed = s.seed + static_cast<std::uint64_t>(k);
    m.integrator = Integrator::verlet;
    const EosResult r = md_eos(p, m);
    pv[k] = r.PV_pot, err[k] = r.PV_pot_error, runs[k] = r.run;
  }
  const double h = 2 * dT * s.temperature * s.boltzmann;  // k ΔT
  return {1 + (pv[1] - pv[0]) / h, std::hypot(err[0], err[1]) / h};
}

void validate_enskog_md(const O& o, const Potential& p) {
  const char* fn = "enskog_md";
  validate_run(fn, o.state, p);
  if (!(o.dT > 0 && o.dT < 1)) throw InvalidArgument(fn, "opt.dT", format_value(o.dT), "must be in (0, 1)");
  if (!(o.rel_tol > 0 && o.rel_tol < 1)) throw InvalidArgument(fn, "opt.rel_tol", format_value(o.rel_tol), "must be in (0, 1)");
}

EnskogMdResult enskog_md(const Potential& p, const O& o) {
  validate_enskog_md(o, p);
  R r;
  r.density = o.state.density, r.particles = o.state.particles;
  CollisionOptions copt;
  copt.rel_tol = o.rel_tol, copt.mass = o.state.mass, copt.boltzmann = o.state.boltzmann;
  const SonineTransportResult st = sonine_transport(p, o.state.temperature, max_sonine_order, SonineOrderOptions{}.order_tol, copt);
  const SonineValue e0 = sonine_value(st.eta), k0 = sonine_value(st.kappa), d0 = sonine_value(st.nD);
  r.eta0 = e0.value, r.kappa0 = k0.value, r.D0 = d0.value / r.density;
  RunInfo runs[2];
  const auto [ratio, ratio_error] = thermal_pressure_ratio(p, o.state, o.dT, runs);
  r.run = combine({runs[0], runs[1]});
  r.thermal_pressure_ratio = ratio, r.thermal_pressure_error = ratio_error;
  if (r.run.status == Status::ok) apply_hard_body(r, p.dim(), e0, k0, d0, ratio, ratio_error);
  // The dilute values' status and convergence count whatever the runs did (the worst, with its reason).
  const Status dilute = worst(st.status, e0.converged && k0.converged && d0.converged ? Status::ok : Status::inaccurate);
  if (worst(r.run.status, dilute) != r.run.status) r.run.status = dilute, r.run.reason = "the dilute Chapman-Enskog values";
  return r;
}

namespace {

std::vector<MethodOption<O>> enskog_md_options() {
  return {
      {"dT", "relative temperature step of the thermal pressure", OptionKind::positive, field(&O::dT)},
      {"rtol", "relative tolerance of the dilute Chapman-Enskog values", OptionKind::positive, field(&O::rel_tol)},
  };
}

std::vector<MethodColumn<R>> enskog_md_columns() {
  return {
      {"N", "particles", +[](const R& r) { return r.particles; }},
      {"eta", "Enskog's shear viscosity", +[](const R& r) { return r.eta; }},
      {"eta_error", "its error", +[](const R& r) { return r.eta_error; }},
      {"kappa", "Enskog's heat conductivity", +[](const R& r) { return r.kappa; }},
      {"kappa_error", "its error", +[](const R& r) { return r.kappa_error; }},
      {"D", "Enskog's self-diffusion", +[](const R& r) { return r.D; }},
      {"D_error", "its error", +[](const R& r) { return r.D_error; }},
      {"eta0", "the dilute (converged Chapman-Enskog) eta", +[](const R& r) { return r.eta0; }},
      {"kappa0", "the dilute kappa", +[](const R& r) { return r.kappa0; }},
      {"D0", "the dilute D", +[](const R& r) { return r.D0; }},
      {"sigma", "the equivalent hard body's diameter", +[](const R& r) { return r.sigma; }},
      {"packing", "its packing fraction", +[](const R& r) { return r.packing; }},
      {"chi", "its contact value", +[](const R& r) { return r.chi; }},
      {"thermal_pressure_ratio", "(1/rho k)(dP/dT)_V from MD", +[](const R& r) { return r.thermal_pressure_ratio; }},
      {"thermal_pressure_error", "its standard error", +[](const R& r) { return r.thermal_pressure_error; }},
      {"status", "the worst of the runs', the hard body's and the dilute values' statuses", +[](const R& r) { return r.run.status; }},
  };
}

}  // namespace

const StatePointMethod<EnskogMdOptions, EnskogMdResult>& enskog_md_method() {
  static const Method<O, R> description{"enskog", "Enskog theory with the hard body of the same thermal pressure (MD)",
                                        enskog_md_options(), enskog_md_columns()};
  static const StatePointMethod<O, R> m{description, &enskog_md, &validate_enskog_md, &O::state, nullptr, nullptr, "", nullptr,
                                        +[](const O&) -> std::uint64_t { return 2; }};
  return m;
}

}  // namespace ktc
