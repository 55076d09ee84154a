// Bird's descriptions (ktc/bird/bird_method.hpp): the options and columns as data.
#include <ktc/bird/bird_method.hpp>

namespace ktc {
namespace {

/// The options both estimators take, over the BirdOptions `of(o)` of O and its χ table's: particles,
/// collisions, seed, m, k_B, rtol (each read from O{}: the estimator's own defaults).
template <class O>
std::vector<MethodOption<O>> bird_option_list(BirdOptions& (*of)(O&)) {
  using Count = std::function<long&(O&)>;
  using Real = std::function<double&(O&)>;
  return {
      MethodOption<O>("particles", "particles N (2 ... 5e7)", OptionKind::count,
                      Count([of](O& o) -> long& { return of(o).particles; }))
          .app_name("--N"),
      MethodOption<O>("collisions", "collisions per row after the equilibration (at least these are counted)",
                      OptionKind::count, Count([of](O& o) -> long& { return of(o).collisions; })),
      MethodOption<O>("seed", "random seed; row (Python: element) k uses seed + k", OptionKind::seed,
                      std::function<std::uint64_t&(O&)>([of](O& o) -> std::uint64_t& { return of(o).seed; })),
      MethodOption<O>("m", "particle mass", OptionKind::positive, Real([of](O& o) -> double& { return of(o).mass; }))
          .common_option("--m"),
      MethodOption<O>("k_B", "Boltzmann's constant (the apps: --units reduced | si)", OptionKind::positive,
                      Real([of](O& o) -> double& { return of(o).boltzmann; }))
          .common_option("--units"),
      MethodOption<O>("rtol", "the chi table's tolerance in radians (cells above it use the exact chi)",
                      OptionKind::positive, field(&O::chi_table, &ChiTableOptions::abs_tol))
          .common_option("--rtol"),
  };
}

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

const Method<BirdEquilibriumMethodOptions, BirdEquilibriumResult>& bird_equilibrium_method() {
  using O = BirdEquilibriumMethodOptions;
  static const Method<O, BirdEquilibriumResult> m{
      "bird_equilibrium", "Bird's equilibrium collision chain: the first Chapman-Enskog eta and kappa",
      bird_option_list<O>(+[](O& o) -> BirdOptions& { return o.estimator; }), equilibrium_columns(), "ktc-bird equilibrium"};
  return m;
}

/// The common options with the step after collisions (Python's order).
const Method<BirdShearMethodOptions, BirdShearResult>& bird_shear_method() {
  using O = BirdShearMethodOptions;
  static const Method<O, BirdShearResult> m = [] {
    Method<O, BirdShearResult> d{"bird_shear", "Bird's homogeneous shear: eta at the strain rate 2 edot/Gamma1",
                                 bird_option_list<O>(+[](O& o) -> BirdOptions& { return o.estimator.bird; }),
                                 shear_columns(), "ktc-bird shear"};
    d.options.insert(d.options.begin() + 2,
                     MethodOption<O>("step", "Gamma1 dt between thermostat rescalings and stress samples",
                                     OptionKind::positive, field(&O::estimator, &BirdShearOptions::step)));
    return d;
  }();
  return m;
}

}  // namespace ktc
