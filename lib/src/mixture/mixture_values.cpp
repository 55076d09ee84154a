// A mixture's collision integrals and transport over a list of temperatures
// (ktc/mixture/mixture_transport.hpp): the unit-mass Ω of each pair potential scaled to each pair,
// the values at an order, and the diffusion coefficients at a pressure (their columns:
// mixture_method.cpp).
#include <ktc/mixture/mixture_transport.hpp>

#include "mixture/mixture_sonine_solves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ktc {

using detail::mixture_sonine::check_order;
using detail::mixture_sonine::nan;

namespace {

CollisionIntegralResult scaled(CollisionIntegralResult r, double factor) {
  for (double& v : r.value) v *= factor;
  for (double& e : r.error) e *= factor;
  return r;
}

/// One pair potential's Ω at every T for particles of mass 1 (reduced mass 1/2): closed form for
/// hard disks and spheres, else one shared cross-section table.
std::vector<CollisionIntegralResult> unit_mass_omega(const Potential& p, const std::vector<double>& T, int lmax,
                                                     int smax, const CollisionOptions& opt,
                                                     const std::vector<OmegaIndex>& idx) {
  if (const auto* hs = std::get_if<HardSphere>(&p.variant())) {
    std::vector<CollisionIntegralResult> out;
    for (double t : T) out.push_back(hard_sphere_collision_integrals(p.dim(), t, lmax, smax, hs->sigma(), 1, opt.boltzmann));
    return out;
  }
  CollisionOptions o = opt;
  o.mass = 1;
  return collision_integrals(p, T, lmax, smax, o, idx);
}

}  // namespace

std::vector<MixtureOmega> mixture_collision_integrals(const Mixture& mix, const std::vector<double>& T, int order,
                                                      const CollisionOptions& opt) {
  static const char* fn = "mixture_collision_integrals";
  check_order(fn, order);
  if (T.empty()) throw InvalidArgument(fn, "T", "empty", "needs at least one temperature");
  for (double t : T) require_positive(fn, "T", t);
  require_relative_tolerance(fn, "opt.rel_tol", opt.rel_tol);  // (the closed-form hard-sphere path checks nothing)
  require_positive(fn, "opt.boltzmann", opt.boltzmann);
  if (opt.max_intervals < 1) throw InvalidArgument(fn, "opt.max_intervals", format_value(opt.max_intervals), "must be ≥ 1");
  const std::vector<OmegaIndex> idx = mixture_omega_indices(mix.dim(), order);
  int lmax = 0, smax = 0;
  for (const OmegaIndex& o : idx) lmax = std::max(lmax, o.l), smax = std::max(smax, o.s);
  WorkBudget own(opt.max_evaluations);
  CollisionOptions o = opt;
  o.budget = opt.budget ? opt.budget : &own;  // one budget for every pair
  const int S = mix.size();
  std::vector<MixtureOmega> out(T.size());
  for (std::size_t t = 0; t < T.size(); ++t) {
    out[t].T = T[t], out[t].dim = mix.dim();
    for (int i = 0; i < S; ++i) out[t].mass.push_back(mix.mass(i));
  }
  // Pairs of one potential (by spec; user potentials are never merged) share their Ω up to the
  // reduced mass: Ω ∝ μ^{−1/2}.
  std::vector<std::pair<std::string, std::vector<CollisionIntegralResult>>> done;
  for (int i = 0; i < S; ++i)
    for (int j = i; j < S; ++j) {
      const Potential& p = mix.pair(i, j);
      const bool shareable = !std::get_if<UserPotential>(&p.variant());
      auto it = std::find_if(done.begin(), done.end(), [&](const auto& d) { return shareable && d.first == p.spec(); });
      if (it == done.end()) {
        done.emplace_back(shareable ? p.spec() : std::string(), unit_mass_omega(p, T, lmax, smax, o, idx));
        it = done.end() - 1;
      }
      const double factor = 1 / std::sqrt(2 * mix.reduced_mass(i, j));
      for (std::size_t t = 0; t < T.size(); ++t) out[t].pairs.push_back(scaled(it->second[t], factor));
    }
  return out;
}

MixtureCoefficientsResult mixture_values(const MixtureTransportResult& r, int order, double rel_tol) {
  MixtureCoefficientsResult v;
  v.T = r.T, v.x = r.x;
  v.cross_sections = r.cross_sections, v.chi_evaluations = r.chi_evaluations, v.evaluations = r.evaluations;
  auto take = [&](const SonineSequenceResult& s) {
    if (s.value.empty()) return SonineValue{nan, nan, 0, true, Status::ok};
    const SonineValue x = sonine_value(s, order, r.stage, rel_tol);
    v.status = worst(v.status, x.status);
    return x;
  };
  v.eta = take(r.eta), v.kappa = take(r.kappa), v.kappa_prime = take(r.kappa_prime);
  for (const auto& s : r.binary_diffusion) v.binary_diffusion.push_back(take(s));
  for (const auto& s : r.fick_diffusion) v.fick_diffusion.push_back(take(s));
  for (const auto& s : r.thermal_diffusion) v.thermal_diffusion.push_back(take(s));
  for (const auto& s : r.thermal_diffusion_ratio) v.thermal_diffusion_ratio.push_back(take(s));
  return v;
}

std::vector<MixtureCoefficientsResult> mixture_transport(const Mixture& mix, const std::vector<double>& T,
                                                         const std::vector<std::vector<double>>& compositions,
                                                         const SonineOrderOptions& so, const CollisionOptions& opt) {
  static const char* fn = "mixture_transport";
  if (so.order != 0) check_order(fn, so.order);
  require_index(fn, "max_order", so.max_order, max_mixture_order);
  require_relative_tolerance(fn, "order_tol", so.order_tol);
  if (compositions.empty()) throw InvalidArgument(fn, "compositions", "empty", "needs at least one composition");
  for (const auto& x : compositions) check_mole_fractions(fn, x, mix.size());
  const int order = so.order == 0 ? so.max_order : so.order;
  const std::vector<MixtureOmega> om = mixture_collision_integrals(mix, T, order, opt);
  std::vector<MixtureCoefficientsResult> out;
  for (const MixtureOmega& o : om)
    for (const auto& x : compositions)
      out.push_back(mixture_values(mixture_transport(o, x, order, so.order_tol, opt.boltzmann), so.order, opt.rel_tol));
  return out;
}

double diffusion_at_pressure(double nD, double T, double pressure, double boltzmann) {
  validate_pressure("diffusion_at_pressure", pressure);
  require_positive("diffusion_at_pressure", "T", T);
  return nD * boltzmann * T / pressure;
}

void validate_pressure(const char* function, double pressure) { require_positive(function, "p", pressure); }

}  // namespace ktc
