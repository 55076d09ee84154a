// The apps' spelling of a method's option keys (method_options.hpp).
#include "method_options.hpp"

#include <algorithm>

namespace ktc::app {

std::string option_name(const std::string& key) {
  std::string name = "--" + key;
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

}  // namespace ktc::app
