// Tabulated potentials: see ktc/tabulated_potential.hpp.
#include <ktc/tabulated_potential.hpp>

#include <ktc/potential_spec.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

namespace ktc {

namespace {

const char* kFn = "tabulated_potential";

/// A clamped cubic spline through (x_i, y_i) with end slopes s0, s1 (second derivatives by the
/// tridiagonal solve), evaluated with its first derivative.
class Spline {
 public:
  Spline(std::vector<double> x, std::vector<double> y, double s0, double s1) : x_(std::move(x)), y_(std::move(y)) {
    const std::size_t n = x_.size();
    m_.assign(n, 0.0);
    std::vector<double> c(n, 0.0), d(n, 0.0);
    auto h = [&](std::size_t i) { return x_[i + 1] - x_[i]; };
    auto slope = [&](std::size_t i) { return (y_[i + 1] - y_[i]) / h(i); };
    // Rows: 2h0 m0 + h0 m1 = 6(slope0 − s0); h_{i−1} m_{i−1} + 2(h_{i−1}+h_i) m_i + h_i m_{i+1} = 6(slope_i − slope_{i−1});
    // h_{n−2} m_{n−2} + 2h_{n−2} m_{n−1} = 6(s1 − slope_{n−2}). Thomas algorithm.
    std::vector<double> a(n), b(n), cc(n), r(n);
    b[0] = 2 * h(0), cc[0] = h(0), r[0] = 6 * (slope(0) - s0);
    for (std::size_t i = 1; i + 1 < n; ++i)
      a[i] = h(i - 1), b[i] = 2 * (h(i - 1) + h(i)), cc[i] = h(i), r[i] = 6 * (slope(i) - slope(i - 1));
    a[n - 1] = h(n - 2), b[n - 1] = 2 * h(n - 2), r[n - 1] = 6 * (s1 - slope(n - 2));
    for (std::size_t i = 1; i < n; ++i) {
      const double w = a[i] / b[i - 1];
      b[i] -= w * cc[i - 1], r[i] -= w * r[i - 1];
    }
    m_[n - 1] = r[n - 1] / b[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) m_[i] = (r[i] - cc[i] * m_[i + 1]) / b[i];
    const double dx = (x_.back() - x_.front()) / static_cast<double>(n - 1);
    uniform_ = true;
    for (std::size_t i = 0; i + 1 < n; ++i) uniform_ = uniform_ && std::abs(h(i) - dx) <= 1e-12 * dx;
    inv_dx_ = 1 / dx;
  }
  bool uniform() const { return uniform_; }
  /// Value and derivative at t in [x_0, x_{n−1}].
  void eval(double t, double& v, double& dv) const {
    const std::size_t i = interval(t);
    const double h = x_[i + 1] - x_[i], A = (x_[i + 1] - t) / h, B = 1 - A;
    v = A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * m_[i] + (B * B * B - B) * m_[i + 1]) * h * h / 6;
    dv = (y_[i + 1] - y_[i]) / h + ((1 - 3 * A * A) * m_[i] + (3 * B * B - 1) * m_[i + 1]) * h / 6;
  }
  double value(double t) const {
    double v, dv;
    eval(t, v, dv);
    return v;
  }

 private:
  std::size_t interval(double t) const {
    const std::size_t last = x_.size() - 2;
    if (uniform_) return std::min(last, static_cast<std::size_t>(std::max(0.0, (t - x_.front()) * inv_dx_)));
    const auto it = std::upper_bound(x_.begin(), x_.end(), t);
    return std::min(last, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - x_.begin() - 1)));
  }
  std::vector<double> x_, y_, m_;
  bool uniform_ = false;
  double inv_dx_ = 0;
};

/// The least-squares Chebyshev fit of degree N to the table.
std::vector<double> chebyshev_fit(const std::vector<double>& r, const std::vector<double>& phi, std::size_t N) {
  const double R = r.back();
  Eigen::MatrixXd A(static_cast<Eigen::Index>(r.size()), static_cast<Eigen::Index>(N + 1));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double x = 2 * r[i] / R - 1;
    double t0 = 1, t1 = x;
    for (std::size_t k = 0; k <= N; ++k) {
      A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = k == 0 ? 1.0 : (k == 1 ? x : 0.0);
      if (k >= 2) {
        const double t2 = 2 * x * t1 - t0;
        A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = t2;
        t0 = t1, t1 = t2;
      }
    }
  }
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(phi.data(), static_cast<Eigen::Index>(phi.size()));
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
  return std::vector<double>(c.data(), c.data() + c.size());
}

/// φ′ at the last point from the four last points (third-order one-sided difference, any spacing:
/// the derivative of the cubic through them).
double end_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double s = 0;
  const double t = x[n - 1];
  for (std::size_t j = n - 4; j < n; ++j) {  // derivative of the Lagrange basis at t
    double lj = 0;
    for (std::size_t k = n - 4; k < n; ++k) {
      if (k == j) continue;
      double term = 1 / (x[j] - x[k]);
      for (std::size_t l = n - 4; l < n; ++l)
        if (l != j && l != k) term *= (t - x[l]) / (x[j] - x[l]);
      lj += term;
    }
    s += y[j] * lj;
  }
  return s;
}

void check_table(const std::vector<double>& r, const std::vector<double>& phi) {
  if (r.size() != phi.size()) throw InvalidArgument(kFn, "phi", format_value(static_cast<double>(phi.size())), "needs one value per r");
  if (r.size() < 8) throw InvalidArgument(kFn, "r", format_value(static_cast<double>(r.size())), "needs at least 8 points");
  if (r.front() != 0) throw InvalidArgument(kFn, "r", format_value(r.front()), "must start at r = 0 (a soft core)");
  double big = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    require_finite(kFn, "r", r[i]);
    require_finite(kFn, "phi", phi[i]);
    if (i > 0 && !(r[i] > r[i - 1])) throw InvalidArgument(kFn, "r", format_value(r[i]), "must increase strictly");
    big = std::max(big, std::abs(phi[i]));
  }
  if (std::abs(phi.back()) > 1e-12 * big)
    throw InvalidArgument(kFn, "phi", format_value(phi.back()), "must vanish at the last r (the range)");
}

/// |S_h − S_2h|/15 at the midpoints of the fine intervals.
double interpolation_error(const std::vector<double>& r, const std::vector<double>& phi, const Spline& fine) {
  std::vector<double> rc, pc;
  for (std::size_t i = 0; i < r.size(); i += 2) rc.push_back(r[i]), pc.push_back(phi[i]);
  if (rc.back() != r.back()) rc.push_back(r.back()), pc.push_back(phi.back());
  const Spline coarse(rc, pc, 0.0, end_slope(rc, pc));
  double e = 0;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const double t = 0.5 * (r[i] + r[i + 1]);
    e = std::max(e, std::abs(fine.value(t) - coarse.value(t)));
  }
  return e / 15;
}

/// The smooth representation when one reproduces the table: the lowest Chebyshev degree (4, 6, 9, … up to
/// n/3, 160) whose largest deviation from the spline at the table points and midpoints is within
/// max(4 × the spline's error, 1e-13 max|φ|); empty when none does (rough data: the spline is used).
std::optional<ChebyshevSeries> smooth_fit(const std::vector<double>& r, const std::vector<double>& phi, const Spline& s,
                                      double spline_err, double big, double* deviation) {
  const double target = std::max(4 * spline_err, 1e-13 * big);
  for (std::size_t N = 4; N <= std::min<std::size_t>(160, r.size() / 3); N = N * 3 / 2) {
    const ChebyshevSeries c(chebyshev_fit(r, phi, N), r.back());
    double dev = 0;
    for (std::size_t i = 0; i + 1 < r.size(); ++i)
      for (double t : {r[i], 0.5 * (r[i] + r[i + 1])}) dev = std::max(dev, std::abs(c.value(t) - s.value(t)));
    if (dev <= target) {
      *deviation = dev;
      return c;
    }
  }
  return std::nullopt;
}

Potential make(const std::vector<double>& r, const std::vector<double>& phi, int dim, TabulatedPotentialInfo* info,
               std::vector<Parameter> params, const std::string& spec) {
  require_dimension(kFn, dim);
  check_table(r, phi);
  auto s = std::make_shared<Spline>(r, phi, 0.0, end_slope(r, phi));
  double big = 0;
  for (double p : phi) big = std::max(big, std::abs(p));
  const double spline_err = interpolation_error(r, phi, *s);
  double dev = 0;
  const std::optional<ChebyshevSeries> c = smooth_fit(r, phi, *s, spline_err, big, &dev);
  bool monotone = true;
  for (std::size_t i = 1; i < phi.size(); ++i) monotone = monotone && phi[i] <= phi[i - 1];
  if (info) {
    info->interpolation_error = spline_err + dev;
    info->max_phi = big;
    info->points = static_cast<int>(r.size());
    info->uniform = s->uniform();
    info->chebyshev_degree = c ? static_cast<int>(c->degree()) : 0;
  }
  if (c) return ChebyshevPotential(*c, dim, monotone, std::move(params), spec);
  UserPotentialSpec u;
  u.phi = [s](double x) { return s->value(x); };
  u.dphi = [s](double x) {
    double v, dv;
    s->eval(x, v, dv);
    return dv;
  };
  u.range = r.back();
  u.dim = dim;
  u.monotone = monotone;
  u.name = "table";
  u.parameters = std::move(params);
  u.spec = spec;
  return UserPotential(std::move(u));
}

}  // namespace

Potential tabulated_potential(const std::vector<double>& r, const std::vector<double>& phi, int dim, TabulatedPotentialInfo* info) {
  return make(r, phi, dim, info, {{"dim", dim}, {"points", static_cast<double>(r.size())}, {"range", r.empty() ? 0.0 : r.back()}}, "");
}

Potential load_tabulated_potential(const std::string& path, int dim, TabulatedPotentialInfo* info) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument(kFn, "file", path, "cannot be read");
  std::vector<double> r, phi;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    double a, b;
    if (!(ss >> a >> b)) throw InvalidArgument(kFn, "file", path + ":" + std::to_string(n), "expected two numbers r phi");
    r.push_back(a), phi.push_back(b);
  }
  return make(r, phi, dim, info, {{"dim", dim}}, "table:file=" + path + ",dim=" + std::to_string(dim));
}

Potential parse_table_spec(const std::string& spec, int default_dim) {
  const std::string body = spec.substr(spec.find(':') == std::string::npos ? spec.size() : spec.find(':') + 1);
  std::string file;
  int dim = default_dim;
  std::stringstream ss(body);
  for (std::string item; std::getline(ss, item, ',');) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq), val = eq == std::string::npos ? "" : item.substr(eq + 1);
    double x = 0;
    if (key == "file") file = val;
    else if (key == "dim" && parse_finite_number(val, x) && (x == 2 || x == 3)) dim = static_cast<int>(x);
    else throw InvalidArgument("parse_potential", key, "\"" + val + "\"", "table takes file=PATH and dim=2|3");
  }
  if (file.empty()) throw InvalidArgument("parse_potential", "file", "\"\"", "table needs file=PATH");
  return load_tabulated_potential(file, dim);
}

}  // namespace ktc
