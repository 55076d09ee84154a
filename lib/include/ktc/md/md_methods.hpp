#pragma once
/// \file md/md_methods.hpp
/// The registry of state-point MD methods (ktc/md/state_point_method.hpp): ktc-md-transport has a
/// subcommand, Python a function (ktc.<name>) and the docs an option table for each entry, all
/// generated from it. A new method is one more line here (docs/extending.md, "A new MD method").
/// The top of the stack: it includes dense/ (Enskog with the MD thermal pressure) as well as md/.
#include <ktc/dense/enskog_md.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/heat_flow_method.hpp>
#include <ktc/md/transverse_current.hpp>

namespace ktc {

/// Calls f(entry) for every state-point MD method, in the order the front ends list them.
template <class F>
void for_each_state_point_method(F&& f) {
  f(green_kubo_method());
  f(heat_flow_method());
  f(enskog_md_method());
  f(transverse_current_method());
}

}  // namespace ktc
