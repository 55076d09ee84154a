#pragma once
/// \file seeds.hpp
/// The seed of each state point of a stochastic run over many (MD, Bird): the one rule of every
/// app's rows and of Python's elements (docs/design.md, "Threading and determinism").
///
/// State point i of a run seeded `seed` uses seed + i·streams, where `streams` is the number of
/// consecutive seeds one state point takes itself (Green–Kubo's runs seed + r, r < runs; the two
/// EOS runs of Enskog's thermal pressure; 1 for every other method). So every state point, and every
/// run within one, has a random stream of its own: the noise of different state points is
/// independent, as a fit across them (temperatures, densities, rates) assumes. (One seed for every
/// state point would start them all from the same lattice and velocities, and correlate their
/// errors.) An app's row i and Python's element i of the same seed are the same run, digit for
/// digit; a row does not depend on --threads.
#include <cstddef>
#include <cstdint>

namespace ktc {

/// seed + i·streams (modulo 2⁶⁴): the seed of state point i (see above); streams ≥ 1.
constexpr std::uint64_t state_point_seed(std::uint64_t seed, std::size_t i, std::uint64_t streams = 1) noexcept {
  return seed + static_cast<std::uint64_t>(i) * streams;
}

}  // namespace ktc
