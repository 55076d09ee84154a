#pragma once
/// \file potential_registry.hpp
/// The potential registry: every potential type's spec name, aliases, keys, description, default
/// dimension, soft-core flag and constructor from parsed key=values, in one entry per spec name.
///
/// Each type in `Potential::Variant` states its entries in its static `registry()`, defined next
/// to the type's constructor (lib/src/potential/potential.cpp; the table's with its reader); the registry is
/// their concatenation in the variant's order, so adding a type to the variant registers it.
/// `parse_potential`, `potential_catalogue()`/`potential_help()` (every app's `--help`), Python's
/// `ktc.potentials()` and the docs' catalogue (docs/apps.md, checked by a test) all read it.
/// Every entry also takes the truncation keys `rc` and `shift` (TruncatedPotential), appended by
/// the registry so that no type repeats them.
#include <ktc/potential/potential.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ktc {

/// A spec key and a short help text ("" when the name says it all).
struct PotentialKey {
  std::string name;
  std::string help;
  bool text = false;  ///< the value is text taken as written (table's file=PATH), not a number
};

/// The parsed key=values of one spec, handed to a registry entry's constructor. Numbers are
/// already checked to be finite decimals; `dim()` is the spec's dim, else the entry's default,
/// else the parser's default_dim.
class SpecValues {
 public:
  SpecValues(std::string spec, int dim, std::map<std::string, double> numbers, std::map<std::string, std::string> texts);
  const std::string& spec() const { return spec_; }
  int dim() const { return dim_; }
  bool has(const std::string& key) const { return numbers_.count(key) > 0 || texts_.count(key) > 0; }
  double get(const std::string& key, double fallback) const;  ///< the number given for key, else fallback
  std::string text(const std::string& key) const;             ///< the text given for key, else ""

 private:
  std::string spec_;
  int dim_;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
};

/// One entry of the potential catalogue.
struct PotentialInfo {
  std::string name;
  std::vector<std::string> aliases;
  std::vector<PotentialKey> keys;  ///< the type's own, then (appended by the registry) rc and shift
  std::string description;         ///< one line
  int default_dim = 0;             ///< dim when the spec has none; 0: the caller's default
  /// φ(0) finite (a soft core, finite range): the parser then checks φ and φ′ finite on the whole
  /// of [0, range]; otherwise (hard or singular cores) from the reference diameter outwards.
  bool soft = false;
  std::function<Potential(const SpecValues&)> make;  ///< the constructor from parsed key=values
  /// kT/ε of a typical table for this potential (ktc-viscosity's default --T); empty: Table 4's
  /// (Hoover & Hess), which belong to the kernels — far below kT/ε ~ 0.5 an attractive well
  /// orbits down to E ~ 1e-7 ε and costs more than the default budget.
  std::vector<double> temperatures = {};
  /// The keys that hold the potential's own scales (ktc/potential/unit_scales.hpp, potential_scales; the unit
  /// check and the SI defaults of the MD apps read them): its length (σ, or a kernel's range h)
  /// and its energy (ε). "" when it has none by name: the length is then the reference diameter,
  /// and the energy a kernel's integral ∫φ d^Dx / h^D (1/h^D for the unit-integral kernels, whose
  /// reduced units these are; hoover-posch's eps= is an amplitude), else |φ(0)| where finite.
  std::string length_key = "", energy_key = "";

  bool takes(const std::string& key) const;  ///< key is one of `keys`
};

/// The keys every entry takes: rc (cut radius) and shift (energy|force|none).
const std::vector<PotentialKey>& truncation_keys();

/// Every potential `parse_potential` understands, in the variant's order.
const std::vector<PotentialInfo>& potential_catalogue();

/// The entry of spec name `name` (or an alias; a truncated potential is its base's entry);
/// nullptr when there is none (a user potential).
const PotentialInfo* find_potential_info(const std::string& name);

/// Multi-line help text listing the catalogue (for `--help`).
std::string potential_help();

}  // namespace ktc
