#include <ktc/constants.hpp>
#include <ktc/cross_section.hpp>
#include <ktc/cross_section_source.hpp>
#include <ktc/quadrature.hpp>

#include "orbit_roots.hpp"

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
  if (lmax < 1 || lmax > L)
    throw InvalidArgument("DirectCrossSections", "lmax", format_value(lmax), "must be in [1, " + std::to_string(L) + "]");
  require_positive("DirectCrossSections", "opt.rel_tol", opt.rel_tol);
}

double hard_sphere_cross_section(int dim, int l, double sigma) {
  if (dim != 2 && dim != 3) throw InvalidArgument("hard_sphere_cross_section", "dim", format_value(dim), "must be 2 or 3");
  if (l < 1) throw InvalidArgument("hard_sphere_cross_section", "l", format_value(l), "must be ≥ 1");
  require_positive("hard_sphere_cross_section", "sigma", sigma);
  if (dim == 3) return pi * sigma * sigma * (1 - (1 + ((l % 2) ? -1.0 : 1.0)) / (2.0 * (l + 1)));
  // (2x² − 1)^l has degree 2l; 30-point Gauss–Legendre is exact to degree 59, i.e. l ≤ 29.
  if (l > 29) throw InvalidArgument("hard_sphere_cross_section", "l", format_value(l), "must be ≤ 29 in 2D");
  const double integral = boost::math::quadrature::gauss<double, 30>::integrate(
      [l](double x) { return 1 - std::pow(2 * x * x - 1, l); }, -1.0, 1.0);
  return sigma * integral;
}

CrossSections cross_sections(const Potential& p, double E, int lmax, const CrossSectionOptions& opt) {
  static const char* fn = "cross_sections";
  require_positive(fn, "E", E);
  if (lmax < 1 || lmax > L)
    throw InvalidArgument(fn, "lmax", format_value(lmax), "must be in [1, " + std::to_string(L) + "]");
  require_positive(fn, "opt.rel_tol", opt.rel_tol);
  if (opt.max_intervals < 1) throw InvalidArgument(fn, "opt.max_intervals", format_value(opt.max_intervals), "must be ≥ 1");
  const int dim = p.dim();
  CrossSections out;
  out.lmax = lmax;
  out.energy = E;

  // Break points in b.
  long pot_evals = 0;
  const Orbits orb = orbits(p, E);
  pot_evals += orb.evaluations;
  const double R = p.range();
  // The radius inside which φ > E, needed by the soft-wall breaks, the tail split and the probe.
  const bool need_wall = !std::isfinite(R) || (p.monotone() && p.core() == 0 && E < p.phi0());
  const double rw = need_wall ? wall_radius(p, E, pot_evals) : 0.0;
  std::vector<double> br{0.0};
  const Knots kn = p.knots();
  for (int i = 0; i < kn.size; ++i) {
    const double x = 1 - p.phi(kn.r[i]) / E;
    if (x > 0) br.push_back(kn.r[i] * std::sqrt(x));
  }
  const double phi0 = p.phi0();
  if (std::isfinite(phi0) && p.core() == 0) {
    const double r1 = 1e-4 * (std::isfinite(R) ? R : 1.0);
    const double k = -p.dphi(r1) / r1;
    if (k > 0) {
      const double s = std::sqrt(2 * std::abs(E - phi0) / k);
      if (s < 0.25 * (std::isfinite(R) ? R : 1.0))
        for (double m : {0.125, 0.5, 2.0, 8.0}) br.push_back(m * s);
    }
  }
  // A soft wall well below φ(0) (finite range R, monotone): the particles scatter like hard disks
  // of diameter r_E (φ(r_E) = E) with the kink of the hard-disk sin²χ at b = r_E smoothed over the
  // wall's width Δ = R − r_E; split there.
  if (p.monotone() && std::isfinite(R) && p.core() == 0 && E < p.phi0()) {
    const double d = R - rw;
    if (rw > 0 && d < 0.25 * R)
      for (double m : {-3.0, -1.0, 0.0, 0.5}) br.push_back(rw + m * d);
  }
  for (double b : orb.b_orbit) br.push_back(b);
  for (double b : orb.b_ridge) br.push_back(b);
  // Tail split for an infinite range: beyond b_s the deflection is weak (|φ| ≪ E there).
  double b_s = R;
  if (!std::isfinite(R)) {
    b_s = outer_radius(p, rw > 0 ? rw : 1.0, E, pot_evals);
    for (double b : br) b_s = std::max(b_s, 2 * b);
  }
  br.erase(std::remove_if(br.begin(), br.end(), [&](double b) { return !(b >= 0 && b < b_s); }), br.end());
  br.push_back(b_s);
  sort_unique(br);

  // χ tolerance relative to the typical deflection at this energy.
  ScatteringOptions chi_opt;
  chi_opt.max_intervals = opt.max_chi_intervals;
  chi_opt.budget = opt.budget;
  {
    double b_probe = 0.5 * b_s;
    if (!std::isfinite(R)) b_probe = rw > 0 ? 0.5 * rw : 0.25 * b_s;
    const Deflection probe = deflection(p, E, b_probe, chi_opt);
    pot_evals += probe.evaluations;
    ++out.chi_evaluations;
    const double typ = std::min(1.0, std::abs(probe.chi));
    chi_opt.abs_tol = std::max(1e-300, std::min(1e-12, 0.1 * opt.rel_tol * typ));
  }

  Status worst_status = Status::ok;
  auto weight = [dim](double b) { return dim == 2 ? 2.0 : 2 * pi * b; };
  // The integrand at impact parameter b, times the Jacobian `jac`; `bounded` marks the orbiting
  // maps, where χ's own status is irrelevant (the integrand is bounded and its weight vanishes).
  // Near an orbiting b_c, χ is ill-conditioned and costly, while its weight vanishes like
  // |b − b_c|: there the χ tolerance is relaxed so that its propagated error stays below
  // 0.1 rel_tol of a lower estimate of Q (a tenth of ∫w db up to the first b_c).
  const double b_first = orb.b_orbit.empty() ? 0.0 : orb.b_orbit.front();
  const double q_floor = 0.1 * (dim == 2 ? 2 * b_first : pi * b_first * b_first);
  const double U = std::log(1e3 / opt.rel_tol);  // cut-off of the orbiting maps: e^{−U} ≤ 1e-3 rel_tol
  auto integrand = [&](double b, double jac, bool bounded) {
    Vec v{};
    if (!(b < R) || jac == 0) return v;
    ScatteringOptions o = chi_opt;
    if (bounded) o.abs_tol = std::max(o.abs_tol, std::min(1e-2, 0.1 * opt.rel_tol * q_floor / (lmax * U * weight(b) * jac)));
    const Deflection d = deflection(p, E, b, o);
    pot_evals += d.evaluations;
    ++out.chi_evaluations;
    // A χ that stopped short of its tolerance (max_intervals) or sits at an ill-conditioned
    // near-double root (orbiting) still carries an honest error estimate, which is propagated
    // below; whether Q meets its target is decided on the total error at the end. A failed
    // turning point is a failure.
    if (!bounded && d.status == Status::max_iterations) worst_status = worst(worst_status, d.status);
    const double w = weight(b) * jac;
    if (!std::isfinite(d.chi)) {
      // At (or numerically indistinguishable from) an orbiting b, χ = −∞: 1 − cos^l χ ∈ [0, 2]
      // is undetermined; take the midpoint and carry its full half-width as propagated error, so
      // the total error decides whether Q meets its target.
      for (int l = 0; l < lmax; ++l) v[l] = v[lmax + l] = std::abs(w);
      return v;
    }
    double f[L], df[L];
    deflection_weights(d.chi, f, df, lmax);
    for (int l = 0; l < lmax; ++l) {
      v[l] = f[l] * w;
      v[lmax + l] = df[l] * d.error * std::abs(w);
    }
    return v;
  };

  // The b-line as pieces, each mapped to a unit interval of one global adaptive quadrature (so
  // refinement goes where the error of the whole is, not where a small piece misses a relative
  // target of its own).
  struct Piece {
    int kind;  // 0: b = a + (c − a)t; 1: b = c t² (from 0); 2: b = a + side·half·e^{−U1 t} (orbit); 3: b = a/t (tail)
    double a, c, side;
  };
  // One side of an orbiting b_c: b = b_c + side·half·e^{−u}. χ(u) = c − A u + O(e^{−u} u) as
  // u → ∞ (logarithmic divergence), so χ is computed for u ≤ U1 and continued beyond (see
  // orbit_tail), where it is ill-conditioned and expensive while the weight is below e^{−U1} of
  // the segment's. U1 = 14: beyond it χ from below costs thousands of potential evaluations and
  // its noise (~1e-7 relative at u = 16–18) would stall the quadrature; the continuation error then
  // limits Q to ~1e-10 relative when orbiting dominates (Lennard-Jones well below E = 0.8ε).
  // From above b_c (b > b_c: the turning point is the near-double root) χ stays cheap and
  // accurate much closer to b_c, so that side is computed to u = 22 before continuing.
  auto U1_of = [](double side) { return side > 0 ? 22.0 : 14.0; };
  std::vector<Piece> pieces;
  struct OrbitSide {
    double bc, side, half;
  };
  std::vector<OrbitSide> sides;
  const auto is_orbit = [&](double b) {
    return std::find(orb.b_orbit.begin(), orb.b_orbit.end(), b) != orb.b_orbit.end();
  };
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double a = br[i], b = br[i + 1];
    const bool oa = is_orbit(a), ob = is_orbit(b);
    if (!oa && !ob) {
      // At b → 0, χ(b) carries b³ ln b terms (from ∫ r^k dr/√(r² − b²)); b = b₁t² smooths them.
      pieces.push_back(a == 0 ? Piece{1, 0.0, b, 0.0} : Piece{0, a, b, 0.0});
      continue;
    }
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    if (oa) {
      pieces.push_back({2, a, half, +1.0});
      sides.push_back({a, +1.0, half});
    } else {
      pieces.push_back(a == 0 ? Piece{1, 0.0, mid, 0.0} : Piece{0, a, mid, 0.0});
    }
    if (ob) {
      pieces.push_back({2, b, half, -1.0});
      sides.push_back({b, -1.0, half});
    } else {
      pieces.push_back({0, mid, b, 0.0});
    }
  }
  if (!std::isfinite(R)) pieces.push_back({3, b_s, 0.0, 0.0});
  std::vector<double> tau;
  for (std::size_t i = 0; i <= pieces.size(); ++i) tau.push_back(static_cast<double>(i));

  QuadratureOptions qo;
  qo.abs_tol = 0;
  qo.rel_tol = opt.rel_tol;
  qo.max_intervals = opt.max_intervals;
  qo.budget = opt.budget;
  const auto res = integrate_vector<21>(
      [&](double x, double* out_v) {
        const std::size_t i = std::min(pieces.size() - 1, static_cast<std::size_t>(x));
        const Piece& pc = pieces[i];
        const double t = x - static_cast<double>(i);
        Vec v{};
        switch (pc.kind) {
          case 0: v = integrand(pc.a + (pc.c - pc.a) * t, pc.c - pc.a, false); break;
          case 1: v = integrand(pc.c * t * t, 2 * pc.c * t, false); break;
          case 2: {
            const double U1 = U1_of(pc.side), d = pc.c * std::exp(-U1 * t);
            v = integrand(pc.a + pc.side * d, d * U1, true);
            break;
          }
          default: v = t > 0 ? integrand(pc.a / t, pc.a / (t * t), false) : Vec{}; break;
        }
        std::copy(v.begin(), v.begin() + 2 * lmax, out_v);
      },
      static_cast<std::size_t>(2 * lmax), tau.data(), tau.size(), qo, static_cast<std::size_t>(lmax));
  worst_status = worst(worst_status, res[0].status);
  std::array<double, L> q{}, e{}, prop{};
  for (int l = 0; l < lmax; ++l) {
    q[l] = res[l].value;
    e[l] = res[l].error;
    prop[l] = res[lmax + l].value;
  }

  // The orbiting tails u > U1. Slopes over the last three unit steps; their changes decay
  // geometrically (ratio ρ ≈ e^{−1} well below the onset, slower just below it), so the slope is
  // continued as s(x) = s3 + d3 ρ(1 − ρ^x)/(1 − ρ) and half of that correction is taken as its
  // error. If the changes are not geometric, the slope is held at s3 and its last change d3 is
  // charged over the whole tail. The remainder past U is bounded by |f| ≤ 2.
  for (const OrbitSide& os : sides) {
    const double U1 = U1_of(os.side);
    auto chi_at = [&](double u) {
      ScatteringOptions o = chi_opt;
      o.abs_tol = std::max(o.abs_tol, 1e-12);
      const Deflection d = deflection(p, E, os.bc + os.side * os.half * std::exp(-u), o);
      pot_evals += d.evaluations;
      ++out.chi_evaluations;
      return d.chi;
    };
    const double c3 = chi_at(U1 - 3), c2 = chi_at(U1 - 2), c1 = chi_at(U1 - 1), c0 = chi_at(U1);
    const double s1 = c2 - c3, s2 = c1 - c2, s3 = c0 - c1, d2 = s2 - s1, d3 = s3 - s2;
    const double rho = d2 != 0 ? d3 / d2 : 0.0;
    const bool geometric = rho > 0 && rho < 0.9;
    const double lr = geometric ? -std::log(rho) : 1.0, gain = geometric ? d3 * rho / (1 - rho) : 0.0;
    auto chi_tail = [&](double x) {
      return c0 + s3 * x + (geometric ? gain * (x - (1 - std::exp(-lr * x)) / lr) : 0.0);
    };
    const double slope_err = geometric ? 0.5 * std::abs(gain) : std::abs(d3);
    const double t1 = os.half * std::exp(-U1);
    const double tail[2] = {0.0, U - U1};
    QuadratureOptions qt = qo;
    qt.abs_tol = 0.01 * opt.rel_tol * std::abs(q[static_cast<std::size_t>(lmax - 1)]);
    const auto r = integrate_components<21, L>(
        [&](double x) {
          std::array<double, L> v{};
          double f[L], df[L];
          deflection_weights(chi_tail(x), f, df);
          const double t = t1 * std::exp(-x), w = weight(os.bc + os.side * t) * t;
          for (int l = 0; l < L; ++l) v[l] = f[l] * w;
          return v;
        },
        tail, 2, qt, static_cast<std::size_t>(lmax));
    for (int l = 0; l < L; ++l) {
      q[l] += r[l].value;
      // |∂f/∂χ| ≤ l and ∫ x e^{−x} dx = 1.
      e[l] += r[l].error + (l + 1) * slope_err * weight(os.bc) * t1 + 2 * weight(os.bc) * os.half * std::exp(-U);
    }
  }
  for (int l = 1; l <= lmax; ++l) {
    out.Q[l] = q[l - 1];
    out.error[l] = e[l - 1] + prop[l - 1];
    if (!std::isfinite(out.Q[l]) || !(out.error[l] <= 10 * opt.rel_tol * std::abs(out.Q[l])))
      worst_status = worst(worst_status, Status::max_intervals);
  }
  out.evaluations = pot_evals;
  out.status = worst_status;
  return out;
}

}  // namespace ktc
