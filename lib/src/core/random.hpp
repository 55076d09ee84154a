#pragma once
// A small, fast, deterministic random number generator for the Monte Carlo stages:
// xoshiro256** (Blackman & Vigna 2018), seeded through splitmix64 so that nearby seeds give
// unrelated streams. Private to the library.
#include <cmath>
#include <cstdint>
#include <vector>

namespace ktc::detail {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& s : s_) s = splitmix(seed);
  }
  std::uint64_t next() {
    const std::uint64_t r = rotl(s_[1] * 5, 7) * 9, t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n) (Lemire's multiply-shift; the bias is below 2^-32 for n < 2^32).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }
  /// Standard normal (Marsaglia's polar method).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2 * uniform() - 1;
      v = 2 * uniform() - 1;
      s = u * u + v * v;
    } while (s >= 1 || s == 0);
    const double f = std::sqrt(-2 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

/// Maxwellian velocities: v[3i + k] = scale·N(0, 1) for k < dim (drawn particle by particle, k
/// fastest), then the mean velocity removed so the total momentum is zero. v has 3n entries (the
/// third zero in 2D). The caller sets the exact kinetic energy.
inline void maxwellian_velocities(Rng& rng, std::size_t n, int dim, double scale, std::vector<double>& v) {
  v.assign(3 * n, 0.0);
  double mean[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < dim; ++k) {
      v[3 * i + static_cast<std::size_t>(k)] = scale * rng.normal();
      mean[k] += v[3 * i + static_cast<std::size_t>(k)];
    }
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < dim; ++k) v[3 * i + static_cast<std::size_t>(k)] -= mean[k] / static_cast<double>(n);
}

}  // namespace ktc::detail
