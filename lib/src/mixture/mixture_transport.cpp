// The transport of a dilute mixture at one temperature (ktc/mixture/mixture_transport.hpp): the
// Sonine sequences order by order (mixture/mixture_sonine_solves.hpp does each order's solves),
// their convergence, the weighted η and κ of the dense theories, and the Ω a given order needs.
#include <ktc/mixture/mixture_transport.hpp>

#include <ktc/dilute/mixture_brackets.hpp>

#include "mixture/mixture_solve.hpp"
#include "mixture/mixture_sonine_solves.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ktc {

using namespace detail::mixture_sonine;

const CollisionIntegralResult& MixtureOmega::at(int i, int j) const {
  const int S = species();
  if (i > j) std::swap(i, j);
  return pairs.at(static_cast<std::size_t>(i * S - i * (i - 1) / 2 + (j - i)));
}

namespace {

void check_omega(const char* fn, const MixtureOmega& om, int order) {
  require_dimension(fn, om.dim, "omega.dim");
  const int S = om.species();
  if (S < 1 || static_cast<int>(om.pairs.size()) != S * (S + 1) / 2)
    throw InvalidArgument(fn, "omega.pairs", std::to_string(om.pairs.size()), "must hold S(S+1)/2 pairs for S = " + std::to_string(S));
  for (double m : om.mass) require_positive(fn, "mass", m);
  int lmax = 0, smax = 0;
  for (const OmegaIndex& o : mixture_omega_indices(om.dim, order)) lmax = std::max(lmax, o.l), smax = std::max(smax, o.s);
  for (const CollisionIntegralResult& o : om.pairs)
    if (o.dim != om.dim || o.lmax < lmax || o.smax < smax)
      throw InvalidArgument(fn, "omega", "lmax = " + std::to_string(o.lmax) + ", smax = " + std::to_string(o.smax),
                            "order " + std::to_string(order) + " needs l ≤ " + std::to_string(lmax) + ", s ≤ " +
                                std::to_string(smax) + " in every pair's dimension");
}

/// Converged at N when every later step is within order_tol·|x| plus the two values' errors (a step
/// below the numerical error cannot be told from none: k_T of identical species is zero).
void converge(SonineSequenceResult& s, double order_tol) {
  for (int N = s.orders(); N >= 2; --N) {
    const std::size_t i = static_cast<std::size_t>(N - 1);
    const double step = std::abs(s.value[i] - s.value[i - 1]);
    if (!(step <= order_tol * std::abs(s.value[i]) + s.error[i] + s.error[i - 1])) break;
    s.converged_order = N;
  }
}

Frame frame(const MixtureOmega& om, const std::vector<double>& x, double boltzmann) {
  Frame f;
  f.D = om.dim, f.S = om.species();
  f.k = boltzmann, f.kT = static_cast<long double>(boltzmann) * om.T;
  f.cD = MixtureBrackets::reduction(om.dim);
  for (int k = 0; k < f.S; ++k) f.m.push_back(om.mass[static_cast<std::size_t>(k)]), f.x.push_back(x[static_cast<std::size_t>(k)]);
  f.eta_weight.assign(static_cast<std::size_t>(f.S), 1.0L), f.kappa_weight = f.eta_weight;
  return f;
}

void add_order(MixtureTransportResult& out, const Galerkin& L, const Galerkin& H, const Frame& f, int N) {
  const std::size_t S = static_cast<std::size_t>(f.S);
  push(out.eta, viscosity(H, f, N));
  push(out.kappa, conductivity(L, f, N));
  const Thermal t = thermal(L, f, N);
  push(out.kappa_prime, t.kappa_prime);
  for (std::size_t k = 0; k < S; ++k) push(out.thermal_diffusion[k], t.DT[k]), push(out.thermal_diffusion_ratio[k], t.kT[k]);
  const Diffusion d = diffusion(L, f, N);
  for (std::size_t k = 0; k < S * S; ++k) {
    if (k % (S + 1) != 0) push(out.binary_diffusion[k], d.ms[k]);  // the diagonal stays empty
    push(out.fick_diffusion[k], d.fick[k]);
  }
}

std::vector<SonineSequenceResult*> sequences(MixtureTransportResult& r) {
  std::vector<SonineSequenceResult*> all{&r.eta, &r.kappa, &r.kappa_prime};
  for (auto* list : {&r.binary_diffusion, &r.fick_diffusion, &r.thermal_diffusion, &r.thermal_diffusion_ratio})
    for (SonineSequenceResult& s : *list)
      if (!s.value.empty()) all.push_back(&s);
  return all;
}

}  // namespace

MixtureTransportResult mixture_transport(const MixtureOmega& om, const std::vector<double>& x, int order,
                                         double order_tol, double boltzmann) {
  static const char* fn = "mixture_transport";
  check_order(fn, order);
  require_relative_tolerance(fn, "order_tol", order_tol);
  require_positive(fn, "boltzmann", boltzmann);
  check_omega(fn, om, order);
  check_mole_fractions(fn, x, om.species());
  const Frame f = frame(om, x, boltzmann);
  const std::size_t S = static_cast<std::size_t>(f.S);
  MixtureTransportResult out;
  out.T = om.T, out.dim = om.dim, out.species = f.S, out.x = x;
  out.binary_diffusion.resize(S * S), out.fick_diffusion.resize(S * S);
  out.thermal_diffusion.resize(S), out.thermal_diffusion_ratio.resize(S);
  const Galerkin L = assemble(om, x, MixtureBracketKind::vector, order + 1);
  const Galerkin H = assemble(om, x, MixtureBracketKind::tensor, order);
  for (int N = 1; N <= order; ++N) add_order(out, L, H, f, N);
  for (const CollisionIntegralResult& o : om.pairs) {
    out.stage = worst(out.stage, o.status);
    out.cross_sections += o.cross_sections, out.chi_evaluations += o.chi_evaluations, out.evaluations += o.evaluations;
  }
  out.status = out.stage;
  for (SonineSequenceResult* s : sequences(out)) {
    converge(*s, order_tol);
    if (std::any_of(s->value.begin(), s->value.end(), [](double v) { return !std::isfinite(v); })) s->status = Status::degenerate;
    out.status = worst(out.status, s->status);
  }
  return out;
}

namespace detail {

EtaKappaSequences weighted_eta_kappa(const MixtureOmega& om, const std::vector<double>& x, int order, double order_tol,
                                     double boltzmann, const std::vector<double>& eta_weight,
                                     const std::vector<double>& kappa_weight) {
  static const char* fn = "weighted_eta_kappa";
  check_order(fn, order);
  check_omega(fn, om, order);
  check_mole_fractions(fn, x, om.species());
  Frame f = frame(om, x, boltzmann);
  if (eta_weight.size() != f.m.size() || kappa_weight.size() != f.m.size())
    throw InvalidArgument(fn, "weights", std::to_string(eta_weight.size()) + ", " + std::to_string(kappa_weight.size()),
                          "must be one per species");
  f.eta_weight.assign(eta_weight.begin(), eta_weight.end());
  f.kappa_weight.assign(kappa_weight.begin(), kappa_weight.end());
  const Galerkin L = assemble(om, x, MixtureBracketKind::vector, order + 1);
  const Galerkin H = assemble(om, x, MixtureBracketKind::tensor, order);
  EtaKappaSequences out;
  for (int N = 1; N <= order; ++N) push(out.eta, viscosity(H, f, N)), push(out.kappa, conductivity(L, f, N));
  converge(out.eta, order_tol), converge(out.kappa, order_tol);
  return out;
}

}  // namespace detail

std::vector<OmegaIndex> mixture_omega_indices(int dim, int order) {
  check_order("mixture_omega_indices", order);
  // The support of the brackets' terms, at equal masses and at a generic mass ratio.
  std::vector<OmegaIndex> out;
  auto add = [&out](const std::vector<BracketTerm>& terms) {
    for (const BracketTerm& t : terms)
      if (std::none_of(out.begin(), out.end(), [&](const OmegaIndex& o) { return o.l == t.l && o.s == t.s; }))
        out.push_back({t.l, t.s});
  };
  const double generic = 1 / 3.14159265358979323846;
  for (double mi : {0.5, generic})
    for (MixtureBracketKind kind : {MixtureBracketKind::vector, MixtureBracketKind::tensor}) {
      const int size = kind == MixtureBracketKind::vector ? order + 1 : order;
      const MixtureBrackets& br = mixture_brackets(dim, kind, size, mi, 1 - mi);
      for (int p = 0; p < size; ++p)
        for (int q = 0; q < size; ++q) add(br.prime(p, q)), add(br.double_prime(p, q));
    }
  std::sort(out.begin(), out.end(), [](const OmegaIndex& a, const OmegaIndex& b) { return a.l != b.l ? a.l < b.l : a.s < b.s; });
  return out;
}

}  // namespace ktc
