#pragma once
/// \file methods.hpp
/// Every method described once (ktc/core/method.hpp), for the front ends that list them
/// (ktc._ktc.methods(), docs/method_reference.md): the state-point MD methods of the registry
/// (ktc/md/md_methods.hpp, whose subcommands and Python functions are generated), and the
/// described methods whose subcommands and functions are written by hand but read their options
/// and columns from the description.
#include <ktc/bird/bird_method.hpp>
#include <ktc/md/eos_method.hpp>
#include <ktc/md/md_methods.hpp>
#include <ktc/md/sllod_method.hpp>

namespace ktc {

/// Calls f(description) for every described method that is not in the state-point registry.
template <class F>
void for_each_described_method(F&& f) {
  f(sllod_method());
  f(eos_method());
  f(bird_equilibrium_method());
  f(bird_shear_method());
}

}  // namespace ktc
