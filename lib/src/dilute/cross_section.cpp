#include <ktc/core/constants.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/cross_section_source.hpp>
#include <ktc/core/quadrature.hpp>

#include "potential/orbit_roots.hpp"

#include <boost/math/quadrature/gauss.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace ktc {
namespace {

constexpr int L = max_cross_section_order;
using Vec = std::array<double, 2 * L>;  // [0, lmax): 1 − cos^l χ (l = 1 … lmax) weighted; [lmax, 2 lmax): χ-error bound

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

/// 1 − cos^l χ for l = 1 … L, without cancellation, and |d/dχ| of each.
void deflection_weights(double chi, double* f, double* df, int n = L) {
  const double s = std::sin(0.5 * chi);
  const double one_minus_c = 2 * s * s, c = std::cos(chi), sn = std::abs(std::sin(chi));
  double geom = 1, cpow = 1;  // 1 + c + … + c^{l−1}, c^{l−1}
  for (int l = 1; l <= n; ++l) {
    f[l - 1] = one_minus_c * geom;
    df[l - 1] = l * std::abs(cpow) * sn;
    cpow *= c;
    geom += cpow;
  }
}

void sort_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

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

DirectCrossSections::DirectCrossSections(Potential p, int lmax, const CrossSectionOptions& opt)
    : p_(std::move(p)), lmax_(lmax), opt_(opt), breaks_(cross_section_breaks(p_)) {
  require_index("DirectCrossSections", "lmax", lmax, L);
  require_relative_tolerance("DirectCrossSections", "opt.rel_tol", opt.rel_tol);
}

double hard_sphere_cross_section(int dim, int l, double sigma) {
  require_dimension("hard_sphere_cross_section", dim);
  if (l < 1) throw InvalidArgument("hard_sphere_cross_section", "l", format_value(l), "must be ≥ 1");
  require_positive("hard_sphere_cross_section", "sigma", sigma);
  if (dim == 3) return pi * sigma * sigma * (1 - (1 + ((l % 2) ? -1.0 : 1.0)) / (2.0 * (l + 1)));
  // (2x² − 1)^l has degree 2l; 30-point Gauss–Legendre is exact to degree 59, i.e. l ≤ 29.
  if (l > 29) throw InvalidArgument("hard_sphere_cross_section", "l", format_value(l), "must be ≤ 29 in 2D");
  const double integral = boost::math::quadrature::gauss<double, 30>::integrate(
      [l](double x) { return 1 - std::pow(2 * x * x - 1, l); }, -1.0, 1.0);
  return sigma * integral;
}

namespace {

/// The b-line of Q^(l)(E): break points, the tail split b_s, the wall radius and the orbits.
struct BGeometry {
  Orbits orb;
  double rw = 0;               ///< radius inside which φ > E (0: not needed or none)
  double b_s = 0;              ///< end of the finite part (the range, or the tail split)
  std::vector<double> breaks;  ///< ascending, from 0 to b_s
};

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

/// One piece of the b-line, mapped to a unit interval of one global adaptive quadrature (so
/// refinement goes where the error of the whole is, not where a small piece misses a relative
/// target of its own).
enum class PieceMap {
  linear,     ///< b = a + (c − a)t
  quadratic,  ///< b = c t² from 0: χ(b) carries b³ ln b terms there (∫ r^k dr/√(r² − b²))
  orbit,      ///< b = a + side·c·e^{−U1 t}, c the half-width next to an orbiting a
  tail,       ///< b = a/t beyond the tail split
};
struct Piece {
  PieceMap map;
  double a, c, side;
};
/// One side of an orbiting b_c: b = b_c + side·half·e^{−u}.
struct OrbitSide {
  double bc, side, half;
};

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

/// Q^(l)(E), l = 1 … lmax, as one computation: the χ tolerance, the integrand over the pieces of
/// the b-line, the global quadrature, the orbiting tails, and the assembled result.
class CrossSectionIntegral {
 public:
  CrossSectionIntegral(const Potential& p, double E, int lmax, const CrossSectionOptions& opt)
      : p_(p), E_(E), lmax_(lmax), opt_(opt), R_(p.range()), U_(std::log(1e3 / opt.rel_tol)) {
    g_ = b_geometry(p, E, evals_);
    const double b_first = g_.orb.b_orbit.empty() ? 0.0 : g_.orb.b_orbit.front();
    q_floor_ = 0.1 * (p.dim() == 2 ? 2 * b_first : pi * b_first * b_first);
    chi_opt_.max_intervals = opt.max_chi_intervals;
    chi_opt_.budget = opt.budget;
    chi_opt_.abs_tol = chi_tolerance();
    make_pieces(g_, !std::isfinite(R_), pieces_, sides_);
  }

  CrossSectionResult run() {
    integrate_pieces();
    for (const OrbitSide& os : sides_) orbit_tail(os);
    CrossSectionResult out;
    out.lmax = lmax_;
    out.energy = E_;
    for (int l = 1; l <= lmax_; ++l) {
      out.Q[l] = q_[l - 1];
      out.error[l] = e_[l - 1] + prop_[l - 1];
      if (!std::isfinite(out.Q[l]) || !(out.error[l] <= 10 * opt_.rel_tol * std::abs(out.Q[l])))
        status_ = worst(status_, Status::max_intervals);
    }
    out.chi_evaluations = chi_evals_;
    out.evaluations = evals_;
    out.status = status_;
    return out;
  }

 private:
  double weight(double b) const { return p_.dim() == 2 ? 2.0 : 2 * pi * b; }

  DeflectionResult chi(double b, const ScatteringOptions& o) {
    const DeflectionResult d = deflection(p_, E_, b, o);
    evals_ += d.evaluations;
    ++chi_evals_;
    return d;
  }

  /// χ's absolute tolerance, relative to the typical deflection at this energy (a probe).
  double chi_tolerance() {
    double b_probe = 0.5 * g_.b_s;
    if (!std::isfinite(R_)) b_probe = g_.rw > 0 ? 0.5 * g_.rw : 0.25 * g_.b_s;
    const double typ = std::min(1.0, std::abs(chi(b_probe, chi_opt_).chi));
    return std::max(1e-300, std::min(1e-12, 0.1 * opt_.rel_tol * typ));
  }

  /// The integrand at impact parameter b, times the Jacobian `jac`; `bounded` marks the orbiting
  /// maps, where χ's own status is irrelevant (the integrand is bounded and its weight vanishes).
  /// Near an orbiting b_c, χ is ill-conditioned and costly, while its weight vanishes like
  /// |b − b_c|: there the χ tolerance is relaxed so that its propagated error stays below
  /// 0.1 rel_tol of a lower estimate of Q (a tenth of ∫w db up to the first b_c).
  Vec integrand(double b, double jac, bool bounded) {
    Vec v{};
    if (!(b < R_) || jac == 0) return v;
    ScatteringOptions o = chi_opt_;
    if (bounded)
      o.abs_tol = std::max(o.abs_tol, std::min(1e-2, 0.1 * opt_.rel_tol * q_floor_ / (lmax_ * U_ * weight(b) * jac)));
    const DeflectionResult d = chi(b, o);
    // A χ that stopped short of its tolerance (max_intervals) or sits at an ill-conditioned
    // near-double root (orbiting) still carries an honest error estimate, which is propagated
    // below; whether Q meets its target is decided on the total error at the end. A failed
    // turning point is a failure.
    if (!bounded && d.status == Status::max_iterations) status_ = worst(status_, d.status);
    const double w = weight(b) * jac;
    if (!std::isfinite(d.chi)) {
      // At (or numerically indistinguishable from) an orbiting b, χ = −∞: 1 − cos^l χ ∈ [0, 2]
      // is undetermined; take the midpoint and carry its full half-width as propagated error, so
      // the total error decides whether Q meets its target.
      for (int l = 0; l < lmax_; ++l) v[l] = v[lmax_ + l] = std::abs(w);
      return v;
    }
    double f[L], df[L];
    deflection_weights(d.chi, f, df, lmax_);
    for (int l = 0; l < lmax_; ++l) {
      v[l] = f[l] * w;
      v[lmax_ + l] = df[l] * d.error * std::abs(w);
    }
    return v;
  }

  Vec on_piece(double x) {
    const std::size_t i = std::min(pieces_.size() - 1, static_cast<std::size_t>(x));
    const Piece& pc = pieces_[i];
    const double t = x - static_cast<double>(i);
    switch (pc.map) {
      case PieceMap::linear: return integrand(pc.a + (pc.c - pc.a) * t, pc.c - pc.a, false);
      case PieceMap::quadratic: return integrand(pc.c * t * t, 2 * pc.c * t, false);
      case PieceMap::orbit: {
        const double U1 = orbit_cutoff(pc.side, opt_.rel_tol), d = pc.c * std::exp(-U1 * t);
        return integrand(pc.a + pc.side * d, d * U1, true);
      }
      case PieceMap::tail: return t > 0 ? integrand(pc.a / t, pc.a / (t * t), false) : Vec{};
    }
    return Vec{};
  }

  void integrate_pieces() {
    std::vector<double> tau;
    for (std::size_t i = 0; i <= pieces_.size(); ++i) tau.push_back(static_cast<double>(i));
    qo_.abs_tol = 0;
    qo_.rel_tol = opt_.rel_tol;
    qo_.max_intervals = opt_.max_intervals;
    qo_.budget = opt_.budget;
    const auto res = integrate_vector<21>(
        [&](double x, double* out_v) {
          const Vec v = on_piece(x);
          std::copy(v.begin(), v.begin() + 2 * lmax_, out_v);
        },
        static_cast<std::size_t>(2 * lmax_), tau.data(), tau.size(), qo_, static_cast<std::size_t>(lmax_));
    status_ = worst(status_, res[0].status);
    for (int l = 0; l < lmax_; ++l) {
      q_[l] = res[l].value;
      e_[l] = res[l].error;
      prop_[l] = res[lmax_ + l].value;
    }
  }

  /// The orbiting tail u > U1 of one side. Slopes over the last three unit steps; their changes
  /// decay geometrically (ratio ρ ≈ e^{−1} well below the onset, slower just below it), so the
  /// slope is continued as s(x) = s3 + d3 ρ(1 − ρ^x)/(1 − ρ) and half of that correction is taken
  /// as its error. If the changes are not geometric, the slope is held at s3 and its last change d3
  /// is charged over the whole tail. The remainder past U is bounded by |f| ≤ 2.
  void orbit_tail(const OrbitSide& os) {
    const double U1 = orbit_cutoff(os.side, opt_.rel_tol);
    ScatteringOptions o = chi_opt_;
    o.abs_tol = std::max(o.abs_tol, 1e-12);
    auto chi_at = [&](double u) { return chi(os.bc + os.side * os.half * std::exp(-u), o).chi; };
    const double c3 = chi_at(U1 - 3), c2 = chi_at(U1 - 2), c1 = chi_at(U1 - 1), c0 = chi_at(U1);
    const double t1 = os.half * std::exp(-U1);
    if (!std::isfinite(c3 + c2 + c1 + c0)) {
      // χ is orbiting (−∞) to working precision this close to b_c: a b_c within ulps of its next
      // break (an orbit just inside the cut of a truncated potential, half ≈ 1e-4). The tail's
      // integrand lies in [0, 2 w t1]: taken at its midpoint, its half-width the error.
      for (int l = 0; l < L; ++l) {
        q_[l] += weight(os.bc) * t1;
        e_[l] += weight(os.bc) * t1 + 2 * weight(os.bc) * os.half * std::exp(-U_);
      }
      return;
    }
    const double s1 = c2 - c3, s2 = c1 - c2, s3 = c0 - c1, d2 = s2 - s1, d3 = s3 - s2;
    const double rho = d2 != 0 ? d3 / d2 : 0.0;
    const bool geometric = rho > 0 && rho < 0.9;
    const double lr = geometric ? -std::log(rho) : 1.0, gain = geometric ? d3 * rho / (1 - rho) : 0.0;
    auto chi_tail = [&](double x) { return c0 + s3 * x + (geometric ? gain * (x - (1 - std::exp(-lr * x)) / lr) : 0.0); };
    const double slope_error = geometric ? 0.5 * std::abs(gain) : std::abs(d3);
    const double tail[2] = {0.0, U_ - U1};
    QuadratureOptions qt = qo_;
    qt.abs_tol = 0.01 * opt_.rel_tol * std::abs(q_[static_cast<std::size_t>(lmax_ - 1)]);
    const auto r = integrate_components<21, L>(
        [&](double x) {
          std::array<double, L> v{};
          double f[L], df[L];
          deflection_weights(chi_tail(x), f, df);
          const double t = t1 * std::exp(-x), w = weight(os.bc + os.side * t) * t;
          for (int l = 0; l < L; ++l) v[l] = f[l] * w;
          return v;
        },
        tail, 2, qt, static_cast<std::size_t>(lmax_));
    for (int l = 0; l < L; ++l) {
      q_[l] += r[l].value;
      // |∂f/∂χ| ≤ l and ∫ x e^{−x} dx = 1.
      e_[l] += r[l].error + (l + 1) * slope_error * weight(os.bc) * t1 + 2 * weight(os.bc) * os.half * std::exp(-U_);
    }
  }

  const Potential& p_;
  double E_;
  int lmax_;
  const CrossSectionOptions& opt_;
  double R_, U_;  ///< the range; the cut-off of the orbiting maps, e^{−U} ≤ 1e-3 rel_tol
  double q_floor_ = 0;
  BGeometry g_;
  ScatteringOptions chi_opt_;
  QuadratureOptions qo_;
  std::vector<Piece> pieces_;
  std::vector<OrbitSide> sides_;
  std::array<double, L> q_{}, e_{}, prop_{};
  long evals_ = 0, chi_evals_ = 0;
  Status status_ = Status::ok;
};

}  // namespace

CrossSectionResult cross_sections(const Potential& p, double E, int lmax, const CrossSectionOptions& opt) {
  static const char* fn = "cross_sections";
  require_positive(fn, "E", E);
  require_index(fn, "lmax", lmax, L);
  require_relative_tolerance(fn, "opt.rel_tol", opt.rel_tol);
  if (opt.max_intervals < 1) throw InvalidArgument(fn, "opt.max_intervals", format_value(opt.max_intervals), "must be ≥ 1");
  return CrossSectionIntegral(p, E, lmax, opt).run();
}

}  // namespace ktc
