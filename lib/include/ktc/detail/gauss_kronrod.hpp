#pragma once
/// \file detail/gauss_kronrod.hpp
/// Implementation detail of ktc/core/quadrature.hpp (not an interface): the Gauss–Kronrod rules laid
/// out flat, the QUADPACK error estimate of one rule application, and the state of the adaptive
/// quadratures built on them (a scalar segment; `VectorQuadrature` for K components on shared
/// subintervals). The error heuristic and the refinement are described in ktc/core/quadrature.hpp.
#include <ktc/core/constants.hpp>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ktc::detail {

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

/// A subinterval [a, b] with its rule value, error estimate, ∫|f| and ∫ noise.
struct Segment {
  double a, b, value, error, l1, noise;
};

/// The segments of a scalar adaptive quadrature, in small-buffer storage (no heap allocation for
/// up to 32 segments), with their totals and the segment with the largest error.
class SegmentStore {
 public:
  SegmentStore() { seg_ = stack_.data(); }
  SegmentStore(const SegmentStore&) = delete;  // seg_ may point into stack_
  SegmentStore& operator=(const SegmentStore&) = delete;

  void push(const Segment& s) {
    if (used_ == cap_) {
      if (heap_.empty()) heap_.assign(seg_, seg_ + used_);
      cap_ *= 2;
      heap_.resize(cap_);  // keeps the first `used_` segments
      seg_ = heap_.data();
    }
    seg_[used_++] = s;
  }
  std::size_t size() const { return used_; }
  Segment& operator[](std::size_t i) { return seg_[i]; }

  /// The sums of value, error, ∫|f| and noise over the segments (a, b unused).
  Segment totals() const {
    Segment sum{0, 0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < used_; ++i) {
      sum.value += seg_[i].value;
      sum.error += seg_[i].error;
      sum.l1 += seg_[i].l1;
      sum.noise += seg_[i].noise;
    }
    return sum;
  }

  /// The index of the segment with the largest error (the first of equals).
  std::size_t worst() const {
    std::size_t worst_i = 0;
    for (std::size_t i = 1; i < used_; ++i)
      if (seg_[i].error > seg_[worst_i].error) worst_i = i;
    return worst_i;
  }

 private:
  static constexpr std::size_t kStack = 32;
  std::array<Segment, kStack> stack_;
  std::vector<Segment> heap_;
  Segment* seg_ = nullptr;
  std::size_t cap_ = kStack, used_ = 0;
};

/// One rule application on [a, b]: `f(x)` returns the integrand's value and rounding noise at x
/// (members `value`, `noise`, as ktc::Sample).
template <unsigned N, class F>
Segment gk_segment(F& f, double a, double b) {
  const auto& r = GKRule<N>::get();
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double fv[2 * GKRule<N>::half];
  const auto s0 = f(c);
  double k = s0.value * r.wk[0], g = s0.value * r.wg[0], l1 = std::abs(s0.value) * r.wk[0], noise = s0.noise * r.wk[0];
  fv[0] = s0.value;
  for (unsigned i = 1; i < GKRule<N>::half; ++i) {
    const auto sp = f(c + h * r.x[i]), sm = f(c - h * r.x[i]);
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

  /// Sets each controlled component's target max(abs_tol, rel_tol·|Q_k|, 100 ε ∫|f_k|); true
  /// when all are met.
  bool converged(std::size_t controlled, double abs_tol, double rel_tol) {
    bool done = true;
    for (std::size_t k = 0; k < controlled; ++k) {
      target[k] = std::max({abs_tol, rel_tol * std::abs(q[k]), 100 * epsilon * l1[k]});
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

}  // namespace ktc::detail
