// A mixture's composition and its checks: see ktc/md/mixture.hpp.
#include <ktc/md/mixture.hpp>

#include <ktc/core/error.hpp>

#include "core/random.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace ktc {

MdMixture md_mixture(const Mixture& mix, const std::vector<double>& x, long N) {
  check_mole_fractions("md_mixture", x, mix.size());
  MdMixture m;
  long used = 0;
  for (int a = 0; a < mix.size(); ++a) {
    const long n = a + 1 < mix.size() ? std::lround(x[static_cast<std::size_t>(a)] * static_cast<double>(N)) : N - used;
    if (n < 1)
      throw InvalidArgument("md_mixture", "x", format_value(x[static_cast<std::size_t>(a)]),
                            "species " + mix.species(a).name + " gets " + std::to_string(n) + " of " + std::to_string(N) +
                                " particles (at least 1)");
    m.counts.push_back(n), m.masses.push_back(mix.mass(a)), used += n;
  }
  return m;
}

PairTable pair_table(const Mixture& mix) {
  std::vector<Potential> pairs;
  for (int a = 0; a < mix.size(); ++a)
    for (int b = 0; b < mix.size(); ++b) pairs.push_back(mix.pair(a, b));
  return PairTable(mix.size(), pairs);
}

double MdMixture::fraction(int a) const {
  const long N = std::accumulate(counts.begin(), counts.end(), 0L);
  return static_cast<double>(counts.at(static_cast<std::size_t>(a))) / static_cast<double>(N);
}

namespace {

std::string entry(const char* name, std::size_t a) { return std::string(name) + "[" + std::to_string(a) + "]"; }

void validate_composition(const char* fn, const MdState& s, const MdMixture& m, int S) {
  if (m.counts.size() != static_cast<std::size_t>(S))
    throw InvalidArgument(fn, "mixture.counts", std::to_string(m.counts.size()) + " species",
                          "the pair table has " + std::to_string(S));
  if (m.masses.size() != static_cast<std::size_t>(S))
    throw InvalidArgument(fn, "mixture.masses", std::to_string(m.masses.size()) + " species",
                          "the pair table has " + std::to_string(S));
  long N = 0;
  for (std::size_t a = 0; a < m.counts.size(); ++a) {
    if (m.counts[a] < 1) throw InvalidArgument(fn, entry("mixture.counts", a), std::to_string(m.counts[a]), "every species needs a particle");
    if (m.counts[a] > max_md_particles)
      throw InvalidArgument(fn, entry("mixture.counts", a), std::to_string(m.counts[a]), "more than an MD run takes");
    N += m.counts[a];
    if (!(m.masses[a] > 0 && std::isfinite(m.masses[a])))
      throw InvalidArgument(fn, entry("mixture.masses", a), format_value(m.masses[a]), "must be positive and finite");
  }
  if (N != s.particles)
    throw InvalidArgument(fn, "mixture.counts", "sum " + std::to_string(N),
                          "must equal state.particles (" + std::to_string(s.particles) + ")");
}

}  // namespace

void validate(const char* fn, const MdState& s, const MdMixture& m, const PairTable& t) {
  validate(fn, s);
  validate_composition(fn, s, m, t.species());
}

void validate_run(const char* fn, const MdState& s, const MdMixture& m, const PairTable& t) {
  validate(fn, s, m, t);  // the time steps and the memory are judged against a valid state, together
  check_all({[&] {
               MdState pair_state = s;
               for (int a = 0; a < t.species(); ++a)
                 for (int b = a; b < t.species(); ++b) {
                   pair_state.mass = std::min(m.masses[static_cast<std::size_t>(a)], m.masses[static_cast<std::size_t>(b)]);
                   validate_time_step(fn, pair_state, t.potential(a, b));
                 }
             },
             [&] {
               // One byte of species per particle beside the single-species arrays.
               const double bytes = md_memory_estimate(s, t.widest()) + static_cast<double>(s.particles);
               require_md_memory(fn, bytes, s.particles);
             }});
}

std::vector<std::uint8_t> species_labels(const MdMixture& m, std::uint64_t seed) {
  std::vector<std::uint8_t> label;
  for (std::size_t a = 0; a < m.counts.size(); ++a) label.insert(label.end(), static_cast<std::size_t>(m.counts[a]), static_cast<std::uint8_t>(a));
  detail::Rng rng(seed ^ 0x6d69787475726573ULL);  // "mixtures": a stream apart from the lattice's
  for (std::size_t k = label.size(); k > 1; --k) std::swap(label[k - 1], label[rng.below(static_cast<std::uint32_t>(k))]);
  return label;
}

}  // namespace ktc
