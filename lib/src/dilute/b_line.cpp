// The b-line of a cross section: see dilute/b_line.hpp. Also the orbiting and ridge impact
// parameters (ktc::orbits) and the energies where Q^(l)(E) is not smooth (cross_section_breaks).
#include "dilute/b_line.hpp"

#include <ktc/core/constants.hpp>
#include <ktc/core/error.hpp>

#include "potential/orbit_roots.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace ktc::detail::b_line {

namespace {

/// The radius inside which φ > E (a wall for every b), found by bisection in log r.
double wall_radius(const Potential& p, double E, long& evals) {
  double hi = std::isfinite(p.range()) ? p.range() : 1.0;
  // For an infinite range, expand until φ(hi) < E and the tail is weak.
  while (!std::isfinite(p.range()) && p.phi(hi) >= E && hi < 1e100) hi *= 2, ++evals;
  double lo = hi;
  for (int i = 0; i < 400 && p.phi(lo) < E; ++i) lo *= 0.5, ++evals;
  if (!(p.phi(lo) >= E)) return 0.0;  // soft core below E: no wall
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    (p.phi(mid) >= E ? lo : hi) = mid;
    ++evals;
  }
  return hi;
}

/// An outer radius beyond which |F| and |φ| are below `small`·E (infinite range), or the range.
double outer_radius(const Potential& p, double r_start, double E, long& evals) {
  if (std::isfinite(p.range())) return p.range();
  double r = std::max(r_start, 1e-300);
  for (int i = 0; i < 200; ++i, r *= 1.5) {
    evals += 2;
    if (std::abs(p.phi(r)) + std::abs(r * p.dphi(r)) < 1e-3 * E) break;
  }
  return r;
}

void sort_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

}  // namespace ktc::detail::b_line

namespace ktc {

using detail::b_line::sort_unique;

Orbits orbits(const Potential& p, double E) {
  require_positive("orbits", "E", E);
  Orbits out;
  const OrbitMaxima m = p.orbit_maxima();
  long ev = 0;
  // Orbiting: b_c = r_c (1 − φ(r_c)/E)^{1/2} at each orbiting radius (where the attraction holds
  // the pair on the barrier top of φ + E b²/r²).
  for (double rc : detail::orbiting_radii(p, m, E, ev)) {
    const double x = 1 - p.phi(rc) / E;
    ev += 2;
    if (x > 0 && p.dphi(rc) > 0) out.b_orbit.push_back(rc * std::sqrt(x));
  }
  // Glory ridges: a barrier top just below E, where χ peaks without diverging.
  for (int i = 0; i < m.size; ++i) {
    const OrbitMaxima::Branch& br = m.branch[static_cast<std::size_t>(i)];
    const double x = 1 - p.phi(br.r_max) / E;
    ++ev;
    if (br.F_max < E && x > 0) out.b_ridge.push_back(br.r_max * std::sqrt(x));
  }
  sort_unique(out.b_orbit);
  sort_unique(out.b_ridge);
  out.evaluations = ev;
  return out;
}

std::vector<double> cross_section_breaks(const Potential& p) {
  std::vector<double> out;
  if (std::isfinite(p.phi0()) && p.core() == 0) out.push_back(p.phi0());
  const OrbitMaxima m = p.orbit_maxima();  // above F_max no orbiting occurs
  for (int i = 0; i < m.size; ++i)
    if (m.branch[static_cast<std::size_t>(i)].F_max > 0) out.push_back(m.branch[static_cast<std::size_t>(i)].F_max);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ktc

namespace ktc::detail::b_line {

/// Breaks where χ(b) turns fast: knots' impact parameters, the soft core's head-on width, the soft
/// wall, orbiting and ridge impact parameters; and the tail split of an infinite range.
BGeometry b_geometry(const Potential& p, double E, long& evals) {
  BGeometry g;
  g.orb = orbits(p, E);
  evals += g.orb.evaluations;
  const double R = p.range(), L1 = std::isfinite(R) ? R : 1.0, phi0 = p.phi0();
  // The radius inside which φ > E, needed by the soft-wall breaks, the tail split and the probe.
  const bool soft_wall = p.monotone() && p.core() == 0 && E < phi0;
  if (!std::isfinite(R) || soft_wall) g.rw = wall_radius(p, E, evals);
  std::vector<double>& br = g.breaks;
  br.push_back(0.0);
  const Knots kn = p.knots();
  for (int i = 0; i < kn.size; ++i) {
    const double x = 1 - p.phi(kn.r[i]) / E;
    if (x > 0) br.push_back(kn.r[i] * std::sqrt(x));
  }
  if (std::isfinite(phi0) && p.core() == 0) {  // χ(b) leaves its head-on value over s
    const double r1 = 1e-4 * L1, k = -p.dphi(r1) / r1;
    const double s = k > 0 ? std::sqrt(2 * std::abs(E - phi0) / k) : infinity;
    if (s < 0.25 * L1)
      for (double m : {0.125, 0.5, 2.0, 8.0}) br.push_back(m * s);
  }
  // A soft wall well below φ(0) (finite range R, monotone): the particles scatter like hard disks
  // of diameter r_E (φ(r_E) = E) with the kink of the hard-disk sin²χ at b = r_E smoothed over the
  // wall's width Δ = R − r_E; split there.
  if (soft_wall && std::isfinite(R) && g.rw > 0 && R - g.rw < 0.25 * R)
    for (double m : {-3.0, -1.0, 0.0, 0.5}) br.push_back(g.rw + m * (R - g.rw));
  for (double b : g.orb.b_orbit) br.push_back(b);
  for (double b : g.orb.b_ridge) br.push_back(b);
  // Tail split for an infinite range: beyond b_s the deflection is weak (|φ| ≪ E there).
  g.b_s = R;
  if (!std::isfinite(R)) {
    g.b_s = outer_radius(p, g.rw > 0 ? g.rw : 1.0, E, evals);
    for (double b : br) g.b_s = std::max(g.b_s, 2 * b);
  }
  br.erase(std::remove_if(br.begin(), br.end(), [&](double b) { return !(b >= 0 && b < g.b_s); }), br.end());
  br.push_back(g.b_s);
  sort_unique(br);
  return g;
}

/// One side of an orbiting b_c: χ(u) = c − A u + O(e^{−u} u) as u → ∞ (logarithmic divergence),
/// so χ is computed for u ≤ U1 and continued beyond (`CrossSectionIntegral::orbit_tail`), where its
/// weight is below e^{−U1} of the segment's. From above b_c (b > b_c, where the turning point is
/// the near-double root) χ stays accurate close to b_c: U1 = 22. From below, U1 follows the target,
/// ln(1/rel_tol) − 8 within [14, 22]: the continuation error falls like e^{−U1}, and χ's cost near
/// b_c grows with U1 (since χ stops at its rounding noise, u ≈ 22 is reachable). At rel_tol 1e-11
/// (Ω to 1e-10) U1 ≈ 17: Lennard-Jones η at T* = 0.5 then converges (its error was 4.6e-10 with
/// U1 = 14) for ~35 % more evaluations; at 1e-9 and looser nothing changes.
double orbit_cutoff(double side, double rel_tol) {
  return side > 0 ? 22.0 : std::clamp(std::log(1 / rel_tol) - 8, 14.0, 22.0);
}

void make_pieces(const BGeometry& g, bool infinite_range, std::vector<Piece>& pieces, std::vector<OrbitSide>& sides) {
  const auto is_orbit = [&](double b) { return std::find(g.orb.b_orbit.begin(), g.orb.b_orbit.end(), b) != g.orb.b_orbit.end(); };
  auto plain = [](double a, double b) { return a == 0 ? Piece{PieceMap::quadratic, 0.0, b, 0.0} : Piece{PieceMap::linear, a, b, 0.0}; };
  const std::vector<double>& br = g.breaks;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double a = br[i], b = br[i + 1];
    const bool oa = is_orbit(a), ob = is_orbit(b);
    if (!oa && !ob) {
      pieces.push_back(plain(a, b));
      continue;
    }
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    if (oa) {
      pieces.push_back({PieceMap::orbit, a, half, +1.0});
      sides.push_back({a, +1.0, half});
    } else {
      pieces.push_back(plain(a, mid));
    }
    if (ob) {
      pieces.push_back({PieceMap::orbit, b, half, -1.0});
      sides.push_back({b, -1.0, half});
    } else {
      pieces.push_back({PieceMap::linear, mid, b, 0.0});
    }
  }
  if (infinite_range) pieces.push_back({PieceMap::tail, g.b_s, 0.0, 0.0});
}

}  // namespace ktc::detail::b_line
