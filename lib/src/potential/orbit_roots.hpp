#pragma once
// Private helpers: a bracketed root finder, and the radii where a collision at energy E orbits.
#include <ktc/core/constants.hpp>
#include <ktc/potential/potential.hpp>

#include <cmath>
#include <vector>

namespace ktc::detail {

/// Root of f in [a, b] with f(a)·f(b) ≤ 0 by the Illinois variant of regula falsi, safeguarded by
/// bisection; stops when the bracket is below 4ε·b or after 200 steps. `evals` counts calls of f.
template <class F>
double illinois_root(F&& f, double a, double b, double fa, double fb, long& evals) {
  for (int i = 0; i < 200 && b - a > 4 * epsilon * std::abs(b); ++i) {
    double m = b - fb * (b - a) / (fb - fa);
    if (!(m > a && m < b)) m = 0.5 * (a + b);
    const double fm = f(m);
    ++evals;
    if (fm == 0) return m;
    if ((fm > 0) == (fa > 0)) {
      a = m, fa = fm, fb *= 0.5;
    } else {
      b = m, fb = fm, fa *= 0.5;
    }
  }
  return 0.5 * (a + b);
}

/// The orbiting radii at energy E: on every descending branch of F = φ + rφ'/2 that passes
/// through E (potential.hpp, OrbitMaxima), the radius where F = E. There the radicand
/// H(r) = r²(1 − φ/E) − b² has its local minima, whatever b (H' = 2r(E − F)/E); these are the
/// only places where a turning point can hide between the points of a scan. Ascending.
/// `evals` counts φ and φ' evaluations.
template <class P>
std::vector<double> orbiting_radii(const P& p, const OrbitMaxima& m, double E, long& evals) {
  std::vector<double> out;
  auto g = [&p, E](double r) { return p.phi(r) + 0.5 * r * p.dphi(r) - E; };
  for (int i = 0; i < m.size; ++i) {
    const OrbitMaxima::Branch& br = m.branch[static_cast<std::size_t>(i)];
    if (!(br.F_max > E && br.F_end < E)) continue;
    // F_max is known to rounding only: the crossing exists when the computed F says so.
    const double g_max = g(br.r_max);
    evals += 2;
    if (!(g_max > 0)) continue;
    double b = br.r_end;
    if (!std::isfinite(b)) {  // expand until F < E
      b = 2 * br.r_max;
      for (int k = 0; k < 200 && g(b) >= 0; ++k) b *= 2, evals += 2;
    }
    long calls = 2;
    out.push_back(illinois_root(g, br.r_max, b, g_max, g(b), calls));
    evals += 2 * calls;
  }
  return out;
}

}  // namespace ktc::detail
