#include <ktc/core/constants.hpp>
#include <ktc/core/quadrature.hpp>
#include <ktc/dilute/virial.hpp>

#include <ktc/core/interrupt.hpp>

#include <boost/math/quadrature/gauss.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace ktc {
namespace {

struct Mayer {
  const Potential& p;
  double kT, T;
  mutable long n = 0;
  WorkBudget* budget = nullptr;  ///< charged every 4096 evaluations (may be null)
  void count() const {
    if ((++n & 4095) != 0) return;
    if (budget) budget->charge(4096);
    throw_if_interrupted();
  }
  double f(double r) const {
    count();
    const double phi = p.phi(r);
    if (!(phi < infinity)) return -1.0;
    return std::expm1(-phi / kT);
  }
  /// f and ∂f/∂T.
  void f_dT(double r, double& f, double& df) const {
    count();
    const double phi = p.phi(r);
    if (!(phi < infinity)) {
      f = -1.0, df = 0.0;
      return;
    }
    const double x = phi / kT;
    f = std::expm1(-x);
    df = (x * std::exp(-x)) / T;  // x e^{−x} first: no ∞·0 when x is huge
  }
};

/// Radii where f is only piecewise smooth: the core, the knots, a finite range.
std::vector<double> special_radii(const Potential& p) {
  std::vector<double> out;
  if (p.core() > 0) out.push_back(p.core());
  const Knots k = p.knots();
  for (int i = 0; i < k.size; ++i) out.push_back(k.r[i]);
  if (std::isfinite(p.range())) out.push_back(p.range());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// For an infinite range: beyond r_s, |φ|/kT < 1e-3 (f ≈ −φ/kT, smooth in u = r_s/r).
double tail_start(const Potential& p, double kT) {
  double r = 1;
  if (p.core() > 0) r = std::max(r, 2 * p.core());
  for (int i = 0; i < 200 && std::abs(p.phi(r)) / kT >= 1e-3; ++i) r *= 1.5;
  for (int i = 0; i < 200 && std::abs(p.phi(r)) / kT < 1e-3 && r > 1e-3; ++i) r /= 1.1;
  return 1.1 * r;
}

/// ∫₀^∞ g(r) dr for integrands that vanish beyond a finite range, or decay like a power beyond
/// r_s (mapped by r = r_s/u). `breaks` are interior break points (ascending, may be empty).
template <std::size_t K, class G>
std::array<QuadratureResult, K> radial(G&& g, std::vector<double> breaks, double r_end, bool infinite,
                                       const QuadratureOptions& qo) {
  breaks.erase(std::remove_if(breaks.begin(), breaks.end(), [&](double b) { return !(b > 0 && b < r_end); }),
               breaks.end());
  breaks.insert(breaks.begin(), 0.0);
  breaks.push_back(r_end);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  auto inner = integrate_components<21, K>(g, breaks.data(), breaks.size(), qo);
  if (!infinite) return inner;
  const double seg[2] = {0.0, 1.0};
  const auto tail = integrate_components<21, K>(
      [&](double u) {
        std::array<double, K> v{};
        if (!(u > 0)) return v;
        const double r = r_end / u;
        v = g(r);
        for (auto& x : v) x *= r_end / (u * u);
        return v;
      },
      seg, 2, qo);
  for (std::size_t k = 0; k < K; ++k) {
    inner[k].value += tail[k].value;
    inner[k].error += tail[k].error;
    inner[k].l1 += tail[k].l1;
    inner[k].evaluations += tail[k].evaluations;
    inner[k].status = worst(inner[k].status, tail[k].status);
  }
  return inner;
}

/// F(u) = ∫₀^u t f(t) dt for the 3D reduction of the θ-integral: ∫₀^π f(t) sin θ dθ =
/// [F(r + s) − F(|r − s|)]/(rs). Tabulated on cells (break points at the special radii, width
/// ≤ r_end/400), each by 10-point Gauss–Legendre, so that F(u) = F(x_i) + ∫_{x_i}^u costs one
/// 10-point rule; beyond the grid (infinite range) the remainder is integrated with t = x/v.
class Cumulative {
 public:
  Cumulative(const Mayer& m, const std::vector<double>& rho, double r_end, bool infinite) : m_(m) {
    const double top = 2 * r_end;
    std::vector<double> br{0.0};
    for (double r : rho)
      if (r < top) br.push_back(r);
    br.push_back(top);
    std::sort(br.begin(), br.end());
    const double hmax = r_end / 400;
    x_.push_back(0.0);
    for (std::size_t i = 0; i + 1 < br.size(); ++i) {
      const int n = std::max(1, static_cast<int>(std::ceil((br[i + 1] - br[i]) / hmax)));
      for (int k = 1; k <= n; ++k) x_.push_back(k == n ? br[i + 1] : br[i] + (br[i + 1] - br[i]) * k / n);
    }
    F_.assign(x_.size(), 0.0);
    for (std::size_t i = 1; i < x_.size(); ++i) F_[i] = F_[i - 1] + piece(x_[i - 1], x_[i]);
    infinite_ = infinite;
  }
  double operator()(double u) const {
    if (!(u > 0)) return 0.0;
    if (u >= x_.back()) {
      if (!infinite_) return F_.back();
      // ∫_X^u t f(t) dt with t = X/v, v ∈ [X/u, 1]: dt = −X/v² dv.
      const double X = x_.back(), seg[2] = {X / u, 1.0};
      QuadratureOptions qo;
      qo.abs_tol = 1e-15 * std::abs(F_.back()) + 1e-300;
      qo.rel_tol = 1e-14;
      const QuadratureResult q = integrate<21>(
          [&](double v) {
            const double t = X / v;
            return t * m_.f(t) * X / (v * v);
          },
          seg, 2, qo);
      return F_.back() + q.value;
    }
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), u) - x_.begin()) - 1;
    return F_[i] + piece(x_[i], u);
  }

 private:
  double piece(double a, double b) const {
    using GL = boost::math::quadrature::gauss<double, 10>;
    return GL::integrate([&](double t) { return t * m_.f(t); }, a, b);
  }
  const Mayer& m_;
  std::vector<double> x_, F_;
  bool infinite_ = false;
};

void validate(const char* fn, double T, const VirialOptions& opt) {
  require_positive(fn, "T", T);
  require_relative_tolerance(fn, "opt.rel_tol", opt.rel_tol);
  require_positive(fn, "opt.boltzmann", opt.boltzmann);
  if (opt.max_intervals < 1) throw InvalidArgument(fn, "opt.max_intervals", format_value(opt.max_intervals), "must be ≥ 1");
}

double surface(int dim) { return dim == 2 ? 2 * pi : 4 * pi; }

/// A coefficient not computed because the shared budget was spent before it started (the budget
/// bounds the run: the overshoot is the unit in flight per thread, not every later temperature's).
VirialCoefficient not_started(double T) {
  VirialCoefficient out;
  out.T = T;
  out.value = out.error = out.dT = out.dT_error = std::numeric_limits<double>::quiet_NaN();
  out.status = Status::budget_exhausted;
  return out;
}

}  // namespace

VirialCoefficient second_virial(const Potential& p, double T, const VirialOptions& opt) {
  validate("second_virial", T, opt);
  throw_if_interrupted();
  if (exhausted(opt.budget)) return not_started(T);
  WorkBudget own(opt.max_evaluations);
  WorkBudget& budget = opt.budget ? *opt.budget : own;
  const Mayer m{p, opt.boltzmann * T, T, 0, &budget};
  const int dim = p.dim();
  const bool infinite = !std::isfinite(p.range());
  const double r_end = infinite ? tail_start(p, m.kT) : p.range();
  QuadratureOptions qo;
  qo.abs_tol = 0;
  qo.rel_tol = opt.rel_tol;
  qo.max_intervals = opt.max_intervals;
  qo.budget = &budget;
  const auto r = radial<2>(
      [&](double x) {
        double f, df;
        m.f_dT(x, f, df);
        const double w = dim == 2 ? x : x * x;
        return std::array<double, 2>{w * f, w * df};
      },
      special_radii(p), r_end, infinite, qo);
  const double c = -0.5 * surface(dim);
  VirialCoefficient out;
  out.T = T;
  out.value = c * r[0].value;
  out.error = std::abs(c) * r[0].error;
  out.dT = c * r[1].value;
  out.dT_error = std::abs(c) * r[1].error;
  out.evaluations = m.n;
  out.status = r[0].status;
  if (!std::isfinite(out.value) || !std::isfinite(out.dT)) out.status = worst(out.status, Status::degenerate);
  return out;
}

namespace {

/// B3 with the targets of every level scaled to `scale` (the magnitude the relative target
/// refers to).
/// The nested quadratures of B3: the θ-integral I(r, s) (3D: through the cumulative integral of
/// f), the s-integral over the half triangle s ≤ r, and their targets.
class ThirdVirialIntegral {
 public:
  ThirdVirialIntegral(const Potential& p, double T, const VirialOptions& opt, double scale3, WorkBudget* budget)
      : m_{p, opt.boltzmann * T, T, 0, budget}, dim_(p.dim()), infinite_(!std::isfinite(p.range())),
        r_end_(infinite_ ? tail_start(p, m_.kT) : p.range()), rho_(special_radii(p)), S_(surface(dim_)),
        C_(dim_ == 2 ? 2.0 : 2 * pi) {
    set_targets(opt, scale3);
    if (dim_ == 3) cum_ = std::make_unique<Cumulative>(m_, rho_, r_end_, infinite_);
  }

  /// B3 and dB3/dT (per particle, the sign and factor S/3 applied).
  VirialCoefficient run(double T, const VirialOptions& opt, double scale3) {
    std::vector<double> br = rho_;
    for (double a : rho_) {
      br.push_back(0.5 * a);  // where the inner break |r − ρ| meets the upper limit s = r
      for (double b : rho_) br.push_back(a + b);
    }
    const auto q = radial<2>(
        [&](double r) {
          if (!(r > 0)) return std::array<double, 2>{0.0, 0.0};
          double f, df;
          m_.f_dT(r, f, df);
          if (f == 0 && df == 0) return std::array<double, 2>{0.0, 0.0};
          const auto A = half_overlap(r);
          const double w = dim_ == 2 ? r : r * r;
          return std::array<double, 2>{2 * w * f * A[0], w * (df * A[0] + f * A[1])};
        },
        br, r_end_, infinite_, qr_);
    VirialCoefficient out;
    out.T = T;
    out.value = -(S_ / 3) * q[0].value;
    out.error = (S_ / 3) * q[0].error + 0.2 * opt.rel_tol * scale3;  // + the inner targets' share (≤ 0.11 by construction)
    out.dT = -S_ * q[1].value;  // ∫∫ ḟ(r) f(s) I over the square = ∫∫ [ḟ(r) f(s) + f(r) ḟ(s)] I over the triangle
    out.dT_error = S_ * q[1].error;
    out.evaluations = m_.n;
    out.status = worst(status_, q[0].status);
    return out;
  }

 private:
  /// Outer target ≈ rel_tol·max(|B3|, 1e-3 B2²); inner targets a hundredth of what would move the
  /// outer integral by that much: an error δo in o(r) moves it by δo ∫ r^{D−1}|f| dr = δo·l1, an
  /// error δI in the θ-integral moves the s-integral by δI·l1.
  void set_targets(const VirialOptions& opt, double scale3) {
    QuadratureOptions q1;
    q1.abs_tol = 0;
    q1.rel_tol = 1e-6;
    q1.max_intervals = opt.max_intervals;
    const auto l1 = radial<1>(
        [&](double x) { return std::array<double, 1>{(dim_ == 2 ? x : x * x) * std::abs(m_.f(x))}; }, rho_, r_end_,
        infinite_, q1);
    qt_.rel_tol = qs_.rel_tol = 0;
    qr_.rel_tol = opt.rel_tol;
    qt_.max_intervals = qs_.max_intervals = qr_.max_intervals = opt.max_intervals;
    qt_.budget = qs_.budget = qr_.budget = m_.budget;
    qs_.abandon = qr_.abandon = &inner_failed_;
    qr_.abs_tol = opt.rel_tol * scale3 / (S_ / 3);
    const double l1r = std::max(1e-300, l1[0].value);
    qs_.abs_tol = 0.1 * qr_.abs_tol / (C_ * l1r);
    qt_.abs_tol = 0.1 * qs_.abs_tol / l1r;
  }

  /// ∫₀^π f(t) sin^{D−2}θ dθ, t² = (r − s)² + 4rs sin²(θ/2), split where t crosses a ρ_k.
  double theta_integral(double r, double s) {
    if (cum_) return ((*cum_)(r + s) - (*cum_)(std::abs(r - s))) / (r * s);
    std::vector<double> br{0.0};
    const double lo = std::abs(r - s), hi = r + s;
    for (double rk : rho_)
      if (rk > lo && rk < hi) {
        // t = ρ: sin²(θ/2) = (ρ² − (r − s)²)/(4rs)
        const double x = (rk - lo) * (rk + lo) / (4 * r * s);
        br.push_back(2 * std::asin(std::sqrt(std::min(1.0, std::max(0.0, x)))));
      }
    br.push_back(pi);
    std::sort(br.begin(), br.end());
    const QuadratureResult q = integrate<21>(
        [&](double th) {
          const double sh = std::sin(0.5 * th);
          const double t = std::sqrt((r - s) * (r - s) + 4 * r * s * sh * sh);
          return (dim_ == 2 ? 1.0 : std::sin(th)) * m_.f(t);
        },
        br.data(), br.size(), qt_);
    record(q.status);
    return q.value;
  }

  /// The integrand f(r) f(s) I(r, s) is symmetric in r ↔ s (particles 2 and 3), so s runs over
  /// [0, r] only and the value doubles; the T-derivative needs ∂/∂T of f(r) f(s) on that triangle:
  /// A(r) = ∫₀^r s^{D−1} f(s) I ds and A'(r) = ∫₀^r s^{D−1} ∂f/∂T(s) I ds.
  std::array<double, 2> half_overlap(double r) {
    std::vector<double> br = rho_;
    for (double rk : rho_) br.push_back(std::abs(r - rk));
    const auto q = radial<2>(
        [&](double s) {
          if (!(s > 0)) return std::array<double, 2>{0.0, 0.0};
          double f, df;
          m_.f_dT(s, f, df);
          if (f == 0 && df == 0) return std::array<double, 2>{0.0, 0.0};
          const double w = (dim_ == 2 ? s : s * s) * theta_integral(r, s);
          return std::array<double, 2>{w * f, w * df};
        },
        br, r, false, qs_);
    record(q[0].status);
    return std::array<double, 2>{C_ * q[0].value, C_ * q[1].value};
  }

  /// An inner level's status. One that did not converge (rough data: a table's 10⁵ spline pieces)
  /// ends the refinement of the levels above it — its error is their floor, and each further outer
  /// node would cost another failing inner quadrature (B3 once spent its whole budget so).
  void record(Status s) {
    status_ = worst(status_, s);
    if (s != Status::ok) inner_failed_ = true;
  }

  const Mayer m_;
  int dim_;
  bool infinite_;
  double r_end_;
  std::vector<double> rho_;
  double S_, C_;
  QuadratureOptions qt_, qs_, qr_;
  std::unique_ptr<Cumulative> cum_;
  Status status_ = Status::ok;
  bool inner_failed_ = false;
};

VirialCoefficient third_virial_scaled(const Potential& p, double T, const VirialOptions& opt, double scale3,
                                      const VirialCoefficient& b2, WorkBudget* budget) {
  ThirdVirialIntegral b3(p, T, opt, scale3, budget);
  VirialCoefficient out = b3.run(T, opt, scale3);
  out.status = worst(out.status, b2.status);
  return out;
}

}  // namespace

VirialCoefficient third_virial(const Potential& p, double T, const VirialOptions& opt) {
  validate("third_virial", T, opt);
  throw_if_interrupted();
  // The relative target refers to max(|B3|, 1e-3 B2²): a coarse pass (1e-4) finds |B3| first.
  const VirialCoefficient b2 = second_virial(p, T, opt);
  if (exhausted(opt.budget)) return not_started(T);
  const double floor3 = std::max(1e-300, 1e-3 * b2.value * b2.value);
  VirialOptions coarse = opt;
  coarse.rel_tol = std::max(opt.rel_tol, 1e-4);
  WorkBudget own(opt.max_evaluations);
  WorkBudget& budget = opt.budget ? *opt.budget : own;
  const VirialCoefficient c = third_virial_scaled(p, T, coarse, floor3, b2, &budget);
  if (coarse.rel_tol == opt.rel_tol || c.status != Status::ok) return c;  // the finer pass cannot mend a failed one
  VirialCoefficient out = third_virial_scaled(p, T, opt, std::max(floor3, std::abs(c.value)), b2, &budget);
  out.evaluations += c.evaluations;
  if (!std::isfinite(out.value) || !std::isfinite(out.dT)) out.status = worst(out.status, Status::degenerate);
  return out;
}

VirialState virial_state(const VirialCoefficient& B2, const VirialCoefficient& B3, double rho, double boltzmann) {
  require_nonnegative("virial_state", "rho", rho);
  if (B2.T != B3.T) throw InvalidArgument("virial_state", "B3.T", format_value(B3.T), "must equal B2.T");
  VirialState s;
  s.rho = rho;
  s.T = B2.T;
  const double kT = boltzmann * B2.T;
  s.PV_pot_2 = kT * B2.value * rho;
  s.PV_pot_3 = s.PV_pot_2 + kT * B3.value * rho * rho;
  s.E_pot_2 = -kT * B2.T * B2.dT * rho;
  s.E_pot_3 = s.E_pot_2 - kT * B2.T * B3.dT * rho * rho / 2;
  s.PV_pot_3_error = kT * (B2.error * rho + B3.error * rho * rho);
  s.E_pot_3_error = kT * B2.T * (B2.dT_error * rho + B3.dT_error * rho * rho / 2);
  s.status = check_error(check_error(worst(B2.status, B3.status), s.PV_pot_3, s.PV_pot_3_error), s.E_pot_3, s.E_pot_3_error);
  s.status = check_error(check_error(s.status, s.PV_pot_2, 0), s.E_pot_2, 0);
  return s;
}

}  // namespace ktc
