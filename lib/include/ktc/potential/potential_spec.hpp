#pragma once
/// \file potential_spec.hpp
/// Parsing of potential specifications for the apps: `name[:key=value,...]`, e.g. `lucy`,
/// `lucy:dim=3,h=2`, `wendland-c2:dim=2`, `lennard-jones`, `inverse-power:n=2,eps=0.5`,
/// `table:file=PATH,dim=3` (ktc/potential/tabulated_potential.hpp).
///
/// The grammar is strict, since a typo must not silently become another potential: after a known
/// name (or alias), either nothing or ':' and one or more items `key=value` separated by single
/// commas; every key known to that potential and given once; every value non-empty. A number is
/// the whole value in decimal notation (`parse_finite_number`): no blanks, no trailing characters,
/// not nan or inf, no overflow, no hex; `dim` is 2 or 3. The value of `file=` is a path taken as written (it may
/// hold blanks, not commas). No control characters anywhere. Anything else throws InvalidArgument
/// naming the key and the value. A parsed potential is checked once more: φ and φ′ finite where
/// the potential is finite (a value such as h = 1e-150 that overflows φ′ is refused).
///
/// Every potential also takes `rc=R` and `shift=energy|force|none` (default energy, needs rc):
/// the potential cut at R (TruncatedPotential), e.g. `lj:dim=3,rc=2.5,shift=energy`. The names,
/// keys and constructors come from the registry (ktc/potential/potential_registry.hpp).
#include <ktc/potential/potential.hpp>
#include <ktc/potential/potential_registry.hpp>

#include <ktc/core/suggest.hpp>

#include <string>
#include <vector>

namespace ktc {

/// Why `text` is not, as a whole, a finite double in decimal notation (strtod's, without its hex
/// floats and its nan and inf): "empty", "contains blanks", "not a number", "trailing characters",
/// "overflows a double", "not finite" (nan, inf), "not in decimal notation" (0x10); nullptr when
/// it is one, and then `out` is set. A value that underflows is accepted (rounded to a
/// subnormal or 0 as strtod rounds it): it is a finite number, and tables hold such tails.
const char* number_problem(const std::string& text, double& out);

/// `number_problem(text, out) == nullptr`: the whole of `text` is a finite number. Shared by the
/// spec parser, the table reader and the apps.
bool parse_finite_number(const std::string& text, double& out);

/// Parses a specification. `default_dim` is used when the spec has no `dim` key and the entry has
/// no default of its own (hard-sphere, lennard-jones and mie default to 3 and hard-disk to 2). Throws InvalidArgument naming the
/// spec, the key or the value for an unknown name, an unknown key, a malformed or bad value (the
/// grammar above), and for a table every fault of its file (load_tabulated_potential).
Potential parse_potential(const std::string& spec, int default_dim = 2);

}  // namespace ktc
