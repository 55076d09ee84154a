#pragma once
// A method's description (ktc/core/method.hpp) as a subcommand's options and a table's columns:
// the apps take every option a method describes as --key (its '_' written '-'), its help and
// default from the description, and print its columns under their names.
#include "app_support.hpp"
#include "default_units.hpp"

#include <ktc/core/method.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ktc::app {

/// `value` as --help shows a default.
template <class T>
std::string default_text(const T& value) {
  if constexpr (std::is_same_v<T, bool>) return value ? "on" : "off";
  else if constexpr (std::is_same_v<T, std::string>) return value;
  else if constexpr (std::is_floating_point_v<T>) return help_value(value);
  else return std::to_string(value);
}

/// A flag option `name` (MethodOption::app_option): --key turns `target` on when it is off by
/// default; --no-key turns it off when it is on by default (the help says what it skips).
void add_flag_option(CLI::App& sub, const std::string& name, const std::string& help, bool& target);

/// Every option of `m` on `sub` (as its flag, or --key; not the apps' common options, which each
/// app adds once), bound to the fields of `opts` (whose values are the defaults shown).
template <class O, class R>
void add_method_options(CLI::App& sub, const ktc::Method<O, R>& m, O& opts) {
  for (const ktc::MethodOption<O>& o : m.options) {
    if (o.common) continue;
    std::visit(
        [&](const auto& ref) {
          auto& target = ref(opts);
          const std::string help = o.help + " (default " + default_text(target) + (o.time ? si_default_help("tau") : "") + ")";
          if constexpr (std::is_same_v<std::decay_t<decltype(target)>, bool>) add_flag_option(sub, o.app_option, o.help, target);
          else option(sub, o.app_option, target, help);
        },
        o.ref);
  }
}

/// The option `key` of `m` on `cli` as the apps spell it (MethodOption::app_option), bound to the
/// app's own `target` (whose value is the default shown), with the description's help.
template <class O, class R, class T>
CLI::Option* add_described_option(CLI::App& cli, const ktc::Method<O, R>& m, const std::string& key, T& target) {
  const ktc::MethodOption<O>* o = m.option(key);
  if (!o) throw std::logic_error(m.name + " describes no option " + key);
  return option(cli, o->app_option, target, o->help + " (default " + default_text(target) + ")");
}

/// The cells of `r` in `m`'s columns: numbers and counts as they are, statuses and words as text.
template <class O, class R>
std::vector<Cell> method_cells(const ktc::Method<O, R>& m, const R& r) {
  std::vector<Cell> row;
  for (const ktc::MethodColumn<R>& c : m.columns)
    std::visit(
        [&](auto get) {
          const auto v = get(r);
          if constexpr (std::is_same_v<decltype(v), const ktc::Status>) row.emplace_back(std::string(ktc::to_string(v)));
          else if constexpr (std::is_same_v<decltype(v), const char* const>) row.emplace_back(std::string(v));
          else row.emplace_back(v);
        },
        c.get);
  return row;
}

}  // namespace ktc::app
