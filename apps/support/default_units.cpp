// The units of the apps' dimensional defaults: see default_units.hpp.
#include "default_units.hpp"

#include <ktc/potential/unit_scales.hpp>

#include <cmath>

namespace ktc::app {

DefaultUnits default_units(const CommonOptions& co, const Potential& pot) {
  DefaultUnits u;
  if (co.units != "si") return u;
  const ktc::PotentialScales s = ktc::potential_scales(pot);
  u.length = s.length, u.energy = s.energy, u.temperature = s.energy / co.boltzmann();
  u.time = s.time(co.mass), u.density = 1 / std::pow(s.length, pot.dim()), u.rate = 1 / u.time;
  return u;
}

double in_units(double reduced, double unit, const std::string& option) {
  if (!std::isfinite(unit) || !(unit > 0))
    throw BadInput(option + ": its default is a reduced number, and the potential has no scale to make it SI: give " + option);
  return reduced * unit;
}

std::string si_default_help(const std::string& unit) { return "; with --units si, times " + unit + " of the potential"; }

}  // namespace ktc::app
