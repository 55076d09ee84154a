// --T and --kT: see temperatures.hpp.
#include "temperatures.hpp"

#include "app_support.hpp"

#include <ktc/core/error.hpp>

namespace ktc::app {

void add_temperature_options(CLI::App& cli, TemperatureOptions& o, const std::string& help) {
  CLI::Option* T = option(cli, "--T", o.T, help);
  CLI::Option* kT = option(cli, "--kT", o.kT,
                           "the temperatures as energies k_B T, in the forms of --T: J with --units si, kT/eps in "
                           "reduced units (instead of --T; T = kT/k_B with the run's k_B)");
  T->type_name("LIST");
  kT->type_name("LIST");
}

bool temperatures_given(const CLI::App& cli) { return cli.count("--T") > 0 || cli.count("--kT") > 0; }

std::string temperature_option(const CLI::App& cli) { return cli.count("--kT") ? "--kT" : "--T"; }

std::vector<double> resolve_temperatures(const CLI::App& cli, const TemperatureOptions& o, double boltzmann,
                                         const std::vector<double>& fallback) {
  const bool T = cli.count("--T") > 0, kT = cli.count("--kT") > 0;
  if (T && kT)
    throw BadInput("--T " + o.T + " and --kT " + o.kT +
                   " both give the temperatures (kT = k_B T): give one of them, --T as temperatures or --kT as energies");
  if (!T && !kT) return fallback;
  const std::string name = temperature_option(cli);
  std::vector<double> out = parse_list(kT ? o.kT : o.T, name);
  for (double& x : out) {
    if (!(x > 0)) throw BadInput(name + ": " + ktc::format_value(x) + " is not > 0 (every " + (kT ? "energy kT" : "temperature") + " must be)");
    if (kT) x /= boltzmann;
  }
  return out;
}

}  // namespace ktc::app
