#pragma once
/// \file kernels.hpp
/// The finite-range smooth-particle kernels φ(r) = A f(r/h) (Kernel<Shape>, one alias per shape of
/// ktc/potential/kernel_shapes.hpp), written with their support radius h as the range and
/// normalised to unit integral over D-dimensional space (ktc/potential/potential.hpp).
#include <ktc/core/error.hpp>
#include <ktc/detail/gauss_legendre.hpp>
#include <ktc/detail/potential_traits.hpp>
#include <ktc/potential/kernel_shapes.hpp>
#include <ktc/potential/potential_common.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace ktc {

namespace detail {
/// Throws InvalidArgument (naming h) unless h² is a normal double (≥ DBL_MIN, about 2.2e-308)
/// and the force scale A/h is finite: a kernel of h = 1e-150 had φ′ = NaN everywhere.
void require_kernel_scale(const char* name, double h, double amplitude);
}  // namespace detail

/// A finite-range kernel φ(r) = A f(r/h) for r < h, 0 beyond, with f one of `shapes::*`.
/// A defaults to the unit-integral normalisation 1 / (h^D ∫_{|q|<1} f) in dimension D.
template <class Shape>
class Kernel {
 public:
  /// dim ∈ {2, 3}; h > 0 is the range; amplitude > 0 overrides the normalisation (NaN: normalised).
  explicit Kernel(int dim = 2, double h = 1.0, double amplitude = std::nan(""), Shape shape = {})
      : shape_(shape), dim_(dim), h_(h) {
    require_dimension(Shape::name, dim);
    require_positive(Shape::name, "h", h);
    const double n = shape_.norm()[dim == 2 ? 0 : 1];
    a_ = std::isnan(amplitude) ? 1 / (n * std::pow(h, dim)) : amplitude;
    require_positive(Shape::name, "amplitude", a_);
    inv_h_ = 1 / h;
    detail::require_kernel_scale(Shape::name, h, a_);
  }
  double phi(double r) const { return r < h_ ? a_ * shape_.f(r * inv_h_) : 0.0; }
  /// φ(r0 + dr) − φ(r0) (dr ≥ 0) without cancellation. Polynomial shapes: Gauss–Legendre
  /// quadrature of φ' over [r0, r0 + dr], split at the knots, with enough points to be exact; φ'
  /// has one sign, so the sum cannot cancel. Other shapes: their own divided difference.
  /// `evals`, if given, is incremented by the number of φ/φ' evaluations made.
  double phi_increment(double r0, double dr, long* evals = nullptr) const {
    if constexpr (detail::has_fdiff<Shape>::value) {
      if (evals) *evals += 2;
      if (r0 + dr < h_ && r0 < h_) return a_ * dr * inv_h_ * shape_.fdiff_quotient(r0 * inv_h_, dr * inv_h_);
      return phi(r0 + dr) - phi(r0);
    } else {
      // Work in offsets from r0 so that a tiny dr is used exactly (r0 + dr would round it).
      double a = 0;
      const double end = std::min(dr, h_ - r0);
      double sum = 0;
      const Knots k = knots();
      auto dphi_at = [this, r0](double o) { return dphi(r0 + o); };
      for (int i = 0; i <= k.size && a < end; ++i) {
        const double b = (i < k.size) ? std::min(k.r[i] - r0, end) : end;
        if (b > a) {
          sum += detail::gauss_legendre<Shape::gl_points>(dphi_at, a, b);
          if (evals) *evals += Shape::gl_points;
        }
        a = std::max(a, b);
      }
      return sum;
    }
  }
  double dphi(double r) const { return r < h_ ? a_ * inv_h_ * shape_.df(r * inv_h_) : 0.0; }
  /// φ'(r)/r (0 < r; the pair force is −φ'(r)/r times the separation): without a division where
  /// the shape has f'(q)/q in closed form.
  double dphi_over_r(double r) const {
    if constexpr (detail::has_df_over_q<Shape>::value) return r < h_ ? a_ * inv_h_ * inv_h_ * shape_.df_over_q(r * inv_h_) : 0.0;
    else return dphi(r) / r;
  }
  double range() const { return h_; }
  double core() const { return 0; }
  double phi0() const { return a_ * shape_.f(0); }
  int dim() const { return dim_; }
  bool monotone() const { return true; }
  OrbitMaxima orbit_maxima() const { return {}; }
  double reference_diameter() const { return h_; }
  Knots knots() const {
    Knots k = shape_.knots();
    for (int i = 0; i < k.size; ++i) k.r[i] *= h_;
    return k;
  }
  double amplitude() const { return a_; }
  const Shape& shape() const { return shape_; }
  std::string name() const { return Shape::name; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  Shape shape_;
  int dim_;
  double h_, a_, inv_h_;
};

using Lucy = Kernel<shapes::Lucy>;
using HooverPosch = Kernel<shapes::HooverPosch>;
using CubicSpline = Kernel<shapes::CubicSpline>;
using QuinticSpline = Kernel<shapes::QuinticSpline>;
using WendlandC2 = Kernel<shapes::WendlandC2>;
using WendlandC4 = Kernel<shapes::WendlandC4>;
using WendlandC6 = Kernel<shapes::WendlandC6>;
using TruncatedGaussian = Kernel<shapes::TruncatedGaussian>;

}  // namespace ktc
