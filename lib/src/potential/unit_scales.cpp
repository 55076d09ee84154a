// Numbers that cannot be meant in their units: see ktc/potential/unit_scales.hpp.
#include "ktc/potential/unit_scales.hpp"

#include "ktc/core/error.hpp"
#include "ktc/potential/potential_registry.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace ktc {

namespace {

std::optional<double> parameter(const Potential& p, const std::string& name) {
  if (name.empty()) return std::nullopt;
  for (const auto& [key, value] : p.parameters())
    if (key == name) return value;
  return std::nullopt;
}

template <class P>
struct is_kernel : std::false_type {};
template <class S>
struct is_kernel<Kernel<S>> : std::true_type {};

/// A kernel's energy: ∫φ d^Dx / h^D, its amplitude over the unit-integral one (computed as the
/// constructor does, so that a unit-integral kernel's is exactly 1/h^D), per h^D; a truncated
/// potential's is its base's. None for the rest.
std::optional<double> kernel_energy(const Potential& p) {
  return std::visit(
      [](const auto& k) -> std::optional<double> {
        using K = std::decay_t<decltype(k)>;
        if constexpr (is_kernel<K>::value) {
          const double h_D = std::pow(k.range(), k.dim());
          const double unit = 1 / (k.shape().norm()[k.dim() == 2 ? 0 : 1] * h_D);
          return k.amplitude() / unit / h_D;
        } else if constexpr (std::is_same_v<K, TruncatedPotential>) {
          return kernel_energy(k.base());
        } else {
          return std::nullopt;
        }
      },
      p.variant());
}

/// The registry's entry of `p`'s scales, if any: molecular when it names both keys and is not soft.
const PotentialInfo* entry_of(const Potential& p) { return find_potential_info(p.name()); }

bool molecular(const PotentialInfo* e) { return e && !e->soft && !e->length_key.empty() && !e->energy_key.empty(); }

bool outside_reduced(double x) { return !(x >= reduced_scale_min && x <= reduced_scale_max); }

std::vector<std::string> reduced_refusals(const Potential& p, double mass) {
  std::vector<std::string> why;
  const PotentialScales s = potential_scales(p);
  if (std::isfinite(s.length) && outside_reduced(s.length)) why.push_back("length " + format_value(s.length));
  if (std::isfinite(s.energy) && outside_reduced(s.energy)) why.push_back("energy " + format_value(s.energy));
  if (mass != 0 && outside_reduced(mass)) why.push_back("mass " + format_value(mass));
  return why;
}

std::vector<std::string> si_refusals(const Potential& p, double mass) {
  std::vector<std::string> why;
  const PotentialInfo* e = entry_of(p);
  if (!molecular(e)) return why;  // a kernel, a hard core, a table: not judged
  const auto sigma = parameter(p, e->length_key), eps = parameter(p, e->energy_key);
  if (!sigma || !eps) return why;
  if (*sigma >= si_molecular_length_max) why.push_back(e->length_key + " " + format_value(*sigma) + " m (Å? 3.4 Å = 3.4e-10 m)");
  if (std::abs(*eps) >= si_molecular_energy_max)
    why.push_back(e->energy_key + " " + format_value(*eps) + " J (kelvin? eps = (eps/k_B) × 1.380649e-23 J)");
  if (mass >= si_molecular_mass_max) why.push_back("mass " + format_value(mass) + " kg (u? 39.948 u = 6.6335e-26 kg)");
  return why;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const auto& x : parts) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

double PotentialScales::time(double mass) const { return length * std::sqrt(mass / energy); }

PotentialScales potential_scales(const Potential& p) {
  const PotentialInfo* e = entry_of(p);
  PotentialScales s;
  const auto length = parameter(p, e ? e->length_key : "");
  const double d = p.reference_diameter();
  s.length = length ? *length : std::isfinite(d) ? d : s.length;
  const double phi0 = p.phi0();
  if (const auto energy = parameter(p, e ? e->energy_key : "")) s.energy = std::abs(*energy);
  else if (const auto k = kernel_energy(p)) s.energy = *k;
  else if (std::isfinite(phi0) && phi0 != 0) s.energy = std::abs(phi0);
  return s;
}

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
