// Numbers that cannot be meant in their units: see ktc/unit_scales.hpp.
#include "ktc/unit_scales.hpp"

#include "ktc/error.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace ktc {

namespace {

std::optional<double> parameter(const Potential& p, const std::string& name) {
  for (const auto& [key, value] : p.parameters())
    if (key == name) return value;
  return std::nullopt;
}

/// ε where the potential has one, else a finite φ(0) (a kernel's height), else none (hard cores).
std::optional<double> energy_scale(const Potential& p) {
  if (const auto eps = parameter(p, "eps")) return std::abs(*eps);
  const double phi0 = p.phi0();
  if (std::isfinite(phi0) && phi0 != 0) return std::abs(phi0);
  return std::nullopt;
}

bool outside_reduced(double x) { return !(x >= reduced_scale_min && x <= reduced_scale_max); }

std::vector<std::string> reduced_refusals(const Potential& p, double mass) {
  std::vector<std::string> why;
  const double d = p.reference_diameter();
  if (std::isfinite(d) && outside_reduced(d)) why.push_back("length " + format_value(d));
  if (const auto e = energy_scale(p); e && outside_reduced(*e)) why.push_back("energy " + format_value(*e));
  if (mass != 0 && outside_reduced(mass)) why.push_back("mass " + format_value(mass));
  return why;
}

std::vector<std::string> si_refusals(const Potential& p, double mass) {
  std::vector<std::string> why;
  const auto sigma = parameter(p, "sigma"), eps = parameter(p, "eps");
  if (!sigma || !eps || parameter(p, "h")) return why;  // not a molecular potential: not judged
  if (*sigma >= si_molecular_length_max) why.push_back("sigma " + format_value(*sigma) + " m (Å? 3.4 Å = 3.4e-10 m)");
  if (std::abs(*eps) >= si_molecular_energy_max)
    why.push_back("eps " + format_value(*eps) + " J (kelvin? eps = (eps/k_B) × 1.380649e-23 J)");
  if (mass >= si_molecular_mass_max) why.push_back("mass " + format_value(mass) + " kg (u? 39.948 u = 6.6335e-26 kg)");
  return why;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& x : parts) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

void check_unit_scales(const Potential& p, UnitSystem units, double mass) {
  if (units == UnitSystem::reduced) {
    if (const auto why = reduced_refusals(p, mass); !why.empty())
      throw InvalidArgument("units", "scales (reduced units)", joined(why),
                            "SI-sized for reduced units, where lengths, energies and masses are of order 1: give "
                            "--units si (Python: units=\"si\", or k_B=ktc.k_B) with the potential in m and J and "
                            "the mass in kg, or the numbers in reduced units");
    return;
  }
  if (const auto why = si_refusals(p, mass); !why.empty())
    throw InvalidArgument("units", "scales (SI)", joined(why),
                          "not SI-sized for a molecular potential: give sigma in m, eps in J and the mass in kg, "
                          "or --units reduced");
}

std::optional<UnitSystem> unit_system_of(double boltzmann) noexcept {
  if (boltzmann == 1) return UnitSystem::reduced;
  if (boltzmann == boltzmann_si) return UnitSystem::si;
  return std::nullopt;
}

}  // namespace ktc
