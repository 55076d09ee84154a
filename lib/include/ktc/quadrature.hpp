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
/// shared work budget is spent (ktc/budget.hpp).
///
/// Use it for smooth integrands on finite intervals after endpoint singularities have been
/// removed by substitution, with `breaks` at the integrand's known kinks. Do not use it for
/// integrable endpoint singularities left in place (tanh–sinh is the tool for those).
#include <ktc/budget.hpp>
#include <ktc/constants.hpp>
#include <ktc/error.hpp>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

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

/// One Gauss–Kronrod G_n/K_{2n+1} rule on [-1, 1] laid out flat: node x[i] >= 0, Kronrod weight
/// wk[i], Gauss weight wg[i] (0 where the node is not a Gauss node).
template <unsigned N>
struct GKRule {
  static constexpr unsigned half = (N + 1) / 2;
  std::array<double, half> x{}, wk{}, wg{};
  GKRule() {
    using GK = boost::math::quadrature::gauss_kronrod<double, N>;
    using G = boost::math::quadrature::gauss<double, (N - 1) / 2>;
    const auto& a = GK::abscissa();
    const auto& w = GK::weights();
    const auto& gw = G::weights();
    constexpr unsigned gauss_order = (N - 1) / 2;
    for (unsigned i = 0; i < half; ++i) {
      x[i] = a[i];
      wk[i] = w[i];
      // Boost's layout: Gauss nodes are the even indices when the Gauss order is odd (then the
      // centre is a Gauss node), otherwise the odd indices.
      const bool is_gauss = (gauss_order & 1u) ? (i % 2 == 0) : (i % 2 == 1);
      wg[i] = is_gauss ? gw[i / 2] : 0.0;
    }
  }
  static const GKRule& get() {
    static const GKRule rule;  // immutable after thread-safe initialisation
    return rule;
  }
};

/// The QUADPACK error estimate of one rule application on [-1, 1] (file comment): `kronrod` and
/// `gauss` the two sums, `asc` = Σ w_K |f − K/2|, `l1` = Σ w_K |f|.
inline double quadpack_error(double kronrod, double gauss, double asc, double l1) {
  double err = std::abs(kronrod - gauss);
  if (asc != 0 && err != 0) err = asc * std::min(1.0, std::pow(200 * err / asc, 1.5));
  return std::max(err, 50 * epsilon * l1);
}

struct Segment {
  double a, b, value, error, l1, noise;
};

/// f(x) as a Sample, whether f returns a double or a Sample.
template <class F>
Sample sample(F& f, double x) {
  if constexpr (std::is_same_v<std::decay_t<decltype(f(x))>, Sample>) {
    return f(x);
  } else {
    return {f(x), 0.0};
  }
}

template <unsigned N, class F>
Segment gk_segment(F& f, double a, double b) {
  const auto& r = GKRule<N>::get();
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double fv[2 * GKRule<N>::half];
  const Sample s0 = sample(f, c);
  double k = s0.value * r.wk[0], g = s0.value * r.wg[0], l1 = std::abs(s0.value) * r.wk[0], noise = s0.noise * r.wk[0];
  fv[0] = s0.value;
  for (unsigned i = 1; i < GKRule<N>::half; ++i) {
    const Sample sp = sample(f, c + h * r.x[i]), sm = sample(f, c - h * r.x[i]);
    fv[2 * i - 1] = sp.value;
    fv[2 * i] = sm.value;
    k += (sp.value + sm.value) * r.wk[i];
    g += (sp.value + sm.value) * r.wg[i];
    l1 += (std::abs(sp.value) + std::abs(sm.value)) * r.wk[i];
    noise += (sp.noise + sm.noise) * r.wk[i];
  }
  const double mean = 0.5 * k;  // K / (b − a) in the [-1,1] normalisation (weights sum to 2)
  double asc = std::abs(fv[0] - mean) * r.wk[0];
  for (unsigned i = 1; i < GKRule<N>::half; ++i)
    asc += (std::abs(fv[2 * i - 1] - mean) + std::abs(fv[2 * i] - mean)) * r.wk[i];
  const double ah = std::abs(h);
  return {a, b, k * h, quadpack_error(k, g, asc, l1) * ah, l1 * ah, noise * ah};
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
  // Small-buffer storage: no heap allocation for the common case.
  constexpr std::size_t kStack = 32;
  std::array<detail::Segment, kStack> stack_buf;
  std::vector<detail::Segment> heap_buf;
  detail::Segment* seg = stack_buf.data();
  std::size_t cap = kStack, used = 0;
  auto push = [&](const detail::Segment& s) {
    if (used == cap) {
      if (heap_buf.empty()) heap_buf.assign(seg, seg + used);
      cap *= 2;
      heap_buf.resize(cap);  // keeps the first `used` segments
      seg = heap_buf.data();
    }
    seg[used++] = s;
  };
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (breaks[i + 1] > breaks[i]) push(detail::gk_segment<N>(counted, breaks[i], breaks[i + 1]));
  auto totals = [&](double& q, double& e, double& l1, double& nz) {
    q = e = l1 = nz = 0;
    for (std::size_t i = 0; i < used; ++i) {
      q += seg[i].value;
      e += seg[i].error;
      l1 += seg[i].l1;
      nz += seg[i].noise;
    }
  };
  double q, e, l1, nz;
  totals(q, e, l1, nz);
  // The target never goes below the rounding floor 100 ε ∫|f| (each segment's estimate is at least
  // 50 ε of its own ∫|f|) nor below the integrand's stated noise: past them bisection only adds
  // rounding.
  while (e > std::max({opt.abs_tol, opt.rel_tol * std::abs(q), 100 * epsilon * l1, nz})) {
    if (static_cast<int>(used) >= opt.max_intervals) {
      res.status = Status::max_intervals;
      break;
    }
    if (exhausted(opt.budget)) {
      res.status = Status::budget_exhausted;
      break;
    }
    std::size_t worst_i = 0;
    for (std::size_t i = 1; i < used; ++i)
      if (seg[i].error > seg[worst_i].error) worst_i = i;
    const detail::Segment s = seg[worst_i];
    const double mid = 0.5 * (s.a + s.b);
    if (!(mid > s.a && mid < s.b)) {  // interval at machine resolution: cannot refine further
      res.status = Status::max_intervals;
      break;
    }
    seg[worst_i] = detail::gk_segment<N>(counted, s.a, mid);
    push(detail::gk_segment<N>(counted, mid, s.b));
    totals(q, e, l1, nz);
  }
  res.value = q;
  res.error = e;
  res.l1 = l1;
  res.noise = nz;
  res.evaluations = count;
  return res;
}

namespace detail {

/// The state of a vector-valued adaptive quadrature: segments whose K (value, error, ∫|f|)
/// triples live in one store, the rule applied to a segment, the totals and the segment to split.
template <unsigned N>
class VectorQuadrature {
 public:
  static constexpr unsigned half = GKRule<N>::half, nodes = 2 * half - 1;
  struct Seg {
    double a, b;
    std::size_t slot;  ///< offset of this segment's value/error/l1 triples in `store`
  };

  explicit VectorQuadrature(std::size_t K) : q(K), e(K), l1(K), target(K), K_(K), fv_(nodes * K) {}

  std::vector<double> q, e, l1, target;  ///< per component: totals of value, error, ∫|f|; the target
  long evaluations = 0;                  ///< integrand calls

  /// Applies the rule on [a, b] and stores the K triples.
  template <class F>
  Seg segment(F& f, double a, double b) {
    const auto& r = GKRule<N>::get();
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    f(c, &fv_[0]);
    for (unsigned i = 1; i < half; ++i) {
      f(c + h * r.x[i], &fv_[(2 * i - 1) * K_]);
      f(c - h * r.x[i], &fv_[(2 * i) * K_]);
    }
    evaluations += nodes;
    const std::size_t slot = take_slot();
    for (std::size_t k = 0; k < K_; ++k) rule(k, h, &store_[slot + 3 * k]);
    return Seg{a, b, slot};
  }

  void release(const Seg& s) { free_slots_.push_back(s.slot); }

  /// Sums the triples of all segments into q, e, l1.
  void totals(const std::vector<Seg>& seg) {
    std::fill(q.begin(), q.end(), 0.0);
    std::fill(e.begin(), e.end(), 0.0);
    std::fill(l1.begin(), l1.end(), 0.0);
    for (const auto& s : seg) {
      const double* v = &store_[s.slot];
      for (std::size_t k = 0; k < K_; ++k) q[k] += v[3 * k], e[k] += v[3 * k + 1], l1[k] += v[3 * k + 2];
    }
  }

  /// Sets each controlled component's target; true when all are met.
  bool converged(std::size_t controlled, const QuadratureOptions& opt) {
    bool done = true;
    for (std::size_t k = 0; k < controlled; ++k) {
      target[k] = std::max({opt.abs_tol, opt.rel_tol * std::abs(q[k]), 100 * epsilon * l1[k]});
      if (e[k] > target[k]) done = false;
    }
    return done;
  }

  /// The segment with the largest error relative to its component's target.
  std::size_t worst(const std::vector<Seg>& seg, std::size_t controlled) const {
    std::size_t worst_i = 0;
    double worst_ratio = -1;
    for (std::size_t i = 0; i < seg.size(); ++i) {
      const double* v = &store_[seg[i].slot];
      for (std::size_t k = 0; k < controlled; ++k) {
        const double w = target[k] > 0 ? v[3 * k + 1] / target[k] : v[3 * k + 1];
        if (w > worst_ratio) worst_ratio = w, worst_i = i;
      }
    }
    return worst_i;
  }

 private:
  std::size_t take_slot() {
    if (!free_slots_.empty()) {
      const std::size_t slot = free_slots_.back();
      free_slots_.pop_back();
      return slot;
    }
    const std::size_t slot = store_.size();
    store_.resize(store_.size() + 3 * K_);
    return slot;
  }

  /// Component k's Kronrod value, QUADPACK error and ∫|f| from the node values.
  void rule(std::size_t k, double h, double* out) const {
    const auto& r = GKRule<N>::get();
    auto at = [&](unsigned j) { return fv_[j * K_ + k]; };
    double kr = at(0) * r.wk[0], g = at(0) * r.wg[0], a1 = std::abs(at(0)) * r.wk[0];
    for (unsigned i = 1; i < half; ++i) {
      const double sum = at(2 * i - 1) + at(2 * i);
      kr += sum * r.wk[i];
      g += sum * r.wg[i];
      a1 += (std::abs(at(2 * i - 1)) + std::abs(at(2 * i))) * r.wk[i];
    }
    const double mean = 0.5 * kr;
    double asc = std::abs(at(0) - mean) * r.wk[0];
    for (unsigned i = 1; i < half; ++i) asc += (std::abs(at(2 * i - 1) - mean) + std::abs(at(2 * i) - mean)) * r.wk[i];
    out[0] = kr * h;
    out[1] = quadpack_error(kr, g, asc, a1) * std::abs(h);
    out[2] = a1 * std::abs(h);
  }

  std::size_t K_;
  std::vector<double> fv_, store_;
  std::vector<std::size_t> free_slots_;
};

}  // namespace detail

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
    if (vq.converged(controlled, opt) || seg.empty()) break;
    if (static_cast<int>(seg.size()) >= opt.max_intervals) {
      status = Status::max_intervals;
      break;
    }
    if (exhausted(opt.budget)) {
      status = Status::budget_exhausted;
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
