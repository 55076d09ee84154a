// The apps' spelling of a method's option keys (method_options.hpp).
#include "method_options.hpp"


namespace ktc::app {

void add_flag_option(CLI::App& sub, const std::string& name, const std::string& help, bool& target) {
  if (!target) {
    sub.add_flag(name, target, help + " (default off)");
    return;
  }
  sub.add_flag_callback(name, [&target] { target = false; }, "skip " + help);
}

}  // namespace ktc::app
