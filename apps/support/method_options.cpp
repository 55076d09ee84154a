// The apps' spelling of a method's option keys (method_options.hpp).
#include "method_options.hpp"

#include <algorithm>

namespace ktc::app {

std::string option_name(const std::string& key) {
  std::string name = "--" + key;
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

void add_flag_option(CLI::App& sub, const std::string& key, const std::string& help, bool& target) {
  if (!target) {
    sub.add_flag(option_name(key), target, help + " (default off)");
    return;
  }
  sub.add_flag_callback("--no-" + option_name(key).substr(2), [&target] { target = false; }, "skip " + help);
}

}  // namespace ktc::app
