// Bird's descriptions (ktc/bird/bird_method.hpp): the columns as data.
#include <ktc/bird/bird_method.hpp>

namespace ktc {
namespace {

std::vector<MethodColumn<BirdEquilibriumResult>> equilibrium_columns() {
  using R = BirdEquilibriumResult;
  return {
      {"T", "the temperature", +[](const R& r) { return r.T; }},
      {"eta", "first Chapman-Enskog shear viscosity by the chain", +[](const R& r) { return r.eta; }},
      {"eta_error", "its standard error (blocking)", +[](const R& r) { return r.eta_error; }},
      {"collisions", "collisions counted", +[](const R& r) { return r.collisions; }},
      {"kappa", "first Chapman-Enskog heat conductivity", +[](const R& r) { return r.kappa; }},
      {"kappa_error", "its standard error", +[](const R& r) { return r.kappa_error; }},
      {"exact_chi", "collisions whose chi was computed exactly", +[](const R& r) { return r.exact_chi; }},
      {"status", "the estimate's status", +[](const R& r) { return r.status; }},
      {"collision_rate", "Gamma1/n = sigma_tot <g> per unit density", +[](const R& r) { return r.collision_rate; }},
  };
}

std::vector<MethodColumn<BirdShearResult>> shear_columns() {
  using R = BirdShearResult;
  return {
      {"T", "the temperature", +[](const R& r) { return r.T; }},
      {"rate", "the strain rate 2 edot/Gamma1", +[](const R& r) { return r.rate; }},
      {"eta", "shear viscosity at the rate", +[](const R& r) { return r.eta; }},
      {"eta_error", "its standard error (blocking)", +[](const R& r) { return r.eta_error; }},
      {"collisions", "collisions in the production", +[](const R& r) { return r.collisions; }},
      {"pxy_over_p", "P_xy/P (mean)", +[](const R& r) { return r.pxy_over_p; }},
      {"normal_stress", "(P_xx - P_yy)/P (mean)", +[](const R& r) { return r.normal_stress; }},
      {"relaxation_collisions", "collisions per stress relaxation time", +[](const R& r) { return r.relaxation_collisions; }},
      {"block_relaxation_times", "block length in relaxation times", +[](const R& r) { return r.block_relaxation_times; }},
      {"exact_chi", "collisions whose chi was computed exactly", +[](const R& r) { return r.exact_chi; }},
      {"status", "the estimate's status", +[](const R& r) { return r.status; }},
      {"steps", "steps, equilibration included", +[](const R& r) { return r.steps; }},
  };
}

}  // namespace

const Method<BirdOptions, BirdEquilibriumResult>& bird_equilibrium_method() {
  static const Method<BirdOptions, BirdEquilibriumResult> m{
      "bird_equilibrium", "Bird's equilibrium collision chain: the first Chapman-Enskog eta and kappa", {}, equilibrium_columns()};
  return m;
}

const Method<BirdShearOptions, BirdShearResult>& bird_shear_method() {
  static const Method<BirdShearOptions, BirdShearResult> m{
      "bird_shear", "Bird's homogeneous shear: eta at the strain rate 2 edot/Gamma1", {}, shear_columns()};
  return m;
}

}  // namespace ktc
