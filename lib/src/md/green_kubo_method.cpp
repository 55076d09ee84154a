// Green–Kubo's description (ktc/md/green_kubo_method.hpp): its options and columns as data.
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/target_error.hpp>

namespace ktc {
namespace {

using O = GreenKuboOptions;
using R = GreenKuboResult;

std::vector<MethodOption<O>> green_kubo_options() {
  return {
      {"runs", "independent runs", OptionKind::count, field(&O::runs)},
      {"blocks", "blocks per run, each with its own correlators", OptionKind::count, field(&O::blocks)},
      {"t_max", "longest correlation lag", OptionKind::positive, field(&O::t_max), true},
      {"t_cut", "cut-off of the integrals; 0: eta, kappa at the plateau of the blocks' running integrals (without one the "
                "value where the correlation is lost in its noise, beside the tail slope: ok in 2D (ln t tails), "
                "inaccurate in 3D), D where the VACF is lost in its noise",
       OptionKind::nonnegative, field(&O::t_cut), true},
      {"points", "correlator points per level", OptionKind::count, field(&O::points)},
      {"diffusion", "the VACF and MSD (D, D_msd)", OptionKind::flag, field(&O::diffusion)},
  };
}

std::vector<MethodColumn<R>> green_kubo_columns() {
  return {
      {"N", "particles", +[](const R& r) { return r.particles; }},
      {"eta", "shear viscosity", +[](const R& r) { return r.eta.value; }},
      {"eta_error", "its standard error", +[](const R& r) { return r.eta.error; }},
      {"kappa", "heat conductivity", +[](const R& r) { return r.kappa.value; }},
      {"kappa_error", "its standard error", +[](const R& r) { return r.kappa.error; }},
      {"D", "self-diffusion (VACF)", +[](const R& r) { return r.D.value; }},
      {"D_error", "its standard error", +[](const R& r) { return r.D.error; }},
      {"D_msd", "self-diffusion (mean square displacement)", +[](const R& r) { return r.D_msd.value; }},
      {"D_msd_error", "its standard error", +[](const R& r) { return r.D_msd.error; }},
      {"t_cut_eta", "the cut-off eta is taken at", +[](const R& r) { return r.eta.t_cut; }},
      {"t_cut_kappa", "the cut-off kappa is taken at", +[](const R& r) { return r.kappa.t_cut; }},
      {"T_measured", "the measured temperature", +[](const R& r) { return r.run.temperature; }},
      {"PV_pot", "potential part of PV/N", +[](const R& r) { return r.PV_pot; }},
      {"PV_pot_error", "its standard error", +[](const R& r) { return r.PV_pot_error; }},
      {"energy_drift", "relative energy drift", +[](const R& r) { return r.run.energy_drift; }},
      {"steps", "production steps run, over all runs", +[](const R& r) { return r.run.steps; }},
      {"status", "the run's status", +[](const R& r) { return r.run.status; }},
      {"D_inf", "Yeh-Hummer's infinite-box D (3D)", +[](const R& r) { return r.D_inf; }},
      {"D_inf_error", "its standard error", +[](const R& r) { return r.D_inf_error; }},
      {"eta_tail_slope", "d eta/d ln t at the window's end", +[](const R& r) { return r.eta.tail_slope; }},
      {"eta_tail_slope_error", "its standard error", +[](const R& r) { return r.eta.tail_slope_error; }},
      {"kappa_tail_slope", "d kappa/d ln t at the window's end", +[](const R& r) { return r.kappa.tail_slope; }},
      {"kappa_tail_slope_error", "its standard error", +[](const R& r) { return r.kappa.tail_slope_error; }},
      {"stop", "what ended the run", +[](const R& r) { return stop_name(r.target); }, stop_names()},
  };
}

}  // namespace

const StatePointMethod<GreenKuboOptions, GreenKuboResult>& green_kubo_method() {
  static const Method<O, R> description{"green_kubo", "equilibrium MD and the Green-Kubo integrals (eta, kappa, D)",
                                        green_kubo_options(), green_kubo_columns()};
  static const StatePointMethod<O, R> m{description,
                                        &green_kubo,
                                        &validate_green_kubo,
                                        &O::state,
                                        &O::threads,
                                        &O::target,
                                        "eta and kappa",
                                        &lammps_green_kubo,
                                        +[](const O& o) { return static_cast<std::uint64_t>(o.runs); }};
  return m;
}

}  // namespace ktc
