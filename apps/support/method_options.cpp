// The apps' spelling of a method's option keys (method_options.hpp).
#include "method_options.hpp"


namespace ktc::app {

void add_flag_option(CLI::App& sub, const std::string& key, const std::string& help, bool& target) {
  if (!target) {
    sub.add_flag(ktc::app_option_name(key), target, help + " (default off)");
    return;
  }
  sub.add_flag_callback(ktc::app_option_name(key, true), [&target] { target = false; }, "skip " + help);
}

}  // namespace ktc::app
