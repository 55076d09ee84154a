#pragma once
// The Chebyshev fit of one cross-section table panel and its truncation-error estimate
// (private to cross_section_table.cpp; here so that the tests can hold the estimate to known
// series).
#include <ktc/core/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace ktc::detail {

/// Chebyshev coefficients (halved end terms folded in) from values at the n Lobatto points
/// t_j = cos(πj/(n−1)).
inline std::vector<double> chebyshev_coefficients(const std::vector<double>& f) {
  const std::size_t n = f.size(), N = n - 1;
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double w = (j == 0 || j == N) ? 0.5 : 1.0;
      s += w * f[j] * std::cos(pi * static_cast<double>(j * k % (2 * N)) / static_cast<double>(N));
    }
    c[k] = 2 * s / static_cast<double>(N);
  }
  c[0] *= 0.5;
  c[N] *= 0.5;
  return c;
}

/// The truncation-error estimate of order l's series c (relative, in ln Q). `tail` is twice the
/// largest of the last three coefficients: right for a series that converges geometrically.
/// Next to an orbiting onset the expansion in |E − E_b|^{1/2} still carries x² ln x terms (the
/// glory ridge) whose coefficients fall off algebraically, |c_k| ~ k^{−p}; there the interpolation
/// error, twice the neglected Σ_{k>N}|c_k| ≈ N|c_N|/(p − 1), is estimated as tail·N/(p − 1), with
/// p read off the envelope of the series (see algebraic_decay); a series without usable decay
/// (p ≤ 2) gets the whole upper half of its coefficients. An order that does not drive refinement
/// (Q^(1) at a soft core converges only algebraically) gets at least that upper half everywhere.
/// `decides` is the estimate the refinement uses: the tail, since a bound that follows the
/// algebraic decay would bisect toward a break without end.
struct TruncationError {
  double value, decides;
};

/// The exponent p of |c_k| ~ k^{−p} from the envelope max_{j ≥ k}|c_j| at k = N/2 and 3N/4
/// (N = n − 1): the envelope smooths out the odd small coefficient; infinite if the series
/// ends in exact zeros.
inline double algebraic_decay(const std::vector<double>& c) {
  const std::size_t N = c.size() - 1, k_half = N / 2, k_three_quarters = 3 * N / 4;
  double upper_quarter = 0, envelope_at_half = 0;
  for (std::size_t k = k_three_quarters; k <= N; ++k) upper_quarter = std::max(upper_quarter, std::abs(c[k]));
  for (std::size_t k = k_half; k <= N; ++k) envelope_at_half = std::max(envelope_at_half, std::abs(c[k]));
  if (!(upper_quarter > 0)) return std::numeric_limits<double>::infinity();
  return std::log(envelope_at_half / upper_quarter) /
         std::log(static_cast<double>(k_three_quarters) / static_cast<double>(k_half));
}

inline TruncationError truncation_error(const std::vector<double>& c, bool controlled, bool at_orbiting_onset) {
  const std::size_t n = c.size();
  const double tail = 2 * std::max({std::abs(c[n - 1]) * 2, std::abs(c[n - 2]), std::abs(c[n - 3])});
  double upper = 0;
  for (std::size_t k = n / 2; k < n; ++k) upper += std::abs(c[k]);
  if (!controlled) return {std::max(tail, upper), 0.0};
  if (!at_orbiting_onset) return {tail, tail};
  const double p = algebraic_decay(c);
  const double algebraic = p > 2 ? tail * std::max(1.0, static_cast<double>(n - 1) / (p - 1)) : std::max(tail, upper);
  return {algebraic, tail};
}

}  // namespace ktc::detail
