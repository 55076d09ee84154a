#pragma once
/// \file potential_spec.hpp
/// Parsing of potential specifications for the apps: `name[:key=value,...]`, e.g. `lucy`,
/// `lucy:dim=3,h=2`, `wendland-c2:dim=2`, `lennard-jones`, `inverse-power:n=2,eps=0.5`,
/// `table:file=PATH,dim=3` (ktc/tabulated_potential.hpp).
///
/// The grammar is strict, since a typo must not silently become another potential: after a known
/// name (or alias), either nothing or ':' and one or more items `key=value` separated by single
/// commas; every key known to that potential and given once; every value non-empty. A number is
/// the whole value in decimal notation (`parse_finite_number`): no blanks, no trailing characters,
/// not nan or inf, no overflow, no hex; `dim` is 2 or 3. The value of `file=` is a path taken as written (it may
/// hold blanks, not commas). No control characters anywhere. Anything else throws InvalidArgument
/// naming the key and the value. A parsed potential is checked once more: φ and φ′ finite where
/// the potential is finite (a value such as h = 1e-150 that overflows φ′ is refused).
#include <ktc/potential.hpp>

#include <string>
#include <vector>

namespace ktc {

/// One entry of the potential catalogue: its name, aliases, keys and a one-line description.
struct PotentialInfo {
  std::string name;
  std::vector<std::string> aliases;
  std::vector<std::string> keys;
  std::string description;
  /// φ(0) finite (a soft core, finite range): the parser then checks φ and φ′ finite on the whole
  /// of [0, range]; otherwise (hard or singular cores) from the reference diameter outwards.
  bool soft = false;
};

/// Why `text` is not, as a whole, a finite double in decimal notation (strtod's, without its hex
/// floats and its nan and inf): "empty", "contains blanks", "not a number", "trailing characters",
/// "overflows a double", "not finite" (nan, inf), "not in decimal notation" (0x10); nullptr when
/// it is one, and then `out` is set. A value that underflows is accepted (rounded to a
/// subnormal or 0 as strtod rounds it): it is a finite number, and tables hold such tails.
const char* number_problem(const std::string& text, double& out);

/// `number_problem(text, out) == nullptr`: the whole of `text` is a finite number. Shared by the
/// spec parser, the table reader and the apps.
bool parse_finite_number(const std::string& text, double& out);

/// `text` in double quotes for an error message: control bytes as backslash-x and two hex
/// digits, double quotes and backslashes preceded by a backslash, cut to its first 120 bytes with
/// "..." (so that a message stays one readable line).
std::string quote_input(const std::string& text);

/// Every potential `parse_potential` understands.
const std::vector<PotentialInfo>& potential_catalogue();

/// Multi-line help text listing the catalogue (for `--help`).
std::string potential_help();

/// Parses a specification. `default_dim` is used when the spec has no `dim` key (hard-sphere and
/// lennard-jones default to 3 and hard-disk to 2 regardless). Throws InvalidArgument naming the
/// spec, the key or the value for an unknown name, an unknown key, a malformed or bad value (the
/// grammar above), and for a table every fault of its file (load_tabulated_potential).
Potential parse_potential(const std::string& spec, int default_dim = 2);

/// The inverse power truncated and shifted at rc, ε[(σ/r)^n − (σ/rc)^n] for r < rc (continuous;
/// the force jumps by nε(σ/rc)^n/rc there): a steep, finite-range, hard-disk-like repulsion for
/// the MD ("inverse-power:...,rc=..."). A UserPotential; its spec() parses back.
Potential truncated_inverse_power(const InversePower& p, double rc);

}  // namespace ktc
