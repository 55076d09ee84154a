#pragma once
// --T and --kT: the temperatures of a run, given as temperatures or as the energies k_B T (issue
// 31, "units that cannot be mixed up"), registered and resolved here for every app that takes
// temperatures (docs/apps.md, "Temperatures").
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ktc::app {

/// The texts of --T and --kT as given (lists: a,b,c | start:stop:n | log:start:stop:n).
struct TemperatureOptions {
  std::string T, kT;
};

/// Registers --T (`help`: what the temperatures are, their forms and default) and --kT, the same
/// list as energies k_B T — J with --units si, ε-units (kT/ε) in reduced units — instead of --T.
void add_temperature_options(CLI::App& cli, TemperatureOptions& o, const std::string& help);

/// Whether --T or --kT was given.
bool temperatures_given(const CLI::App& cli);

/// The option that gave the temperatures ("--kT" when it did, else "--T"), for a message about them.
std::string temperature_option(const CLI::App& cli);

/// The run's temperatures: --T's list, or --kT's divided by `boltzmann` (the k_B of the run,
/// CommonOptions::boltzmann()), or `fallback` when neither is given. BadInput when both are
/// given (naming both, and that one is enough), and for a temperature that is not > 0.
std::vector<double> resolve_temperatures(const CLI::App& cli, const TemperatureOptions& o, double boltzmann,
                                         const std::vector<double>& fallback);

}  // namespace ktc::app
