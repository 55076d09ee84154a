#pragma once
/// \file kernel_shapes.hpp
/// The shapes f(q), q = r/h ∈ [0, 1], of the smooth-particle kernels (ktc/potential/kernels.hpp):
/// each with its name, value, derivative, knots and the integrals that normalise it.
#include <ktc/core/constants.hpp>
#include <ktc/potential/potential_common.hpp>

#include <array>
#include <cmath>

namespace ktc {

/// ∫ over the D-ball of radius 1 of f(|x|) for the kernel shapes below: `norm[0]` is D = 2,
/// `norm[1]` is D = 3. Each shape also states its knots (in q = r/h) and its value and
/// derivative in q ∈ [0, 1].
namespace shapes {

/// Lucy (1977): (1 + 3q)(1 − q)³. Hoover & Hess 1996, Sec. 1: normalisations 5/πh² (2D), 105/16πh³ (3D).
struct Lucy {
  static constexpr const char* name = "lucy";
  static constexpr const char* alias = "";  ///< "" when none
  static constexpr const char* description = "Lucy (1+3r/h)(1-r/h)^3, unit integral (5/pi h^2 in 2D) [default]";
  /// The support radius in PySPH's smoothing lengths; 0: PySPH has no such kernel.
  static constexpr double pysph_support = 0.0;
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
  /// The support radius in PySPH's smoothing lengths; 0: PySPH has no such kernel.
  static constexpr double pysph_support = 0.0;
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
  /// The support radius in PySPH's smoothing lengths (its CubicSpline: W(r; h) is this kernel with
  /// support 2 h); 0: PySPH has no such kernel.
  static constexpr double pysph_support = 2.0;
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
  /// The support radius in PySPH's smoothing lengths (its QuinticSpline: W(r; h) is this kernel with
  /// support 3 h); 0: PySPH has no such kernel.
  static constexpr double pysph_support = 3.0;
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
  /// The support radius in PySPH's smoothing lengths (its WendlandQuintic: W(r; h) is this kernel with
  /// support 2 h); 0: PySPH has no such kernel.
  static constexpr double pysph_support = 2.0;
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
  /// The support radius in PySPH's smoothing lengths (its WendlandQuinticC4: W(r; h) is this kernel with
  /// support 2 h); 0: PySPH has no such kernel.
  static constexpr double pysph_support = 2.0;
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
  /// The support radius in PySPH's smoothing lengths (its WendlandQuinticC6: W(r; h) is this kernel with
  /// support 2 h); 0: PySPH has no such kernel.
  static constexpr double pysph_support = 2.0;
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
  /// The support radius in PySPH's smoothing lengths; 0: PySPH has no such kernel.
  static constexpr double pysph_support = 0.0;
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

}  // namespace ktc
