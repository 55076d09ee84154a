#pragma once
/// \file constants.hpp
/// Mathematical constants used throughout ktc: Boost.Math's values (boost/math/constants), to the
/// last bit — lib/src/dilute/collision.cpp checks each against Boost at compile time. Boost's header is not
/// included here: it costs a second of parsing in each of the 180 translation units that include this one.
#include <limits>

namespace ktc {

inline constexpr double pi = 3.141592653589793238462643383279502884e+00;       ///< boost::math::constants::pi<double>()
inline constexpr double half_pi = 1.570796326794896619231321658979323846e+00;  ///< boost::math::constants::half_pi<double>()
inline constexpr double root_pi = 1.772453850905516027298167483341145182e+00;  ///< boost::math::constants::root_pi<double>()
inline constexpr double infinity = std::numeric_limits<double>::infinity();
inline constexpr double epsilon = std::numeric_limits<double>::epsilon();

}  // namespace ktc
