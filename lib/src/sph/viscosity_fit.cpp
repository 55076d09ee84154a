#include <ktc/core/constants.hpp>
#include <ktc/core/quadrature.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/sph/viscosity_fit.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ktc {

double eta_interpolation(double T, double h, double a, double c, double m) {
  require_positive("eta_interpolation", "T", T);
  require_positive("eta_interpolation", "h", h);
  require_positive("eta_interpolation", "m", m);
  const double s = std::sqrt(m * T);
  return a * s / h + c * s * (T * h * h) * (T * h * h) / h;
}

ViscosityRefitResult refit_eta_interpolation(const std::vector<double>& T, const std::vector<double>& eta, double h) {
  static const char* fn = "refit_eta_interpolation";
  if (T.size() != eta.size()) throw InvalidArgument(fn, "eta", format_value(static_cast<double>(eta.size())), "must have as many points as T");
  if (T.size() < 2) throw InvalidArgument(fn, "T", format_value(static_cast<double>(T.size())), "needs at least 2 points");
  for (std::size_t i = 0; i < T.size(); ++i) {
    require_positive(fn, "T", T[i]);
    require_positive(fn, "eta", eta[i]);
  }
  require_positive(fn, "h", h);
  const std::size_t n = T.size();
  // Basis: η_fit = a u + c v with u = √T/h, v = √T (T h²)²/h. Start from linear least squares
  // in relative terms (weights 1/η), then Gauss–Newton on the log residuals.
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  std::vector<double> u(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = std::sqrt(T[i]) / h;
    v[i] = u[i] * (T[i] * h * h) * (T[i] * h * h);
    A(static_cast<Eigen::Index>(i), 0) = u[i] / eta[i];
    A(static_cast<Eigen::Index>(i), 1) = v[i] / eta[i];
    y(static_cast<Eigen::Index>(i)) = 1;
  }
  Eigen::Vector2d p = A.colPivHouseholderQr().solve(y);
  ViscosityRefitResult out;
  out.status = Status::max_iterations;
  for (int it = 0; it < 100; ++it) {
    Eigen::MatrixXd J(n, 2);
    Eigen::VectorXd r(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double f = p(0) * u[i] + p(1) * v[i];
      const auto k = static_cast<Eigen::Index>(i);
      r(k) = std::log(eta[i]) - std::log(f);
      J(k, 0) = u[i] / f;
      J(k, 1) = v[i] / f;
    }
    const Eigen::Vector2d step = J.colPivHouseholderQr().solve(r);
    p += step;
    out.iterations = it + 1;
    if (step.norm() <= 1e-12 * p.norm()) {
      out.status = Status::ok;
      break;
    }
  }
  out.a = p(0);
  out.c = p(1);
  double ss = 0, mx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double f = out.a * u[i] + out.c * v[i];
    ss += std::pow(std::log(eta[i] / f), 2);
    mx = std::max(mx, std::abs(eta[i] / f - 1));
  }
  out.rms_log_residual = std::sqrt(ss / static_cast<double>(n));
  out.max_rel_residual = mx;
  out.T_min = *std::min_element(T.begin(), T.end());
  out.T_max = *std::max_element(T.begin(), T.end());
  out.points = static_cast<int>(n);
  return out;
}

ViscosityLimits viscosity_limits(const Potential& p) {
  ViscosityLimits out;
  const int dim = p.dim();
  const double R = p.range();
  out.cold = std::isfinite(R) ? (dim == 2 ? 1 / (2 * root_pi * R) : 5 / (16 * root_pi * R * R))
                              : std::numeric_limits<double>::quiet_NaN();
  if (p.core() > 0 || !std::isfinite(R)) {
    out.hot = out.hot_error = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  // χ₁(b) = E χ_small-angle(E, b) is independent of E; S = ∫ χ₁² dσ.
  ScatteringOptions so;
  so.abs_tol = 1e-15;
  long evals = 0;
  auto chi1 = [&](double b) {
    const DeflectionResult d = small_angle_deflection(p, 1.0, b, so);
    evals += d.evaluations;
    return d.chi;
  };
  std::vector<double> br{0.0};
  const Knots k = p.knots();
  for (int i = 0; i < k.size; ++i) br.push_back(k.r[i]);
  br.push_back(R);
  QuadratureOptions qo;
  qo.abs_tol = 0;
  qo.rel_tol = 1e-13;
  qo.max_intervals = 400;
  const QuadratureResult S = integrate<21>(
      [&](double b) {
        const double c = chi1(b);
        return dim == 2 ? 2 * c * c : 2 * pi * b * c * c;
      },
      br.data(), br.size(), qo);
  out.hot = dim == 2 ? 2 / (root_pi * S.value) : 1.25 * root_pi / S.value;
  out.hot_error = out.hot * S.error / S.value;
  out.evaluations = evals;
  return out;
}

}  // namespace ktc
