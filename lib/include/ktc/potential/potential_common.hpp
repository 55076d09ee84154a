#pragma once
/// \file potential_common.hpp
/// What every potential shares (ktc/potential/potential.hpp lists the members each one has): its
/// knots, its orbit maxima and their scan, a named parameter, and the increment φ(r0 + dr) − φ(r0)
/// of any of them (its own cancellation-free form, else the generic one).
#include <ktc/detail/gauss_legendre.hpp>
#include <ktc/detail/potential_traits.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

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

/// φ(r0 + dr) − φ(r0) for any potential: the potential's own cancellation-free form where it has
/// one (`phi_increment` member), else the plain difference for |dr| > r0/100, else five-point
/// Gauss–Legendre quadrature of φ' over [r0, r0 + dr] (exact for φ' of degree ≤ 9; relative
/// error ~(n dr/r0)^10/10! for an r^−n potential). Used for the radicand near a turning point.
template <class P>
double phi_increment(const P& p, double r0, double dr, long* evals = nullptr);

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

}  // namespace ktc
