// The binary-encounter pair potential of an SPH fluid (ktc/sph/binary_encounter.hpp).
#include <ktc/sph/binary_encounter.hpp>

#include <ktc/core/error.hpp>
#include <ktc/potential/user_potential.hpp>

#include <cmath>
#include <string>

namespace ktc {
namespace {

/// Whether φ is repulsive everywhere: P > 0 over the densities of an encounter, [mW(0), 2mW(0)]
/// (P is monotone in ρ for every form, so its two ends decide).
bool repulsive(const EquationOfState& eos, double rho_apart) {
  return eos.pressure(rho_apart) > 0 && eos.pressure(2 * rho_apart) > 0;
}

std::string spec_text(const Potential& kernel, double mass, const EquationOfState& eos) {
  return "binary-encounter(" + kernel.spec() + "; m=" + format_value(mass) + "; eos=" + to_string(eos.form) + ")";
}

}  // namespace

Potential binary_encounter_potential(const Potential& kernel, double mass, const EquationOfState& eos) {
  const char* fn = "binary_encounter_potential";
  require_positive(fn, "mass", mass);
  validate(fn, eos);
  const double w0 = kernel.phi0();
  if (!std::isfinite(w0) || !(w0 > 0))
    throw InvalidArgument(fn, "kernel", kernel.spec(), "is not a smooth-particle kernel (W(0) must be finite and > 0)");
  const double rho_apart = mass * w0;  // each particle's own density
  UserPotentialSpec s;
  s.phi = [kernel, mass, eos, rho_apart](double r) { return 2 * mass * eos.energy_increment(rho_apart, mass * kernel.phi(r)); };
  s.dphi = [kernel, mass, eos, rho_apart](double r) {
    return 2 * mass * mass * eos.energy_derivative(rho_apart + mass * kernel.phi(r)) * kernel.dphi(r);
  };
  // φ(r0 + dr) − φ(r0) from the kernel's own cancellation-free increment: the turning point and
  // the orbit integrals near it need it (the plain difference loses the digits there).
  s.increment = [kernel, mass, eos, rho_apart](double r0, double dr, long* evals) {
    const double w = kernel.phi(r0), dw = kernel.phi_increment(r0, dr, evals);
    if (evals) ++*evals;
    return 2 * mass * eos.energy_increment(rho_apart + mass * w, mass * dw);
  };
  s.range = kernel.range();
  s.dim = kernel.dim();
  s.monotone = repulsive(eos, rho_apart);
  const Knots k = kernel.knots();
  s.knots.assign(k.r.begin(), k.r.begin() + k.size);
  s.name = "binary-encounter";
  s.spec = spec_text(kernel, mass, eos);
  return UserPotential(std::move(s));
}

}  // namespace ktc
