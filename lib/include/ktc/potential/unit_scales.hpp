#pragma once
/// \file unit_scales.hpp
/// Numbers that cannot be meant in the units they are given in (issue 31): `lj:sigma=3.405e-10,
/// eps=1.654e-21` in reduced units gave η = 1.5e23 with status ok, and σ in Å with ε in K read as
/// SI ran 23 s into budget_exhausted. The apps and Python check a request's scales before computing.
#include <ktc/potential/potential.hpp>
#include <ktc/core/si_units.hpp>

#include <limits>
#include <optional>

namespace ktc {

/// The range of a length, energy or mass in reduced units (m = k_B = 1, lengths of order the
/// potential's range) outside which it is taken for an SI number.
inline constexpr double reduced_scale_min = 1e-6, reduced_scale_max = 1e6;
/// In SI, the molecular potentials' (σ and ε, no kernel range h: Lennard-Jones, Mie, inverse power)
/// σ, ε and the mass from which they are taken for Å, kelvin and atomic mass units.
inline constexpr double si_molecular_length_max = 1e-6;   ///< m
inline constexpr double si_molecular_energy_max = 1e-15;  ///< J (7·10⁷ K)
inline constexpr double si_molecular_mass_max = 1e-15;    ///< kg

/// A potential's own scales: the length L and the energy E its registry entry names
/// (PotentialInfo::length_key, energy_key: σ and ε, a kernel's range h and its integral
/// ∫φ d^Dx / h^D) — the units of its reduced numbers. A potential without an entry (a user's)
/// or without such keys has its reference diameter and |φ(0)| where finite. NaN where it has none
/// (a hard core has no energy, an infinite-range user potential no length).
struct PotentialScales {
  double length = std::numeric_limits<double>::quiet_NaN();
  double energy = std::numeric_limits<double>::quiet_NaN();
  /// L (m/E)^{1/2}: the unit of time of a particle of mass m (NaN without an energy or length).
  double time(double mass) const;
};
PotentialScales potential_scales(const Potential& p);

/// Throws InvalidArgument (function "units", every refusal of the call in one message, each with
/// its hint) when `p`'s length or energy (potential_scales) or
/// `mass` is outside [reduced_scale_min, reduced_scale_max] in reduced units — "give --units si" —
/// or, in SI, when a molecular potential's (an entry naming a length and an energy key, not a
/// soft one) σ, ε or the mass is Å-, K- or u-sized — "σ in m, ε in J, m in kg". Kernels in SI are
/// not judged: an SPH smoothing length may be metres. A mass of 0 is
/// not judged (a caller that did not give one).
void check_unit_scales(const Potential& p, UnitSystem units, double mass);

/// The unit system a Boltzmann constant implies (Python's `k_B=`): 1 reduced, boltzmann_si SI;
/// any other value is the caller's own units, which are not judged (none).
std::optional<UnitSystem> unit_system_of(double boltzmann) noexcept;

}  // namespace ktc
