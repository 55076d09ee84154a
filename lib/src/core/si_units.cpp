// The names of the unit systems: see ktc/core/si_units.hpp.
#include "ktc/core/si_units.hpp"

#include "core/enum_names.hpp"

namespace ktc {

const char* to_string(UnitSystem u) noexcept {
  switch (u) {
    case UnitSystem::reduced: return "reduced";
    case UnitSystem::si: return "si";
  }
  return "?";
}

UnitSystem unit_system_from_string(const std::string& name) {
  return detail::enum_from_string("unit_system_from_string", name, {UnitSystem::reduced, UnitSystem::si});
}

}  // namespace ktc
