#pragma once
/// \file md/pair_table.hpp
/// The pair potentials of a mixture of S species for ktc's MD (docs/md_transport.md, "Mixtures"):
/// a symmetric S × S table, φ_ab = φ_ba, each a finite-range potential without a hard core, all in
/// one dimension. The engine's cells and list follow the largest range (range()); each pair is cut
/// at its own. One species is the table of one potential (the single-species MD is that case).
#include <ktc/potential/potential.hpp>

#include <vector>

namespace ktc {

/// The most species a table holds (the engine stores a species as one byte; S² pair kernels).
inline constexpr int max_species = 16;

class PairTable {
 public:
  /// One species interacting by `p`.
  explicit PairTable(const Potential& p);
  /// S species; `pairs` row-major S × S (pairs[a·S + b] is φ_ab). Throws InvalidArgument for
  /// S < 1 or beyond max_species, S² entries not given, a table that is not symmetric (φ_ab and
  /// φ_ba with different specs), a potential of infinite range or with a hard core, or mixed dimensions.
  PairTable(int species, const std::vector<Potential>& pairs);

  int species() const { return S_; }
  int dim() const { return pairs_.front().dim(); }
  /// φ_ab (a, b in 0 … S − 1).
  const Potential& potential(int a, int b) const { return pairs_.at(static_cast<std::size_t>(a * S_ + b)); }
  /// The largest range of the table: the cut-off of the engine's cells and list.
  double range() const { return range_; }
  /// The potential of the largest range (the first in row-major order): what the single-potential
  /// checks (time step, memory) see when they need one potential.
  const Potential& widest() const;
  /// All S² potentials, row-major.
  const std::vector<Potential>& pairs() const { return pairs_; }

 private:
  int S_;
  std::vector<Potential> pairs_;
  double range_ = 0;
};

}  // namespace ktc
