#pragma once
/// \file constants.hpp
/// Mathematical constants used throughout ktc. Taken from Boost.Math, never typed by hand.
#include <boost/math/constants/constants.hpp>
#include <limits>

namespace ktc {

inline constexpr double pi = boost::math::constants::pi<double>();
inline constexpr double half_pi = boost::math::constants::half_pi<double>();
inline constexpr double root_pi = boost::math::constants::root_pi<double>();
inline constexpr double infinity = std::numeric_limits<double>::infinity();
inline constexpr double epsilon = std::numeric_limits<double>::epsilon();

}  // namespace ktc
