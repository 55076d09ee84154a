#pragma once
// The units of the apps' dimensional defaults (issue 31): a default is the library's reduced
// number times its unit, 1 in reduced units, and with --units si the potential's own scale — so
// that an SI MD run on its defaults is the reduced run of the same potential, not a time step of
// 0.01 s (docs/apps.md, "Units").
#include "app_support.hpp"

#include <ktc/potential/potential.hpp>

#include <string>

namespace ktc::app {

/// Reduced units: 1 each. --units si: from the potential's length L and energy E
/// (ktc::potential_scales: σ and ε, a kernel's range h and integral/h^D) and the mass m (--m):
/// L, E, the temperature E/k_B, the time τ = L (m/E)^{1/2}, the number density 1/L^D, the rate 1/τ.
/// NaN where the potential has no such scale (a hard core has no energy).
struct DefaultUnits {
  double length = 1, energy = 1, temperature = 1, time = 1, density = 1, rate = 1;
};
DefaultUnits default_units(const CommonOptions& co, const Potential& pot);

/// A default stated in reduced units in the run's: `reduced` × `unit`. BadInput naming `option`
/// (give it) when the unit is not known (NaN).
double in_units(double reduced, double unit, const std::string& option);

/// The words --help adds to such a default: "; with --units si, times " + `unit` + " of the potential".
std::string si_default_help(const std::string& unit);

}  // namespace ktc::app
