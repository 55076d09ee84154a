#include <ktc/export/transport_fit.hpp>

#include <Eigen/QR>

#include "core/enum_names.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace ktc {
namespace {

/// What the fit works in: z(y, T) = Σ c_k x^k with x one of these variables of T.
enum class Variable { T, log_T, inverse_T };

/// Everything a form is: its rule, the linearising change of variable, how its coefficients are
/// read and how its consumer evaluates it. One entry per form, in the enum's order.
struct FormTraits {
  const char* name;
  const char* rule;
  int fixed_count;  ///< 0: free
  Variable variable;
  double (*z)(double y, double T);  ///< the linearised value
  bool log_weights;                 ///< z = ln y: unit weights; else weights 1/z (relative error)
  /// The consumer's coefficients from those of z's polynomial in the variable.
  std::vector<double> (*read)(const std::vector<double>& c);
  /// The consumer's rule: y at T from its coefficients.
  double (*evaluate)(const std::vector<double>& a, double T);
};

double identity(double y, double) { return y; }
double log_y(double y, double) { return std::log(y); }
double sutherland_z(double y, double T) { return std::sqrt(T) / y; }  // = 1/A + (T_s/A)/T
double root_over_sqrt_t(double y, double T) { return std::sqrt(y / std::sqrt(T)); }
double over_sqrt_t(double y, double T) { return y / std::sqrt(T); }
double over_t_3_2(double y, double T) { return y / (T * std::sqrt(T)); }

double polynomial(const std::vector<double>& a, double x) {
  double sum = a.empty() ? 0.0 : a[0], power = 1;
  for (std::size_t k = 1; k < a.size(); ++k) power *= x, sum += a[k] * power;
  return sum;
}

/// The linear interpolation of the table {T_0, y_0, T_1, y_1, …} (T ascending) at T, clipped at its ends.
double table_value(const std::vector<double>& a, double T) {
  const std::size_t n = a.size() / 2;
  if (n == 0) return 0;
  if (T <= a[0]) return a[1];
  for (std::size_t i = 1; i < n; ++i)
    if (T <= a[2 * i]) {
      const double t = (T - a[2 * i - 2]) / (a[2 * i] - a[2 * i - 2]);
      return a[2 * i - 1] + t * (a[2 * i + 1] - a[2 * i - 1]);
    }
  return a[2 * n - 1];
}

std::vector<double> as_fitted(const std::vector<double>& c) { return c; }
std::vector<double> sutherland_read(const std::vector<double>& c) {  // z = 1/A + (T_s/A)/T
  if (!(c[0] > 0)) throw DegenerateFit("fit_transport", "y", "the data", "give a Sutherland fit with A <= 0 (the fit is degenerate)");
  return {1 / c[0], c[1] / c[0]};
}
std::vector<double> power_law_read(const std::vector<double>& c) { return {std::exp(c[0]), c[1]}; }

double power_series(const std::vector<double>& a, double T) { return polynomial(a, T); }
double log_power_series(const std::vector<double>& a, double T) { return std::exp(polynomial(a, std::log(T))); }
double sutherland(const std::vector<double>& a, double T) { return a.at(0) * std::sqrt(T) / (1 + a.at(1) / T); }
double cantera_viscosity(const std::vector<double>& a, double T) {
  const double p = polynomial(a, std::log(T));
  return std::sqrt(T) * p * p;
}
double cantera_conductivity(const std::vector<double>& a, double T) { return std::sqrt(T) * polynomial(a, std::log(T)); }
double cantera_diffusion(const std::vector<double>& a, double T) { return T * std::sqrt(T) * polynomial(a, std::log(T)); }
double power_law(const std::vector<double>& a, double T) { return a.at(0) * std::pow(T, a.at(1)); }

const std::array<FormTraits, static_cast<std::size_t>(FitForm::last) + 1> traits{{
    {"power_series", "y = sum_k a_k T^k", 0, Variable::T, identity, false, as_fitted, power_series},
    {"log_power_series", "y = exp(sum_k a_k (ln T)^k)", 0, Variable::log_T, log_y, true, as_fitted, log_power_series},
    {"sutherland", "y = A sqrt(T)/(1 + Ts/T), coefficients (A, Ts)", 2, Variable::inverse_T, sutherland_z, false,
     sutherland_read, sutherland},
    {"cantera_viscosity", "y = sqrt(T) (sum_k a_k (ln T)^k)^2", 0, Variable::log_T, root_over_sqrt_t, false, as_fitted,
     cantera_viscosity},
    {"cantera_conductivity", "y = sqrt(T) sum_k a_k (ln T)^k", 0, Variable::log_T, over_sqrt_t, false, as_fitted,
     cantera_conductivity},
    {"cantera_diffusion", "y = T^(3/2) sum_k a_k (ln T)^k", 0, Variable::log_T, over_t_3_2, false, as_fitted, cantera_diffusion},
    {"power_law", "y = a T^omega, coefficients (a, omega)", 2, Variable::log_T, log_y, true, power_law_read, power_law},
    {"table", "y linear in T between the table's points (T_i, y_i), constant beyond", 0, Variable::T, identity, false,
     as_fitted, table_value},
}};

const FormTraits& traits_of(FitForm f) { return traits.at(static_cast<std::size_t>(f)); }

/// The fit's variable x(T) and its affine scaling u = (x − shift)/scale onto about [−1, 1]
/// (for T only a scale, so that the coefficients convert without cancellation).
struct Scaling {
  double shift = 0, scale = 1;
};
double variable(Variable v, double T) { return v == Variable::T ? T : v == Variable::log_T ? std::log(T) : 1 / T; }
Scaling scaling(Variable v, const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (v == Variable::T) return {0.0, *hi};
  return {(*hi + *lo) / 2, (*hi - *lo) / 2};
}

/// Σ c_k ((x − s)/w)^k rewritten as Σ a_j x^j.
std::vector<double> unscale(const std::vector<double>& c, Scaling s) {
  const std::size_t n = c.size();
  std::vector<double> a(n, 0.0), binom(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    binom.assign(n, 0.0), binom[0] = 1;  // row k of Pascal's triangle
    for (std::size_t i = 1; i <= k; ++i)
      for (std::size_t j = i; j > 0; --j) binom[j] += binom[j - 1];
    const double ck = c[k] / std::pow(s.scale, static_cast<double>(k));
    for (std::size_t j = 0; j <= k; ++j) a[j] += ck * binom[j] * std::pow(-s.shift, static_cast<double>(k - j));
  }
  return a;
}

/// The weighted least-squares coefficients c_k of z in the scaled variable.
std::vector<double> solve_scaled(const std::vector<double>& u, const std::vector<double>& z, bool log_weights, int n) {
  const auto m = static_cast<Eigen::Index>(u.size());
  Eigen::MatrixXd A(m, n);
  Eigen::VectorXd b(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double w = log_weights ? 1.0 : 1 / std::abs(z[static_cast<std::size_t>(i)]);
    double power = 1;
    for (int k = 0; k < n; ++k) A(i, k) = w * power, power *= u[static_cast<std::size_t>(i)];
    b(i) = w * z[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < n) throw DegenerateFit("fit_transport", "T", std::to_string(u.size()) + " points", "give a rank-deficient basis (the fit is degenerate)");
  const Eigen::VectorXd c = qr.solve(b);
  return {c.data(), c.data() + n};
}

void check_points(const std::vector<double>& T, const std::vector<double>& y, int n) {
  static const char* fn = "fit_transport";
  if (T.size() != y.size()) throw InvalidArgument(fn, "y", std::to_string(y.size()) + " values", "must have as many points as T");
  for (std::size_t i = 0; i < T.size(); ++i) {
    require_positive(fn, "T", T[i]);
    require_positive(fn, "y", y[i]);
  }
  std::vector<double> sorted = T;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw InvalidArgument(fn, "T", format_value(*std::adjacent_find(sorted.begin(), sorted.end())), "appears twice");
  if (T.size() < static_cast<std::size_t>(n))
    throw InvalidArgument(fn, "T", std::to_string(T.size()) + " points", "must be at least the " + std::to_string(n) + " coefficients");
}

}  // namespace

const char* to_string(FitForm f) noexcept { return traits_of(f).name; }
const char* fit_rule(FitForm f) noexcept { return traits_of(f).rule; }

FitForm fit_form_from_string(const std::string& name) {
  std::vector<FitForm> all;
  for (std::size_t i = 0; i < traits.size(); ++i) all.push_back(static_cast<FitForm>(i));
  return detail::enum_from_string("fit_form_from_string", name, all);
}
int fixed_coefficient_count(FitForm f) noexcept { return traits_of(f).fixed_count; }

double evaluate_fit(FitForm form, const std::vector<double>& a, double T) { return traits_of(form).evaluate(a, T); }

TransportFitResult measure_fit(FitForm form, std::vector<double> coefficients, const std::vector<double>& T,
                               const std::vector<double>& y) {
  check_points(T, y, 1);
  TransportFitResult out;
  out.form = form;
  out.coefficients = std::move(coefficients);
  out.points = out.checked_points = static_cast<int>(T.size());
  out.T_min = *std::min_element(T.begin(), T.end());
  out.T_max = *std::max_element(T.begin(), T.end());
  for (std::size_t i = 0; i < T.size(); ++i) {
    double e = std::abs(evaluate_fit(out, T[i]) / y[i] - 1);
    if (!std::isfinite(e)) e = std::numeric_limits<double>::infinity();  // an overflow is the worst error
    if (i == 0 || e > out.max_rel_error) out.max_rel_error = e, out.T_at_max_error = T[i];
  }
  return out;
}

TransportFitResult fit_transport(FitForm form, const std::vector<double>& T, const std::vector<double>& y, int n) {
  const FormTraits& f = traits_of(form);
  if (form == FitForm::table) throw InvalidArgument("fit_transport", "form", "table", "is written, not fitted (measure_fit gives a table's error)");
  if (n == 0 && f.fixed_count) n = f.fixed_count;
  if (f.fixed_count ? n != f.fixed_count : (n < 1 || n > max_fit_coefficients))
    throw InvalidArgument("fit_transport", "coefficients", std::to_string(n),
                          f.fixed_count ? "must be " + std::to_string(f.fixed_count) + " for " + f.name
                                        : "must be in 1 … " + std::to_string(max_fit_coefficients));
  check_points(T, y, n);
  std::vector<double> x(T.size()), z(T.size());
  for (std::size_t i = 0; i < T.size(); ++i) x[i] = variable(f.variable, T[i]), z[i] = f.z(y[i], T[i]);
  const Scaling s = scaling(f.variable, x);
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) u[i] = (x[i] - s.shift) / s.scale;
  return measure_fit(form, f.read(unscale(solve_scaled(u, z, f.log_weights, n), s)), T, y);
}

}  // namespace ktc
