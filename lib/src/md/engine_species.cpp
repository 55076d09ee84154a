// The pair forces of a mixture (PairEngine with a PairTable): see ktc/md/engine.hpp.
#include <ktc/md/engine.hpp>

#include <ktc/core/error.hpp>

#include "md/pair_kernel.hpp"

#include <string>
#include <type_traits>
#include <variant>

namespace ktc {

namespace detail {

/// A mixture's pairs as the loop sees them: the kernel of pair (a, b) at a·S + b, of one type B
/// (one Lucy per pair, say: no dispatch per pair), or ktc::Potential when the table mixes types;
/// each pair cut at its own range (the list follows the largest).
template <class B>
struct SpeciesKernel {
  std::vector<B> pair;
  std::vector<double> range2;
  const std::uint8_t* species;
  std::size_t S;
};

template <class B>
inline PairValue pair_value(const SpeciesKernel<B>& q, std::size_t i, std::size_t j, double r2) {
  const std::size_t c = q.species[i] * q.S + q.species[j];
  const B& b = q.pair[c];
  const double r = std::sqrt(r2);
  const bool within = r2 < q.range2[c];
  return {within ? b.phi(r) : 0.0, within ? -force_over_r(b, r) : 0.0, within};
}

}  // namespace detail

namespace {

/// The table's S² kernels as type B (each entry holds a B).
template <class B>
detail::SpeciesKernel<B> species_kernel(const PairTable& t, const Particles& s) {
  detail::SpeciesKernel<B> k{{}, {}, s.species.data(), static_cast<std::size_t>(t.species())};
  for (const Potential& p : t.pairs()) {
    if constexpr (std::is_same_v<B, Potential>) k.pair.push_back(p);
    else k.pair.push_back(std::get<B>(p.variant()));
    k.range2.push_back(p.range() * p.range());
  }
  return k;
}

/// The SPH kernels (Kernel<Shape>): the types a mixture's pair loop is specialised for; the others
/// go through ktc::Potential (a dispatch per pair).
template <class B>
struct is_sph_kernel : std::false_type {};
template <class Shape>
struct is_sph_kernel<Kernel<Shape>> : std::true_type {};

/// Whether every entry of the table holds the same alternative (and it is not a truncation,
/// whose base would need a second dispatch).
bool one_kernel_type(const PairTable& t) {
  const auto& first = t.pairs().front().variant();
  if (std::holds_alternative<TruncatedPotential>(first)) return false;
  for (const Potential& p : t.pairs())
    if (p.variant().index() != first.index()) return false;
  return true;
}

}  // namespace

/// A mixture's forces: one kernel type for the whole table where it can, ktc::Potential otherwise.
PairSums PairEngine::compute_table(const Particles& s, std::vector<double>& f, AtomSums* atoms) const {
  detail::require_species("PairEngine::compute", s);
  if (!one_kernel_type(*table_)) return run_kernel(species_kernel<Potential>(*table_, s), s, f, atoms);
  return std::visit(
      [&](const auto& q) {
        using B = std::decay_t<decltype(q)>;
        if constexpr (is_sph_kernel<B>::value) return run_kernel(species_kernel<B>(*table_, s), s, f, atoms);
        else return run_kernel(species_kernel<Potential>(*table_, s), s, f, atoms);
      },
      table_->pairs().front().variant());
}


}  // namespace ktc
