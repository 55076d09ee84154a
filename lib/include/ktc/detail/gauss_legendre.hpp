#pragma once
/// \file detail/gauss_legendre.hpp
/// Implementation detail of ktc/potential/potential.hpp (not an interface): fixed-point Gauss–Legendre rules
/// with compile-time nodes, for the potentials' cancellation-free φ increments.
#include <cstddef>

namespace ktc::detail {

/// Nodes x ≥ 0 and weights of the m-point Gauss–Legendre rule on [−1, 1], m = 2 … 6
/// (Abramowitz & Stegun, Table 25.4, 20 digits), as compile-time constants: `phi_increment`'s inner
/// loop is hot, and Boost.Math's run-time nodes cost it ~40 % more instructions (callgrind). The
/// test "Gauss-Legendre tables equal Boost.Math's nodes" keeps them identical to Boost's rule, the
/// one used everywhere else.
template <int M>
struct GaussLegendreTable;
template <>
struct GaussLegendreTable<2> {
  static constexpr double x[1] = {0.57735026918962576451};
  static constexpr double w[1] = {1.0};
};
template <>
struct GaussLegendreTable<3> {
  static constexpr double x[2] = {0.0, 0.77459666924148337704};
  static constexpr double w[2] = {0.88888888888888888889, 0.55555555555555555556};
};
template <>
struct GaussLegendreTable<4> {
  static constexpr double x[2] = {0.33998104358485626480, 0.86113631159405257522};
  static constexpr double w[2] = {0.65214515486254614263, 0.34785484513745385737};
};
template <>
struct GaussLegendreTable<5> {
  static constexpr double x[3] = {0.0, 0.53846931010568309104, 0.90617984593866399280};
  static constexpr double w[3] = {0.56888888888888888889, 0.47862867049936646804, 0.23692688505618908751};
};
template <>
struct GaussLegendreTable<6> {
  static constexpr double x[3] = {0.23861918608319690863, 0.66120938646626451366, 0.93246951420315202781};
  static constexpr double w[3] = {0.46791393457269104739, 0.36076157304813860757, 0.17132449237917034504};
};

/// m-point Gauss–Legendre rule on [a, b]: exact for polynomials of degree 2m − 1.
template <int M, class F>
double gauss_legendre(F&& f, double a, double b) {
  using T = GaussLegendreTable<M>;
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double sum = 0;
  for (std::size_t i = 0; i < sizeof(T::x) / sizeof(double); ++i) {
    if (T::x[i] == 0)
      sum += T::w[i] * f(c);
    else
      sum += T::w[i] * (f(c - h * T::x[i]) + f(c + h * T::x[i]));
  }
  return h * sum;
}

}  // namespace ktc::detail
