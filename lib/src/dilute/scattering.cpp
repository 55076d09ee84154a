#include "ktc/dilute/scattering.hpp"

#include "ktc/core/interrupt.hpp"

#include "ktc/core/constants.hpp"
#include "ktc/core/quadrature.hpp"

#include "potential/orbit_roots.hpp"

#include <algorithm>
#include <cmath>

namespace ktc {
namespace {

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

/// The χ integrand's radicand g = A + D and D, where A = b²(1/r0² − 1/r²) and D = (φ(r0) − φ(r))/E,
/// with `scale`, the size of the terms g was formed from (its rounding is ~4ε scale).
struct Radicand {
  double D, g, scale;
};

/// The subtracted radicand A + D vanishes at the computed r0 by construction, but it is the
/// radicand of a slightly different problem: r0 is a double, up to half an ulp off the root, and
/// φ(r0)'s rounding enters every D, so A + D = G(r) − δ with δ ~ |G′(r0)| ulp(r0) + ε|φ(r0)|/E
/// (1e-13 for truncated Lennard-Jones at E = 0.02, where φ(r0)/E ≈ −4.7 and G′(r0) ≈ 1e3). Away
/// from r0 that offset costs O(δ), but across a near-double root, where G ≪ A + |D|, χ is
/// amplified by 1/G_min: at E = 0.02, b = 2.4 (G_min = 0.027) χ moved by 15δ = 1.6e-12, outside
/// the error estimate. There the radicand is taken directly, G(r) = (r − b)(r + b)/r² − φ(r)/E,
/// whose terms are O(1) and which does not depend on r0 (one more φ evaluation per such node);
/// D = G − A. Next to r0 (r − r0 ≤ r0/100), where G comes out ≤ 0 and where G's own terms are
/// the larger the subtracted form stays.
template <class P>
Radicand radicand(Counted<P>& c, double E, double b, double r0, double dr, double A, double D) {
  const double g = A + D, scale = A + std::abs(D);
  if (g >= 0.25 * scale || dr <= 0.01 * r0) return {D, g, scale};
  const double r = r0 + dr, phi_r = c.phi(r);
  const double G = (r - b) * (r + b) / (r * r) - phi_r / E;
  const double scale_G = 1 + (b * b) / (r * r) + std::abs(phi_r) / E;
  if (!(G > 0) || scale_G > scale) return {D, g, scale};
  return {G - A, G, scale_G};
}

/// Rounding noise of the χ integrand f ∝ D/(√A √g (√A + √g)): the radicand is known to ~4ε of
/// the terms it was formed from, δg ≈ 4ε scale, and |∂ ln f/∂ ln g| ≤ 1. Near a near-double
/// turning point (b close to an orbiting b_c) g ≪ scale and this noise, not the quadrature, limits
/// χ: the quadrature stops at it instead of spending its interval budget on rounding. Where the
/// radicand is not a small difference (g ≥ scale/4) its noise, ≤ 16ε|f|, is below the
/// quadrature's own rounding floor (50ε ∫|f| per segment), and the division is skipped (it is
/// the hot loop of every χ).
double radicand_noise(double f, const Radicand& rad) {
  return rad.g >= 0.25 * rad.scale ? 0.0 : std::abs(f) * 4 * epsilon * rad.scale / rad.g;
}

/// Insertion sort for the handful of quadrature break points (std::sort trips a GCC 12
/// -Warray-bounds false positive on tiny arrays).
void sort_small(double* x, std::size_t n) {
  for (std::size_t i = 1; i < n; ++i)
    for (std::size_t j = i; j > 0 && x[j] < x[j - 1]; --j) std::swap(x[j], x[j - 1]);
}

void check_inputs(const char* fn, double E, double b) {
  require_positive(fn, "E", E);
  require_nonnegative(fn, "b", b);
}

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

/// Non-monotone (attractive) potential: the outermost root, and the near-double root above it
/// (a break point for the quadrature) when there is one.
template <class P>
RootInfo attractive_turning_point(Counted<P>& c, double E, double b) {
  RootInfo out;
  const P& p = c.p;
  auto H = [&](double r) { return c.H(E, b, r); };
  // Non-monotone (attractive) potential. H' = 2r(E − F)/E with F = φ + rφ'/2, so H's only local
  // minima are the orbiting radii r_d (orbit_roots.hpp), and between consecutive critical points
  // H is monotone: no root can hide between the points of a scan. Going inward from above all
  // structure: the outermost r_d with H(r_d) ≤ 0 brackets the root with the point above it; an
  // r_d with H(r_d) > 0 is a near-double root (a break point for the quadrature) and the search
  // continues below the barrier top r_max of its branch (H(r_max) > H(r_d) > 0). Below the last
  // one, H increases with r, and a geometric scan finds the sign change.
  const OrbitMaxima m = p.orbit_maxima();
  const std::vector<double> rd = detail::orbiting_radii(p, m, E, c.n);
  double top = std::isfinite(p.range()) ? p.range() : 4 * std::max(b, scan_scale(p));
  if (!rd.empty()) top = std::max(top, 2 * rd.back());
  while (H(top) <= 0) top *= 2;
  double h_top = H(top);
  auto bracketed = [&](double lo, double h_lo) {
    return lo + newton_bracketed(c, E, b, lo, top, h_lo, h_top, out.status, 2 * epsilon * lo);
  };
  double best_gmin = infinity;
  for (std::size_t k = rd.size(); k-- > 0;) {
    const double h_d = H(rd[k]);
    if (h_d <= 0) {
      out.r0 = bracketed(rd[k], h_d);
      break;
    }
    const double g_d = h_d / (rd[k] * rd[k]);
    if (g_d < best_gmin) best_gmin = g_d, out.r_near_double = rd[k];
    // The barrier top of this branch: the first maximum of F below r_d.
    double r_max = 0;
    for (int i = 0; i < m.size; ++i)
      if (m.branch[static_cast<std::size_t>(i)].r_max <= rd[k]) r_max = std::max(r_max, m.branch[static_cast<std::size_t>(i)].r_max);
    top = r_max, h_top = H(top);
  }
  if (!(out.r0 > 0)) {
    double r_up = top, h_up = h_top;
    for (int it = 0; it < 4000; ++it) {
      const double r_dn = 0.9 * r_up, h_dn = H(r_dn);
      if (h_dn <= 0) {
        top = r_up, h_top = h_up;
        out.r0 = bracketed(r_dn, h_dn);
        break;
      }
      r_up = r_dn, h_up = h_dn;
    }
    if (!(out.r0 > 0)) {
      out.status = Status::max_iterations;
      out.r0 = r_up;
      out.scan_failed = true;
      return out;
    }
  }
  // Just above an orbiting onset (F_max < E) H has no minimum but is nearly flat at the barrier top
  // r_max: a near-double root too, when H is small there.
  for (int i = 0; i < m.size; ++i) {
    const OrbitMaxima::Branch& br = m.branch[static_cast<std::size_t>(i)];
    if (!(br.F_max <= E && br.r_max > out.r0)) continue;
    const double g_m = H(br.r_max) / (br.r_max * br.r_max);
    if (g_m < best_gmin) best_gmin = g_m, out.r_near_double = br.r_max;
  }
  if (!(best_gmin < 0.25) || !(out.r_near_double > out.r0)) out.r_near_double = 0;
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

/// The part of χ a quadrature needs, and the closed-form free-motion part.
struct ChiParts {
  QuadratureResult q;
  double chi_free = 0;
  bool missed = false;  ///< the radicand went negative beyond rounding: a turning point was missed
};

/// Finite range R: χ = 2[arccos(b/R) − arccos(r0/R)] + the subtracted integral over [r0, R].
template <class P>
ChiParts finite_range_chi(Counted<P>& c, const RootInfo& ri, double E, double b, const QuadratureOptions& qo) {
  const P& p = c.p;
  const double R = p.range(), r0 = ri.r0, b2 = b * b, inv_r0sq = 1 / (r0 * r0);
  ChiParts out;
  bool& missed = out.missed;
  double& chi_free = out.chi_free;
  // r = r0 exp(T s²), s ∈ [0, 1]; dr = 2 T s r ds.
  // Two maps of s ∈ [0, 1] onto [r0, R], both with r − r0 ∝ s² near the turning point:
  // geometric r = r0 exp(T s²) when r0 ≪ R (it resolves the scales r0 and R alike), and the
  // cheaper quadratic r = r0 + (R − r0) s² otherwise.
  const double L = R - r0;
  const bool geometric = r0 < 0.25 * R;
  const double T = geometric ? std::log1p(L / r0) : 0.0;
  auto map = [&](double s, double& dr, double& jac) {  // r − r0 and (dr/ds)/s
    if (geometric) {
      dr = r0 * std::expm1(T * s * s);
      jac = 2 * T * (r0 + dr);
    } else {
      dr = L * s * s;
      jac = 2 * L;
    }
  };
  auto inverse_map = [&](double r) {
    return geometric ? std::sqrt(std::log(r / r0) / T) : std::sqrt((r - r0) / L);
  };
  auto integrand = [&](double s) {
    double dr, jac;
    map(s, dr, jac);
    const double r = r0 + dr;
    const double A = b2 * dr * (r + r0) * inv_r0sq / (r * r);  // b²(1/r0² − 1/r²)
    const double D0 = -c.increment(r0, dr) / E;                // (φ(r0) − φ(r))/E
    if (A + D0 < -1e-12 * (A + std::abs(D0))) missed = true;
    const Radicand rad = radicand(c, E, b, r0, dr, A, D0);
    const double D = rad.D, g = rad.g;
    if (!(g > 0) || !(A > 0)) return Sample{};
    const double sa = std::sqrt(A), sg = std::sqrt(g);
    const double f = 2 * b * jac * s / (r * r) * D / (sa * sg * (sa + sg));
    return Sample{f, radicand_noise(f, rad)};
  };
  double br[8];
  std::size_t nb = 0;
  br[nb++] = 0;
  const Knots k = p.knots();
  for (int i = 0; i < k.size; ++i)
    if (k.r[i] > r0 && k.r[i] < R) br[nb++] = inverse_map(k.r[i]);
  if (ri.r_near_double > r0 && ri.r_near_double < R) br[nb++] = inverse_map(ri.r_near_double);
  br[nb++] = 1;
  sort_small(br, nb);
  out.q = integrate<31>(integrand, br, nb, qo);
  // 2[acos(b/R) − acos(r0/R)] in a cancellation-free form (x = b/R < y = r0/R):
  // asin((y − x)(y + x) / (y √(1 − x²) + x √(1 − y²))).
  const double x = b / R, y = r0 / R;
  const double num = (ri.r0_minus_b / R) * (y + x);
  const double den = y * std::sqrt((1 - x) * (1 + x)) + x * std::sqrt((1 - y) * (1 + y));
  chi_free = 2 * std::asin(std::min(1.0, num / den));
  return out;
}

/// Infinite range: u = r0/r, the whole of χ by quadrature (the free part vanishes).
template <class P>
ChiParts infinite_range_chi(Counted<P>& c, const RootInfo& ri, double E, double b, const QuadratureOptions& qo) {
  const double r0 = ri.r0, phi_r0 = c.phi(r0);
  ChiParts out;
  bool& missed = out.missed;
  // u = r0 / r = 1 − t², t ∈ [0, 1]; du = −2t dt; 1 − u² = t²(2 − t²).
  const double beta = b / r0;
  auto integrand = [&](double t) {
    const double t2 = t * t, u = 1 - t2;
    const double A = beta * beta * t2 * (2 - t2);  // β²(1 − u²)
    // r = r0/u, so r − r0 = r0 t²/u; at u = 0 (r = ∞) φ = 0.
    const double dr = u > 0 ? r0 * t2 / u : infinity;
    const double D0 = u > 0 ? -c.increment(r0, dr) / E : phi_r0 / E;
    if (A + D0 < -1e-12 * (A + std::abs(D0))) missed = true;
    const Radicand rad = u > 0 ? radicand(c, E, b, r0, dr, A, D0) : Radicand{D0, A + D0, A + std::abs(D0)};
    const double D = rad.D, g = rad.g;
    if (!(g > 0) || !(A > 0)) return Sample{};
    const double sa = std::sqrt(A), sg = std::sqrt(g);
    const double f = 4 * beta * t * D / (sa * sg * (sa + sg));
    return Sample{f, radicand_noise(f, rad)};
  };
  double br[3];
  std::size_t nb = 0;
  br[nb++] = 0;
  if (ri.r_near_double > r0) br[nb++] = std::sqrt(1 - r0 / ri.r_near_double);
  br[nb++] = 1;
  out.q = integrate<31>(integrand, br, nb, qo);
  return out;
}

/// χ where no quadrature is needed: b beyond the range, a pure hard core, head-on. Returns false
/// when χ needs the integral.
template <class P>
bool closed_form_deflection(const P& p, double E, double b, DeflectionResult& d) {
  const double R = p.range();
  if (b >= R) {  // no interaction
    d.r0 = b;
    return true;
  }
  if (p.core() > 0 && p.core() >= R) {  // pure hard core: χ = π − 2 arcsin(b/σ)
    d.r0 = p.core();
    d.chi = pi - 2 * std::asin(b / R);
    d.error = 2 * epsilon * pi;
    return true;
  }
  if (b != 0) return false;
  const TurningPoint tp = turning_point_impl(p, E, b);
  d.r0 = tp.r0;
  d.evaluations = tp.evaluations;
  d.status = tp.status;
  if (tp.status == Status::degenerate) {
    d.chi = half_pi;
    d.error = half_pi;
  } else {
    d.chi = (tp.r0 == 0) ? 0.0 : pi;
  }
  return true;
}

template <class P>
DeflectionResult deflection_impl(const P& p, double E, double b, const ScatteringOptions& opt) {
  DeflectionResult d;
  if (closed_form_deflection(p, E, b, d)) return d;
  Counted<P> c{p};
  const RootInfo ri = find_turning_point(c, E, b);
  const double R = p.range(), r0 = ri.r0;
  d.r0 = r0;
  d.status = ri.status;
  if (ri.status == Status::orbiting) {
    d.chi = -infinity;
    d.error = infinity;
    d.evaluations = c.n;
    return d;
  }
  QuadratureOptions qo;
  qo.abs_tol = 0.5 * opt.abs_tol;
  qo.rel_tol = 0;
  qo.max_intervals = opt.max_intervals;
  qo.budget = opt.budget;
  const ChiParts parts = std::isfinite(R) ? finite_range_chi(c, ri, E, b, qo) : infinite_range_chi(c, ri, E, b, qo);
  const QuadratureResult& q = parts.q;
  const double chi_free = parts.chi_free;
  const bool missed = parts.missed;
  d.chi = chi_free + q.value;
  // Quadrature error; rounding in the assembly and in the radicand (the computed radicand is that
  // of a problem with b and E perturbed by a few ε, hence a relative term); and the uncertainty of
  // r0 − b in the closed-form part (∂/∂r0 of 2 arccos(r0/R) is −2/√(R² − r0²)).
  const double r0_term = std::isfinite(R) ? 2 * ri.r0_minus_b_error / std::sqrt((R - r0) * (R + r0)) : 0.0;
  d.error = q.error + q.noise + 8 * epsilon * (chi_free + std::abs(q.value)) + r0_term + ri.chi_conditioning_error;
  d.status = worst(d.status, q.status);
  if (missed) d.status = Status::missed_root;
  d.evaluations = c.n;
  return d;
}

template <class P>
DeflectionResult small_angle_impl(const P& p, double E, double b, const ScatteringOptions& opt) {
  DeflectionResult d;
  d.r0 = b;
  const double R = p.range();
  if (b >= R || b == 0) return d;
  Counted<P> c{p};
  QuadratureOptions qo;
  qo.abs_tol = 0.5 * opt.abs_tol;
  qo.rel_tol = 0;
  qo.max_intervals = opt.max_intervals;
  QuadratureResult q;
  const double scale = -b / E;
  if (std::isfinite(R)) {
    // χ ≈ −(b/E) ∫_0^Y φ'(r)/r dy with r = √(b² + y²), Y = √(R² − b²).
    auto integrand = [&](double y) {
      const double r = std::hypot(b, y);
      return scale * c.dphi(r) / r;
    };
    double br[7];
    std::size_t nb = 0;
    br[nb++] = 0;
    const Knots k = p.knots();
    for (int i = 0; i < k.size; ++i)
      if (k.r[i] > b) br[nb++] = std::sqrt((k.r[i] - b) * (k.r[i] + b));
    br[nb++] = std::sqrt((R - b) * (R + b));
    sort_small(br, nb);
    q = integrate<31>(integrand, br, nb, qo);
  } else {
    // y = b x / (1 − x), x ∈ [0, 1).
    auto integrand = [&](double x) {
      if (x >= 1) return 0.0;
      const double y = b * x / (1 - x), r = std::hypot(b, y);
      return scale * c.dphi(r) / r * b / ((1 - x) * (1 - x));
    };
    q = integrate<21>(integrand, 0.0, 1.0, qo);
  }
  d.chi = q.value;
  d.error = q.error;
  d.evaluations = c.n;
  d.status = q.status;
  return d;
}

}  // namespace

TurningPoint turning_point(const Potential& p, double E, double b) {
  check_inputs("turning_point", E, b);
  return std::visit([&](const auto& q) { return turning_point_impl(q, E, b); }, p.variant());
}

DeflectionResult deflection(const Potential& p, double E, double b, const ScatteringOptions& opt) {
  check_inputs("deflection", E, b);
  require_positive("deflection", "opt.abs_tol", opt.abs_tol);
  if (opt.max_intervals < 1)
    throw InvalidArgument("deflection", "opt.max_intervals", std::to_string(opt.max_intervals), "must be >= 1");
  throw_if_interrupted();  // one deflection angle is the unit of work the chain polls between
  DeflectionResult d = std::visit([&](const auto& q) { return deflection_impl(q, E, b, opt); }, p.variant());
  if (opt.budget) opt.budget->charge(d.evaluations);
  d.status = check_angle_error(d.status, d.chi, d.error, opt.abs_tol);
  return d;
}

DeflectionResult small_angle_deflection(const Potential& p, double E, double b, const ScatteringOptions& opt) {
  check_inputs("small_angle_deflection", E, b);
  require_positive("small_angle_deflection", "opt.abs_tol", opt.abs_tol);
  if (p.core() > 0)
    throw InvalidArgument("small_angle_deflection", "potential", p.name(), "no small-angle limit for a hard core");
  return std::visit([&](const auto& q) { return small_angle_impl(q, E, b, opt); }, p.variant());
}

}  // namespace ktc
