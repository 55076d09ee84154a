#pragma once
/// \file potential.hpp
/// Radial pair potentials φ(r), shared by every stage of ktc.
///
/// Every concrete potential is a small value type with the same members:
///   - `phi(r)`, `dphi(r)`   φ(r) and dφ/dr, energy and energy/length (reduced units, docs/design.md);
///   - `range()`             r beyond which φ ≡ 0 (`ktc::infinity` for an infinite-range potential);
///   - `core()`              hard-core radius (φ = +∞ for r < core), 0 for soft potentials;
///   - `phi0()`              φ(0) where finite, +∞ otherwise;
///   - `dim()`               the space dimension D ∈ {2, 3} the potential is normalised for;
///   - `knots()`             radii in (0, range) where φ is only piecewise smooth;
///   - `monotone()`          true if φ is non-increasing (repulsive): then the turning point of a
///                           collision is unique;
///   - `orbit_maxima()`      the barrier tops of the effective potential (empty when monotone);
///   - `reference_diameter()` the length of reduced quantities (Ω*) and the scale of scans: the
///                           range h of a kernel, σ of hard cores, inverse powers and Lennard-Jones,
///                           the range of a user potential (∞ when it has none);
///   - `name()`, `parameters()`;
///   - `static registry()`   its entries in the potential registry (ktc/potential/potential_registry.hpp):
///                           spec name, aliases, keys, description, default dimension, soft core,
///                           and the constructor from parsed key=values — defined next to the
///                           type's constructor in potential.cpp. The parser, `--help`, Python's
///                           `ktc.potentials()` and the docs' catalogue all read the registry.
/// `Potential` holds any of them (a closed `std::variant`, so the numerical kernels are compiled
/// for each type and inlined); `UserPotential` wraps a caller's callables; `TruncatedPotential`
/// cuts any of them at a radius rc (the spec keys `rc=` and `shift=` of every potential).
/// Adding a potential: docs/extending.md, "A new potential".
///
/// The smooth-particle kernels are written with their support radius h as the range (the
/// convention of Hoover & Hess 1996: "we set the range of the weighting function equal to unity"),
/// and normalised to unit integral over D-dimensional space: ∫ φ(|x|) d^D x = 1.
#include <ktc/core/chebyshev.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/detail/gauss_legendre.hpp>
#include <ktc/detail/potential_traits.hpp>
#include <ktc/core/error.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace ktc {

/// Interior break points of a piecewise-smooth potential (at most four).
struct Knots {
  std::array<double, 4> r{};
  int size = 0;
};

/// The barrier tops of the effective potential φ + E b²/r²: the local maxima of the orbit function
/// F(r) = φ(r) + rφ'(r)/2, each with the descending branch that follows it up to the next local
/// minimum of F (or r = ∞). A collision at energy E orbits where F = E on a descending branch, and
/// there the radicand of χ has its near-double roots; E = F_max is an orbiting onset. Empty for a
/// monotone (repulsive) potential, whose F < φ never reaches E where φ < E.
struct OrbitMaxima {
  struct Branch {
    double r_max = 0, F_max = 0;  ///< the local maximum of F
    double r_end = 0, F_end = 0;  ///< end of its descending branch (r_end = ∞: F → F_end there)
  };
  std::array<Branch, 4> branch{};
  int size = 0;
};

/// The local maxima of an orbit function F (and the local minima that end their descending
/// branches) found by a geometric scan of n points over [lo, hi], refined by golden section: for
/// potentials without closed-form maxima. At most four are kept.
OrbitMaxima scan_orbit_maxima(const std::function<double(double)>& F, double lo, double hi, int n = 4000);

/// A named parameter value, for printing a potential's specification.
using Parameter = std::pair<std::string, double>;

struct PotentialInfo;  // a registry entry: ktc/potential/potential_registry.hpp

/// ∫ over the D-ball of radius 1 of f(|x|) for the kernel shapes below: `norm[0]` is D = 2,
/// `norm[1]` is D = 3. Each shape also states its knots (in q = r/h) and its value and
/// derivative in q ∈ [0, 1].
namespace shapes {

/// Lucy (1977): (1 + 3q)(1 − q)³. Hoover & Hess 1996, Sec. 1: normalisations 5/πh² (2D), 105/16πh³ (3D).
struct Lucy {
  static constexpr const char* name = "lucy";
  static constexpr const char* alias = "";  ///< "" when none
  static constexpr const char* description = "Lucy (1+3r/h)(1-r/h)^3, unit integral (5/pi h^2 in 2D) [default]";
  static constexpr int gl_points = 2;  ///< Gauss–Legendre points integrating f' exactly per piece
  double f(double q) const {
    const double u = 1 - q;
    return (1 + 3 * q) * u * u * u;
  }
  double df(double q) const {
    const double u = 1 - q;
    return -12 * q * u * u;
  }
  double df_over_q(double q) const {  ///< f'(q)/q without the division (the MD force kernel)
    const double u = 1 - q;
    return -12 * u * u;
  }
  std::array<double, 2> norm() const { return {pi / 5, 16 * pi / 105}; }
  Knots knots() const { return {}; }
};

/// Hoover–Posch (Hoover & Hess 1996, Sec. 5; Phys. Rev. E 51 (1995) 273): (1 − q²)⁴.
struct HooverPosch {
  static constexpr const char* name = "hoover-posch";
  static constexpr const char* alias = "hp";  ///< "" when none
  static constexpr const char* description = "eps[1-(r/sigma)^2]^4; eps defaults to unit integral (5/pi sigma^2 in 2D)";
  static constexpr int gl_points = 4;  ///< Gauss–Legendre points integrating f' exactly per piece
  double f(double q) const {
    const double u = 1 - q * q;
    return (u * u) * (u * u);
  }
  double df(double q) const {
    const double u = 1 - q * q;
    return -8 * q * u * u * u;
  }
  double df_over_q(double q) const {
    const double u = 1 - q * q;
    return -8 * u * u * u;
  }
  std::array<double, 2> norm() const { return {pi / 5, 512 * pi / 3465}; }
  Knots knots() const { return {}; }
};

/// Cubic B-spline M4 (Monaghan & Lattanzio 1985) with support radius 1: x = 2q,
/// f = 1 − 3x²/2 + 3x³/4 (x < 1), (2 − x)³/4 (1 ≤ x < 2).
struct CubicSpline {
  static constexpr const char* name = "cubic-spline";
  static constexpr const char* alias = "m4";  ///< "" when none
  static constexpr const char* description = "cubic B-spline M4, support radius h, unit integral";
  static constexpr int gl_points = 2;  ///< Gauss–Legendre points integrating f' exactly per piece
  double f(double q) const {
    const double x = 2 * q;
    if (x < 1) return 1 - 1.5 * x * x + 0.75 * x * x * x;
    const double u = 2 - x;
    return 0.25 * u * u * u;
  }
  double df(double q) const {
    const double x = 2 * q;
    if (x < 1) return 2 * (-3 * x + 2.25 * x * x);
    const double u = 2 - x;
    return 2 * (-0.75 * u * u);
  }
  std::array<double, 2> norm() const { return {7 * pi / 40, pi / 8}; }
  Knots knots() const { return {{0.5}, 1}; }
};

/// Quintic spline M6 (Schoenberg 1946; Morris 1996) with support radius 1: x = 3q,
/// f = (3 − x)⁵₊ − 6 (2 − x)⁵₊ + 15 (1 − x)⁵₊.
struct QuinticSpline {
  static constexpr const char* name = "quintic-spline";
  static constexpr const char* alias = "m6";  ///< "" when none
  static constexpr const char* description = "quintic spline M6, support radius h, unit integral";
  static constexpr int gl_points = 3;  ///< Gauss–Legendre points integrating f' exactly per piece
  static double p5(double u) { return u > 0 ? (u * u) * (u * u) * u : 0.0; }
  static double p4(double u) { return u > 0 ? (u * u) * (u * u) : 0.0; }
  double f(double q) const {
    const double x = 3 * q;
    return p5(3 - x) - 6 * p5(2 - x) + 15 * p5(1 - x);
  }
  double df(double q) const {
    const double x = 3 * q;
    return 3 * (-5 * p4(3 - x) + 30 * p4(2 - x) - 75 * p4(1 - x));
  }
  std::array<double, 2> norm() const { return {478 * pi / 63, 40 * pi / 9}; }
  Knots knots() const { return {{1.0 / 3, 2.0 / 3}, 2}; }
};

/// Wendland C2 (Wendland 1995; Dehnen & Aly 2012, Table 1): (1 − q)⁴ (1 + 4q).
struct WendlandC2 {
  static constexpr const char* name = "wendland-c2";
  static constexpr const char* alias = "";  ///< "" when none
  static constexpr const char* description = "Wendland C2 (1-q)^4(1+4q), unit integral";
  static constexpr int gl_points = 3;  ///< Gauss–Legendre points integrating f' exactly per piece
  double f(double q) const {
    const double u = 1 - q;
    return (u * u) * (u * u) * (1 + 4 * q);
  }
  double df(double q) const {
    const double u = 1 - q;
    return -20 * q * u * u * u;
  }
  double df_over_q(double q) const {
    const double u = 1 - q;
    return -20 * u * u * u;
  }
  std::array<double, 2> norm() const { return {pi / 7, 2 * pi / 21}; }
  Knots knots() const { return {}; }
};

/// Wendland C4: (1 − q)⁶ (1 + 6q + 35q²/3).
struct WendlandC4 {
  static constexpr const char* name = "wendland-c4";
  static constexpr const char* alias = "";  ///< "" when none
  static constexpr const char* description = "Wendland C4 (1-q)^6(1+6q+35q^2/3), unit integral";
  static constexpr int gl_points = 4;  ///< Gauss–Legendre points integrating f' exactly per piece
  double f(double q) const {
    const double u = 1 - q, u2 = u * u;
    return u2 * u2 * u2 * (1 + 6 * q + 35.0 / 3 * q * q);
  }
  double df(double q) const {
    const double u = 1 - q, u2 = u * u;
    return -56.0 / 3 * q * (1 + 5 * q) * u2 * u2 * u;
  }
  double df_over_q(double q) const {
    const double u = 1 - q, u2 = u * u;
    return -56.0 / 3 * (1 + 5 * q) * u2 * u2 * u;
  }
  std::array<double, 2> norm() const { return {pi / 9, 32 * pi / 495}; }
  Knots knots() const { return {}; }
};

/// Wendland C6: (1 − q)⁸ (1 + 8q + 25q² + 32q³).
struct WendlandC6 {
  static constexpr const char* name = "wendland-c6";
  static constexpr const char* alias = "";  ///< "" when none
  static constexpr const char* description = "Wendland C6 (1-q)^8(1+8q+25q^2+32q^3), unit integral";
  static constexpr int gl_points = 6;  ///< Gauss–Legendre points integrating f' exactly per piece
  double f(double q) const {
    const double u = 1 - q, u2 = u * u, u4 = u2 * u2;
    return u4 * u4 * (1 + q * (8 + q * (25 + 32 * q)));
  }
  double df(double q) const {
    const double u = 1 - q, u2 = u * u, u4 = u2 * u2;
    return -22 * q * (1 + q * (7 + 16 * q)) * u4 * u2 * u;
  }
  std::array<double, 2> norm() const { return {7 * pi / 78, 64 * pi / 1365}; }
  Knots knots() const { return {}; }
};

/// Gaussian truncated at x_c = qc (x = qc·q) and shifted so that it is continuous at the cut:
/// exp(−x²) − exp(−qc²). The shift keeps φ continuous (an unshifted cut is a potential step).
struct TruncatedGaussian {
  static constexpr const char* name = "gaussian";
  static constexpr const char* alias = "truncated-gaussian";  ///< "" when none
  static constexpr const char* description = "exp(-(qc r/h)^2)-exp(-qc^2) for r<h (qc=3), unit integral";
  double qc = 3;
  double f(double q) const {
    const double x = qc * q;
    return std::exp(-x * x) - std::exp(-qc * qc);
  }
  /// (f(p + d) − f(p)) / d without cancellation, through expm1.
  double fdiff_quotient(double p, double d) const {
    const double x = qc * p, dx = qc * d;
    if (dx == 0) return df(p);
    return std::exp(-x * x) * std::expm1(-dx * (2 * x + dx)) / d;
  }
  double df(double q) const {
    const double x = qc * q;
    return -2 * qc * x * std::exp(-x * x);
  }
  std::array<double, 2> norm() const {
    const double e = std::exp(-qc * qc);
    const double n2 = pi / (qc * qc) * (1 - (1 + qc * qc) * e);
    const double n3 = 4 * pi / (qc * qc * qc) * (root_pi / 4 * std::erf(qc) - (qc / 2 + qc * qc * qc / 3) * e);
    return {n2, n3};
  }
  Knots knots() const { return {}; }
};

}  // namespace shapes

/// φ(r0 + dr) − φ(r0) for any potential: the potential's own cancellation-free form where it has
/// one (`phi_increment` member), else the plain difference for |dr| > r0/100, else five-point
/// Gauss–Legendre quadrature of φ' over [r0, r0 + dr] (exact for φ' of degree ≤ 9; relative
/// error ~(n dr/r0)^10/10! for an r^−n potential). Used for the radicand near a turning point.
template <class P>
double phi_increment(const P& p, double r0, double dr, long* evals = nullptr);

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

/// Hard disks (D = 2) or hard spheres (D = 3) of diameter σ: φ = +∞ for r < σ, 0 beyond.
class HardSphere {
 public:
  explicit HardSphere(int dim = 3, double sigma = 1.0);
  double phi(double r) const { return r < sigma_ ? infinity : 0.0; }
  double dphi(double) const { return 0.0; }  // zero wherever it is defined (r ≠ σ)
  double range() const { return sigma_; }
  double core() const { return sigma_; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return true; }
  OrbitMaxima orbit_maxima() const { return {}; }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double sigma() const { return sigma_; }
  std::string name() const { return dim_ == 2 ? "hard-disk" : "hard-sphere"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();  ///< hard-disk (dim 2) and hard-sphere (dim 3)

 private:
  int dim_;
  double sigma_;
};

/// Inverse power φ = ε (σ/r)^n, n > 0 (n = 2 in 2D has a closed-form χ).
class InversePower {
 public:
  InversePower(int dim = 2, double n = 12, double eps = 1.0, double sigma = 1.0);
  double phi(double r) const { return eps_ * std::pow(sigma_ / r, n_); }
  double dphi(double r) const { return -n_ * phi(r) / r; }
  double range() const { return infinity; }
  double core() const { return 0; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return true; }
  OrbitMaxima orbit_maxima() const { return {}; }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double exponent() const { return n_; }
  double sigma() const { return sigma_; }
  std::string name() const { return "inverse-power"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  int dim_;
  double n_, eps_, sigma_;
};

/// Lennard-Jones 12-6: φ = 4ε [(σ/r)¹² − (σ/r)⁶]. Attractive: collisions can orbit.
class LennardJones {
 public:
  explicit LennardJones(int dim = 3, double eps = 1.0, double sigma = 1.0);
  double phi(double r) const {
    const double s2 = (sigma_ / r) * (sigma_ / r), s6 = s2 * s2 * s2;
    return 4 * eps_ * s6 * (s6 - 1);
  }
  double dphi(double r) const {
    const double s2 = (sigma_ / r) * (sigma_ / r), s6 = s2 * s2 * s2;
    return -24 * eps_ * s6 * (2 * s6 - 1) / r;
  }
  /// φ′(r)/r with one division (the MD force kernel).
  double dphi_over_r(double r) const {
    const double ir2 = 1 / (r * r), s2 = sigma_ * sigma_ * ir2, s6 = s2 * s2 * s2;
    return -24 * eps_ * s6 * (2 * s6 - 1) * ir2;
  }
  double range() const { return infinity; }
  double core() const { return 0; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return false; }
  /// F = 4ε[2(σ/r)⁶ − 5(σ/r)¹²] has one maximum, F = 0.8ε at r = 5^{1/6}σ, and falls to 0⁺ beyond.
  OrbitMaxima orbit_maxima() const {
    OrbitMaxima m;
    m.branch[0] = {std::pow(5.0, 1.0 / 6) * sigma_, 0.8 * eps_, infinity, 0.0};
    m.size = 1;
    return m;
  }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double sigma() const { return sigma_; }
  std::string name() const { return "lennard-jones"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  int dim_;
  double eps_, sigma_;
};

/// Mie n–m (Mie 1903): φ = C ε [(σ/r)ⁿ − (σ/r)ᵐ], C = (n/(n−m)) (n/m)^{m/(n−m)}, n > m > 0, so that
/// the well is −ε deep at r = σ (n/m)^{1/(n−m)} whatever n and m; 12-6 is Lennard-Jones.
class Mie {
 public:
  explicit Mie(int dim = 3, double n = 12, double m = 6, double eps = 1.0, double sigma = 1.0);
  double phi(double r) const {
    const double s = sigma_ / r;
    return c_eps_ * (std::pow(s, n_) - std::pow(s, m_));
  }
  double dphi(double r) const {
    const double s = sigma_ / r;
    return -c_eps_ * (n_ * std::pow(s, n_) - m_ * std::pow(s, m_)) / r;
  }
  double range() const { return infinity; }
  double core() const { return 0; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return false; }
  /// F = Cε[(1 − n/2)(σ/r)ⁿ − (1 − m/2)(σ/r)ᵐ]: for m > 2 one maximum, where
  /// (σ/r)^{n−m} = m(m − 2)/(n(n − 2)), and F falls to 0⁺ beyond it; for m ≤ 2 none (F < 0 wherever
  /// F' = 0 could vanish, so no collision at E > 0 orbits).
  OrbitMaxima orbit_maxima() const { return orbit_maxima_; }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double sigma() const { return sigma_; }
  double prefactor() const { return c_eps_ / eps_; }  ///< C
  std::string name() const { return "mie"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  int dim_;
  double n_, m_, eps_, sigma_, c_eps_;
  OrbitMaxima orbit_maxima_;
};

/// A caller's own potential. `phi` and `dphi` must be thread-safe to call concurrently.
/// Set `monotone = false` for a potential with attraction (the turning-point search then scans
/// for the outermost root); `range` may be `ktc::infinity`.
struct UserPotentialSpec {
  std::function<double(double)> phi;
  std::function<double(double)> dphi;
  double range = infinity;
  int dim = 2;
  bool monotone = true;
  std::vector<double> knots;  ///< at most 4 interior break points
  std::string name = "user";
  /// The spec's parameters (empty: dim and range); a named user potential lists its own, so that
  /// Potential::spec() parses back (e.g. a table's spline "table:file=...").
  std::vector<Parameter> parameters;
  /// The whole spec string when it is not name:key=number,... (e.g. "table:file=PATH,dim=2").
  std::string spec;
  /// φ(r0 + dr) − φ(r0) without cancellation, counting its evaluations into *evals (optional;
  /// empty: the generic increment of ktc::phi_increment). The mean of two kernels supplies theirs.
  std::function<double(double r0, double dr, long* evals)> increment;
};

class UserPotential {
 public:
  explicit UserPotential(UserPotentialSpec spec);
  double phi(double r) const { return r < range_ ? spec_.phi(r) : 0.0; }
  double dphi(double r) const { return r < range_ ? spec_.dphi(r) : 0.0; }
  /// The spec's increment, else the generic one (detail::difference_increment).
  double phi_increment(double r0, double dr, long* evals = nullptr) const;
  double range() const { return range_; }
  double core() const { return 0; }
  double phi0() const { return phi0_; }
  int dim() const { return spec_.dim; }
  bool monotone() const { return spec_.monotone; }
  /// Found once, at construction, by a scan over [10⁻² L, range] (L the range, or 1 and 10³ for an
  /// infinite range); empty for a monotone potential.
  OrbitMaxima orbit_maxima() const { return orbit_maxima_; }
  double reference_diameter() const { return range_; }
  Knots knots() const { return knots_; }
  std::string name() const { return spec_.name; }
  std::vector<Parameter> parameters() const;
  const std::string& spec_text() const { return spec_.spec; }
  /// Empty: a caller's callables cannot be told apart, so nothing computed from them is cached.
  std::string identity() const { return {}; }
  static std::vector<PotentialInfo> registry();  ///< none: a caller's callables have no spec

 private:
  UserPotentialSpec spec_;
  double range_, phi0_;
  Knots knots_;
  OrbitMaxima orbit_maxima_;
};

/// A potential given as a Chebyshev series on [0, range] (φ ≡ 0 beyond): what
/// `ktc::tabulated_potential` makes of a smooth table. Inlined like the closed-form kernels (no
/// std::function), with a cancellation-free `phi_increment` (ChebyshevSeries::increment).
class ChebyshevPotential {
 public:
  /// `phi` on [0, range]; `monotone` false for a potential with attraction (orbit maxima are then
  /// found by a scan at construction, as for UserPotential). `spec` is the text Potential::spec()
  /// returns (empty: name and parameters).
  ChebyshevPotential(ChebyshevSeries phi, int dim, bool monotone, std::vector<Parameter> parameters,
                     std::string spec = {});
  double phi(double r) const { return r < range_ ? s_->phi.value(r) : 0.0; }
  double dphi(double r) const { return r < range_ ? s_->phi.derivative(r) : 0.0; }
  double phi_increment(double r0, double dr, long* evals = nullptr) const {
    if (evals) *evals += 2;
    if (r0 + dr < range_ && r0 < range_) return s_->phi.increment(r0, dr);
    return phi(r0 + dr) - phi(r0);
  }
  double range() const { return range_; }
  double core() const { return 0; }
  double phi0() const { return s_->phi.value(0.0); }
  int dim() const { return dim_; }
  bool monotone() const { return monotone_; }
  OrbitMaxima orbit_maxima() const { return s_->orbit_maxima; }
  double reference_diameter() const { return range_; }
  Knots knots() const { return {}; }
  std::string name() const { return "table"; }
  std::vector<Parameter> parameters() const { return s_->parameters; }
  const std::string& spec_text() const { return s_->spec; }
  /// The series itself (a hash of its coefficients, range, dimension and monotonicity), not the
  /// file it was read from, which may change between two calls.
  std::string identity() const;
  const ChebyshevSeries& series() const { return s_->phi; }
  /// The `table` entry (defined with the table reader, tabulated_potential.cpp).
  static std::vector<PotentialInfo> registry();

 private:
  struct Shared {
    ChebyshevSeries phi;
    std::vector<Parameter> parameters;
    std::string spec;
    OrbitMaxima orbit_maxima;
  };
  std::shared_ptr<const Shared> s_;
  double range_;
  int dim_;
  bool monotone_;
};

namespace detail {
/// The generic increment: the plain difference for |dr| > r0/100, else five-point Gauss–Legendre of φ′.
template <class P>
double difference_increment(const P& p, double r0, double dr, long* evals) {
  if (!(std::abs(dr) <= 0.01 * r0)) {
    if (evals) *evals += 2;
    return p.phi(r0 + dr) - p.phi(r0);
  }
  if (evals) *evals += 5;
  return detail::gauss_legendre<5>([&p, r0](double o) { return p.dphi(r0 + o); }, 0.0, dr);
}
}  // namespace detail

template <class P>
double phi_increment(const P& p, double r0, double dr, long* evals) {
  if constexpr (detail::has_phi_increment<P>::value) {
    return p.phi_increment(r0, dr, evals);
  } else {
    return detail::difference_increment(p, r0, dr, evals);
  }
}

class Potential;

/// What a truncation subtracts at the cut radius rc (the spec key `shift=`; LAMMPS' `lj/cut` is
/// `none`, with `pair_modify shift yes` it is `energy`):
///   - energy: φ(r) − φ(rc) — continuous, the force jumps by φ′(rc) at rc (the default: ktc's
///             choice for transport, where the energy must be conserved);
///   - force:  φ(r) − φ(rc) − (r − rc) φ′(rc) — φ and the force both continuous;
///   - none:   φ(r) — φ jumps by −φ(rc) at rc (an impulse the MD does not see).
enum class Shift { energy, force, none };
const char* to_string(Shift s) noexcept;  ///< "energy", "force", "none": the spec's words
Shift default_shift() noexcept;           ///< Shift::energy

/// Any potential cut at rc: φ_t(r) = φ(r) − φ(rc) − (r − rc) φ′(rc) (the terms per `Shift`) for
/// r < rc, 0 beyond; range() = rc. A different potential from the uncut one, with its own χ, Ω and
/// η (docs/apps.md, "Truncated potentials"). The base is reached through `Potential` (one
/// dispatch per evaluation); its reference diameter, core, dimension and knots below rc are kept.
/// rc must lie beyond the core (and the reference diameter's first hundredth) and, for a
/// finite-range base, below its range.
class TruncatedPotential {
 public:
  TruncatedPotential(const Potential& base, double rc, Shift shift = Shift::energy);
  inline double phi(double r) const;
  inline double dphi(double r) const;
  /// φ_t(r0 + dr) − φ_t(r0): the base's own cancellation-free increment minus dr φ′(rc).
  inline double phi_increment(double r0, double dr, long* evals = nullptr) const;
  double range() const { return rc_; }
  double core() const { return core_; }
  double phi0() const { return phi0_; }
  int dim() const { return dim_; }
  bool monotone() const { return monotone_; }
  /// Found once, at construction, by a scan of F_t = φ_t + rφ_t′/2 over [10⁻² d, rc] (d the
  /// reference diameter); the last branch ends at rc, where F_t drops to 0.
  OrbitMaxima orbit_maxima() const { return orbit_maxima_; }
  double reference_diameter() const { return reference_diameter_; }
  Knots knots() const { return knots_; }
  std::string name() const;
  std::vector<Parameter> parameters() const;  ///< the base's, then rc (the shift is a word: spec())
  std::string identity() const;  ///< the base's identity, rc and the shift ("" when the base has none)
  const Potential& base() const { return *base_; }
  double cut() const { return rc_; }
  Shift shift() const { return shift_; }
  /// φ_t = φ − energy_offset − (r − rc)·force_offset below rc (both 0 for shift=none).
  double energy_offset() const { return c0_; }
  double force_offset() const { return c1_; }
  static std::vector<PotentialInfo> registry();  ///< none: `rc=`, `shift=` belong to every entry

 private:
  std::shared_ptr<const Potential> base_;
  double rc_;
  Shift shift_;
  double c0_ = 0, c1_ = 0;  ///< φ_t = φ − c0 − (r − rc) c1 below rc
  double core_, phi0_, reference_diameter_;
  int dim_;
  bool monotone_;
  Knots knots_;
  OrbitMaxima orbit_maxima_;
};

/// Any ktc potential. Cheap to copy (except UserPotential, which holds std::functions).
class Potential {
 public:
  using Variant = std::variant<Lucy, HooverPosch, CubicSpline, QuinticSpline, WendlandC2, WendlandC4,
                               WendlandC6, TruncatedGaussian, HardSphere, InversePower, LennardJones, Mie,
                               ChebyshevPotential, UserPotential, TruncatedPotential>;
  template <class P, class = std::enable_if_t<std::is_constructible_v<Variant, P>>>
  Potential(P p) : v_(std::move(p)) {}  // NOLINT: implicit by design

  double phi(double r) const {
    return std::visit([r](const auto& p) { return p.phi(r); }, v_);
  }
  double dphi(double r) const {
    return std::visit([r](const auto& p) { return p.dphi(r); }, v_);
  }
  /// φ(r0 + dr) − φ(r0) by the type's own method (ktc::phi_increment).
  double phi_increment(double r0, double dr, long* evals = nullptr) const {
    return std::visit([=](const auto& p) { return ktc::phi_increment(p, r0, dr, evals); }, v_);
  }
  double range() const {
    return std::visit([](const auto& p) { return p.range(); }, v_);
  }
  double core() const {
    return std::visit([](const auto& p) { return p.core(); }, v_);
  }
  double phi0() const {
    return std::visit([](const auto& p) { return p.phi0(); }, v_);
  }
  int dim() const {
    return std::visit([](const auto& p) { return p.dim(); }, v_);
  }
  bool monotone() const {
    return std::visit([](const auto& p) { return p.monotone(); }, v_);
  }
  OrbitMaxima orbit_maxima() const {
    return std::visit([](const auto& p) { return p.orbit_maxima(); }, v_);
  }
  /// The type's reference diameter (∞ for an infinite-range user potential); see the file comment.
  double reference_diameter() const {
    return std::visit([](const auto& p) { return p.reference_diameter(); }, v_);
  }
  Knots knots() const {
    return std::visit([](const auto& p) { return p.knots(); }, v_);
  }
  std::string name() const {
    return std::visit([](const auto& p) { return p.name(); }, v_);
  }
  std::vector<Parameter> parameters() const {
    return std::visit([](const auto& p) { return p.parameters(); }, v_);
  }
  /// "name:key=value,..." — parseable by `parse_potential` (a truncated potential: its base's
  /// spec with ",rc=...,shift=..." appended).
  std::string spec() const;
  /// What results computed from this potential may be cached under (ktc/dilute/cross_section_cache.hpp):
  /// equal identities mean the same φ. The spec for the closed forms, a hash of the series for a
  /// table, "" (never cached) for a caller's own callables.
  std::string identity() const;

  const Variant& variant() const { return v_; }

 private:
  Variant v_;
};

double TruncatedPotential::phi(double r) const { return r < rc_ ? base_->phi(r) - c0_ - (r - rc_) * c1_ : 0.0; }
double TruncatedPotential::dphi(double r) const { return r < rc_ ? base_->dphi(r) - c1_ : 0.0; }
double TruncatedPotential::phi_increment(double r0, double dr, long* evals) const {
  if (r0 < rc_ && r0 + dr < rc_) return base_->phi_increment(r0, dr, evals) - dr * c1_;
  if (evals) *evals += 2;
  return phi(r0 + dr) - phi(r0);
}

}  // namespace ktc
