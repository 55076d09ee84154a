#include <ktc/core/constants.hpp>
#include <ktc/dilute/cross_section_table.hpp>
#include <ktc/core/parallel.hpp>

#include "dilute/table_truncation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

namespace ktc {
namespace {

using Panel = detail::TablePanel;
using detail::chebyshev_coefficients;
using detail::TruncationError;
using detail::truncation_error;
constexpr int first_points = 17, max_points = 65;

/// Q at each energy, with `threads` workers; each evaluation is independent and deterministic.
std::vector<CrossSectionResult> evaluate_all(const Potential& p, const std::vector<double>& E, int lmax,
                                        const CrossSectionOptions& opt, int threads) {
  std::vector<CrossSectionResult> out(E.size());
  parallel_for(E.size(), threads, [&](std::size_t i) { out[i] = cross_sections(p, E[i], lmax, opt); });
  return out;
}

double clenshaw(const double* c, int n, double t) {
  double b1 = 0, b2 = 0;
  for (int k = n - 1; k >= 1; --k) {
    const double b0 = 2 * t * b1 - b2 + c[k];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

double energy_of(const Panel& pn, double x) {
  switch (pn.variable) {
    case PanelVariable::log_energy: return std::exp(x);
    case PanelVariable::above_break: return pn.e_break + x * x;
    case PanelVariable::below_break: return pn.e_break - x * x;
  }
  return x;
}

double variable_of(const Panel& pn, double E) {
  switch (pn.variable) {
    case PanelVariable::log_energy: return std::log(E);
    case PanelVariable::above_break: return std::sqrt(std::max(0.0, E - pn.e_break));
    case PanelVariable::below_break: return -std::sqrt(std::max(0.0, pn.e_break - E));
  }
  return E;
}

Panel make_panel(double e_lo, double e_hi, double x_lo, double x_hi, PanelVariable v, double e_break) {
  Panel pn;
  pn.e_lo = e_lo, pn.e_hi = e_hi, pn.x_lo = x_lo, pn.x_hi = x_hi, pn.variable = v, pn.e_break = e_break;
  return pn;
}

/// Initial panels: √-panels next to each break (out to a factor 1/2 or 3/2 of E_b), log panels of
/// width ≤ 8 in ln E elsewhere (bisected as needed).
std::deque<Panel> initial_panels(double E_min, double E_max, const std::vector<double>& breaks) {
  std::deque<Panel> todo;
  auto add_log = [&](double lo, double hi) {
    if (!(hi > lo)) return;
    const double xl = std::log(lo), xh = std::log(hi);
    const int m = std::max(1, static_cast<int>(std::ceil((xh - xl) / 8.0)));
    for (int i = 0; i < m; ++i) {
      const double a = xl + (xh - xl) * i / m, b = (i + 1 == m) ? xh : xl + (xh - xl) * (i + 1) / m;
      todo.push_back(make_panel(i == 0 ? lo : std::exp(a), i + 1 == m ? hi : std::exp(b), a, b,
                                PanelVariable::log_energy, 0.0));
    }
  };
  std::vector<double> inside;
  for (double b : breaks)
    if (b > E_min && b < E_max) inside.push_back(b);
  double lo = E_min;
  for (std::size_t i = 0; i <= inside.size(); ++i) {
    const double hi = i < inside.size() ? inside[i] : E_max;
    const bool lo_break = i > 0, hi_break = i < inside.size();
    double a = lo, b = hi;
    if (lo_break) {
      const double top = std::min(hi_break ? 0.5 * (lo + hi) : hi, 1.5 * lo);
      todo.push_back(make_panel(lo, top, 0.0, std::sqrt(top - lo), PanelVariable::above_break, lo));
      a = top;
    }
    if (hi_break) {
      const double bottom = std::max(lo_break ? std::max(a, 0.5 * (lo + hi)) : lo, 0.5 * hi);
      todo.push_back(make_panel(bottom, hi, -std::sqrt(hi - bottom), 0.0, PanelVariable::below_break, hi));
      b = bottom;
    }
    add_log(a, b);
    lo = hi;
  }
  return todo;
}

/// Lobatto points j = 0 … n−1 of a panel as energies; with `only_new` only the odd j (the points a
/// doubling adds).
std::vector<double> node_energies(const Panel& pn, int n, bool only_new) {
  std::vector<double> e;
  for (int j = 0; j < n; ++j) {
    if (only_new && j % 2 == 0) continue;
    const double t = std::cos(pi * j / (n - 1));
    double E = energy_of(pn, 0.5 * (pn.x_lo + pn.x_hi) + 0.5 * (pn.x_hi - pn.x_lo) * t);
    if (j == 0) E = pn.e_hi;
    if (j == n - 1) E = pn.e_lo;
    e.push_back(E);
  }
  return e;
}

/// The interpolation of one panel from its node values, and whether it meets the target.
/// `noise_limited`: a controlled order's tail missed the target but was accepted at the level of
/// its nodes' own errors (more points cannot resolve it; a narrower panel may, see grade_onset).
struct PanelFit {
  std::vector<double> coef, err, node_error;
  bool ok = true, noise_limited = false;
};

PanelFit fit_panel(const std::vector<CrossSectionResult>& vals, const std::vector<char>& ctrl, bool at_orbiting_onset,
                   double rel_tol) {
  const std::size_t L = ctrl.size(), n = vals.size();
  PanelFit fit;
  fit.coef.assign(L * n, 0.0);
  fit.err.assign(L, 0.0);
  fit.node_error.assign(L * n, 0.0);
  for (std::size_t l = 0; l < L; ++l) {
    std::vector<double> f(n);
    double coefficient_noise = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double q = vals[j].Q[l + 1];
      f[j] = q > 0 ? std::log(q) : std::log(std::numeric_limits<double>::min());
      const double e = q > 0 ? vals[j].error[l + 1] / q : 1.0;
      fit.node_error[l * n + j] = e;
      coefficient_noise += (j == 0 || j + 1 == n ? 1.0 : 2.0) * e / static_cast<double>(n - 1);
    }
    const std::vector<double> c = chebyshev_coefficients(f);
    std::copy(c.begin(), c.end(), fit.coef.begin() + static_cast<std::ptrdiff_t>(l * n));
    const TruncationError te = truncation_error(c, ctrl[l] != 0, at_orbiting_onset);
    fit.err[l] = te.value;
    // Refining cannot resolve below the noise of the data themselves: accept a tail at the level
    // the Q errors put into the coefficients, (2/N) Σ_j w_j δ_j (the Lobatto weights w_j; these
    // errors are part of the error anyway). Not the largest node error: one noisy node next to
    // an orbiting onset (~1e-7 there) would pass a tail a hundred times the target.
    if (ctrl[l] && te.decides > std::max(rel_tol, 2 * coefficient_noise)) fit.ok = false;
    if (ctrl[l] && te.decides > rel_tol) fit.noise_limited = true;
  }
  return fit;
}

/// Whether a panel met its target, and whether only its nodes' noise let it (PanelFit).
struct FitOutcome {
  bool ok, noise_limited;
};

/// Builds the table's panels: fit 17 points, double to 33 and 65 (reusing the points) while the
/// fit misses its target, then bisect the panel; stop refining when the budget is spent.
class TableBuilder {
 public:
  TableBuilder(const Potential& p, int lmax, std::vector<char> ctrl, const CrossSectionOptions& cso,
               const CrossSectionTableOptions& opt)
      : p_(p), lmax_(lmax), ctrl_(std::move(ctrl)), cso_(cso), opt_(opt), phi0_(p.phi0()) {}

  std::vector<Panel> run(std::deque<Panel> todo) {
    std::vector<Panel> done;
    while (!todo.empty()) {
      Panel pn = todo.front();
      todo.pop_front();
      if (static_cast<int>(done.size() + todo.size()) >= opt_.max_panels) status = worst(status, Status::max_intervals);
      const FitOutcome fit = interpolate(pn);
      const bool ok = fit.ok && !(fit.noise_limited && grade_onset(pn, done.size() + todo.size()));
      if (!ok && exhausted(cso_.budget)) {
        status = worst(status, Status::budget_exhausted);
      } else if (!ok && can_split(pn, done.size() + todo.size())) {
        const double xm = 0.5 * (pn.x_lo + pn.x_hi), em = energy_of(pn, xm);
        Panel left = pn, right = pn;
        left.x_hi = xm, left.e_hi = em;
        right.x_lo = xm, right.e_lo = em;
        todo.push_front(right);
        todo.push_front(left);
        continue;
      } else if (!ok) {
        status = worst(status, Status::max_intervals);
      }
      done.push_back(std::move(pn));
    }
    std::sort(done.begin(), done.end(), [](const Panel& a, const Panel& b) { return a.e_lo < b.e_lo; });
    return done;
  }

  long cross_sections = 0, chi_evaluations = 0, evaluations = 0;
  Status status = Status::ok;

 private:
  /// Fits pn at 17, 33, 65 points; fills its coefficients and errors; returns whether it met the target.
  FitOutcome interpolate(Panel& pn) {
    const bool onset = pn.variable != PanelVariable::log_energy && pn.e_break != phi0_;
    std::vector<CrossSectionResult> vals = evaluate(node_energies(pn, first_points, false));
    PanelFit fit = fit_panel(vals, ctrl_, onset, opt_.rel_tol);
    int n = first_points;
    while (!fit.ok && n < max_points && !exhausted(cso_.budget)) {
      const int n2 = 2 * n - 1;
      const std::vector<CrossSectionResult> extra = evaluate(node_energies(pn, n2, true));
      std::vector<CrossSectionResult> v(static_cast<std::size_t>(n2));
      for (int j = 0; j < n2; ++j)
        v[static_cast<std::size_t>(j)] = (j % 2 == 0) ? vals[static_cast<std::size_t>(j / 2)] : extra[static_cast<std::size_t>(j / 2)];
      vals = std::move(v);
      n = n2;
      fit = fit_panel(vals, ctrl_, onset, opt_.rel_tol);
    }
    pn.n = n;
    pn.coef = std::move(fit.coef);
    pn.err = std::move(fit.err);
    pn.node_error = std::move(fit.node_error);
    return {fit.ok, fit.noise_limited};
  }

  /// Grading toward an orbiting onset: just below it the Q values' own error estimates grow a
  /// thousandfold (1e-8 at E = (1 − 3e-6) E_b for Lennard-Jones, where they are right to 5e-12),
  /// so the noise floor of fit_panel accepts a panel whose tail missed the target, and the whole
  /// panel then carries the algebraic bound (2.3e-9 on [E_b/2, E_b] at a 1e-11 target). Such a
  /// panel is bisected while that error times its share of the energy scale, ΔE/E_b, exceeds the
  /// target: the far part's nodes are clean and converge, and the part left next to the onset
  /// shrinks fourfold in E per cut, so the loop ends after a few cuts.
  bool grade_onset(const Panel& pn, std::size_t panels) const {
    if (pn.variable == PanelVariable::log_energy || pn.e_break == phi0_) return false;
    double err = 0;
    for (std::size_t l = 0; l < ctrl_.size(); ++l)
      if (ctrl_[l]) err = std::max(err, pn.err[l]);
    return err * (pn.e_hi - pn.e_lo) / pn.e_break > opt_.rel_tol && can_split(pn, panels);
  }

  /// Whether a panel may still be bisected: within the panel budget and wider than what x can
  /// resolve — judged in units-free terms, so that a potential in SI and in reduced units is cut
  /// into the same panels (an absolute floor on x once stopped SI tables ~10⁻¹¹ J^{1/2} wide:
  /// argon's table ended max_intervals in SI and ok in reduced units). ln E: a relative energy
  /// width of 10⁻⁶; √|E − E_b|: 10⁻⁶ of x and 10⁻¹² of √E_b.
  bool can_split(const Panel& pn, std::size_t panels) const {
    const double width = pn.x_hi - pn.x_lo;
    const bool resolvable = pn.variable == PanelVariable::log_energy
                                ? width > 1e-6
                                : width > 1e-6 * std::max(std::abs(pn.x_lo), std::abs(pn.x_hi)) &&
                                      width > 1e-12 * std::sqrt(std::abs(pn.e_break));
    return static_cast<int>(panels) + 2 <= opt_.max_panels && resolvable;
  }

  std::vector<CrossSectionResult> evaluate(const std::vector<double>& E) {
    std::vector<CrossSectionResult> cs = evaluate_all(p_, E, lmax_, cso_, opt_.threads);
    for (const auto& c : cs) {
      ++cross_sections;
      chi_evaluations += c.chi_evaluations;
      evaluations += c.evaluations;
      if (c.status == Status::max_iterations || c.status == Status::budget_exhausted) status = worst(status, c.status);
    }
    return cs;
  }

  const Potential& p_;
  int lmax_;
  std::vector<char> ctrl_;
  CrossSectionOptions cso_;
  const CrossSectionTableOptions& opt_;
  double phi0_;
};

}  // namespace

CrossSectionTable::CrossSectionTable(const Potential& p, double E_min, double E_max, int lmax,
                                     const CrossSectionTableOptions& opt)
    : dim_(p.dim()), lmax_(lmax), e_min_(E_min), e_max_(E_max), breaks_(cross_section_breaks(p)) {
  static const char* fn = "CrossSectionTable";
  require_positive(fn, "E_min", E_min);
  require_positive(fn, "E_max", E_max);
  if (!(E_max > E_min)) throw InvalidArgument(fn, "E_max", format_value(E_max), "must exceed E_min");
  require_index(fn, "lmax", lmax, max_cross_section_order);
  require_relative_tolerance(fn, "opt.rel_tol", opt.rel_tol);
  if (opt.threads < 1) throw InvalidArgument(fn, "opt.threads", format_value(opt.threads), "must be ≥ 1");
  std::vector<char> ctrl(static_cast<std::size_t>(lmax), opt.controlled.empty() ? 1 : 0);
  for (int l : opt.controlled) {
    if (l < 1 || l > lmax) throw InvalidArgument(fn, "opt.controlled", format_value(l), "must be in [1, lmax]");
    ctrl[static_cast<std::size_t>(l - 1)] = 1;
  }
  CrossSectionOptions cso = opt.cross_section;
  if (!(cso.rel_tol > 0)) cso.rel_tol = 0.1 * opt.rel_tol;
  TableBuilder builder(p, lmax, std::move(ctrl), cso, opt);
  panels_ = builder.run(initial_panels(E_min, E_max, breaks_));
  cross_sections_ = builder.cross_sections;
  chi_evaluations_ = builder.chi_evaluations;
  evaluations_ = builder.evaluations;
  status_ = builder.status;
}

const CrossSectionTable::Panel& CrossSectionTable::find(double E) const {
  if (!(E >= e_min_ && E <= e_max_))
    throw InvalidArgument("CrossSectionTable", "E", format_value(E),
                          "outside the table's range [" + format_value(e_min_) + ", " + format_value(e_max_) + "]");
  auto it = std::upper_bound(panels_.begin(), panels_.end(), E, [](double e, const Panel& p) { return e < p.e_lo; });
  if (it != panels_.begin()) --it;
  return *it;
}

void CrossSectionTable::evaluate(double E, double* Q, double* err) const {
  const Panel& pn = find(E);
  const double x = variable_of(pn, E);
  const double t = std::clamp((2 * x - pn.x_lo - pn.x_hi) / (pn.x_hi - pn.x_lo), -1.0, 1.0);
  // Lobatto node j sits at t = cos(πj/(n − 1)): the neighbours of t.
  const double jf = std::acos(t) * (pn.n - 1) / pi;
  const std::size_t j0 = std::min(static_cast<std::size_t>(pn.n - 2), static_cast<std::size_t>(jf));
  for (int l = 1; l <= lmax_; ++l) {
    const double q = std::exp(clenshaw(&pn.coef[static_cast<std::size_t>((l - 1) * pn.n)], pn.n, t));
    const double* ne = &pn.node_error[static_cast<std::size_t>((l - 1) * pn.n)];
    Q[l] = q;
    err[l] = q * (pn.err[static_cast<std::size_t>(l - 1)] + std::max(ne[j0], ne[j0 + 1]));
  }
}

CrossSectionResult CrossSectionTable::at(double E) const {
  CrossSectionResult cs;
  cs.lmax = lmax_;
  cs.energy = E;
  if (E < e_min_) {
    evaluate(e_min_, cs.Q.data(), cs.error.data());
    for (int l = 1; l <= lmax_; ++l) cs.error[static_cast<std::size_t>(l)] = cs.Q[static_cast<std::size_t>(l)];
  } else {
    evaluate(E, cs.Q.data(), cs.error.data());
  }
  return cs;
}

double CrossSectionTable::Q(int l, double E) const {
  if (l < 1 || l > lmax_) throw InvalidArgument("CrossSectionTable::Q", "l", format_value(l), "outside [1, lmax]");
  double q[max_cross_section_order + 1], e[max_cross_section_order + 1];
  evaluate(E, q, e);
  return q[l];
}

double CrossSectionTable::error(int l, double E) const {
  if (l < 1 || l > lmax_) throw InvalidArgument("CrossSectionTable::error", "l", format_value(l), "outside [1, lmax]");
  double q[max_cross_section_order + 1], e[max_cross_section_order + 1];
  evaluate(E, q, e);
  return e[l];
}

std::size_t CrossSectionTable::bytes() const {
  std::size_t n = sizeof *this + breaks_.capacity() * sizeof(double);
  for (const Panel& p : panels_)
    n += sizeof p + (p.coef.capacity() + p.err.capacity() + p.node_error.capacity()) * sizeof(double);
  return n;
}

}  // namespace ktc
