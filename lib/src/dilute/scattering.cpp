// Scattering in a central potential (ktc/dilute/scattering.hpp): the closed-form deflections, χ
// by quadrature (dilute/chi_integrals.hpp) from the turning point (dilute/turning_point.hpp), the
// small-angle limit, and the public entry points.
#include "ktc/dilute/scattering.hpp"

#include "ktc/core/interrupt.hpp"

#include "ktc/core/constants.hpp"
#include "ktc/core/quadrature.hpp"

#include "dilute/chi_integrals.hpp"
#include "dilute/turning_point.hpp"

#include <algorithm>
#include <cmath>

namespace ktc {
namespace {

using namespace detail;

void check_inputs(const char* fn, double E, double b) {
  require_positive(fn, "E", E);
  require_nonnegative(fn, "b", b);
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
