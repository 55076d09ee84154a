// Enskog's η and κ of a hard-body mixture at Sonine order N: see ktc/dense/enskog_mixture.hpp.
#include <ktc/dense/enskog_mixture.hpp>

#include <ktc/dilute/collision.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/mixture/mixture_transport.hpp>

#include "mixture/mixture_solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ktc {

namespace {

constexpr const char* fn = "enskog_mixture_transport";

/// The hard bodies' state, with the pair quantities the formulas use.
struct HardState {
  int D = 0;
  std::size_t S = 0;
  std::vector<double> sigma, mass, n, x, chi;
  double T = 0, k = 1, B = 0;
  double s(std::size_t i, std::size_t j) const { return 0.5 * (sigma[i] + sigma[j]); }
  double b(std::size_t i, std::size_t j) const { return B * std::pow(s(i, j), D); }
  double mu(std::size_t i, std::size_t j) const { return mass[i] * mass[j] / (mass[i] + mass[j]); }
  double M(std::size_t i, std::size_t j) const { return mass[i] / (mass[i] + mass[j]); }  ///< M_ij
  double g(std::size_t i, std::size_t j) const { return chi[i * S + j]; }
};

void check_sizes(const std::vector<double>& sigma, const std::vector<double>& mass, const std::vector<double>& n,
                 const std::vector<double>& chi) {
  const std::size_t S = sigma.size();
  if (S == 0 || mass.size() != S || n.size() != S)
    throw InvalidArgument(fn, "sigma, mass, n", std::to_string(S) + ", " + std::to_string(mass.size()) + ", " +
                          std::to_string(n.size()) + " values", "must be one of each per species");
  if (!chi.empty() && chi.size() != S * S)
    throw InvalidArgument(fn, "chi", std::to_string(chi.size()) + " values", "must be S × S = " + std::to_string(S * S));
}

HardState hard_state(int dim, const std::vector<double>& sigma, const std::vector<double>& mass, const std::vector<double>& n,
                     double T, double boltzmann, const std::vector<double>& chi) {
  require_dimension(fn, dim);
  check_sizes(sigma, mass, n, chi);
  for (double m : mass) require_positive(fn, "mass", m);
  require_positive(fn, "T", T);
  require_positive(fn, "boltzmann", boltzmann);
  HardState h{dim, sigma.size(), sigma, mass, n, {}, {}, T, boltzmann, dim == 2 ? pi / 2 : 2 * pi / 3};
  h.chi = chi.empty() ? mixture_contact_values(dim, sigma, n) : chi;  // (checks σ and n)
  for (double v : n) require_nonnegative(fn, "n", v);
  double total = 0;
  for (double v : n) total += v;
  if (!(total > 0)) throw InvalidArgument(fn, "n", "all zero", "needs a positive density");
  for (double v : n) h.x.push_back(v / total);
  for (std::size_t i = 0; i < h.S; ++i) {
    require_positive(fn, "sigma", sigma[i]);
    for (std::size_t j = 0; j < h.S; ++j) {
      require_positive(fn, "chi", h.g(i, j));
      if (h.g(i, j) != h.g(j, i)) throw InvalidArgument(fn, "chi", format_value(h.g(i, j)), "must be symmetric");
    }
  }
  return h;
}

/// The dilute pairs' Ω (closed form) times χ_ij: the Enskog collision operator's.
MixtureOmega enskog_omega(const HardState& h, int order) {
  int lmax = 0, smax = 0;
  for (const OmegaIndex& o : mixture_omega_indices(h.D, order)) lmax = std::max(lmax, o.l), smax = std::max(smax, o.s);
  MixtureOmega om;
  om.T = h.T, om.dim = h.D, om.mass = h.mass;
  for (std::size_t i = 0; i < h.S; ++i)
    for (std::size_t j = i; j < h.S; ++j) {
      CollisionIntegralResult r = hard_sphere_collision_integrals(h.D, h.T, lmax, smax, h.s(i, j), 2 * h.mu(i, j), h.k);
      for (double& v : r.value) v *= h.g(i, j);
      for (double& e : r.error) e *= h.g(i, j);
      om.pairs.push_back(r);
    }
  return om;
}

/// K_i^η and K_i^κ.
void k_factors(const HardState& h, std::vector<double>& K_eta, std::vector<double>& K_kappa) {
  for (std::size_t i = 0; i < h.S; ++i) {
    double e = 0, c = 0;
    for (std::size_t j = 0; j < h.S; ++j) {
      const double w = h.n[j] * h.b(i, j) * h.g(i, j);
      e += w * h.M(j, i), c += w * h.M(i, j) * h.M(j, i);
    }
    K_eta.push_back(1 + 4 * e / (h.D + 2));
    K_kappa.push_back(1 + 12 * c / (h.D + 2));
  }
}

/// η_c and κ_c: the collisional transfer of the local Maxwellian.
void maxwellian_parts(const HardState& h, double& eta_c, double& kappa_c) {
  double e = 0, c = 0;
  for (std::size_t i = 0; i < h.S; ++i)
    for (std::size_t j = 0; j < h.S; ++j) {
      const double t = h.n[i] * h.n[j] * h.g(i, j) * std::pow(h.s(i, j), h.D + 1) * std::sqrt(2 * pi * h.mu(i, j) * h.k * h.T);
      e += t, c += t / (h.mass[i] + h.mass[j]);
    }
  eta_c = 2 * h.B / ((h.D + 2) * pi) * e;
  kappa_c = 2 * h.B / pi * h.k * c;
}

void add(SonineSequenceResult& s, double part) {
  for (std::size_t i = 0; i < s.value.size(); ++i) {
    s.value[i] += part;
    s.error[i] += 4 * std::numeric_limits<double>::epsilon() * std::abs(part);
  }
}

}  // namespace

HardMixtureTransportResult enskog_mixture_transport(int dim, const std::vector<double>& sigma,
                                                    const std::vector<double>& mass, const std::vector<double>& n,
                                                    double T, int order, double boltzmann,
                                                    const std::vector<double>& chi, double order_tol) {
  require_index(fn, "order", order, max_mixture_order);
  require_relative_tolerance(fn, "order_tol", order_tol);
  const HardState h = hard_state(dim, sigma, mass, n, T, boltzmann, chi);
  HardMixtureTransportResult out;
  out.chi = h.chi;
  for (double c : h.chi) out.diffusion_ratio.push_back(1 / c);
  k_factors(h, out.K_eta, out.K_kappa);
  maxwellian_parts(h, out.eta_maxwellian, out.kappa_maxwellian);
  // order_tol only marks the converged order; the sequences are the values
  detail::EtaKappaSequences s =
      detail::weighted_eta_kappa(enskog_omega(h, order), h.x, order, order_tol, boltzmann, out.K_eta, out.K_kappa);
  add(s.eta, out.eta_maxwellian), add(s.kappa, out.kappa_maxwellian);
  out.eta = s.eta, out.kappa = s.kappa;
  for (const SonineSequenceResult* q : {&out.eta, &out.kappa})
    for (double v : q->value)
      if (!std::isfinite(v)) out.status = Status::degenerate;
  return out;
}

}  // namespace ktc
