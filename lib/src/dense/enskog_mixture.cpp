#include <ktc/dense/enskog_mixture.hpp>

#include <ktc/core/constants.hpp>

#include <cmath>
#include <string>

namespace ktc {

namespace {

void check(const char* fn, int dim, const std::vector<double>& sigma, const std::vector<double>& n) {
  require_dimension(fn, dim);
  if (sigma.empty() || sigma.size() != n.size())
    throw InvalidArgument(fn, "sigma, n", std::to_string(sigma.size()) + ", " + std::to_string(n.size()) + " values",
                          "must be one of each per species");
  for (double s : sigma) require_positive(fn, "sigma", s);
  for (double v : n) require_nonnegative(fn, "n", v);
}

/// Σ_k n_k σ_k^l times the dimension's area or volume factor (π/4 in 2D, π/6 in 3D).
double moment(int dim, const std::vector<double>& sigma, const std::vector<double>& n, int l) {
  double m = 0;
  for (std::size_t k = 0; k < sigma.size(); ++k) m += n[k] * std::pow(sigma[k], l);
  return (dim == 2 ? pi / 4 : pi / 6) * m;
}

}  // namespace

std::vector<double> mixture_contact_values(int dim, const std::vector<double>& sigma, const std::vector<double>& n) {
  static const char* fn = "mixture_contact_values";
  check(fn, dim, sigma, n);
  const double phi = moment(dim, sigma, n, dim), xi = moment(dim, sigma, n, dim - 1);
  if (!(phi < 1)) throw InvalidArgument(fn, "packing fraction", format_value(phi), "must be below 1");
  const std::size_t S = sigma.size();
  std::vector<double> chi(S * S);
  for (std::size_t i = 0; i < S; ++i)
    for (std::size_t j = 0; j < S; ++j) {
      const double d = sigma[i] * sigma[j] / (sigma[i] + sigma[j]), g = 1 - phi;
      chi[i * S + j] = dim == 2 ? 1 / g + 9.0 / 8 * d * xi / (g * g) : 1 / g + 3 * d * xi / (g * g) + 2 * d * d * xi * xi / (g * g * g);
    }
  return chi;
}

double hard_mixture_excess_pressure(int dim, const std::vector<double>& sigma, const std::vector<double>& n) {
  const std::vector<double> chi = mixture_contact_values(dim, sigma, n);
  const std::size_t S = sigma.size();
  double sum = 0, total = 0;
  for (double v : n) total += v;
  if (!(total > 0)) return 0;
  for (std::size_t i = 0; i < S; ++i)
    for (std::size_t j = 0; j < S; ++j) {
      const double s = 0.5 * (sigma[i] + sigma[j]);
      const double b = dim == 2 ? pi * s * s / 2 : 2 * pi * s * s * s / 3;
      sum += n[i] * n[j] * b * chi[i * S + j];
    }
  return sum / total;
}

EquivalentHardMixture equivalent_hard_mixture(int dim, double density, const std::vector<double>& x,
                                              const std::vector<double>& ranges, double ratio) {
  static const char* fn = "equivalent_hard_mixture";
  require_dimension(fn, dim);
  require_positive(fn, "density", density);
  require_finite(fn, "thermal_pressure_ratio", ratio);
  if (x.empty() || x.size() != ranges.size())
    throw InvalidArgument(fn, "x, ranges", std::to_string(x.size()) + ", " + std::to_string(ranges.size()) + " values",
                          "must be one of each per species");
  std::vector<double> n;
  for (double v : x) require_positive(fn, "x", v), n.push_back(density * v);
  for (double h : ranges) require_positive(fn, "ranges", h);
  EquivalentHardMixture out;
  if (!(ratio - 1 > 0)) {
    out.status = Status::degenerate;
    return out;
  }
  // φ(s) = s^D φ(1): bisection on the packing fraction φ ∈ (0, 1), where the excess grows to ∞.
  const double phi1 = moment(dim, ranges, n, dim);
  auto diameters = [&](double phi) {
    std::vector<double> s;
    for (double h : ranges) s.push_back(h * std::pow(phi / phi1, 1.0 / dim));
    return s;
  };
  double lo = 0, hi = 1;
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hard_mixture_excess_pressure(dim, diameters(mid), n) < ratio - 1 ? lo : hi) = mid;
  }
  out.packing = 0.5 * (lo + hi);
  out.sigma = diameters(out.packing);
  out.chi = mixture_contact_values(dim, out.sigma, n);
  for (double c : out.chi) out.diffusion_ratio.push_back(1 / c);
  return out;
}

}  // namespace ktc
