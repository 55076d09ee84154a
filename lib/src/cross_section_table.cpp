#include <ktc/collision.hpp>
#include <ktc/constants.hpp>
#include <ktc/cross_section_table.hpp>
#include <ktc/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace ktc {
namespace {

/// Q at each energy, with `threads` workers; each evaluation is independent and deterministic.
std::vector<CrossSections> evaluate_all(const Potential& p, const std::vector<double>& E, int lmax,
                                        const CrossSectionOptions& opt, int threads) {
  std::vector<CrossSections> out(E.size());
  parallel_for(E.size(), threads, [&](std::size_t i) { out[i] = cross_sections(p, E[i], lmax, opt); });
  return out;
}

/// Chebyshev coefficients (halved end terms folded in) from values at the n Lobatto points
/// t_j = cos(πj/(n−1)).
std::vector<double> chebyshev_coefficients(const std::vector<double>& f) {
  const std::size_t n = f.size(), N = n - 1;
  std::vector<double> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double w = (j == 0 || j == N) ? 0.5 : 1.0;
      s += w * f[j] * std::cos(pi * static_cast<double>(j * k % (2 * N)) / static_cast<double>(N));
    }
    c[k] = 2 * s / static_cast<double>(N);
  }
  c[0] *= 0.5;
  c[N] *= 0.5;
  return c;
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

}  // namespace

CrossSectionTable::CrossSectionTable(const Potential& p, double E_min, double E_max, int lmax,
                                     const CrossSectionTableOptions& opt)
    : dim_(p.dim()), lmax_(lmax), e_min_(E_min), e_max_(E_max) {
  static const char* fn = "CrossSectionTable";
  require_positive(fn, "E_min", E_min);
  require_positive(fn, "E_max", E_max);
  if (!(E_max > E_min)) throw InvalidArgument(fn, "E_max", format_value(E_max), "must exceed E_min");
  if (lmax < 1 || lmax > max_cross_section_order)
    throw InvalidArgument(fn, "lmax", format_value(lmax), "must be in [1, " + std::to_string(max_cross_section_order) + "]");
  require_positive(fn, "opt.rel_tol", opt.rel_tol);
  if (opt.threads < 1) throw InvalidArgument(fn, "opt.threads", format_value(opt.threads), "must be ≥ 1");
  std::vector<char> ctrl(static_cast<std::size_t>(lmax), opt.controlled.empty() ? 1 : 0);
  for (int l : opt.controlled) {
    if (l < 1 || l > lmax) throw InvalidArgument(fn, "opt.controlled", format_value(l), "must be in [1, lmax]");
    ctrl[static_cast<std::size_t>(l - 1)] = 1;
  }
  CrossSectionOptions cso = opt.cross_section;
  if (!(cso.rel_tol > 0)) cso.rel_tol = 0.1 * opt.rel_tol;

  // Initial panels: √-panels next to each break (out to a factor 1/2 or 3/2 of E_b), log panels
  // of width ≤ 8 in ln E elsewhere (bisected as needed).
  std::vector<double> breaks;
  for (double b : cross_section_breaks(p))
    if (b > E_min && b < E_max) breaks.push_back(b);
  std::deque<Panel> todo;
  auto add_log = [&](double lo, double hi) {
    if (!(hi > lo)) return;
    const double xl = std::log(lo), xh = std::log(hi);
    const int m = std::max(1, static_cast<int>(std::ceil((xh - xl) / 8.0)));
    for (int i = 0; i < m; ++i) {
      const double a = xl + (xh - xl) * i / m, b = (i + 1 == m) ? xh : xl + (xh - xl) * (i + 1) / m;
      todo.push_back({i == 0 ? lo : std::exp(a), i + 1 == m ? hi : std::exp(b), a, b, 0, 0.0, 0, {}, {}, {}});
    }
  };
  double lo = E_min;
  for (std::size_t i = 0; i <= breaks.size(); ++i) {
    const double hi = i < breaks.size() ? breaks[i] : E_max;
    const bool lo_break = i > 0, hi_break = i < breaks.size();
    double a = lo, b = hi;
    if (lo_break) {
      const double top = std::min(hi_break ? 0.5 * (lo + hi) : hi, 1.5 * lo);
      todo.push_back({lo, top, 0.0, std::sqrt(top - lo), +1, lo, 0, {}, {}, {}});
      a = top;
    }
    if (hi_break) {
      const double bottom = std::max(lo_break ? std::max(a, 0.5 * (lo + hi)) : lo, 0.5 * hi);
      todo.push_back({bottom, hi, -std::sqrt(hi - bottom), 0.0, -1, hi, 0, {}, {}, {}});
      // x = −√(E_b − E) runs upward with E; stored as the negative root so x_lo < x_hi.
      b = bottom;
    }
    add_log(a, b);
    lo = hi;
  }

  // A √-panel at an orbiting onset (not at the soft core's φ(0)).
  const double phi0 = p.phi0();
  auto orbiting_onset = [phi0](const Panel& pn) { return pn.kind != 0 && pn.e_break != phi0; };
  auto energy = [](const Panel& pn, double x) {
    if (pn.kind == 0) return std::exp(x);
    if (pn.kind > 0) return pn.e_break + x * x;
    return pn.e_break - x * x;
  };
  const std::size_t L = static_cast<std::size_t>(lmax);
  std::vector<Panel> done;
  auto node_energies = [&](const Panel& pn, int n, int stride_skip) {
    // Lobatto points j = 0 … n−1; with stride_skip = 2 only the odd j (the new points of a doubling).
    std::vector<double> e;
    for (int j = 0; j < n; ++j) {
      if (stride_skip == 2 && j % 2 == 0) continue;
      const double t = std::cos(pi * j / (n - 1));
      const double x = 0.5 * (pn.x_lo + pn.x_hi) + 0.5 * (pn.x_hi - pn.x_lo) * t;
      double E = energy(pn, x);
      if (j == 0) E = pn.e_hi;
      if (j == n - 1) E = pn.e_lo;
      e.push_back(E);
    }
    return e;
  };
  auto account = [&](const std::vector<CrossSections>& cs) {
    for (const auto& c : cs) {
      ++cross_sections_;
      chi_evaluations_ += c.chi_evaluations;
      evaluations_ += c.evaluations;
      if (c.status == Status::max_iterations || c.status == Status::budget_exhausted) status_ = worst(status_, c.status);
    }
  };
  constexpr int max_points = 65;
  while (!todo.empty()) {
    Panel pn = todo.front();
    todo.pop_front();
    if (static_cast<int>(done.size() + todo.size()) >= opt.max_panels) {
      status_ = worst(status_, Status::max_intervals);
    }
    // 17 points, then 33 reusing them.
    std::vector<CrossSections> v17 = evaluate_all(p, node_energies(pn, 17, 1), lmax, cso, opt.threads);
    account(v17);
    // err[l] is the interpolation part of the error; node_err[l][j] the relative error of the Q
    // value at node j, interpolated between neighbouring nodes at look-up (the Q errors vary by
    // orders of magnitude across a panel next to an orbiting onset).
    std::vector<double> node_err;
    auto fit = [&](const std::vector<CrossSections>& vals, int n, std::vector<double>& coef, std::vector<double>& err,
                   bool& ok) {
      coef.assign(L * static_cast<std::size_t>(n), 0.0);
      err.assign(L, 0.0);
      node_err.assign(L * static_cast<std::size_t>(n), 0.0);
      ok = true;
      for (std::size_t l = 0; l < L; ++l) {
        std::vector<double> f(static_cast<std::size_t>(n));
        double qerr = 0;
        for (int j = 0; j < n; ++j) {
          const CrossSections& c = vals[static_cast<std::size_t>(j)];
          const double q = c.Q[l + 1];
          f[static_cast<std::size_t>(j)] = q > 0 ? std::log(q) : std::log(std::numeric_limits<double>::min());
          const double e = q > 0 ? c.error[l + 1] / q : 1.0;
          node_err[l * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = e;
          qerr = std::max(qerr, e);
        }
        const std::vector<double> c = chebyshev_coefficients(f);
        std::copy(c.begin(), c.end(), coef.begin() + static_cast<std::ptrdiff_t>(l * static_cast<std::size_t>(n)));
        const double tail = 2 * std::max({std::abs(c[static_cast<std::size_t>(n - 1)]) * 2,
                                          std::abs(c[static_cast<std::size_t>(n - 2)]),
                                          std::abs(c[static_cast<std::size_t>(n - 3)])});
        // Next to an orbiting onset the expansion in x = |E − E_b|^{1/2} still carries x² ln x
        // terms (the glory ridge just above it), whose coefficients fall off algebraically: there
        // the truncation error is bounded by the whole upper half of the series.
        double upper = 0;
        for (int k = n / 2; k < n; ++k) upper += std::abs(c[static_cast<std::size_t>(k)]);
        if (ctrl[l]) {
          err[l] = orbiting_onset(pn) ? std::max(tail, upper) : tail;
          // Refining cannot resolve below the noise of the data themselves: accept a tail at the
          // level of the Q errors (which are part of err[l] anyway).
          // (The decision uses the last coefficients: the upper-half bound next to a break stays an
          // honest error estimate but would bisect toward the break without end.)
          if (tail > std::max(opt.rel_tol, 2 * qerr)) ok = false;
        } else {
          // An order that does not drive refinement may converge only algebraically (Q^(1) at a
          // soft core): bound its truncation error by the whole upper half of the series.
          err[l] = std::max(tail, upper);
        }
      }
    };
    std::vector<double> coef, err;
    bool ok;
    fit(v17, 17, coef, err, ok);
    int n = 17;
    std::vector<CrossSections> vals = std::move(v17);
    while (!ok && n < max_points && !exhausted(cso.budget)) {
      const int n2 = 2 * n - 1;
      const std::vector<CrossSections> extra = evaluate_all(p, node_energies(pn, n2, 2), lmax, cso, opt.threads);
      account(extra);
      std::vector<CrossSections> v(static_cast<std::size_t>(n2));
      for (int j = 0; j < n2; ++j)
        v[static_cast<std::size_t>(j)] = (j % 2 == 0) ? vals[static_cast<std::size_t>(j / 2)] : extra[static_cast<std::size_t>(j / 2)];
      vals = std::move(v);
      n = n2;
      fit(vals, n, coef, err, ok);
    }
    const double width = pn.x_hi - pn.x_lo;
    if (!ok && exhausted(cso.budget)) {
      status_ = worst(status_, Status::budget_exhausted);
    } else if (!ok && static_cast<int>(done.size() + todo.size()) + 2 <= opt.max_panels &&
        width > 1e-6 * std::max(std::abs(pn.x_lo), std::abs(pn.x_hi)) && width > 1e-12) {
      const double xm = 0.5 * (pn.x_lo + pn.x_hi), em = energy(pn, xm);
      Panel left = pn, right = pn;
      left.x_hi = xm, left.e_hi = em;
      right.x_lo = xm, right.e_lo = em;
      todo.push_front(right);
      todo.push_front(left);
      continue;
    }
    if (!ok) status_ = worst(status_, Status::max_intervals);
    pn.n = n;
    pn.coef = std::move(coef);
    pn.err = std::move(err);
    pn.node_err = std::move(node_err);
    done.push_back(std::move(pn));
  }
  std::sort(done.begin(), done.end(), [](const Panel& a, const Panel& b) { return a.e_lo < b.e_lo; });
  panels_ = std::move(done);
}

const CrossSectionTable::Panel& CrossSectionTable::find(double E) const {
  if (!(E >= e_min_ && E <= e_max_))
    throw InvalidArgument("CrossSectionTable", "E", format_value(E),
                          "outside the table's range [" + format_value(e_min_) + ", " + format_value(e_max_) + "]");
  auto it = std::upper_bound(panels_.begin(), panels_.end(), E, [](double e, const Panel& p) { return e < p.e_lo; });
  if (it != panels_.begin()) --it;
  return *it;
}

double CrossSectionTable::x_of(const Panel& pn, double E) const {
  if (pn.kind == 0) return std::log(E);
  if (pn.kind > 0) return std::sqrt(std::max(0.0, E - pn.e_break));
  return -std::sqrt(std::max(0.0, pn.e_break - E));
}

void CrossSectionTable::evaluate(double E, double* Q, double* err) const {
  const Panel& pn = find(E);
  const double x = x_of(pn, E);
  const double t = std::clamp((2 * x - pn.x_lo - pn.x_hi) / (pn.x_hi - pn.x_lo), -1.0, 1.0);
  // Lobatto node j sits at t = cos(πj/(n − 1)): the neighbours of t.
  const double jf = std::acos(t) * (pn.n - 1) / pi;
  const std::size_t j0 = std::min(static_cast<std::size_t>(pn.n - 2), static_cast<std::size_t>(jf));
  for (int l = 1; l <= lmax_; ++l) {
    const double q = std::exp(clenshaw(&pn.coef[static_cast<std::size_t>((l - 1) * pn.n)], pn.n, t));
    const double* ne = &pn.node_err[static_cast<std::size_t>((l - 1) * pn.n)];
    Q[l] = q;
    err[l] = q * (pn.err[static_cast<std::size_t>(l - 1)] + std::max(ne[j0], ne[j0 + 1]));
  }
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

}  // namespace ktc
