#pragma once
/// \file named_value.hpp
/// A number with the name the apps print it under and Python returns it as: the library names a
/// result's columns once (mixture_columns, binary_columns) and the apps and Python read them.
#include <string>

namespace ktc {

struct NamedValue {
  std::string name;
  double value = 0;
  bool count = false;  ///< an integer (an order, a work count), printed as one
};

}  // namespace ktc
