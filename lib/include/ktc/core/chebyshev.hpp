#pragma once
/// \file chebyshev.hpp
/// A Chebyshev series f(r) = Σ_k c_k T_k(x), x = 2r/R − 1, on [0, R]: value and derivative by
/// Clenshaw's recurrence, and the increment f(r0 + dr) − f(r0) without cancellation by the
/// divided-difference recurrence (below). Header-only and allocation-free to evaluate, so that a
/// potential built on it (`ktc::ChebyshevPotential`, from a table) is inlined into the collision
/// integrands like the closed-form kernels.
///
/// Divided differences: D_k = (T_k(a) − T_k(b))/(a − b) obeys D_0 = 0, D_1 = 1,
/// D_{k+1} = 2a D_k + 2T_k(b) − D_{k−1} (subtract the three-term recurrences at a and b), so
/// Σ c_k (T_k(a) − T_k(b)) = (a − b) Σ c_k D_k(a, b) with no difference of nearly equal values:
/// the radicand of χ is made of increments φ(r0 + dr) − φ(r0) (docs/design.md, "Scattering").
///
/// Values are summed as two Clenshaw chains of half the length in y = T_2(x) = 2x² − 1, run side
/// by side (Clenshaw's recurrence is one serial chain, so its latency, not its flops, is the cost):
/// f = Σ_j c_{2j} T_j(y) + x Σ_j o_j T_j(y), from T_{2j}(x) = T_j(y) and
/// 2x T_{2j}(x) = T_{2j+1}(x) + T_{2j−1}(x), which give c_1 = o_0 + o_1/2 and
/// c_{2j+1} = (o_j + o_{j+1})/2 for j ≥ 1 (solved from the top down).
#include <cstddef>
#include <utility>
#include <vector>

namespace ktc {

class ChebyshevSeries {
 public:
  ChebyshevSeries() = default;
  /// Coefficients c_0 … c_N (at least one) on [0, R], R > 0.
  ChebyshevSeries(std::vector<double> c, double R) : c_(std::move(c)), R_(R), scale_(2 / R) {
    const std::size_t n = c_.size();
    std::vector<double> d(n, 0.0);  // the derivative's coefficients: d_{k−1} = d_{k+1} + 2k c_k, d_0 halved, × dx/dr
    for (std::size_t k = n; k-- > 1;) d[k - 1] = (k + 1 < n ? d[k + 1] : 0.0) + 2.0 * static_cast<double>(k) * c_[k];
    if (n > 0) d[0] *= 0.5;
    for (double& x : d) x *= scale_;
    split(c_, ce_, co_);
    split(d, de_, do_);
  }
  double value(double r) const { return paired_clenshaw(ce_, co_, scale_ * r - 1); }
  double derivative(double r) const { return paired_clenshaw(de_, do_, scale_ * r - 1); }
  /// f(r0 + dr) − f(r0), accurate to rounding relative to |dr f′| for any dr (also dr ≪ r0): with
  /// u, v the points in x and Y_u, Y_v in y, f(v) − f(u) = (Y_v − Y_u)[ΔE + v ΔO] + (v − u) O(Y_u),
  /// ΔE, ΔO the divided differences in y (one recurrence D_j(Y_v, Y_u) for both) and
  /// Y_v − Y_u = 2(v − u)(v + u).
  double increment(double r0, double dr) const {
    const double u = scale_ * r0 - 1, v = scale_ * (r0 + dr) - 1;
    const double yu = 2 * u * u - 1, yv = 2 * v * v - 1;
    if (ce_.empty()) return 0.0;
    double t_prev = 1, t = yu;  // T_{j−1}(Y_u), T_j(Y_u) at j = 1
    double d_prev = 0, d = 1;   // D_0, D_1
    double se = 0, so = 0, o = co_[0];
    for (std::size_t j = 1; j < ce_.size(); ++j) {
      se += ce_[j] * d, so += co_[j] * d, o += co_[j] * t;
      const double d_next = 2 * yv * d + 2 * t - d_prev, t_next = 2 * yu * t - t_prev;
      d_prev = d, d = d_next, t_prev = t, t = t_next;
    }
    return scale_ * dr * (2 * (u + v) * (se + v * so) + o);
  }
  std::size_t degree() const { return c_.empty() ? 0 : c_.size() - 1; }
  double length() const { return R_; }
  const std::vector<double>& coefficients() const { return c_; }

 private:
  /// The even and odd parts' coefficients in y (see the file comment), padded to one length.
  static void split(const std::vector<double>& c, std::vector<double>& even, std::vector<double>& odd) {
    const std::size_t n = c.size(), m = (n + 1) / 2;
    even.assign(m, 0.0), odd.assign(m, 0.0);
    for (std::size_t j = 0; 2 * j < n; ++j) even[j] = c[2 * j];
    for (std::size_t j = m; j-- > 1;) odd[j] = (2 * j + 1 < n ? 2 * c[2 * j + 1] : 0.0) - (j + 1 < m ? odd[j + 1] : 0.0);
    if (n > 1) odd[0] = c[1] - (m > 1 ? 0.5 * odd[1] : 0.0);
  }
  static double paired_clenshaw(const std::vector<double>& e, const std::vector<double>& o, double x) {
    const double y = 2 * x * x - 1, y2 = 2 * y;
    double b1 = 0, b2 = 0, g1 = 0, g2 = 0;
    for (std::size_t k = e.size(); k-- > 1;) {
      const double b0 = y2 * b1 - b2 + e[k], g0 = y2 * g1 - g2 + o[k];
      b2 = b1, b1 = b0, g2 = g1, g1 = g0;
    }
    if (e.empty()) return 0.0;
    return (y * b1 - b2 + e[0]) + x * (y * g1 - g2 + o[0]);
  }
  std::vector<double> c_, ce_, co_, de_, do_;  // c_ kept for coefficients(); the rest evaluate
  double R_ = 1, scale_ = 2;
};

}  // namespace ktc
