// The dilute single-species methods' descriptions (ktc/dilute/dilute_methods.hpp): options and
// columns as data.
#include <ktc/dilute/dilute_methods.hpp>

namespace ktc {
namespace {

const char* const budget_help =
    "work budget in potential evaluations (<= 0: unlimited); when it is spent the best values "
    "are returned with their errors and status budget_exhausted";

/// rtol, m, k_B, max_evaluations of the CollisionOptions `of(o)` in O (the omega's options, the
/// transport's collision part).
template <class O>
std::vector<MethodOption<O>> collision_option_list(CollisionOptions& (*of)(O&), const std::string& rtol_help) {
  using Real = std::function<double&(O&)>;
  return {
      MethodOption<O>("rtol", rtol_help, OptionKind::positive, Real([of](O& o) -> double& { return of(o).rel_tol; }))
          .common_option("--rtol"),
      MethodOption<O>("m", "particle mass", OptionKind::positive, Real([of](O& o) -> double& { return of(o).mass; }))
          .common_option("--m"),
      MethodOption<O>("k_B", "Boltzmann's constant (the apps: --units reduced | si)", OptionKind::positive,
                      Real([of](O& o) -> double& { return of(o).boltzmann; }))
          .common_option("--units"),
      MethodOption<O>("max_evaluations", budget_help, OptionKind::whole,
                      std::function<long&(O&)>([of](O& o) -> long& { return of(o).max_evaluations; }))
          .common_option("--max-evaluations"),
  };
}

std::vector<MethodColumn<DeflectionResult>> deflection_columns() {
  using R = DeflectionResult;
  return {
      {"r0", "the distance of closest approach (0: the pair passes through)", +[](const R& r) { return r.r0; }},
      {"chi", "the deflection angle (radians)", +[](const R& r) { return r.chi; }},
      {"chi_error", "its estimated absolute error", +[](const R& r) { return r.error; }},
      {"status", "chi's status", +[](const R& r) { return r.status; }},
      {"evaluations", "potential evaluations (turning point and quadrature)",
       +[](const R& r) { return r.evaluations; }},
  };
}

std::vector<MethodColumn<OmegaResult>> omega_columns() {
  using R = OmegaResult;
  return {
      {"omega", "the collision integral Omega(l,s)", +[](const R& r) { return r.omega; }},
      {"omega_error", "its error estimate", +[](const R& r) { return r.omega_error; }},
      {"omega_star", "Omega/Omega_hard: reduced by hard disks or spheres of the potential's reference diameter",
       +[](const R& r) { return r.omega_star; }},
      {"status", "the integral's status", +[](const R& r) { return r.status; }},
  };
}

std::vector<MethodColumn<SonineOrderResult>> transport_columns() {
  using R = SonineOrderResult;
  return {
      {"T", "the temperature", +[](const R& r) { return r.T; }},
      {"eta", "shear viscosity", +[](const R& r) { return r.eta.value; }},
      {"eta_error", "its error estimate (order converged: with the last step)",
       +[](const R& r) { return r.eta.error; }},
      {"kappa", "heat conductivity", +[](const R& r) { return r.kappa.value; }},
      {"kappa_error", "its error estimate", +[](const R& r) { return r.kappa.error; }},
      {"nD", "number density x self-diffusion coefficient", +[](const R& r) { return r.nD.value; }},
      {"nD_error", "its error estimate", +[](const R& r) { return r.nD.error; }},
      {"status", "the worst of eta_status, kappa_status, nD_status", +[](const R& r) { return r.status; }},
      {"evaluations", "potential evaluations", +[](const R& r) { return r.evaluations; }},
      {"eta_order", "the Sonine order eta is taken at", +[](const R& r) { return static_cast<long>(r.eta.order); }},
      {"kappa_order", "the Sonine order kappa is taken at",
       +[](const R& r) { return static_cast<long>(r.kappa.order); }},
      {"nD_order", "the Sonine order nD is taken at", +[](const R& r) { return static_cast<long>(r.nD.order); }},
      {"eta_status", "eta's own status", +[](const R& r) { return r.eta.status; }},
      {"kappa_status", "kappa's own status", +[](const R& r) { return r.kappa.status; }},
      {"nD_status", "nD's own status", +[](const R& r) { return r.nD.status; }},
  };
}

std::vector<MethodColumn<VirialResult>> virial_columns() {
  using R = VirialResult;
  return {
      {"B2", "second virial coefficient (PV/NkT = 1 + B2 rho + B3 rho^2)", +[](const R& r) { return r.B2.value; }},
      {"B2_error", "its error estimate", +[](const R& r) { return r.B2.error; }},
      {"B3", "third virial coefficient", +[](const R& r) { return r.B3.value; }},
      {"B3_error", "its error estimate", +[](const R& r) { return r.B3.error; }},
      {"dB2_dT", "dB2/dT", +[](const R& r) { return r.B2.dT; }},
      {"dB3_dT", "dB3/dT", +[](const R& r) { return r.B3.dT; }},
      {"status", "the worse of B2's and B3's", +[](const R& r) { return r.status; }},
  };
}

}  // namespace

const Method<ScatteringOptions, DeflectionResult>& deflection_method() {
  using O = ScatteringOptions;
  static const Method<O, DeflectionResult> m{"deflection",
                                             "the classical deflection angle chi(E, b) with its error",
                                             {MethodOption<O>("abs_tol", "absolute error target on chi (radians)",
                                                              OptionKind::positive, field(&O::abs_tol))
                                                  .app_name("--tol")},
                                             deflection_columns(), "ktc-scatter"};
  return m;
}

const Method<CrossSectionOptions, CrossSectionValueResult>& cross_section_method() {
  using O = CrossSectionOptions;
  using R = CrossSectionValueResult;
  static const Method<O, R> m{"cross_section",
                              "the transport cross section Q(l)(E) with its error",
                              {{"rtol", "relative error target on Q(l)", OptionKind::positive, field(&O::rel_tol)}},
                              {{"Q", "the cross section (2D: a length, 3D: an area)", +[](const R& r) { return r.Q; }},
                               {"Q_error", "its error estimate", +[](const R& r) { return r.error; }},
                               {"status", "its status", +[](const R& r) { return r.status; }}}};
  return m;
}

const Method<CollisionOptions, OmegaResult>& omega_method() {
  static const Method<CollisionOptions, OmegaResult> m{
      "omega", "the Chapman-Enskog collision integral Omega(l,s)(T) and its reduced Omega*",
      collision_option_list<CollisionOptions>(
          +[](CollisionOptions& o) -> CollisionOptions& { return o; }, "relative error target on Omega(l,s)"),
      omega_columns(), "ktc-viscosity --omega"};
  return m;
}

/// The collision options, then tol (the Sonine `order` is the front ends': 1 … 11 or converged).
const Method<TransportOptions, SonineOrderResult>& transport_method() {
  using O = TransportOptions;
  static const Method<O, SonineOrderResult> m = [] {
    Method<O, SonineOrderResult> d{
        "transport", "Chapman-Enskog eta, kappa and nD of a dilute gas at a Sonine order",
        collision_option_list<O>(
            +[](O& o) -> CollisionOptions& { return o.collision; }, "relative error target on eta, kappa and nD"),
        transport_columns(), "ktc-viscosity"};
    d.options.insert(d.options.begin() + 1,
                     MethodOption<O>("tol", "relative agreement of successive orders for order converged",
                                     OptionKind::positive, field(&O::sonine, &SonineOrderOptions::order_tol))
                         .app_name("--order-tol"));
    return d;
  }();
  return m;
}

const Method<VirialOptions, VirialResult>& virial_method() {
  using O = VirialOptions;
  static const Method<O, VirialResult> m{
      "virial",
      "the second and third virial coefficients B2(T), B3(T) and their T-derivatives",
      {MethodOption<O>("rtol", "relative error target (B3: relative to max(|B3|, 1e-3 B2^2))", OptionKind::positive,
                       field(&O::rel_tol))
           .common_option("--rtol"),
       MethodOption<O>("k_B", "Boltzmann's constant (the apps: --units reduced | si)", OptionKind::positive,
                       field(&O::boltzmann))
           .common_option("--units"),
       MethodOption<O>("max_evaluations", "work budget of each B2 or B3 in Mayer-function evaluations (<= 0: unlimited)",
                       OptionKind::whole, field(&O::max_evaluations))
           .common_option("--max-evaluations")},
      virial_columns(), "ktc-virial"};
  return m;
}

}  // namespace ktc
