#include "app_support.hpp"
#include "columns.hpp"
#include "suggest_options.hpp"
#include "threads.hpp"

#include <cmath>
#include <cstdio>

#include <ktc/mixture/mixture.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/unit_scales.hpp>

#include <ktc/core/error.hpp>
#include <ktc/core/interrupt.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/core/suggest.hpp>
#include <ktc/version.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <signal.h>
#include <iostream>
#include <sstream>


namespace ktc::app {
namespace {

/// True when one of the spec's items (after "name:", split at commas) is `key`=...: not the same
/// text inside another key's value, such as a table path ".../dim=3/phi.txt".
bool names_key(const std::string& spec, const std::string& key) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos) return false;
  for (const std::string& item : split_text(spec.substr(colon + 1), ','))
    if (item.compare(0, key.size() + 1, key + "=") == 0) return true;
  return false;
}

}  // namespace

std::string with_range(const std::string& spec, double h) {
  if (!(h > 0) || !std::isfinite(h)) throw BadInput("--h must be finite and > 0");
  char buf[64];
  std::snprintf(buf, sizeof buf, "h=%.17g", h);
  return spec + (spec.find(':') == std::string::npos ? ":" : ",") + buf;
}

void add_common_options(CLI::App& cli, CommonOptions& o, const std::string& rtol_help, const std::string& mass_help) {
  option(cli, "--potential", o.spec, "potential SPEC name[:key=value,...] (default lucy)");
  option(cli, "--dim", o.dim, "space dimension 2 or 3 (default: the potential's, 2 for lucy)");
  option(cli, "--h", o.h, "range of the kernel (same as the spec's h=; results in the units of that range)");
  option(cli, "--m", o.mass, mass_help);
  if (!rtol_help.empty()) option(cli, "--rtol", o.rtol, rtol_help);  // an app that uses no tolerance takes none
  add_threads_option(cli, o.threads);
  cli.add_flag("--quiet", o.quiet, "no progress line on stderr (drawn only when stderr is a terminal)");
}

void add_units_option(CLI::App& cli, CommonOptions& o) {
  // The library's names, in any case: o.units holds the canonical one ("SI" reads as "si").
  auto read = [&o](const std::string& s) {
    try {
      o.units = ktc::to_string(ktc::unit_system_from_string(s));
    } catch (const ktc::InvalidArgument& e) {
      throw BadInput(std::string("--units: ") + e.what());
    }
  };
  cli.add_option_function<std::string>("--units", read,
                 "reduced (default: m = k_B = 1) | si (k_B = 1.380649e-23 J/K; give the potential in m and J, --m in kg, "
                 "--T in K; eta in Pa s, kappa in W/(m K))")
      ->type_name("TEXT");
}

std::string units_description(const CommonOptions& o, int dim) {
  if (o.units != "si") return "reduced: m = k_B = 1, lengths in the range h (or sigma) of the potential";
  const std::string common = "SI: T in K, lengths in m, energies in J, mass in kg, k_B = 1.380649e-23 J/K; ";
  if (dim == 2) return common + "2D: eta in kg/s (Pa s m), kappa in W/K, D in m^2/s, nD in 1/s, B2 in m^2, B3 in m^4, rho in 1/m^2";
  return common + "eta in Pa s, kappa in W/(m K), D in m^2/s, nD in 1/(m s), B2 in m^3, B3 in m^6, rho in 1/m^3";
}

void add_budget_option(CLI::App& cli, CommonOptions& o) {
  option(cli, "--max-evaluations", o.max_evaluations,
                 "work budget in potential (B2, B3: Mayer-function) evaluations (default " +
                     ktc::format_value(static_cast<double>(ktc::default_max_evaluations)) + "; <= 0: unlimited). "
                 "When it is spent the best values are printed with their errors, status budget_exhausted, exit 3");
}


Potential resolve_common_options(const CLI::App& cli, const CommonOptions& o) {
  record_tolerance("rtol", o.rtol);
  if (cli.count("--dim") && o.dim != 2 && o.dim != 3) throw BadInput("--dim must be 2 or 3");
  if (!(o.rtol > 0 && o.rtol < 1)) throw BadInput("--rtol must be in (0, 1)");
  ktc::validate_threads("--threads", o.threads);
  if (!(o.mass > 0) || !std::isfinite(o.mass)) throw BadInput("--m must be finite and > 0");
  const Potential pot = resolve_potential(cli, o.spec, o.dim, o.h);
  // SI-sized numbers in reduced units, Å/K in SI (the mass only when given: B2 does not use it)
  ktc::check_unit_scales(pot, ktc::unit_system_from_string(o.units), cli.count("--m") ? o.mass : 0.0);
  return pot;
}

void check_species_scales(const Mixture& mix, const CommonOptions& o) {
  const ktc::UnitSystem units = ktc::unit_system_from_string(o.units);
  std::string refused;  // every species' and pair's refusal, in one message
  auto check = [units, &refused](const std::string& what, const Potential& p, double mass) {
    try {
      ktc::check_unit_scales(p, units, mass);
    } catch (const ktc::InvalidArgument& e) {
      refused += (refused.empty() ? "" : "; ") + what + ": " + e.what();
    }
  };
  for (int i = 0; i < mix.size(); ++i) check("--species " + mix.species(i).name, mix.species(i).potential, mix.mass(i));
  for (int i = 0; i < mix.size(); ++i)
    for (int j = i + 1; j < mix.size(); ++j)
      if (!mix.by_rule(i, j)) check("--pair " + mix.species(i).name + "-" + mix.species(j).name, mix.pair(i, j), 0.0);
  if (!refused.empty()) throw BadInput(refused);
}

Potential resolve_potential(const CLI::App& cli, const std::string& spec_text, int dim, double h) {
  if (cli.count("--dim") && dim != 2 && dim != 3) throw BadInput("--dim must be 2 or 3");
  std::string spec = cli.count("--h") ? with_range(spec_text, h) : spec_text;
  // --dim is the spec's dim= when the spec has none (hard-sphere and lennard-jones would otherwise
  // keep their own default of 3 and then conflict).
  if (cli.count("--dim") && !names_key(spec, "dim"))
    spec += (spec.find(':') == std::string::npos ? ":dim=" : ",dim=") + std::to_string(dim);
  const Potential pot = parse_potential(spec, dim == 0 ? 2 : dim);
  if (cli.count("--dim") && pot.dim() != dim) throw BadInput("--dim conflicts with the potential's dim");
  return pot;
}

}  // namespace ktc::app
