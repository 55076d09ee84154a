#pragma once
// The turning point of a collision (private to dilute/scattering.cpp): the counted potential and its
// radial function H(r) = r²(1 − φ/E) − b², the safeguarded Newton on H, the outermost root for a
// monotone and for an attractive potential, the conditioning of that root, and turning_point's
// implementation per potential type.
#include <ktc/core/constants.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/potential/potential.hpp>

#include "potential/orbit_roots.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ktc::detail {

/// Counts potential evaluations around a concrete potential type.
template <class P>
struct Counted {
  const P& p;
  long n = 0;
  double phi(double r) {
    ++n;
    return p.phi(r);
  }
  double dphi(double r) {
    ++n;
    return p.dphi(r);
  }
  /// φ(r0 + dr) − φ(r0) without cancellation (potential.hpp).
  double increment(double r0, double dr) { return phi_increment(p, r0, dr, &n); }
  /// H(r) = r²(1 − φ(r)/E) − b², whose outermost root is the turning point, evaluated to avoid
  /// the two cancellations that matter: r² − b² when r ≈ b (b near the range, large E), and
  /// E − φ(r) when φ(r) ≈ E ≈ φ(0) (near the barrier top), there as (E − φ(0)) − (φ(r) − φ(0)).
  /// `rb` is r − b, passed separately so that a root just above b (high E, b near the range)
  /// keeps its relative accuracy.
  double H(double E, double b, double r, double rb, double phi_r) {
    if (phi_r <= 0.5 * E) return rb * (r + b) - r * r * (phi_r / E);
    const double phi0 = p.phi0();
    // The detour through φ(0) only pays where φ(r) is itself close to φ(0).
    const bool near_top = std::isfinite(phi0) && phi_r > (2.0 / 3) * phi0 && r < p.range();
    const double e_minus_phi = near_top ? (E - phi0) - increment(0.0, r) : E - phi_r;
    return r * r * (e_minus_phi / E) - b * b;
  }
  double H(double E, double b, double r) { return H(E, b, r, r - b, phi(r)); }
};

/// Length scale for the turning-point scan of a non-monotone, infinite-range potential.
template <class P>
double scan_scale(const P& p) {
  const double d = p.reference_diameter();
  return std::isfinite(d) ? d : 1.0;
}

/// Radius where φ(r) = E for a monotone potential with E < φ(0) (the head-on turning point).
template <class P>
double head_on_radius(Counted<P>& c, double E) {
  double lo = c.p.core(), hi = c.p.range();
  if (!std::isfinite(hi)) {
    hi = 1;
    while (c.phi(hi) > E) hi *= 2;
  }
  // Bisection: φ(lo) > E ≥ φ(hi); φ is monotone. 60 halvings reach the last ulp for hi ≈ 1.
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (c.phi(mid) > E ? lo : hi) = mid;
  }
  return hi;
}

/// Safeguarded Newton on H(r) = r²(1 − φ/E) − b² inside a sign-changing bracket [base, top]
/// (H(base) = hlo < 0 < H(top) = hhi), iterating on the offset d = r − base so that the root
/// comes out to a few ulp of d, not of r. Returns d.
template <class P>
double newton_bracketed(Counted<P>& c, double E, double b, double base, double top, double hlo, double hhi,
                        Status& status, double abs_floor = 0) {
  const double base_b = base - b;  // exact when base = b
  auto Hd = [&](double d) {
    const double r = base + d;
    return c.H(E, b, r, base_b + d, c.phi(r));
  };
  // Walk ulp by ulp (of d) to the sign change of H and keep the neighbour with the smaller |H|.
  // (The sign of H(r0) itself does not matter: the quadrature uses the radicand in the form
  // G(r) − G(r0), which vanishes at the computed r0.)
  auto polish = [&](double d) {
    double hd = Hd(d);
    const double dir = hd < 0 ? infinity : 0.0;
    for (int k = 0; k < 8 && hd != 0; ++k) {
      const double d1 = std::nextafter(d, dir), h1 = Hd(d1);
      if ((h1 < 0) != (hd < 0)) return std::abs(h1) < std::abs(hd) ? d1 : d;
      d = d1, hd = h1;
    }
    return d;
  };
  double lo = 0, hi = top - base;
  double x = hi * (-hlo) / (hhi - hlo);
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  // Rounding in φ(r) (r = base + x rounded) can put a noise floor on H above the resolution of
  // the offset; then Newton stagnates inside a tight bracket: after 6 such steps without a smaller
  // |H| the best iterate is the root to the attainable accuracy.
  double best_x = x, best_h = infinity;
  int stagnant = 0;
  for (int it = 0; it < 100; ++it) {
    const double r = base + x, phi = c.phi(r);
    const double h = c.H(E, b, r, base_b + x, phi);
    if (h == 0) return x;
    if (std::abs(h) < best_h) {
      best_h = std::abs(h), best_x = x, stagnant = 0;
    } else if (++stagnant >= 6 && hi - lo <= 1e-6 * x) {
      return polish(best_x);
    }
    (h < 0 ? lo : hi) = x;
    const double slope_phi = -r * r * c.dphi(r) / E;
    const double dh = 2 * r * (1 - phi / E) + slope_phi;
    double xn = x - h / dh;
    if (!(xn > lo && xn < hi) || !std::isfinite(xn)) xn = 0.5 * (lo + hi);
    // Converged to a few ulp of the offset — or, when the offset is not computed more accurately
    // than r itself (abs_floor > 0), to a few ulp of r. Where φ's slope dominates H' (a steep soft
    // wall at low E), φ sees only the rounded r = base + x, so the offset is resolved to the ulp
    // of r in proportion to that share of the slope.
    const double floor_phi = 2 * epsilon * r * std::min(1.0, std::abs(slope_phi / dh));
    if (std::abs(xn - x) <= std::max({2 * epsilon * x, abs_floor, floor_phi}) || !(lo < hi)) return polish(xn);
    x = xn;
  }
  if (hi - lo <= 1e-6 * best_x) return polish(best_x);  // converged to the noise floor
  status = Status::max_iterations;
  return best_x;
}

struct RootInfo {
  double r0 = 0;
  double r0_minus_b = 0;     ///< r0 − b, to a few ulp of itself where the root search allows it
  double r0_minus_b_error = 0;  ///< its uncertainty
  double chi_conditioning_error = 0;  ///< χ error from the r0 uncertainty near a double root
  Status status = Status::ok;
  double r_near_double = 0;  ///< location of a near-double root above r0 (0: none)
  bool scan_failed = false;  ///< the inward scan found no sign change (status max_iterations)
};

/// Monotone potential: for φ' ≤ 0, H is negative where φ ≥ E and increasing where φ < E: one
/// root, above b (H(b) = −b²φ(b)/E < 0 whenever φ(b) > 0).
template <class P>
RootInfo monotone_turning_point(Counted<P>& c, double E, double b) {
  RootInfo out;
  const P& p = c.p;
  auto H = [&](double r) { return c.H(E, b, r); };
  double lo = std::max(b, p.core());
  double hlo = H(lo);
  if (hlo >= 0) {  // hard wall reached with the radicand still positive, or φ(b) = 0
    out.r0 = lo;
    out.r0_minus_b = lo - b;
    return out;
  }
  double hi = p.range();
  if (!std::isfinite(hi)) {
    hi = 2 * lo;
    while (H(hi) <= 0) hi *= 2;
  }
  const double d = newton_bracketed(c, E, b, lo, hi, hlo, H(hi), out.status);
  out.r0 = lo + d;
  out.r0_minus_b = (lo - b) + d;
  // d solves d(2b + d) = r²φ(r)/E with φ taken at the rounded r = b + d: its relative error is
  // that of φ under a one-ulp change of r, ε r|φ'|/φ (large just inside the range, where φ
  // vanishes like (h − r)³).
  const double phi_r0 = c.phi(out.r0), cond = phi_r0 > 0 ? out.r0 * std::abs(c.dphi(out.r0)) / phi_r0 : 0.0;
  out.r0_minus_b_error = 4 * epsilon * (std::abs(lo - b) + d * (1 + cond));
  return out;
}

/// The inward search of an attractive potential's turning point: the upper end `top` of the
/// bracket and H there, and the smallest G = H/r² met at a near-double root so far.
struct InwardSearch {
  double top = 0, h_top = 0;
  double best_gmin = infinity;
};

/// The root of H in [lo, s.top] (H(lo) = h_lo ≤ 0 < s.h_top), to a few ulp of lo at least.
template <class P>
double bracketed_root(Counted<P>& c, double E, double b, double lo, double h_lo, const InwardSearch& s, RootInfo& out) {
  return lo + newton_bracketed(c, E, b, lo, s.top, h_lo, s.h_top, out.status, 2 * epsilon * lo);
}

/// Where the inward search starts: above the range (or 4 max(b, scale)) and twice the outermost
/// orbiting radius, doubled until H > 0 there.
template <class P>
double search_start(Counted<P>& c, double E, double b, const std::vector<double>& rd) {
  const P& p = c.p;
  double top = std::isfinite(p.range()) ? p.range() : 4 * std::max(b, scan_scale(p));
  if (!rd.empty()) top = std::max(top, 2 * rd.back());
  while (c.H(E, b, top) <= 0) top *= 2;
  return top;
}

/// The first maximum of F below r (0: none): the barrier top of the branch r lies on.
inline double barrier_top_below(const OrbitMaxima& m, double r) {
  double r_max = 0;
  for (int i = 0; i < m.size; ++i)
    if (m.branch[static_cast<std::size_t>(i)].r_max <= r) r_max = std::max(r_max, m.branch[static_cast<std::size_t>(i)].r_max);
  return r_max;
}

/// The orbiting radii from the outermost in: the first with H(r_d) ≤ 0 brackets the root with
/// s.top; each one above it is a near-double root candidate, and the search moves below its
/// barrier top.
template <class P>
void search_orbiting_radii(Counted<P>& c, double E, double b, const OrbitMaxima& m, const std::vector<double>& rd,
                           InwardSearch& s, RootInfo& out) {
  for (std::size_t k = rd.size(); k-- > 0;) {
    const double h_d = c.H(E, b, rd[k]);
    if (h_d <= 0) {
      out.r0 = bracketed_root(c, E, b, rd[k], h_d, s, out);
      break;
    }
    const double g_d = h_d / (rd[k] * rd[k]);
    if (g_d < s.best_gmin) s.best_gmin = g_d, out.r_near_double = rd[k];
    s.top = barrier_top_below(m, rd[k]), s.h_top = c.H(E, b, s.top);
  }
}

/// Below the last orbiting radius H increases with r: a geometric scan inward from s.top to the
/// sign change, then the bracketed root. No sign change: status max_iterations, scan_failed.
template <class P>
void scan_inward(Counted<P>& c, double E, double b, InwardSearch& s, RootInfo& out) {
  double r_up = s.top, h_up = s.h_top;
  for (int it = 0; it < 4000; ++it) {
    const double r_dn = 0.9 * r_up, h_dn = c.H(E, b, r_dn);
    if (h_dn <= 0) {
      s.top = r_up, s.h_top = h_up;
      out.r0 = bracketed_root(c, E, b, r_dn, h_dn, s, out);
      break;
    }
    r_up = r_dn, h_up = h_dn;
  }
  if (!(out.r0 > 0)) {
    out.status = Status::max_iterations;
    out.r0 = r_up;
    out.scan_failed = true;
  }
}

/// Just above an orbiting onset (F_max < E) H has no minimum but is nearly flat at the barrier top
/// r_max: a near-double root too, when H is small there. Keeps the near-double root only when
/// G = H/r² < 1/4 there and it lies above r0.
template <class P>
void near_double_at_onsets(Counted<P>& c, double E, double b, const OrbitMaxima& m, double best_gmin, RootInfo& out) {
  for (int i = 0; i < m.size; ++i) {
    const OrbitMaxima::Branch& br = m.branch[static_cast<std::size_t>(i)];
    if (!(br.F_max <= E && br.r_max > out.r0)) continue;
    const double g_m = c.H(E, b, br.r_max) / (br.r_max * br.r_max);
    if (g_m < best_gmin) best_gmin = g_m, out.r_near_double = br.r_max;
  }
  if (!(best_gmin < 0.25) || !(out.r_near_double > out.r0)) out.r_near_double = 0;
}

/// Non-monotone (attractive) potential: the outermost root, and the near-double root above it
/// (a break point for the quadrature) when there is one.
template <class P>
RootInfo attractive_turning_point(Counted<P>& c, double E, double b) {
  RootInfo out;
  // H' = 2r(E − F)/E with F = φ + rφ'/2, so H's only local minima are the orbiting radii r_d
  // (orbit_roots.hpp), and between consecutive critical points H is monotone: no root can hide
  // between the points of a scan. Going inward from above all structure: the outermost r_d with
  // H(r_d) ≤ 0 brackets the root with the point above it; an r_d with H(r_d) > 0 is a near-double
  // root (a break point for the quadrature) and the search continues below the barrier top r_max
  // of its branch (H(r_max) > H(r_d) > 0). Below the last one, H increases with r, and a
  // geometric scan finds the sign change.
  const OrbitMaxima m = c.p.orbit_maxima();
  const std::vector<double> rd = detail::orbiting_radii(c.p, m, E, c.n);
  InwardSearch s;
  s.top = search_start(c, E, b, rd);
  s.h_top = c.H(E, b, s.top);
  search_orbiting_radii(c, E, b, m, rd, s, out);
  if (!(out.r0 > 0)) {
    scan_inward(c, E, b, s, out);
    if (out.scan_failed) return out;
  }
  near_double_at_onsets(c, E, b, m, s.best_gmin, out);
  return out;
}

/// The conditioning of an attractive potential's root: its uncertainty, the orbiting decision and
/// χ's error from it.
template <class P>
void root_conditioning(Counted<P>& c, double E, double b, RootInfo& out) {
  out.r0_minus_b = out.r0 - b;
  out.r0_minus_b_error = 4 * epsilon * out.r0;
  // Double root: the radial velocity and its derivative vanish together — orbiting. Decided by the
  // conditioning of the root: H is known to ~4ε of its terms, so r0 is uncertain by
  // δr0 = noise/|H'(r0)|; at a double root δr0 ~ √noise, and χ, which diverges like ln(r0 − r_c),
  // is then undetermined. Declared orbiting when δr0 > 1e-9 r0.
  const double phi0r = c.phi(out.r0);
  const double dh = 2 * out.r0 * (1 - phi0r / E) - out.r0 * out.r0 * c.dphi(out.r0) / E;
  const double noise = 4 * epsilon * (out.r0 * out.r0 * (1 + std::abs(phi0r) / E) + b * b);
  out.r0_minus_b_error = std::max(out.r0_minus_b_error, noise / std::abs(dh));
  if (!(noise < 1e-9 * out.r0 * std::abs(dh))) out.status = Status::orbiting;
  // Close to a double root χ ≈ −c ln(r0 − r_c) + const with c ≈ 1 (twice that from inside), and
  // r0 − r_c ≈ H'/H'', so the r0 uncertainty costs ≈ 2|H''| noise / H'² in χ. H'' by a central
  // difference of H'.
  auto dH = [&](double r) { return 2 * r * (1 - c.phi(r) / E) - r * r * c.dphi(r) / E; };
  const double step = 1e-4 * out.r0;
  const double d2h = (dH(out.r0 + step) - dH(out.r0 - step)) / (2 * step);
  out.chi_conditioning_error = 2 * std::abs(d2h) * noise / (dh * dh);
}

/// Outermost turning point for b > 0.
template <class P>
RootInfo find_turning_point(Counted<P>& c, double E, double b) {
  if (c.p.monotone()) return monotone_turning_point(c, E, b);
  RootInfo out = attractive_turning_point(c, E, b);
  if (!out.scan_failed) root_conditioning(c, E, b, out);
  return out;
}

template <class P>
TurningPoint turning_point_impl(const P& p, double E, double b) {
  Counted<P> c{p};
  TurningPoint tp;
  if (b >= p.range()) {
    tp.r0 = b;
    return tp;
  }
  if (b == 0) {
    if (E > p.phi0() && p.monotone()) {
      tp.r0 = 0;  // passes through the centre
    } else if (E == p.phi0()) {
      tp.r0 = 0;
      tp.status = Status::degenerate;
    } else if (p.monotone()) {
      tp.r0 = p.core() > 0 ? p.core() : head_on_radius(c, E);
    } else {
      // Non-monotone head-on: outermost root of 1 − φ/E, via the b → 0 scan on H = r²(1 − φ/E).
      RootInfo ri = find_turning_point(c, E, 0.0);
      tp.r0 = ri.r0;
      tp.status = ri.status == Status::orbiting ? Status::ok : ri.status;
    }
    tp.evaluations = c.n;
    return tp;
  }
  RootInfo ri = find_turning_point(c, E, b);
  tp.r0 = ri.r0;
  tp.status = ri.status;
  tp.evaluations = c.n;
  return tp;
}

}  // namespace ktc::detail
