#pragma once
/// \file cross_section_cache.hpp
/// Repeated calls reuse what they computed: the cross-section tables of the many-temperature path
/// (tabulate_cross_sections, ktc/dilute/collision.hpp) are kept for later calls in this process, so that a
/// notebook's second η(T) of the same potential costs only its γ-quadratures over the table.
///
/// Keyed so that nothing wrong is reused and nothing depends on the history of calls: a hit needs
/// an equal request — the potential's identity (Potential::identity(): the spec of a closed form,
/// a hash of a table's series; a caller's own callables are never cached), the energy range, lmax,
/// the orders that drive refinement and every tolerance and limit of the table and its cross
/// sections — and returns the very table that request built, so its results are the same digits
/// a fresh call gives. (A T list with the same lowest and highest temperature asks for the same
/// range.) The thread count and the work budget are not part of the key: the table does not
/// depend on the first, and only a table that ended ok is kept, never one a budget or an
/// interrupt cut short. Memory is bounded (least recently used tables evicted first);
/// thread-safe (a table is built outside the lock; two threads asking at once may both build).
/// A hit charges nothing to the caller's budget, and the results report the work of this call:
/// zero cross sections for the table.
#include <ktc/dilute/cross_section_table.hpp>
#include <ktc/potential/potential.hpp>

#include <cstddef>
#include <memory>

namespace ktc {

/// The default bound of the cache's memory, 256 MiB (a Lennard-Jones table to l = 12 is ~0.3 MB).
inline constexpr std::size_t default_cross_section_cache_bytes = std::size_t{256} << 20;

/// What the cache holds and has done since the process started (or the last clear).
struct CrossSectionCacheStats {
  long hits = 0, misses = 0;
  std::size_t tables = 0, bytes = 0, capacity = default_cross_section_cache_bytes;
};

CrossSectionCacheStats cross_section_cache_stats();
/// Forgets every table and resets the counts.
void clear_cross_section_cache();
/// Bounds the cache's memory (0: nothing is kept), evicting the least recently used tables beyond it.
void set_cross_section_cache_capacity(std::size_t bytes);

/// The table CrossSectionTable(p, E_min, E_max, lmax, opt) would build: the cached one for an equal
/// request, else built now (and kept when its status is ok). `*built` (if given) says which.
std::shared_ptr<const CrossSectionTable> cached_cross_section_table(const Potential& p, double E_min, double E_max, int lmax,
                                                                  const CrossSectionTableOptions& opt, bool* built = nullptr);

}  // namespace ktc
