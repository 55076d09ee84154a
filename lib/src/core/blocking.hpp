#pragma once
// Mean and standard error of a time series of equal blocks by the blocking method (Flyvbjerg &
// Petersen 1989): the standard error of the block means is computed as neighbouring blocks are
// merged, down to `min_blocks` blocks, and the largest value is kept (correlations longer than a
// fine block make the fine-level value too small). Private to the library (Monte Carlo and MD).
#include <algorithm>
#include <cmath>
#include <vector>

namespace ktc::detail {

struct BlockStats {
  double mean = 0, stderr_ = 0;
};

inline BlockStats block_stats(std::vector<double> v, int min_blocks) {
  BlockStats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  while (static_cast<int>(v.size()) >= min_blocks) {
    const double n = static_cast<double>(v.size());
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.stderr_ = std::max(s.stderr_, std::sqrt(ss / (n - 1) / n));
    if (v.size() % 2) break;
    std::vector<double> w(v.size() / 2);
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = 0.5 * (v[2 * k] + v[2 * k + 1]);
    v.swap(w);
  }
  return s;
}

/// The fine blocks of a production asked to be `items` long (MD steps, Bird's collisions or steps):
/// `count` = min_blocks · 2^k blocks (at most 64 min_blocks and `max_count`) of `per` items each,
/// covering the request —
/// count · per ≥ items, never shorter (a per = ⌊items / count⌋ truncation once ran `--steps 400`
/// as 256) —, the most blocks that overshoot by at most a sixteenth; min_blocks blocks of
/// ⌈items / min_blocks⌉ when none does. The run is `total()` long and reports it in its steps.
struct FineBlocks {
  long count, per;
  long total() const { return count * per; }
};

inline FineBlocks covering_blocks(long items, int min_blocks, long max_count) {
  FineBlocks best{min_blocks, (items + min_blocks - 1) / min_blocks};
  for (long f = 2L * min_blocks; f <= 64L * min_blocks && f <= max_count; f *= 2) {
    const long per = (items + f - 1) / f;
    if (f * per * 16 <= items * 17) best = {f, per};
  }
  return best;
}
inline FineBlocks covering_blocks(long items, int min_blocks) { return covering_blocks(items, min_blocks, items); }

/// The length of each of `count` equal blocks covering `items`: ⌈items / count⌉ (never shorter;
/// Green–Kubo's blocks, whose count is given).
inline long covering_block_length(long items, long count) { return (items + count - 1) / count; }

}  // namespace ktc::detail
