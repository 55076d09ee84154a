// Transport cross sections Q^(l)(E) (ktc/dilute/cross_section.hpp): the weights 1 − cos^l χ, the
// global quadrature over the b-line's pieces (dilute/b_line.hpp) with its orbiting tails, and the
// hard-sphere closed forms.
#include <ktc/core/constants.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/cross_section_source.hpp>
#include <ktc/core/quadrature.hpp>

#include "dilute/b_line.hpp"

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

}  // namespace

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

using namespace detail::b_line;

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

CrossSectionValueResult cross_section(const Potential& p, double E, int l, const CrossSectionOptions& opt) {
  const CrossSectionResult q = cross_sections(p, E, l, opt);
  const auto i = static_cast<std::size_t>(l);
  return {l, E, q.Q[i], q.error[i], q.chi_evaluations, q.evaluations, q.status};
}

}  // namespace ktc
