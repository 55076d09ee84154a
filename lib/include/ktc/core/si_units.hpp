#pragma once
/// \file si_units.hpp
/// The SI constants ktc's `--units si` and Python's `ktc.k_B`, `ktc.u` use, defined once, and the
/// names of the unit systems.
#include <string>

namespace ktc {

inline constexpr double boltzmann_si = 1.380649e-23;          ///< k_B, J/K (exact, SI 2019)
inline constexpr double atomic_mass_unit_si = 1.66053906660e-27;  ///< u, kg (CODATA 2018)
inline constexpr double angstrom_si = 1e-10;                   ///< Å, m

/// The units of the apps' `--units` and Python's `units=`: reduced (m = k_B = 1) or SI
/// (k_B = boltzmann_si, the potential in m and J, masses in kg, T in K).
enum class UnitSystem { reduced, si };
/// "reduced", "si".
const char* to_string(UnitSystem u) noexcept;
/// The unit system named `name` (any case: "SI"); InvalidArgument listing the names and the closest.
UnitSystem unit_system_from_string(const std::string& name);

}  // namespace ktc
