#pragma once
/// \file md/mixture.hpp
/// A mixture of S species for ktc's MD (docs/md_transport.md, "Mixtures"): the composition as
/// particle counts and each species' mass, beside the MdState (N, ρ, kT, the run) and the pair
/// table (ktc/md/pair_table.hpp). Simulation(table, state, mixture) puts the species on the
/// lattice sites in an order drawn from the state's seed, with Maxwellian velocities of variance
/// kT/m_a and no centre-of-mass motion. The mixture's masses replace MdState::mass. (The kinetic
/// theory's mixture, ktc::Mixture of ktc/mixture/mixture.hpp, is a separate type: the MD needs counts
/// where the theory needs fractions.)
#include <ktc/md/pair_table.hpp>
#include <ktc/md/state.hpp>
#include <ktc/mixture/mixture.hpp>

#include <cstdint>
#include <vector>

namespace ktc {

struct MdMixture {
  std::vector<long> counts;    ///< particles of each species (S entries, summing to MdState::particles)
  std::vector<double> masses;  ///< each species' mass (S entries)
  int species() const { return static_cast<int>(counts.size()); }
  /// x_a = N_a / N.
  double fraction(int a) const;
};

/// Throws InvalidArgument for a bad state (validate(fn, MdState)), a table whose S differs from
/// the mixture's counts or masses, counts not summing to N, a species with no particles, or a
/// mass that is not positive and finite. (The table refuses infinite ranges and asymmetry itself.)
void validate(const char* function, const MdState& s, const MdMixture& m, const PairTable& t);

/// Everything checked before a mixture's run: validate() above, the time step of every pair
/// (validate_time_step with the lighter of the two masses) and the memory (of the widest pair).
void validate_run(const char* function, const MdState& s, const MdMixture& m, const PairTable& t);

/// The MD composition of N particles at mole fractions x (check_mole_fractions): counts
/// round(x_a N), the last species the remainder, with the mixture's masses. Throws
/// InvalidArgument when a species would get no particle.
MdMixture md_mixture(const Mixture& mixture, const std::vector<double>& x, long N);

/// The mixture's S × S pair potentials as the MD's table.
PairTable pair_table(const Mixture& mixture);

/// The species of the N lattice sites: counts[a] sites of species a, in a random order drawn from
/// `seed` (a stream of its own: the positions and velocities of the seed are not changed by it).
std::vector<std::uint8_t> species_labels(const MdMixture& m, std::uint64_t seed);

}  // namespace ktc
