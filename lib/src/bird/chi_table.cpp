#include <ktc/bird/chi_table.hpp>
#include <ktc/core/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace ktc {

namespace {

/// Lagrange weights of the 4 equally spaced nodes 0, 1, 2, 3 at position u.
inline void lagrange4(double u, double w[4]) {
  const double a = u, b = u - 1, c = u - 2, d = u - 3;
  w[0] = -b * c * d / 6;
  w[1] = a * c * d / 2;
  w[2] = -a * b * d / 2;
  w[3] = a * b * c / 6;
}

constexpr double gap = 1e-6;  // relative half-width of the exact band around φ(0)

}  // namespace

// Energy variables: below φ(0) x = ln(E/(φ(0) − E)) (ln E when cold, −ln(φ(0) − E) at the barrier
// top); above, x = ln(E − φ(0)); without a soft core in range, x = ln E. b = b_max s², s uniform.
double ChiTable::x_of(Side side, double E) const {
  switch (side) {
    case Side::below: return std::log(E / (phi0_ - E));
    case Side::above: return std::log(E - phi0_);
    case Side::whole: break;
  }
  return std::log(E);
}

// b-variable: s = S(β) = (√β + 1 − √(1 − β))/2, β = b/b_max — two square roots, ∝ √β at b → 0 and
// 1 − s ∝ √(1 − β) at b → b_max. Nodes come from the inverse, by bisection, once.
double ChiTable::s_of(double b) const {
  const double beta = std::min(1.0, b / b_max_);
  return 0.5 * (std::sqrt(beta) + 1 - std::sqrt(1 - beta));
}

double ChiTable::b_of(double s) const {
  double lo = 0, hi = 1;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (s_of(mid * b_max_) < s ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * b_max_;
}

double ChiTable::e_of(Side side, double x) const {
  switch (side) {
    case Side::below: return phi0_ / (1 + std::exp(-x));
    case Side::above: return phi0_ + std::exp(x);
    case Side::whole: break;
  }
  return std::exp(x);
}

ChiTable::ChiTable(const Potential& p, double E_min, double E_max, const ChiTableOptions& opt)
    : p_(p), opt_(opt), e_min_(E_min), e_max_(E_max) {
  static const char* fn = "ChiTable";
  require_positive(fn, "E_min", E_min);
  require_positive(fn, "E_max", E_max);
  if (!(E_max > E_min)) throw InvalidArgument(fn, "E_max", format_value(E_max), "must exceed E_min");
  if (!std::isfinite(p.range()))
    throw InvalidArgument(fn, "potential", p.spec(), "needs a finite range (impact parameters uniform over it)");
  if (opt.energy_nodes < 16) throw InvalidArgument(fn, "opt.energy_nodes", format_value(opt.energy_nodes), "must be ≥ 16");
  if (opt.b_nodes < 8) throw InvalidArgument(fn, "opt.b_nodes", format_value(opt.b_nodes), "must be ≥ 8");
  require_relative_tolerance(fn, "chi_table.abs_tol", opt.abs_tol);  // radians: an error of 1 or more is no table
  b_max_ = p.range();
  phi0_ = p.phi0();
  if (p.core() >= p.range()) {  // a pure hard core: χ in closed form
    closed_form_ = true;
    return;
  }
  nb_ = opt.b_nodes;
  db_ = 1.0 / (nb_ - 1);
  layout_grids(E_min, E_max);
  build_evaluations_ = fill_nodes() + check_centres();
}

void ChiTable::layout_grids(double E_min, double E_max) {
  const bool split = std::isfinite(phi0_) && p_.core() == 0 && E_min < phi0_ * (1 - gap) && E_max > phi0_ * (1 + gap);
  auto setup = [&](Grid& g, Side side, double a, double b, int n) {
    g.side = side;
    g.nx = std::max(8, n);
    g.x0 = a;
    g.dx = (b - a) / (g.nx - 1);
    g.v.assign(static_cast<std::size_t>(g.nx * nb_), 0.0);
    g.exact.assign(static_cast<std::size_t>((g.nx - 1) * (nb_ - 1)), 0);
  };
  if (split) {
    gap_lo_ = phi0_ * (1 - gap);
    gap_hi_ = phi0_ * (1 + gap);
    const double a0 = x_of(Side::below, E_min), a1 = x_of(Side::below, gap_lo_);
    const double b0 = x_of(Side::above, gap_hi_), b1 = x_of(Side::above, E_max);
    const int n_lo = static_cast<int>(std::lround(opt_.energy_nodes * (a1 - a0) / (a1 - a0 + b1 - b0)));
    setup(lo_, Side::below, a0, a1, n_lo);
    setup(hi_, Side::above, b0, b1, opt_.energy_nodes - n_lo);
  } else {
    gap_lo_ = gap_hi_ = 0;
    setup(hi_, Side::whole, std::log(E_min), std::log(E_max), opt_.energy_nodes);
  }
}

long ChiTable::fill_nodes() {
  std::vector<double> b_node(static_cast<std::size_t>(nb_));
  for (int j = 0; j < nb_; ++j) b_node[static_cast<std::size_t>(j)] = j == 0 ? 0.0 : j == nb_ - 1 ? b_max_ : b_of(db_ * j);
  long evals = 0;
  for (Grid* g : {&lo_, &hi_}) {
    if (g->nx == 0) continue;
    parallel_for(static_cast<std::size_t>(g->nx), opt_.threads, [&](std::size_t i) {
      const double E = e_of(g->side, g->x0 + g->dx * static_cast<double>(i));
      for (int j = 0; j < nb_; ++j)
        g->v[i * static_cast<std::size_t>(nb_) + static_cast<std::size_t>(j)] = exact_chi(E, b_node[static_cast<std::size_t>(j)]);
    });
    evals += static_cast<long>(g->nx) * nb_;
  }
  return evals;
}

long ChiTable::check_centres() {
  std::vector<double> b_mid(static_cast<std::size_t>(nb_ - 1));
  for (int j = 0; j + 1 < nb_; ++j) b_mid[static_cast<std::size_t>(j)] = b_of(db_ * (j + 0.5));
  double worst = 0;
  long marked = 0, cells = 0;
  for (Grid* g : {&lo_, &hi_}) {
    if (g->nx == 0) continue;
    const std::size_t ncx = static_cast<std::size_t>(g->nx - 1), ncb = static_cast<std::size_t>(nb_ - 1);
    std::vector<double> row_worst(ncx, 0.0);
    std::vector<long> row_marked(ncx, 0);
    parallel_for(ncx, opt_.threads, [&](std::size_t i) {
      const double x = g->x0 + g->dx * (static_cast<double>(i) + 0.5);
      const double E = e_of(g->side, x);
      for (std::size_t j = 0; j < ncb; ++j) {
        const double err = std::abs(interpolate(*g, x, db_ * (static_cast<double>(j) + 0.5)) - exact_chi(E, b_mid[j]));
        if (!(err <= opt_.abs_tol)) {
          g->exact[i * ncb + j] = 1;
          ++row_marked[i];
        } else {
          row_worst[i] = std::max(row_worst[i], err);
        }
      }
    });
    for (std::size_t i = 0; i < ncx; ++i) {
      worst = std::max(worst, row_worst[i]);
      marked += row_marked[i];
    }
    cells += static_cast<long>(ncx * ncb);
  }
  bound_ = 4 * worst;
  exact_fraction_ = cells > 0 ? static_cast<double>(marked) / static_cast<double>(cells) : 0.0;
  return cells;
}

double ChiTable::exact_chi(double E, double b) const {
  if (closed_form_) {
    const double s = p_.range();
    return b < s ? 2 * std::acos(b / s) : 0.0;
  }
  if (b >= b_max_) return 0.0;
  return deflection(p_, E, b, opt_.exact).chi;
}

double ChiTable::interpolate(const Grid& g, double x, double s) const {
  const double fx = (x - g.x0) / g.dx, fb = s / db_;
  const int ix = std::clamp(static_cast<int>(fx) - 1, 0, g.nx - 4);
  const int jb = std::clamp(static_cast<int>(fb) - 1, 0, nb_ - 4);
  double wx[4], wb[4];
  lagrange4(fx - ix, wx);
  lagrange4(fb - jb, wb);
  double sum = 0;
  for (int a = 0; a < 4; ++a) {
    const double* row = &g.v[static_cast<std::size_t>((ix + a) * nb_ + jb)];
    sum += wx[a] * (wb[0] * row[0] + wb[1] * row[1] + wb[2] * row[2] + wb[3] * row[3]);
  }
  return sum;
}

double ChiTable::chi(double E, double b, bool* exact) const {
  b = std::abs(b);
  if (closed_form_) return exact_chi(E, b);
  if (b >= b_max_) return 0.0;
  if (!(E >= e_min_ && E <= e_max_) || (E > gap_lo_ && E < gap_hi_)) {
    if (exact) *exact = true;
    return exact_chi(E, b);
  }
  const Grid& g = E <= gap_lo_ && lo_.nx > 0 ? lo_ : hi_;
  const double x = x_of(g.side, E), s = s_of(b);
  const double fx = (x - g.x0) / g.dx, fb = s / db_;
  const int i = std::clamp(static_cast<int>(fx), 0, g.nx - 2), j = std::clamp(static_cast<int>(fb), 0, nb_ - 2);
  if (g.exact[static_cast<std::size_t>(i * (nb_ - 1) + j)]) {
    if (exact) *exact = true;
    return exact_chi(E, b);
  }
  return interpolate(g, x, s);
}

}  // namespace ktc
