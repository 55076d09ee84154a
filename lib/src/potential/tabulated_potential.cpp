// Tabulated potentials: see ktc/potential/tabulated_potential.hpp.
#include <ktc/potential/tabulated_potential.hpp>

#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <system_error>

namespace ktc {

namespace {

const char* kFn = "tabulated_potential";
const char* kLoad = "load_tabulated_potential";

constexpr std::size_t max_degree = 160;     ///< of the Chebyshev series
constexpr std::size_t max_fit_rows = 4096;  ///< rows in the least squares (ktc/potential/tabulated_potential.hpp)
constexpr std::size_t max_fit_bytes = std::size_t{6} << 20;
static_assert(max_fit_rows * (max_degree + 1) * sizeof(double) <= max_fit_bytes,
              "the least-squares matrix is bounded whatever the table's length");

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
  /// Every second derivative finite (else steps of r too small for the steps of φ overflowed).
  bool finite() const {
    return std::all_of(m_.begin(), m_.end(), [](double m) { return std::isfinite(m); });
  }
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
    if (uniform_) {  // clamped as a double first: no cast of a value past size_t (inv_dx_ may be ∞)
      const double u = (t - x_.front()) * inv_dx_;
      return u >= static_cast<double>(last) ? last : (u > 0 ? static_cast<std::size_t>(u) : 0);
    }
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
  const auto n = static_cast<double>(r.size());
  if (r.size() != phi.size()) throw InvalidArgument(kFn, "phi", format_value(static_cast<double>(phi.size())), "needs one value per r");
  if (r.size() < min_table_rows) throw InvalidArgument(kFn, "points", format_value(n), "a table needs at least 8 points");
  if (r.size() > max_table_rows) throw InvalidArgument(kFn, "points", format_value(n), "a table has at most 100000 points (max_table_rows)");
  if (r.front() != 0) throw InvalidArgument(kFn, "r", format_value(r.front()), "must start at r = 0 (a soft core)");
  double big = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    require_finite(kFn, "r", r[i]);
    require_finite(kFn, "phi", phi[i]);
    if (i > 0 && !(r[i] > r[i - 1]))
      throw InvalidArgument(kFn, "r", format_value(r[i]), "must increase strictly (after r = " + format_value(r[i - 1]) + ")");
    big = std::max(big, std::abs(phi[i]));
  }
  if (big == 0) throw InvalidArgument(kFn, "phi", "0", "is 0 at every r (no interaction to tabulate)");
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

/// The rows of the least squares: all of a table of at most max_fit_rows, else max_fit_rows of
/// them evenly spaced in index, both ends kept.
void fit_rows(const std::vector<double>& r, const std::vector<double>& phi, std::vector<double>& rf, std::vector<double>& pf) {
  if (r.size() <= max_fit_rows) {
    rf = r, pf = phi;
    return;
  }
  rf.clear(), pf.clear();
  for (std::size_t k = 0; k < max_fit_rows; ++k) {
    const std::size_t i = k * (r.size() - 1) / (max_fit_rows - 1);
    rf.push_back(r[i]), pf.push_back(phi[i]);
  }
}

/// max |c − s| at the table points and midpoints, stopping once it exceeds `target`.
double deviation(const ChebyshevSeries& c, const std::vector<double>& r, const Spline& s, double target) {
  double dev = 0;
  for (std::size_t i = 0; i + 1 < r.size() && !(dev > target); ++i)
    for (double t : {r[i], 0.5 * (r[i] + r[i + 1])}) dev = std::max(dev, std::abs(c.value(t) - s.value(t)));
  return dev;
}

/// The smooth representation when one reproduces the table: the lowest Chebyshev degree (4, 6, 9, … up to
/// n/3, 160) whose largest deviation from the spline at the table points and midpoints is within
/// max(4 × the spline's error, 1e-13 max|φ|); empty when none does (rough data: the spline is used).
std::optional<ChebyshevSeries> smooth_fit(const std::vector<double>& r, const std::vector<double>& phi, const Spline& s,
                                      double spline_error, double big, double* deviation_out) {
  const double target = std::max(4 * spline_error, 1e-13 * big);
  std::vector<double> rf, pf;
  fit_rows(r, phi, rf, pf);
  for (std::size_t N = 4; N <= std::min(max_degree, r.size() / 3); N = N * 3 / 2) {
    const ChebyshevSeries c(chebyshev_fit(rf, pf, N), r.back());
    const double dev = deviation(c, r, s, target);
    if (dev <= target) {
      *deviation_out = dev;
      return c;
    }
  }
  return std::nullopt;
}

/// φ and φ′ of the representation finite at every table point and midpoint.
template <class P>
void check_finite(const P& p, const std::vector<double>& r) {
  for (std::size_t i = 0; i + 1 < r.size(); ++i)
    for (double t : {r[i], 0.5 * (r[i] + r[i + 1])})
      if (!std::isfinite(p.phi(t)) || !std::isfinite(p.dphi(t)))
        throw InvalidArgument(kFn, "phi", "the interpolant at r = " + format_value(t),
                              "overflows a double (steps of r too small for the steps of phi)");
}

/// The error of a file, naming it (and the line, when `line` > 0).
InvalidArgument file_error(const std::string& path, std::size_t line, const std::string& why) {
  return InvalidArgument(kLoad, "file", quote_input(path) + (line ? " line " + std::to_string(line) : ""), why);
}

/// The byte that makes `chunk` binary (NUL or a control character other than tab, LF and CR), or nullptr.
const char* binary_byte(const char* chunk, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const auto u = static_cast<unsigned char>(chunk[i]);
    if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f) return chunk + i;
  }
  return nullptr;
}

/// The whole file, read to at most max_table_bytes (+1 to see that there is more).
std::string read_bounded(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw file_error(path, 0, "is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, 0, std::string("cannot be opened") + (errno ? std::string(": ") + std::strerror(errno) : ""));
  std::string text;
  std::vector<char> chunk(std::size_t{1} << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (const char* b = binary_byte(chunk.data(), got)) {
      const auto line = 1 + std::count(text.begin(), text.end(), '\n') + std::count(static_cast<const char*>(chunk.data()), b, '\n');
      char why[96];
      std::snprintf(why, sizeof why, "byte 0x%02x: a binary file, not a text table of r phi", static_cast<unsigned char>(*b));
      throw file_error(path, static_cast<std::size_t>(line), why);
    }
    if (text.size() + got > max_table_bytes)
      throw file_error(path, 0, "is larger than 16 MiB (max_table_bytes = 16777216), the limit of a table file");
    text.append(chunk.data(), got);
  }
  if (in.bad()) throw file_error(path, 0, "cannot be read");
  return text;
}

/// "1 field", "3 fields".
std::string count(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

/// The blank-separated fields of one line.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < line.size();) {
    const std::size_t a = line.find_first_not_of(" \t\r", i);
    if (a == std::string::npos) break;
    const std::size_t b = std::min(line.find_first_of(" \t\r", a), line.size());
    out.push_back(line.substr(a, b - a));
    i = b;
  }
  return out;
}

double field_number(const std::string& path, std::size_t line, const char* name, const std::string& text) {
  double x = 0;
  if (const char* why = number_problem(text, x))
    throw file_error(path, line, std::string(name) + " " + quote_input(text) + " is not a finite number: " + why);
  return x;
}

/// The rows of a table file's text: two numbers per line, r strictly increasing.
void read_table(const std::string& path, const std::string& text, std::vector<double>& r, std::vector<double>& phi) {
  std::size_t line_no = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    start = end + 1, ++line_no;
    const std::vector<std::string> f = fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    if (f.size() != 2)
      throw file_error(path, line_no, "expected two numbers r phi, got " + count(f.size(), "field") + ": " + quote_input(line));
    if (r.size() == max_table_rows)
      throw file_error(path, line_no, "more than 100000 rows (max_table_rows), the limit of a table");
    const double x = field_number(path, line_no, "r", f[0]), y = field_number(path, line_no, "phi", f[1]);
    if (!r.empty() && !(x > r.back()))
      throw file_error(path, line_no, "r = " + format_value(x) + " after r = " + format_value(r.back()) + " (r must increase strictly)");
    r.push_back(x), phi.push_back(y);
  }
  if (r.size() < min_table_rows)
    throw file_error(path, 0, "has " + count(r.size(), "data row") + "; a table needs at least 8");
}

Potential make(const std::vector<double>& r, const std::vector<double>& phi, int dim, TabulatedPotentialInfo* info,
               std::vector<Parameter> params, const std::string& spec) {
  require_dimension(kFn, dim);
  check_table(r, phi);
  auto s = std::make_shared<Spline>(r, phi, 0.0, end_slope(r, phi));
  if (!s->finite())
    throw InvalidArgument(kFn, "phi", "the spline", "overflows a double (steps of r too small for the steps of phi)");
  double big = 0;
  for (double p : phi) big = std::max(big, std::abs(p));
  const double spline_error = interpolation_error(r, phi, *s);
  double dev = 0;
  const std::optional<ChebyshevSeries> c = smooth_fit(r, phi, *s, spline_error, big, &dev);
  bool monotone = true;
  for (std::size_t i = 1; i < phi.size(); ++i) monotone = monotone && phi[i] <= phi[i - 1];
  if (info) {
    info->interpolation_error = spline_error + dev;
    info->max_phi = big;
    info->points = static_cast<int>(r.size());
    info->uniform = s->uniform();
    info->chebyshev_degree = c ? static_cast<int>(c->degree()) : 0;
  }
  if (!std::isfinite(spline_error))
    throw InvalidArgument(kFn, "phi", "the spline's error estimate", "overflows a double (steps of r too small for the steps of phi)");
  if (c) {
    ChebyshevPotential p(*c, dim, monotone, std::move(params), spec);
    check_finite(p, r);
    return p;
  }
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
  UserPotential p(std::move(u));
  check_finite(p, r);
  return p;
}

}  // namespace

Potential tabulated_potential(const std::vector<double>& r, const std::vector<double>& phi, int dim, TabulatedPotentialInfo* info) {
  return make(r, phi, dim, info, {{"dim", dim}, {"points", static_cast<double>(r.size())}, {"range", r.empty() ? 0.0 : r.back()}}, "");
}

Potential load_tabulated_potential(const std::string& path, int dim, TabulatedPotentialInfo* info) {
  std::vector<double> r, phi;
  read_table(path, read_bounded(path), r, phi);
  return make(r, phi, dim, info, {{"dim", dim}}, "table:file=" + path + ",dim=" + std::to_string(dim));
}

std::vector<PotentialInfo> ChebyshevPotential::registry() {
  return {{"table", {}, {{"dim", "space dimension, 2 or 3"}, {"file", "two columns r phi, r from 0 to the range", true}},
           "phi(r) from a two-column file r phi, from r = 0 to the range (phi = 0 there); cubic spline", 0, true,
           [](const SpecValues& v) -> Potential {
             const std::string file = v.text("file");
             if (file.empty()) throw InvalidArgument("parse_potential", "file", "\"\"", "table needs file=PATH");
             return load_tabulated_potential(file, v.dim());
           }}};
}

Potential parse_table_spec(const std::string& spec, int default_dim) {
  if (spec.compare(0, spec.find(':'), "table") != 0)
    throw InvalidArgument("parse_table_spec", "spec", quote_input(spec), "not a table:file=PATH[,dim=D] spec");
  return parse_potential(spec, default_dim);
}

}  // namespace ktc
