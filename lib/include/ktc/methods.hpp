#pragma once
/// \file methods.hpp
/// Every method described once (ktc/core/method.hpp), at the top of the stack (it includes md/,
/// dense/, bird/, mixture/ and export/). The registry of state-point MD methods (ktc/md/state_point_method.hpp):
/// ktc-md-transport has a subcommand, Python a function (ktc.NAME) and the docs an option table
/// for each entry, all generated from it — a new method is one more line in
/// for_each_state_point_method (docs/extending.md, "A new MD method"). And the described methods
/// whose subcommands and Python functions are written by hand but read their options and columns
/// from the description (for_each_described_method). Both are listed by ktc._ktc.methods() and
/// docs/method_reference.md.
#include <ktc/bird/bird_method.hpp>
#include <ktc/dense/enskog_md.hpp>
#include <ktc/dilute/dilute_methods.hpp>
#include <ktc/dense/enskog_mixture_method.hpp>
#include <ktc/export/export_method.hpp>
#include <ktc/md/eos_method.hpp>
#include <ktc/md/green_kubo_binary_method.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/heat_flow_method.hpp>
#include <ktc/md/sllod_method.hpp>
#include <ktc/md/transverse_current.hpp>
#include <ktc/mixture/mixture_method.hpp>
#include <ktc/sph/sph_transport.hpp>

#include <optional>
#include <string>

namespace ktc {

/// Calls f(entry) for every state-point MD method, in the order the front ends list them.
template <class F>
void for_each_state_point_method(F&& f) {
  f(green_kubo_method());
  f(heat_flow_method());
  f(enskog_md_method());
  f(transverse_current_method());
}

/// Calls f(description) for every described method that is not in the state-point registry.
template <class F>
void for_each_described_method(F&& f) {
  f(sllod_method());
  f(green_kubo_binary_method());
  f(eos_method());
  f(bird_equilibrium_method());
  f(bird_shear_method());
  f(deflection_method());
  f(cross_section_method());
  f(omega_method());
  f(transport_method());
  f(virial_method());
  f(mixture_transport_method());
  f(enskog_mixture_method());
  f(export_method());
  f(sph_dilute_method());
}

/// The apps' option for the key `key` as the descriptions spell it (MethodOption::app_option: the
/// same in every description that has the key — a test holds them to it), or nothing when no
/// description has it. The apps name a refused argument with it (ktc::option_key's key).
inline std::optional<std::string> app_option_for_key(const std::string& key) {
  std::optional<std::string> found;
  auto look = [&](const auto& m) {
    for (const auto& o : m.options)
      if (!found && o.key == key) found = o.app_option;
  };
  for_each_state_point_method([&](const auto& e) { look(e.description); });
  for_each_described_method(look);
  return found;
}

}  // namespace ktc
