#pragma once
/// \file quadrature.hpp
/// Globally adaptive Gauss–Kronrod quadrature with an absolute/relative error target,
/// evaluation counting and a convergence status.
///
/// The rule is Gauss–Kronrod G_n/K_{2n+1} (nodes and weights from Boost.Math). Each subinterval's
/// error is estimated with the QUADPACK heuristic (Piessens et al., QUADPACK, Springer 1983,
/// routine QK21): err = I_asc · min(1, (200 |K − G| / I_asc)^{3/2}), where I_asc = ∫|f − K/(b−a)|,
/// bounded below by 50 ε ∫|f|. The interval with the largest error is bisected until
/// Σ err ≤ max(abs_tol, rel_tol · |Q|, 100 ε ∫|f|) or the interval budget is spent.
///
/// An integrand may return `Sample{value, noise}` instead of a double: `noise` is its own rounding
/// uncertainty at that node (e.g. |f| ε·cond of a cancelling radicand). Its integral is a floor
/// under the target — past it, bisection would only chase rounding — and is reported in
/// `QuadratureResult::noise` for the caller to add to the error.
///
/// With `QuadratureOptions::budget` set, refinement also stops (status budget_exhausted) when the
/// shared work budget is spent (ktc/core/budget.hpp).
///
/// Use it for smooth integrands on finite intervals after endpoint singularities have been
/// removed by substitution, with `breaks` at the integrand's known kinks. Do not use it for
/// integrable endpoint singularities left in place (tanh–sinh is the tool for those).
#include <ktc/core/budget.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/detail/gauss_kronrod.hpp>
#include <ktc/core/error.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace ktc {

/// Tolerances and budget of `integrate`.
struct QuadratureOptions {
  double abs_tol = 1e-13;   ///< absolute error target
  double rel_tol = 1e-13;   ///< relative error target (relative to |Q|)
  int max_intervals = 200;  ///< subinterval budget
  const WorkBudget* budget = nullptr;  ///< shared work budget checked before each bisection (may be null)
  /// Set by the caller when refining cannot help (a nested inner integral has failed: its error is
  /// the floor of this one's): checked before each bisection, stops with Status::max_intervals.
  const bool* abandon = nullptr;
};

/// An integrand value with its rounding uncertainty (see the file comment).
struct Sample {
  double value = 0;
  double noise = 0;
};

/// A quadrature result: value, error estimate, ∫|f| (so that L1/|Q| is the condition number),
/// number of integrand evaluations, and status (ok or max_intervals).
struct QuadratureResult {
  double value = 0;
  double error = 0;
  double l1 = 0;
  double noise = 0;  ///< ∫ of the integrand's stated rounding noise (0 for a plain integrand)
  long evaluations = 0;
  Status status = Status::ok;
};

namespace detail {

/// f(x) as a Sample, whether f returns a double or a Sample.
template <class F>
Sample sample(F& f, double x) {
  if constexpr (std::is_same_v<std::decay_t<decltype(f(x))>, Sample>) {
    return f(x);
  } else {
    return {f(x), 0.0};
  }
}

}  // namespace detail

/// ∫ f over [breaks[0], breaks[n−1]], split at every interior break point (sorted ascending).
/// Rule order N ∈ {15, 21, 31, 41, 51, 61}: N evaluations per subinterval.
template <unsigned N = 21, class F>
QuadratureResult integrate(F&& f, const double* breaks, std::size_t n, const QuadratureOptions& opt = {}) {
  QuadratureResult res;
  if (n < 2) return res;
  long count = 0;
  auto counted = [&](double x) {
    ++count;
    return detail::sample(f, x);
  };
  detail::SegmentStore seg;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (breaks[i + 1] > breaks[i]) seg.push(detail::gk_segment<N>(counted, breaks[i], breaks[i + 1]));
  detail::Segment sum = seg.totals();
  // The target never goes below the rounding floor 100 ε ∫|f| (each segment's estimate is at least
  // 50 ε of its own ∫|f|) nor below the integrand's stated noise: past them bisection only adds
  // rounding.
  while (sum.error > std::max({opt.abs_tol, opt.rel_tol * std::abs(sum.value), 100 * epsilon * sum.l1, sum.noise})) {
    if (static_cast<int>(seg.size()) >= opt.max_intervals) {
      res.status = Status::max_intervals;
      break;
    }
    if (exhausted(opt.budget)) {
      res.status = Status::budget_exhausted;
      break;
    }
    if (opt.abandon && *opt.abandon) {
      res.status = Status::max_intervals;
      break;
    }
    const std::size_t worst_i = seg.worst();
    const detail::Segment s = seg[worst_i];
    const double mid = 0.5 * (s.a + s.b);
    if (!(mid > s.a && mid < s.b)) {  // interval at machine resolution: cannot refine further
      res.status = Status::max_intervals;
      break;
    }
    seg[worst_i] = detail::gk_segment<N>(counted, s.a, mid);
    seg.push(detail::gk_segment<N>(counted, mid, s.b));
    sum = seg.totals();
  }
  res.value = sum.value;
  res.error = sum.error;
  res.l1 = sum.l1;
  res.noise = sum.noise;
  res.evaluations = count;
  return res;
}

/// Vector-valued form: f(x, out) writes K values to out[0 … K), all components integrated on one
/// shared set of subintervals (one evaluation of f per node serves every component). Each
/// controlled component k < `controlled` must meet max(abs_tol, rel_tol·|Q_k|, 100 ε ∫|f_k|); the
/// interval bisected next is the one with the largest error relative to its component's target.
/// Components k ≥ `controlled` (error bounds carried along, say) are integrated on the same
/// subintervals without driving refinement. Results share `evaluations` and `status`.
template <unsigned N = 21, class F>
std::vector<QuadratureResult> integrate_vector(F&& f, std::size_t K, const double* breaks, std::size_t n,
                                               const QuadratureOptions& opt = {},
                                               std::size_t controlled = static_cast<std::size_t>(-1)) {
  std::vector<QuadratureResult> res(K);
  if (n < 2 || K == 0) return res;
  controlled = std::min(controlled, K);
  detail::VectorQuadrature<N> vq(K);
  using Seg = typename detail::VectorQuadrature<N>::Seg;
  std::vector<Seg> seg;
  seg.reserve(64);
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (breaks[i + 1] > breaks[i]) seg.push_back(vq.segment(f, breaks[i], breaks[i + 1]));
  Status status = Status::ok;
  for (;;) {
    vq.totals(seg);
    if (vq.converged(controlled, opt.abs_tol, opt.rel_tol) || seg.empty()) break;
    if (static_cast<int>(seg.size()) >= opt.max_intervals) {
      status = Status::max_intervals;
      break;
    }
    if (exhausted(opt.budget)) {
      status = Status::budget_exhausted;
      break;
    }
    if (opt.abandon && *opt.abandon) {
      status = Status::max_intervals;
      break;
    }
    const std::size_t worst_i = vq.worst(seg, controlled);
    const Seg s = seg[worst_i];
    const double mid = 0.5 * (s.a + s.b);
    if (!(mid > s.a && mid < s.b)) {  // interval at machine resolution: cannot refine further
      status = Status::max_intervals;
      break;
    }
    vq.release(s);
    seg[worst_i] = vq.segment(f, s.a, mid);
    seg.push_back(vq.segment(f, mid, s.b));
  }
  for (std::size_t k = 0; k < K; ++k) res[k] = {vq.q[k], vq.e[k], vq.l1[k], 0.0, vq.evaluations, status};
  return res;
}

/// Fixed-size form of `integrate_vector`: f(x) returns std::array<double, K>.
template <unsigned N = 21, std::size_t K, class F>
std::array<QuadratureResult, K> integrate_components(F&& f, const double* breaks, std::size_t n,
                                                     const QuadratureOptions& opt = {},
                                                     std::size_t controlled = K) {
  const auto v = integrate_vector<N>(
      [&f](double x, double* out) {
        const std::array<double, K> y = f(x);
        std::copy(y.begin(), y.end(), out);
      },
      K, breaks, n, opt, controlled);
  std::array<QuadratureResult, K> res{};
  std::copy(v.begin(), v.end(), res.begin());
  return res;
}

/// ∫_a^b f, no interior break points.
template <unsigned N = 21, class F>
QuadratureResult integrate(F&& f, double a, double b, const QuadratureOptions& opt = {}) {
  const double br[2] = {a, b};
  return integrate<N>(std::forward<F>(f), br, 2, opt);
}

}  // namespace ktc
