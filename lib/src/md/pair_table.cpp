// The pair potentials of a mixture: see ktc/md/pair_table.hpp.
#include <ktc/md/pair_table.hpp>

#include <ktc/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace ktc {

namespace {

std::string pair_name(int a, int b) { return "pairs[" + std::to_string(a) + "][" + std::to_string(b) + "]"; }

void check_pair(const Potential& p, int a, int b, int dim) {
  const char* fn = "PairTable";
  if (!std::isfinite(p.range())) throw InvalidArgument(fn, pair_name(a, b), p.spec(), "needs a finite range");
  if (p.core() > 0) throw InvalidArgument(fn, pair_name(a, b), p.spec(), "a hard core has no forces to integrate");
  if (p.dim() != dim)
    throw InvalidArgument(fn, pair_name(a, b), p.spec(), "is in " + std::to_string(p.dim()) + "D, the table in " + std::to_string(dim) + "D");
}

}  // namespace

PairTable::PairTable(const Potential& p) : PairTable(1, {p}) {}

PairTable::PairTable(int species, const std::vector<Potential>& pairs) : S_(species), pairs_(pairs) {
  const char* fn = "PairTable";
  if (species < 1 || species > max_species)
    throw InvalidArgument(fn, "species", std::to_string(species), "must be in 1 … " + std::to_string(max_species));
  const auto n = static_cast<std::size_t>(species) * static_cast<std::size_t>(species);
  if (pairs.size() != n)
    throw InvalidArgument(fn, "pairs", std::to_string(pairs.size()) + " potentials", "needs S² = " + std::to_string(n));
  for (int a = 0; a < S_; ++a)
    for (int b = 0; b < S_; ++b) {
      check_pair(potential(a, b), a, b, pairs_.front().dim());
      if (b > a && potential(a, b).spec() != potential(b, a).spec())
        throw InvalidArgument(fn, pair_name(b, a), potential(b, a).spec(),
                              "the table must be symmetric: " + pair_name(a, b) + " is " + potential(a, b).spec());
      range_ = std::max(range_, potential(a, b).range());
    }
}

const Potential& PairTable::widest() const {
  return *std::max_element(pairs_.begin(), pairs_.end(),
                           [](const Potential& x, const Potential& y) { return x.range() < y.range(); });
}

}  // namespace ktc
