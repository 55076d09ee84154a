#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/cross_section_cache.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/dilute/cross_section_table.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/core/quadrature.hpp>

#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace ktc {

// ktc/core/constants.hpp gives Boost.Math's constants as literals (Boost's header is a second of parsing
// in every translation unit): they must be Boost's to the last bit.
static_assert(pi == boost::math::constants::pi<double>(), "ktc::pi is not Boost.Math's");
static_assert(half_pi == boost::math::constants::half_pi<double>(), "ktc::half_pi is not Boost.Math's");
static_assert(root_pi == boost::math::constants::root_pi<double>(), "ktc::root_pi is not Boost.Math's");

std::size_t CollisionIntegralResult::index(int l, int s) const {
  if (l < 1 || l > lmax || s < 1 || s > smax)
    throw InvalidArgument("CollisionIntegralResult::omega", "(l, s)", "(" + std::to_string(l) + ", " + std::to_string(s) + ")",
                          "outside the computed range l ≤ " + std::to_string(lmax) + ", s ≤ " + std::to_string(smax));
  return static_cast<std::size_t>((l - 1) * smax + (s - 1));
}

double reference_diameter(const Potential& p) {
  const double d = p.reference_diameter();
  if (!std::isfinite(d))
    throw InvalidArgument("reference_diameter", "potential", p.name(),
                          "an infinite-range user potential has no reference diameter");
  return d;
}

double hard_sphere_omega(int dim, int l, int s, double T, double sigma, double mass, double boltzmann) {
  static const char* fn = "hard_sphere_omega";
  require_positive(fn, "T", T);
  require_positive(fn, "mass", mass);
  require_positive(fn, "boltzmann", boltzmann);
  if (s < 1) throw InvalidArgument(fn, "s", format_value(s), "must be ≥ 1");
  const double kT = boltzmann * T;
  return std::sqrt(kT / (pi * mass)) * 0.5 * std::tgamma(s + 0.5 * (dim + 1)) *
         hard_sphere_cross_section(dim, l, sigma);
}

OmegaResult collision_integral(const Potential& p, double T, int l, int s, const CollisionOptions& opt) {
  const CollisionIntegralResult c = collision_integrals(p, T, l, s, opt, {{l, s}});
  const double hard = hard_sphere_omega(p.dim(), l, s, T, reference_diameter(p), opt.mass, opt.boltzmann);
  OmegaResult r;
  r.l = l, r.s = s, r.T = T, r.omega = c.omega(l, s), r.omega_error = c.omega_error(l, s), r.omega_star = r.omega / hard;
  r.evaluations = c.evaluations, r.status = c.status;
  return r;
}

namespace {

/// x_max = γ_max²: the Gaussian tail e^{−γ²} γ^{2s+D} past it is below 1e-3 rel_tol of every
/// moment up to smax.
double gamma_squared_max(int smax, int dim, double rel_tol) {
  const double a_max = smax + 0.5 * (dim + 1);
  double x_max = 30;
  while (boost::math::gamma_q(a_max, x_max) > 1e-3 * rel_tol * 1e-3 && x_max < 1e3) x_max += 5;
  return x_max;
}

/// Component layout of the vector quadrature: the controlled (l, s) pairs first (they drive the
/// refinement), then the rest. order[j] = (l − 1)·smax + (s − 1) of component j.
struct ComponentOrder {
  std::vector<std::size_t> order;
  std::size_t controlled = 0;
};
ComponentOrder component_order(const char* fn, int lmax, int smax, const std::vector<OmegaIndex>& controlled) {
  const std::size_t K = static_cast<std::size_t>(lmax * smax);
  ComponentOrder c;
  std::vector<char> taken(K, 0);
  for (const OmegaIndex& ix : controlled) {
    if (ix.l < 1 || ix.l > lmax || ix.s < 1 || ix.s > smax)
      throw InvalidArgument(fn, "controlled", "(" + std::to_string(ix.l) + ", " + std::to_string(ix.s) + ")",
                            "outside l ≤ lmax, s ≤ smax");
    const std::size_t k = static_cast<std::size_t>((ix.l - 1) * smax + (ix.s - 1));
    if (!taken[k]) c.order.push_back(k), taken[k] = 1;
  }
  c.controlled = controlled.empty() ? K : c.order.size();
  for (std::size_t k = 0; k < K; ++k)
    if (!taken[k]) c.order.push_back(k);
  return c;
}

/// Panels in γ between the break points. Q^(l)(E) behaves like |E − E_b|^{3/2} and
/// |E − E_b| ln|E − E_b| at a break, so a panel is mapped quadratically toward a break end
/// (γ = a + (b − a)t²), which makes the half-integer powers smooth. Panel i is the τ-interval
/// [i, i + 1] of one global adaptive quadrature.
enum class PanelEnd { none, low, high };
struct GammaPanel {
  double a, b;
  PanelEnd singular;
};
std::vector<GammaPanel> gamma_panels(const std::vector<double>& E_breaks, double kT, double g_max) {
  std::vector<double> gb;
  for (double Eb : E_breaks) {
    const double g = std::sqrt(Eb / kT);
    if (g > 0 && g < g_max) gb.push_back(g);
  }
  std::vector<GammaPanel> panels;
  double a = 0;
  bool sing_a = false;
  for (std::size_t i = 0; i <= gb.size(); ++i) {
    const double b = i < gb.size() ? gb[i] : g_max;
    const bool sing_b = i < gb.size();
    if (sing_a && sing_b) {
      const double m = 0.5 * (a + b);
      panels.push_back({a, m, PanelEnd::low});
      panels.push_back({m, b, PanelEnd::high});
    } else {
      panels.push_back({a, b, sing_a ? PanelEnd::low : (sing_b ? PanelEnd::high : PanelEnd::none)});
    }
    a = b;
    sing_a = sing_b;
  }
  return panels;
}

/// γ and dγ/dτ at τ (panel ⌊τ⌋, local t = τ − ⌊τ⌋).
void gamma_map(const std::vector<GammaPanel>& panels, double tau, double& g, double& jac) {
  const std::size_t i = std::min(panels.size() - 1, static_cast<std::size_t>(tau));
  const GammaPanel& pn = panels[i];
  const double t = tau - static_cast<double>(i), h = pn.b - pn.a;
  switch (pn.singular) {
    case PanelEnd::low: g = pn.a + h * t * t, jac = 2 * h * t; break;
    case PanelEnd::high: g = pn.b - h * (1 - t) * (1 - t), jac = 2 * h * (1 - t); break;
    case PanelEnd::none: g = pn.a + h * t, jac = h; break;
  }
}

/// Sums the work counters and status of one Q evaluation into the result.
void account(CollisionIntegralResult& out, Status& status, const CrossSectionResult& cs) {
  ++out.cross_sections;
  out.chi_evaluations += cs.chi_evaluations;
  out.evaluations += cs.evaluations;
  status = worst(status, cs.status);
}

/// The final status: cross sections that missed their own target are acceptable when the total
/// error still meets rel_tol, so the decision is taken on the propagated error of each
/// controlled Ω; a budget or root failure stays.
Status final_status(Status nodes, Status quadrature, const CollisionIntegralResult& out, const ComponentOrder& co,
                    double rel_tol) {
  Status status = nodes == Status::max_intervals ? Status::ok : nodes;
  status = worst(status, quadrature);
  for (std::size_t j = 0; j < co.controlled; ++j)
    if (!(out.error[co.order[j]] <= rel_tol * std::abs(out.value[co.order[j]]))) status = worst(status, Status::max_intervals);
  for (double v : out.value)
    if (!std::isfinite(v) || !(v > 0)) status = worst(status, Status::degenerate);
  return status;
}

void validate(const char* fn, double T, int lmax, int smax, const CollisionOptions& opt) {
  require_positive(fn, "T", T);
  require_index(fn, "lmax", lmax, max_cross_section_order);
  require_index(fn, "smax", smax, 30);
  require_relative_tolerance(fn, "opt.rel_tol", opt.rel_tol);
  require_positive(fn, "opt.mass", opt.mass);
  require_positive(fn, "opt.boltzmann", opt.boltzmann);
  if (opt.max_intervals < 1) throw InvalidArgument(fn, "opt.max_intervals", format_value(opt.max_intervals), "must be ≥ 1");
}

/// The cross-section options of a collision-integral call: rel_tol / 10 unless set, its budget.
CrossSectionOptions cross_section_options(const CollisionOptions& opt, WorkBudget* budget) {
  CrossSectionOptions cso = opt.cross_section;
  if (!(cso.rel_tol > 0)) cso.rel_tol = 0.1 * opt.rel_tol;
  cso.budget = budget;
  return cso;
}

}  // namespace

double collision_energy_min(double T, double rel_tol, double boltzmann, int dim) {
  require_positive("collision_energy_min", "T", T);
  require_dimension("collision_energy_min", dim);
  // Below γ_min the weight γ^{2s+D} e^{−γ²} ≤ γ^{2+D} (s ≥ 1) integrates to < 1e-3 rel_tol of
  // the smallest moment: γ_min^{3+D}/(3 + D) ≤ 1e-3 rel_tol Γ((3 + D)/2)/2.
  const double a = 3.0 + dim;
  const double g = std::pow(1e-3 * rel_tol * a * 0.5 * std::tgamma(0.5 * a), 1 / a);
  return g * g * boltzmann * T;
}

double collision_energy_max(double T, int smax, int dim, double rel_tol, double boltzmann) {
  require_positive("collision_energy_max", "T", T);
  return gamma_squared_max(smax, dim, rel_tol) * boltzmann * T;
}

CollisionIntegralResult collision_integrals(const CrossSectionSource& q, double T, int lmax, int smax,
                                       const CollisionOptions& opt, const std::vector<OmegaIndex>& controlled) {
  static const char* fn = "collision_integrals";
  validate(fn, T, lmax, smax, opt);
  const int dim = q.dim();
  if (lmax > q.lmax()) throw InvalidArgument(fn, "lmax", format_value(lmax), "exceeds the cross sections' lmax");
  const double kT = opt.boltzmann * T;
  const double e_lo = collision_energy_min(T, opt.rel_tol, opt.boltzmann, dim);
  const double e_hi = collision_energy_max(T, smax, dim, opt.rel_tol, opt.boltzmann);
  if (e_hi > q.E_max() * (1 + 1e-12) || e_lo < q.E_min() * (1 - 1e-12))
    throw InvalidArgument(fn, "T", format_value(T),
                          "needs cross sections on [" + format_value(e_lo) + ", " + format_value(e_hi) +
                              "], outside the source's [" + format_value(q.E_min()) + ", " + format_value(q.E_max()) + "]");
  CollisionIntegralResult out;
  out.T = T, out.dim = dim, out.lmax = lmax, out.smax = smax;
  const ComponentOrder co = component_order(fn, lmax, smax, controlled);
  const std::size_t K = co.order.size(), S = static_cast<std::size_t>(smax);
  const double x_max = gamma_squared_max(smax, dim, opt.rel_tol);
  const std::vector<GammaPanel> panels = gamma_panels(q.breaks(), kT, std::sqrt(x_max));
  Status nodes = Status::ok;
  std::vector<double> powers(S);
  auto integrand = [&](double tau, double* v) {
    std::fill(v, v + 2 * K, 0.0);
    double g = 0, jac = 0;
    gamma_map(panels, tau, g, jac);
    if (!(g > 0) || jac == 0) return;
    const CrossSectionResult cs = q.at(g * g * kT);
    account(out, nodes, cs);
    double w = jac * std::pow(g, 2 + dim) * std::exp(-g * g);  // γ^{2s+D} e^{−γ²}, s = 1 … smax
    for (std::size_t s = 0; s < S; ++s, w *= g * g) powers[s] = w;
    for (std::size_t j = 0; j < K; ++j) {
      const std::size_t l = co.order[j] / S + 1, s = co.order[j] % S;
      v[j] = powers[s] * cs.Q[l];
      v[K + j] = powers[s] * cs.error[l];
    }
  };
  std::vector<double> br;
  for (std::size_t i = 0; i <= panels.size(); ++i) br.push_back(static_cast<double>(i));
  QuadratureOptions qo;
  qo.abs_tol = 0;
  qo.rel_tol = 0.5 * opt.rel_tol;  // headroom for the propagated cross-section errors
  qo.max_intervals = opt.max_intervals;
  qo.budget = opt.budget;
  const auto r = integrate_vector<21>(integrand, 2 * K, br.data(), br.size(), qo, co.controlled);
  // The tail γ > γ_max, estimated with Q at γ_max (and counted in full as error).
  const CrossSectionResult tail = q.at(std::min(x_max * kT, q.E_max()));
  account(out, nodes, tail);
  const double pref = std::sqrt(kT / (pi * opt.mass));
  out.value.resize(K);
  out.error.resize(K);
  for (std::size_t j = 0; j < K; ++j) {
    const std::size_t k = co.order[j], l = k / S + 1, s = k % S + 1;
    const double t = tail.Q[l] * 0.5 * boost::math::tgamma(static_cast<double>(s) + 0.5 * (dim + 1), x_max);
    out.value[k] = pref * (r[j].value + t);
    out.error[k] = pref * (r[j].error + r[K + j].value + std::abs(t));
  }
  out.status = final_status(nodes, r[0].status, out, co, opt.rel_tol);
  return out;
}

CollisionIntegralResult collision_integrals(const Potential& p, double T, int lmax, int smax, const CollisionOptions& opt,
                                       const std::vector<OmegaIndex>& controlled) {
  validate("collision_integrals", T, lmax, smax, opt);
  WorkBudget own(opt.max_evaluations);
  CollisionOptions o = opt;
  if (!o.budget) o.budget = &own;
  const DirectCrossSections direct(p, lmax, cross_section_options(o, o.budget));
  return collision_integrals(direct, T, lmax, smax, o, controlled);
}

namespace {

/// What tabulate_cross_sections builds: the energy range every T needs and the table's options.
struct TableRequest {
  double e_lo = 0, e_hi = 0;
  CrossSectionTableOptions options;
};

TableRequest table_request(const Potential& p, const std::vector<double>& T, int lmax, int smax,
                           const CollisionOptions& opt, const std::vector<OmegaIndex>& controlled, WorkBudget* budget) {
  static const char* fn = "tabulate_cross_sections";
  if (T.empty()) throw InvalidArgument(fn, "T", "{}", "needs at least one temperature");
  for (double t : T) validate(fn, t, lmax, smax, opt);
  const auto [t_lo, t_hi] = std::minmax_element(T.begin(), T.end());
  TableRequest r;
  CrossSectionTableOptions& to = r.options;
  to.rel_tol = 0.1 * opt.rel_tol;
  to.threads = opt.threads;
  for (const OmegaIndex& c : controlled)
    if (std::find(to.controlled.begin(), to.controlled.end(), c.l) == to.controlled.end()) to.controlled.push_back(c.l);
  if (opt.cross_section.rel_tol > 0) to.cross_section = opt.cross_section;
  to.cross_section.budget = budget;
  r.e_lo = collision_energy_min(*t_lo, opt.rel_tol, opt.boltzmann, p.dim());
  r.e_hi = collision_energy_max(*t_hi, smax, p.dim(), opt.rel_tol, opt.boltzmann);
  return r;
}

}  // namespace

CrossSectionTable tabulate_cross_sections(const Potential& p, const std::vector<double>& T, int lmax, int smax,
                                          const CollisionOptions& opt, const std::vector<OmegaIndex>& controlled,
                                          WorkBudget* budget) {
  const TableRequest r = table_request(p, T, lmax, smax, opt, controlled, budget);
  return CrossSectionTable(p, r.e_lo, r.e_hi, lmax, r.options);
}

std::vector<CollisionIntegralResult> collision_integrals(const Potential& p, const std::vector<double>& T, int lmax,
                                                         int smax, const CollisionOptions& opt,
                                                         const std::vector<OmegaIndex>& controlled) {
  // One temperature needs no table: the direct path (the same digits as the single-T overload).
  if (T.size() == 1) return {collision_integrals(p, T[0], lmax, smax, opt, controlled)};
  WorkBudget own(opt.max_evaluations);
  const TableRequest req = table_request(p, T, lmax, smax, opt, controlled, opt.budget ? opt.budget : &own);
  bool built = false;  // a table from the cache (ktc/dilute/cross_section_cache.hpp) cost this call nothing
  const std::shared_ptr<const CrossSectionTable> table =
      cached_cross_section_table(p, req.e_lo, req.e_hi, lmax, req.options, &built);
  std::vector<CollisionIntegralResult> out(T.size());
  parallel_for(T.size(), opt.threads, [&](std::size_t i) {
    CollisionIntegralResult r = collision_integrals(*table, T[i], lmax, smax, opt, controlled);
    r.cross_sections = built ? table->cross_sections() : 0;
    r.chi_evaluations = built ? table->chi_evaluations() : 0;
    r.evaluations = built ? table->evaluations() : 0;
    r.status = worst(r.status, table->status());
    out[i] = std::move(r);
  });
  return out;
}

CollisionIntegralResult hard_sphere_collision_integrals(int dim, double T, int lmax, int smax, double sigma, double mass,
                                                   double boltzmann) {
  static const char* fn = "hard_sphere_collision_integrals";
  require_dimension(fn, dim);
  if (lmax < 1) throw InvalidArgument(fn, "lmax", format_value(lmax), "must be ≥ 1");
  require_index(fn, "smax", smax, 30);
  require_positive(fn, "sigma", sigma);
  CollisionIntegralResult out;
  out.T = T;
  out.dim = dim;
  out.lmax = lmax;
  out.smax = smax;
  out.value.resize(static_cast<std::size_t>(lmax * smax));
  out.error.assign(out.value.size(), 0.0);
  for (int l = 1; l <= lmax; ++l)
    for (int s = 1; s <= smax; ++s)
      out.value[static_cast<std::size_t>((l - 1) * smax + (s - 1))] = hard_sphere_omega(dim, l, s, T, sigma, mass, boltzmann);
  return out;
}

}  // namespace ktc
