#pragma once
// MD starting positions (Simulation, md/simulation.cpp; the LAMMPS decks, md/lammps.cpp). Private
// to the library.
#include "core/random.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace ktc::detail {

/// A lattice in a box of sides L[0..2] (square, cubic or elongated; positions three per particle,
/// z = 0 in 2D): ⌈L_d/a⌉ sites along d, a = (V/N)^{1/D}, the first N sites filled, each with a small
/// random displacement.
inline void lattice_positions(Rng& rng, std::size_t N, int dim, const double L[3], std::vector<double>& x) {
  x.assign(3 * N, 0.0);
  const double V = dim == 2 ? L[0] * L[1] : L[0] * L[1] * L[2], a = std::pow(V / static_cast<double>(N), 1.0 / dim);
  std::size_t n[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d) n[d] = static_cast<std::size_t>(std::ceil(L[d] / a - 1e-9));
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t idx[3] = {i % n[0], (i / n[0]) % n[1], i / (n[0] * n[1])};
    for (int d = 0; d < dim; ++d)
      x[3 * i + static_cast<std::size_t>(d)] =
          (static_cast<double>(idx[d]) + 0.5 + 0.1 * (rng.uniform() - 0.5)) * L[d] / static_cast<double>(n[d]);
  }
}

}  // namespace ktc::detail
