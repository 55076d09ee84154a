// ktc-md-transport enskog: Enskog theory with the hard body of the same thermal pressure (MD)
// and the converged dilute Chapman–Enskog values (docs/md_transport.md).
#include "md_options.hpp"

#include <ktc/core/parallel.hpp>
#include <ktc/dense/enskog.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/md/eos.hpp>

#include <cmath>
#include <memory>

namespace mdt {
namespace {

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
    const ktc::EosResult r = ktc::md_eos(pot, m);
    pv[k] = r.PV_pot, err[k] = r.PV_pot_error;
  }
  const double h = 2 * rel * s.temperature * s.boltzmann;  // k ΔT
  return {1 + (pv[1] - pv[0]) / h, std::hypot(err[0], err[1]) / h};
}

int enskog_main(StateOptions& o, const EnskogCli& c, const CLI::App& sub) {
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
    const ktc::EquivalentHardBodyResult h = ktc::equivalent_hard_body(pot.dim(), sp.rho, ratio);
    // The thermal-pressure error carried through the hard body (half the spread at ±1σ).
    const ktc::EquivalentHardBodyResult hi = ktc::equivalent_hard_body(pot.dim(), sp.rho, ratio + ratio_error),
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

struct EnskogCommand {
  StateOptions state{ktc::MdState{}};
  EnskogCli cli;
};

}  // namespace

Subcommand add_enskog(CLI::App& cli) {
  auto c = std::make_shared<EnskogCommand>();
  CLI::App* en = cli.add_subcommand("enskog", "Enskog theory with the hard body of the same thermal pressure (MD)");
  add_state_options(*en, c->state);
  ktc::app::option(*en, "--dT", c->cli.dT, "relative temperature step of the thermal pressure (default 0.25)");
  c->state.co.rtol = 1e-8;
  return {en, [c, en] { return enskog_main(c->state, c->cli, *en); }};
}

}  // namespace mdt
