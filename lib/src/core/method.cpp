// The spellings of ktc/core/method.hpp's option kinds (the fault suite's kind names) and column
// spans, the apps' option names and the front ends' keys of options fields.
#include <ktc/core/method.hpp>

#include <algorithm>
#include <map>

namespace ktc {

const char* to_string(OptionKind k) noexcept {
  switch (k) {
    case OptionKind::real: return "real";
    case OptionKind::positive: return "positive";
    case OptionKind::nonnegative: return "nonnegative";
    case OptionKind::count: return "count";
    case OptionKind::whole: return "whole";
    case OptionKind::seed: return "seed";
    case OptionKind::flag: return "flag";
    case OptionKind::text: return "text";
  }
  return "?";
}

const char* to_string(ColumnSpan s) noexcept {
  switch (s) {
    case ColumnSpan::one: return "one";
    case ColumnSpan::species: return "species";
    case ColumnSpan::pairs: return "pairs";
    case ColumnSpan::ordered_pairs: return "ordered_pairs";
    case ColumnSpan::all_pairs: return "all_pairs";
    case ColumnSpan::binary: return "binary";
  }
  return "?";
}

namespace {

/// Removes `prefix` from the front of `text`: false (and `text` as it was) when it does not start with it.
bool strip(std::string& text, const std::string& prefix) {
  if (text.compare(0, prefix.size(), prefix) != 0) return false;
  text.erase(0, prefix.size());
  return true;
}

}  // namespace

std::string app_option_name(const std::string& key, bool flag_on_by_default) {
  std::string name = (flag_on_by_default ? "--no-" : "--") + key;
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

std::string option_key(const std::string& argument) {
  // By the path below the options struct: a field's key where it differs from its name, and
  // where one C++ name has two keys, by its struct (an MdState's particles are N, Bird's are particles).
  static const std::map<std::string, std::string> renamed{
      {"rel_tol", "rtol"}, {"order_tol", "tol"}, {"mass", "m"}, {"boltzmann", "k_B"},
      {"state.particles", "N"}, {"state.temperature", "T"}, {"state.density", "rho"}, {"state.mass", "m"},
      {"state.boltzmann", "k_B"}, {"target.error", "target_error"}, {"target.max_steps", "max_steps"},
      {"fit.rel_tol", "fit_tol"}, {"chi_table.abs_tol", "rtol"}, {"collision.rel_tol", "rtol"},
      {"number_density", "n"}};
  std::string path = argument;
  const bool in_options = strip(path, "opt.") || strip(path, "options.");
  if (const auto it = renamed.find(path); it != renamed.end()) return it->second;
  if (strip(path, "state.") || strip(path, "collision.") || strip(path, "eos.") || in_options) return path;
  return argument;
}

}  // namespace ktc
