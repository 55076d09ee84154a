#pragma once
/// \file md/state_point_method.hpp
/// An MD method that runs one state point (ρ, T) at a time, described once: its description
/// (ktc/core/method.hpp: options, columns), the call, the library's validator, and what the front
/// ends need to know about it beyond that — where its options struct keeps the state, the thread
/// count and the target-error request, and which engine runs it in LAMMPS. The apps' subcommand and
/// Python's function of every method in ktc::for_each_state_point_method (ktc/methods.hpp)
/// follow from this entry; a new method adds its entry there and nothing in the front ends.
#include <ktc/core/method.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>
#include <ktc/potential/potential.hpp>

#include <string>

namespace ktc {

struct LammpsOptions;

/// One state-point MD method over the options struct O (which has an MdState) and its result R
/// (which has a RunInfo `run`).
template <class O, class R>
struct StatePointMethod {
  const Method<O, R>& description;
  R (*run)(const Potential&, const O&);
  /// Throws InvalidArgument for options the run would refuse (called for every state point
  /// before the first run, so that every refusal is heard at once).
  void (*validate)(const O&, const Potential&);
  MdState O::*state;
  /// The options' thread count (the run's own parallelism), or nullptr: then the front ends run
  /// the state points in parallel instead, each on one thread.
  int O::*threads = nullptr;
  /// The options' target-error request, or nullptr (no precision on demand); `target_what` names
  /// the coefficients it applies to ("eta and kappa").
  TargetRequest O::*target = nullptr;
  const char* target_what = "";
  /// The same method in LAMMPS (ktc/md/lammps/lammps.hpp), or nullptr (native engine only).
  R (*lammps)(const Potential&, const O&, const LammpsOptions&) = nullptr;
  /// The seeds one state point takes (ktc::state_point_seed's `streams`): its independent runs.
  std::uint64_t (*streams)(const O&) = nullptr;
  /// The apps' subcommand when it is not the name with '_' written '-' (heat_flow: "heat").
  const char* subcommand = nullptr;
};

/// The refusals of one state point before any run (the front ends check every point before the
/// first): with the native engine the method's validator; with LAMMPS the state's time step (the
/// same integrator there), the rest being LAMMPS's own to judge.
template <class O, class R>
void validate_state_point(const StatePointMethod<O, R>& m, const O& o, const Potential& p, bool lammps) {
  if (lammps) validate_time_step(m.description.name.c_str(), o.*m.state, p);
  else m.validate(o, p);
}

/// The apps' subcommand of `m`: its `subcommand`, else its name with '_' written '-'.
template <class O, class R>
std::string subcommand_name(const StatePointMethod<O, R>& m) {
  if (m.subcommand) return m.subcommand;
  std::string s = m.description.name;
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

}  // namespace ktc
