#include <ktc/collision.hpp>
#include <ktc/constants.hpp>
#include <ktc/cross_section_table.hpp>
#include <ktc/parallel.hpp>
#include <ktc/quadrature.hpp>


#include <boost/math/special_functions/gamma.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace ktc {

std::size_t CollisionIntegrals::index(int l, int s) const {
  if (l < 1 || l > lmax || s < 1 || s > smax)
    throw InvalidArgument("CollisionIntegrals::omega", "(l, s)", "(" + std::to_string(l) + ", " + std::to_string(s) + ")",
                          "outside the computed range l ≤ " + std::to_string(lmax) + ", s ≤ " + std::to_string(smax));
  return static_cast<std::size_t>((l - 1) * smax + (s - 1));
}

double reference_diameter(const Potential& p) {
  return std::visit(
      [](const auto& q) -> double {
        using T = std::decay_t<decltype(q)>;
        if constexpr (std::is_same_v<T, HardSphere> || std::is_same_v<T, InversePower> ||
                      std::is_same_v<T, LennardJones>) {
          return q.sigma();
        } else {
          if (!std::isfinite(q.range()))
            throw InvalidArgument("reference_diameter", "potential", q.name(),
                                  "an infinite-range user potential has no reference diameter");
          return q.range();
        }
      },
      p.variant());
}

std::vector<double> cross_section_breaks(const Potential& p) {
  std::vector<double> out;
  if (std::isfinite(p.phi0()) && p.core() == 0) out.push_back(p.phi0());
  const OrbitMaxima m = p.orbit_maxima();  // above F_max no orbiting occurs
  for (int i = 0; i < m.size; ++i)
    if (m.branch[static_cast<std::size_t>(i)].F_max > 0) out.push_back(m.branch[static_cast<std::size_t>(i)].F_max);
  std::sort(out.begin(), out.end());
  return out;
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

namespace {

/// The γ-integrals for any source of cross sections: q_at(E) returns CrossSections at E.
template <class QAt>
CollisionIntegrals gamma_integrals(const char* fn, int dim, const std::vector<double>& E_breaks, double T, int lmax,
                                   int smax, const CollisionOptions& opt, const std::vector<OmegaIndex>& controlled,
                                   QAt&& q_at) {
  const double kT = opt.boltzmann * T;
  CollisionIntegrals out;
  out.T = T;
  out.dim = dim;
  out.lmax = lmax;
  out.smax = smax;
  const std::size_t K = static_cast<std::size_t>(lmax * smax);
  // Component layout: the controlled pairs first (they drive the quadrature), then the rest.
  std::vector<std::size_t> order;  // order[j] = pair index (l−1)·smax + (s−1) of component j
  std::vector<char> taken(K, 0);
  for (const OmegaIndex& c : controlled) {
    if (c.l < 1 || c.l > lmax || c.s < 1 || c.s > smax)
      throw InvalidArgument(fn, "controlled", "(" + std::to_string(c.l) + ", " + std::to_string(c.s) + ")",
                            "outside l ≤ lmax, s ≤ smax");
    const std::size_t k = static_cast<std::size_t>((c.l - 1) * smax + (c.s - 1));
    if (!taken[k]) order.push_back(k), taken[k] = 1;
  }
  const std::size_t n_controlled = controlled.empty() ? K : order.size();
  for (std::size_t k = 0; k < K; ++k)
    if (!taken[k]) order.push_back(k);

  // γ_max: the Gaussian tail past it is below 1e-3 rel_tol of every moment.
  const double a_max = smax + 0.5 * (dim + 1);
  double x_max = 30;
  while (boost::math::gamma_q(a_max, x_max) > 1e-3 * opt.rel_tol * 1e-3 && x_max < 1e3) x_max += 5;
  const double g_max = std::sqrt(x_max);

  // Panels in γ between the break points; Q^(l)(E) behaves like |E − E_b|^{3/2} and
  // |E − E_b| ln|E − E_b| at a break, so panels are mapped quadratically toward break ends
  // (γ = a + (b − a)t²), which makes the half-integer powers smooth. Panel i is the τ-interval
  // [i, i + 1] of one global adaptive quadrature.
  struct Panel {
    double a, b;
    int singular;  // 0 none, −1 at a, +1 at b
  };
  std::vector<double> gb;
  for (double Eb : E_breaks) {
    const double g = std::sqrt(Eb / kT);
    if (g > 0 && g < g_max) gb.push_back(g);
  }
  std::vector<Panel> panels;
  {
    double a = 0;
    bool sing_a = false;
    for (std::size_t i = 0; i <= gb.size(); ++i) {
      const double b = i < gb.size() ? gb[i] : g_max;
      const bool sing_b = i < gb.size();
      if (sing_a && sing_b) {
        const double m = 0.5 * (a + b);
        panels.push_back({a, m, -1});
        panels.push_back({m, b, +1});
      } else {
        panels.push_back({a, b, sing_a ? -1 : (sing_b ? +1 : 0)});
      }
      a = b;
      sing_a = sing_b;
    }
  }
  std::vector<double> br;
  for (std::size_t i = 0; i <= panels.size(); ++i) br.push_back(static_cast<double>(i));
  Status status = Status::ok;
  std::vector<double> powers(static_cast<std::size_t>(smax));
  auto integrand = [&](double tau, double* v) {
    std::fill(v, v + 2 * K, 0.0);
    const std::size_t pi_ = std::min(panels.size() - 1, static_cast<std::size_t>(tau));
    const Panel& pn = panels[pi_];
    const double t = tau - static_cast<double>(pi_), h = pn.b - pn.a;
    double g, jac;
    if (pn.singular < 0) g = pn.a + h * t * t, jac = 2 * h * t;
    else if (pn.singular > 0) g = pn.b - h * (1 - t) * (1 - t), jac = 2 * h * (1 - t);
    else g = pn.a + h * t, jac = h;
    if (!(g > 0) || jac == 0) return;
    const CrossSections cs = q_at(g * g * kT);
    ++out.cross_sections;
    out.chi_evaluations += cs.chi_evaluations;
    out.evaluations += cs.evaluations;
    status = worst(status, cs.status);
    // γ^{2s+D} e^{−γ²}, s = 1 … smax
    double w = jac * std::pow(g, 2 + dim) * std::exp(-g * g);
    for (int s = 1; s <= smax; ++s, w *= g * g) powers[static_cast<std::size_t>(s - 1)] = w;
    for (std::size_t j = 0; j < K; ++j) {
      const std::size_t k = order[j];
      const std::size_t l = k / static_cast<std::size_t>(smax) + 1, s = k % static_cast<std::size_t>(smax);
      v[j] = powers[s] * cs.Q[l];
      v[K + j] = powers[s] * cs.error[l];
    }
  };
  QuadratureOptions qo;
  qo.abs_tol = 0;
  qo.rel_tol = 0.5 * opt.rel_tol;  // headroom for the propagated cross-section errors
  qo.max_intervals = opt.max_intervals;
  qo.budget = opt.budget;
  const auto r = integrate_vector<21>(integrand, 2 * K, br.data(), br.size(), qo, n_controlled);
  status = worst(status, r[0].status);

  // The tail γ > γ_max, estimated with Q at γ_max (and counted in full as error).
  const CrossSections tail = q_at(x_max * kT);
  ++out.cross_sections;
  out.chi_evaluations += tail.chi_evaluations;
  out.evaluations += tail.evaluations;

  const double pref = std::sqrt(kT / (pi * opt.mass));
  out.value.resize(K);
  out.error.resize(K);
  for (std::size_t j = 0; j < K; ++j) {
    const std::size_t k = order[j];
    const std::size_t l = k / static_cast<std::size_t>(smax) + 1, s = k % static_cast<std::size_t>(smax) + 1;
    const double a = static_cast<double>(s) + 0.5 * (dim + 1);
    const double t = tail.Q[l] * 0.5 * boost::math::tgamma(a, x_max);
    out.value[k] = pref * (r[j].value + t);
    out.error[k] = pref * (r[j].error + r[K + j].value + std::abs(t));
  }
  // Cross sections that missed their own target are acceptable when the total error still meets
  // rel_tol: the decision is taken on the propagated error of each controlled Ω.
  if (status == Status::max_intervals) status = Status::ok;
  status = worst(status, r[0].status);
  for (std::size_t j = 0; j < n_controlled; ++j)
    if (!(out.error[order[j]] <= opt.rel_tol * std::abs(out.value[order[j]]))) status = worst(status, Status::max_intervals);
  for (std::size_t k = 0; k < K; ++k)
    if (!std::isfinite(out.value[k]) || !(out.value[k] > 0)) status = worst(status, Status::degenerate);
  out.status = status;
  return out;
}


void validate(const char* fn, double T, int lmax, int smax, const CollisionOptions& opt) {
  require_positive(fn, "T", T);
  if (lmax < 1 || lmax > max_cross_section_order)
    throw InvalidArgument(fn, "lmax", format_value(lmax),
                          "must be in [1, " + std::to_string(max_cross_section_order) + "]");
  if (smax < 1 || smax > 30) throw InvalidArgument(fn, "smax", format_value(smax), "must be in [1, 30]");
  require_positive(fn, "opt.rel_tol", opt.rel_tol);
  require_positive(fn, "opt.mass", opt.mass);
  require_positive(fn, "opt.boltzmann", opt.boltzmann);
  if (opt.max_intervals < 1) throw InvalidArgument(fn, "opt.max_intervals", format_value(opt.max_intervals), "must be ≥ 1");

}

}  // namespace

double collision_energy_min(double T, double rel_tol, double boltzmann, int dim) {
  require_positive("collision_energy_min", "T", T);
  if (dim != 2 && dim != 3) throw InvalidArgument("collision_energy_min", "dim", format_value(dim), "must be 2 or 3");
  // Below γ_min the weight γ^{2s+D} e^{−γ²} ≤ γ^{2+D} (s ≥ 1) integrates to < 1e-3 rel_tol of
  // the smallest moment: γ_min^{3+D}/(3 + D) ≤ 1e-3 rel_tol Γ((3 + D)/2)/2.
  const double a = 3.0 + dim;
  const double g = std::pow(1e-3 * rel_tol * a * 0.5 * std::tgamma(0.5 * a), 1 / a);
  return g * g * boltzmann * T;
}

double collision_energy_max(double T, int smax, int dim, double rel_tol, double boltzmann) {
  require_positive("collision_energy_max", "T", T);
  const double a_max = smax + 0.5 * (dim + 1);
  double x_max = 30;
  while (boost::math::gamma_q(a_max, x_max) > 1e-3 * rel_tol * 1e-3 && x_max < 1e3) x_max += 5;
  return x_max * boltzmann * T;
}

CollisionIntegrals collision_integrals(const Potential& p, double T, int lmax, int smax, const CollisionOptions& opt,
                                       const std::vector<OmegaIndex>& controlled) {
  static const char* fn = "collision_integrals";
  validate(fn, T, lmax, smax, opt);
  WorkBudget own(opt.max_evaluations);
  CollisionOptions o = opt;
  if (!o.budget) o.budget = &own;
  CrossSectionOptions cso = o.cross_section;
  if (!(cso.rel_tol > 0)) cso.rel_tol = 0.1 * o.rel_tol;
  cso.budget = o.budget;
  return gamma_integrals(fn, p.dim(), cross_section_breaks(p), T, lmax, smax, o, controlled,
                         [&](double E) { return cross_sections(p, E, lmax, cso); });
}

CollisionIntegrals collision_integrals(const CrossSectionTable& table, const std::vector<double>& E_breaks, double T,
                                       int lmax, int smax, const CollisionOptions& opt,
                                       const std::vector<OmegaIndex>& controlled) {
  static const char* fn = "collision_integrals(table)";
  validate(fn, T, lmax, smax, opt);
  if (lmax > table.lmax()) throw InvalidArgument(fn, "lmax", format_value(lmax), "exceeds the table's lmax");
  const double e_lo = collision_energy_min(T, opt.rel_tol, opt.boltzmann, table.dim());
  const double e_hi = collision_energy_max(T, smax, table.dim(), opt.rel_tol, opt.boltzmann);
  if (e_lo < table.E_min() * (1 - 1e-12) || e_hi > table.E_max() * (1 + 1e-12))
    throw InvalidArgument(fn, "T", format_value(T),
                          "needs cross sections on [" + format_value(e_lo) + ", " + format_value(e_hi) +
                              "], outside the table's [" + format_value(table.E_min()) + ", " +
                              format_value(table.E_max()) + "]");
  return gamma_integrals(fn, table.dim(), E_breaks, T, lmax, smax, opt, controlled, [&](double E) {
    CrossSections cs;
    cs.lmax = lmax;
    cs.energy = E;
    if (E < table.E_min()) {
      // Below the table (weight < 1e-3 rel_tol): the value at E_min, with 100 % error.
      table.evaluate(table.E_min(), cs.Q.data(), cs.error.data());
      for (int l = 1; l <= lmax; ++l) cs.error[l] = cs.Q[l];
    } else {
      table.evaluate(std::min(E, table.E_max()), cs.Q.data(), cs.error.data());
    }
    return cs;
  });
}

std::vector<CollisionIntegrals> collision_integrals(const Potential& p, const std::vector<double>& T, int lmax, int smax,
                                                    const CollisionOptions& opt,
                                                    const std::vector<OmegaIndex>& controlled, int threads) {
  static const char* fn = "collision_integrals(T list)";
  if (T.empty()) throw InvalidArgument(fn, "T", "{}", "needs at least one temperature");
  for (double t : T) validate(fn, t, lmax, smax, opt);
  const auto [t_lo, t_hi] = std::minmax_element(T.begin(), T.end());
  CrossSectionTableOptions to;
  to.rel_tol = 0.1 * opt.rel_tol;
  to.threads = threads;
  for (const OmegaIndex& c : controlled)
    if (std::find(to.controlled.begin(), to.controlled.end(), c.l) == to.controlled.end()) to.controlled.push_back(c.l);
  if (opt.cross_section.rel_tol > 0) to.cross_section = opt.cross_section;
  WorkBudget own(opt.max_evaluations);
  to.cross_section.budget = opt.budget ? opt.budget : &own;
  const double e_lo = collision_energy_min(*t_lo, opt.rel_tol, opt.boltzmann, p.dim());
  const double e_hi = collision_energy_max(*t_hi, smax, p.dim(), opt.rel_tol, opt.boltzmann);
  const CrossSectionTable table(p, e_lo, e_hi, lmax, to);
  const std::vector<double> breaks = cross_section_breaks(p);
  std::vector<CollisionIntegrals> out(T.size());
  parallel_for(T.size(), threads, [&](std::size_t i) {
    CollisionIntegrals r = collision_integrals(table, breaks, T[i], lmax, smax, opt, controlled);
    r.cross_sections = table.cross_sections();
    r.chi_evaluations = table.chi_evaluations();
    r.evaluations = table.evaluations();
    r.status = worst(r.status, table.status());
    out[i] = std::move(r);
  });
  return out;
}

CollisionIntegrals hard_sphere_collision_integrals(int dim, double T, int lmax, int smax, double sigma, double mass,
                                                   double boltzmann) {
  static const char* fn = "hard_sphere_collision_integrals";
  if (dim != 2 && dim != 3) throw InvalidArgument(fn, "dim", format_value(dim), "must be 2 or 3");
  if (lmax < 1) throw InvalidArgument(fn, "lmax", format_value(lmax), "must be ≥ 1");
  if (smax < 1 || smax > 30) throw InvalidArgument(fn, "smax", format_value(smax), "must be in [1, 30]");
  require_positive(fn, "sigma", sigma);
  CollisionIntegrals out;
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
