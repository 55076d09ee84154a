#pragma once
/// \file mixture_spec.hpp
/// The text form of a mixture, shared by ktc-mixture, ktc-md-transport and Python:
///
///     species:  NAME=POTENTIAL[;m=MASS]     e.g.  A=lucy:h=1   B=lucy:h=1.5;m=2   Ar=lj:sigma=3.35,eps=141.5;m=39.948
///     pair:     NAME-NAME=POTENTIAL          e.g.  A-B=lucy:h=1.2
///     rule:     none | lorentz-berthelot | mean-range | mean-kernel
///
/// NAME is a letter followed by letters, digits or '_'; POTENTIAL is a spec of
/// ktc/potential/potential_spec.hpp (its grammar, its errors); MASS a positive finite number (default 1).
/// Every fault throws InvalidArgument naming the text.
#include <ktc/mixture/mixture.hpp>

#include <string>
#include <vector>

namespace ktc {

/// The dimension of a species spec without dim= whose potential has no default of its own.
inline constexpr int default_mixture_dim = 2;

MixtureSpecies parse_species(const std::string& text, int default_dim = default_mixture_dim);

/// An unlike pair's text: the two species' names and the potential.
struct PairSpec {
  std::string first, second;
  Potential potential;
};
PairSpec parse_pair(const std::string& text, int default_dim = default_mixture_dim);

/// The mixture of `species` texts, unlike `pairs` texts and a `rule` name; species names in the
/// pairs must be among the species.
Mixture parse_mixture(const std::vector<std::string>& species, const std::vector<std::string>& pairs = {},
                      const std::string& rule = "none", int default_dim = default_mixture_dim);

/// A species as text, NAME=POTENTIAL;m=MASS: the potential's full spec and the mass's shortest
/// round-trip digits, so that parse_species reads back the same species.
std::string species_text(const MixtureSpecies& species);

/// The pair (i, j) as text, NAME-NAME=POTENTIAL (the pair's potential, given or made by the rule).
std::string pair_text(const Mixture& mixture, int i, int j);

/// The text form of a mixture, which parse_mixture(species, pairs, rule) reads back to the same
/// mixture: every species (species_text), the unlike pairs that were given (not those made by the
/// rule) and the rule's name. Python's repr(ktc.Mixture) is written from it.
struct MixtureText {
  std::vector<std::string> species, pairs;
  std::string rule;
};
MixtureText mixture_text(const Mixture& mixture);

}  // namespace ktc
