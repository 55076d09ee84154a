// The dilute SPH particle fluid's transport in its user's terms (ktc/sph/sph_transport.hpp).
#include <ktc/sph/sph_transport.hpp>

#include <ktc/core/error.hpp>

#include <cmath>
#include <limits>

namespace ktc {

SphTransportResult sph_dilute_transport(const SphTransportOptions& o) {
  const char* fn = "sph_dilute";
  require_nonnegative(fn, "alpha", o.alpha);
  require_nonnegative(fn, "nu_physical", o.nu_physical);
  SphFluid f = o.fluid;
  f.convention = smoothing_convention_from_string(o.convention);
  f.eos.form = eos_form_from_string(o.eos);
  const SphMapping m = map_sph_fluid(f);
  SphTransportResult r;
  r.support = m.support, r.n_star = m.n_star, r.T_star = m.T_star, r.phi0 = m.pair.phi0();
  r.pressure = m.pressure, r.sound_speed = m.sound_speed, r.many_body = m.many_body;
  CollisionOptions c = o.collision;
  c.mass = f.mass, c.boltzmann = 1;  // the temperature is the energy kT
  r.dilute = first_order_transport(m.pair, f.kT, c);
  r.D = r.dilute.nD / f.number_density, r.D_error = r.dilute.nD_error / f.number_density;
  r.nu = r.dilute.eta / m.mass_density, r.nu_error = r.dilute.eta_error / m.mass_density;
  r.nu_artificial = o.alpha * f.h * m.sound_speed / (2.0 * (f.dim + 2));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.nu_over_physical = o.nu_physical > 0 ? r.nu / o.nu_physical : nan;
  r.nu_over_artificial = r.nu_artificial > 0 ? r.nu / r.nu_artificial : nan;
  return r;
}

namespace {

std::vector<MethodOption<SphTransportOptions>> sph_options() {
  using O = SphTransportOptions;
  using F = SphFluid;
  using E = EquationOfState;
  return {
      {"dim", "dimension, 2 or 3", OptionKind::count, field(&O::fluid, &F::dim)},
      {"kernel", "the kernel by name (cubic-spline, quintic-spline, wendland-c2, -c4, -c6, lucy, ...)", OptionKind::text,
       field(&O::fluid, &F::kernel)},
      {"convention", "what h is: pysph (support 2h; quintic spline 3h) or support (h is the support radius)",
       OptionKind::text, field(&O::convention)},
      {"h", "the smoothing length", OptionKind::positive, field(&O::fluid, &F::h)},
      {"m", "the particle mass", OptionKind::positive, field(&O::fluid, &F::mass)},
      {"n", "the number density (particles per area or volume; rho = n m)", OptionKind::positive,
       field(&O::fluid, &F::number_density)},
      {"kT", "the particles' kinetic temperature, an energy (m<v_x^2> about the flow)", OptionKind::positive,
       field(&O::fluid, &F::kT)},
      {"eos", "the equation of state: quadratic (P = K rho^2), tait, isothermal (P = c0^2 rho)", OptionKind::text,
       field(&O::eos)},
      {"K", "quadratic: P = K rho^2", OptionKind::positive, field(&O::fluid, &F::eos, &E::K)},
      {"rho0", "tait: the reference density", OptionKind::positive, field(&O::fluid, &F::eos, &E::rho0)},
      {"c0", "tait, isothermal: the reference sound speed", OptionKind::positive, field(&O::fluid, &F::eos, &E::c0)},
      {"gamma", "tait: the exponent (>= 1)", OptionKind::positive, field(&O::fluid, &F::eos, &E::gamma)},
      {"background", "tait: the background pressure p_b", OptionKind::real, field(&O::fluid, &F::eos, &E::background)},
      {"alpha", "the artificial viscosity's alpha to compare with (0: none)", OptionKind::nonnegative, field(&O::alpha)},
      {"nu_physical", "a physical kinematic viscosity to compare with (0: none)", OptionKind::nonnegative,
       field(&O::nu_physical)},
      {"rtol", "relative error target of the Chapman-Enskog values", OptionKind::positive,
       field(&O::collision, &CollisionOptions::rel_tol)},
  };
}

std::vector<MethodColumn<SphTransportResult>> sph_columns() {
  using R = SphTransportResult;
  return {
      {"support", "ktc's kernel support radius R", +[](const R& r) { return r.support; }},
      {"n_star", "n R^D", +[](const R& r) { return r.n_star; }},
      {"T_star", "kT/|phi(0)|", +[](const R& r) { return r.T_star; }},
      {"phi0", "the binary-encounter pair potential at r = 0", +[](const R& r) { return r.phi0; }},
      {"pressure", "P(rho)", +[](const R& r) { return r.pressure; }},
      {"sound_speed", "(dP/drho)^1/2 at rho", +[](const R& r) { return r.sound_speed; }},
      {"eta", "shear viscosity of the dilute particle fluid (first Chapman-Enskog)", +[](const R& r) { return r.dilute.eta; }},
      {"eta_error", "its error estimate", +[](const R& r) { return r.dilute.eta_error; }},
      {"kappa", "heat conductivity (k_B = 1: per unit of kT)", +[](const R& r) { return r.dilute.kappa; }},
      {"kappa_error", "its error estimate", +[](const R& r) { return r.dilute.kappa_error; }},
      {"D", "self-diffusion coefficient at n", +[](const R& r) { return r.D; }},
      {"D_error", "its error estimate", +[](const R& r) { return r.D_error; }},
      {"nu", "kinematic viscosity eta/rho", +[](const R& r) { return r.nu; }},
      {"nu_error", "its error estimate", +[](const R& r) { return r.nu_error; }},
      {"nu_artificial", "alpha h c/(2(D + 2)) (0 without alpha)", +[](const R& r) { return r.nu_artificial; }},
      {"nu_over_physical", "nu/nu_physical (nan without it)", +[](const R& r) { return r.nu_over_physical; }},
      {"nu_over_artificial", "nu/nu_artificial (nan without alpha)", +[](const R& r) { return r.nu_over_artificial; }},
      {"status", "the Chapman-Enskog values' status", +[](const R& r) { return r.dilute.status; }},
  };
}

}  // namespace

const Method<SphTransportOptions, SphTransportResult>& sph_dilute_method() {
  static const Method<SphTransportOptions, SphTransportResult> m{
      "sph_dilute",
      "an SPH particle fluid's eta, kappa, D and nu in the dilute limit (Chapman-Enskog of its binary-encounter pair potential)",
      sph_options(), sph_columns()};
  return m;
}

}  // namespace ktc
