#pragma once
/// \file scaling.hpp
/// Corresponding states for smooth-particle potentials of range h (Hoover & Hess 1996, Sec. 2 and
/// Table 1): a system with range h is the h = 1 system seen in a space scaled by h, with the time
/// kept and the mass scaled so that the ratio of kinetic to potential energy is kept. The factor of
/// a quantity is the ratio (value in the range-h system) / (value in the h = 1 system):
///
///     time h⁰, length h, velocity h, mass h^{−D−2}, energy h^{−D}, temperature h^{−D},
///     force h^{−D−1}, volume h^D, number density h^{−D}, pressure (stress) h^{−2D},
///     viscosity h^{−2D}                                   (Table 1, as printed), and, derived here,
///     heat conductivity h^{2−D} (κ = q/∇T with k fixed), density × self-diffusion h^{2−D},
///     B2 h^D (a volume), B3 h^{2D}.
///
/// The kernel potentials of ktc/potential/potential.hpp satisfy φ_h(r) = h^{−D} φ_1(r/h) (unit integral), the
/// premise of the mapping. Dimensionless groups (PV/NkT, E/NkT, κ/(η c_v)) are invariant.
#include <ktc/core/error.hpp>

namespace ktc {

enum class Quantity {
  time, length, velocity, mass, energy, temperature, force, volume, number_density, pressure,
  viscosity, conductivity, density_diffusion, second_virial, third_virial
};

/// The ratio (range-h value)/(h = 1 value). Throws InvalidArgument for dim ∉ {2, 3} or h ≤ 0.
double scale_factor(Quantity q, int dim, double h);

/// A value of the range-h system expressed in the h = 1 system, and back.
inline double to_unit_range(Quantity q, int dim, double h, double value) { return value / scale_factor(q, dim, h); }
inline double from_unit_range(Quantity q, int dim, double h, double value) { return value * scale_factor(q, dim, h); }

}  // namespace ktc
