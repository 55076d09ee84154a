#include <ktc/dilute/sonine_transport.hpp>

#include "core/scaled_condition.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ktc {

namespace {

using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

/// The Sonine sequence of one coefficient: `scale` is its first-order value times the Ω its
/// bracket 00 is normalised to (Ω^(2,2) for η and κ, Ω^(1,1) for nD).
SonineSequenceResult solve_sequence(const SonineBrackets& br, const CollisionIntegralResult& om, int order,
                                    double scale, double order_tol) {
  MatrixL B(order, order), dB(order, order);
  for (int p = 0; p < order; ++p)
    for (int q = p; q < order; ++q) {
      const SonineBrackets::Value v = br.evaluate(p, q, om);
      B(p, q) = B(q, p) = v.value;
      dB(p, q) = dB(q, p) = v.error + std::numeric_limits<long double>::epsilon() * 4 * v.magnitude;
    }
  SonineSequenceResult seq;
  for (int N = 1; N <= order; ++N) {
    const MatrixL b = B.topLeftCorner(N, N);
    double value = std::numeric_limits<double>::quiet_NaN(), error = value, cond = value;
    const Eigen::LLT<MatrixL> llt(b);
    if (llt.info() == Eigen::Success) {
      VectorL e0 = VectorL::Zero(N);
      e0(0) = 1;
      const VectorL y = llt.solve(e0);
      long double err = 0;
      for (int p = 0; p < N; ++p)
        for (int q = 0; q < N; ++q) err += std::fabs(y(p)) * dB(p, q) * std::fabs(y(q));
      value = static_cast<double>(scale * y(0));
      error = static_cast<double>(scale * err);
      cond = detail::scaled_condition(b);
    }
    if (!std::isfinite(value) || !(value > 0) || !std::isfinite(error)) seq.status = Status::degenerate;
    seq.value.push_back(value);
    seq.error.push_back(error);
    seq.condition.push_back(cond);
  }
  // Converged at N when every later step, up to the highest order computed, is within order_tol (a
  // single small step is not enough: soft potentials show near-stalls between orders).
  for (int N = order; N >= 2; --N) {
    const double x = seq.value[static_cast<std::size_t>(N - 1)], x0 = seq.value[static_cast<std::size_t>(N - 2)];
    if (!(std::abs(x - x0) <= order_tol * std::abs(x))) break;
    seq.converged_order = N;
  }
  return seq;
}

}  // namespace

double detail::scaled_condition(const MatrixL& b) {
  const VectorL d = b.diagonal().cwiseSqrt().cwiseInverse();
  const MatrixL s = d.asDiagonal() * b * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<MatrixL> es(s, Eigen::EigenvaluesOnly);
  const auto& ev = es.eigenvalues();
  return static_cast<double>(ev(b.rows() - 1) / ev(0));
}

std::vector<OmegaIndex> sonine_omega_indices(int dim, int order) {
  require_index("sonine_omega_indices", "order", order, SonineBrackets::max_order);
  std::vector<OmegaIndex> out;
  for (SonineKind k : {SonineKind::viscosity, SonineKind::conductivity}) {
    const SonineBrackets& br = sonine_brackets(dim, k, order);
    for (int p = 0; p < order; ++p)
      for (int q = p; q < order; ++q)
        for (const BracketTerm& t : br.terms(p, q))
          if (std::none_of(out.begin(), out.end(), [&](const OmegaIndex& o) { return o.l == t.l && o.s == t.s; }))
            out.push_back({t.l, t.s});
  }
  std::sort(out.begin(), out.end(), [](const OmegaIndex& a, const OmegaIndex& b) { return a.l != b.l ? a.l < b.l : a.s < b.s; });
  return out;
}

int sonine_lmax(int dim, int order) {
  require_index("sonine_lmax", "order", order, SonineBrackets::max_order);
  return std::max({sonine_brackets(dim, SonineKind::viscosity, order).lmax(),
                   sonine_brackets(dim, SonineKind::conductivity, order).lmax(),
                   sonine_brackets(dim, SonineKind::diffusion, order).lmax()});
}

int sonine_smax(int dim, int order) {
  require_index("sonine_smax", "order", order, SonineBrackets::max_order);
  return std::max({sonine_brackets(dim, SonineKind::viscosity, order).smax(),
                   sonine_brackets(dim, SonineKind::conductivity, order).smax(),
                   sonine_brackets(dim, SonineKind::diffusion, order).smax()});
}

SonineTransportResult sonine_transport(const CollisionIntegralResult& om, int order, double order_tol,
                                       const CollisionOptions& opt) {
  static const char* fn = "sonine_transport";
  require_index(fn, "order", order, SonineBrackets::max_order);
  require_relative_tolerance(fn, "order_tol", order_tol);
  require_dimension(fn, om.dim, "omega.dim");
  const int lmax = sonine_lmax(om.dim, order), smax = sonine_smax(om.dim, order);
  if (om.lmax < lmax || om.smax < smax)
    throw InvalidArgument(fn, "omega", "lmax = " + std::to_string(om.lmax) + ", smax = " + std::to_string(om.smax),
                          "order " + std::to_string(order) + " needs l ≤ " + std::to_string(lmax) + ", s ≤ " +
                              std::to_string(smax));
  const TransportResult first = first_order_transport(om, opt);
  SonineTransportResult out;
  out.T = om.T;
  out.dim = om.dim;
  out.status = first.status;
  out.first = first;
  const double o22 = om.omega(2, 2);
  out.eta =
      solve_sequence(sonine_brackets(om.dim, SonineKind::viscosity, order), om, order, first.eta * o22, order_tol);
  out.kappa =
      solve_sequence(sonine_brackets(om.dim, SonineKind::conductivity, order), om, order, first.kappa * o22, order_tol);
  out.nD = solve_sequence(sonine_brackets(om.dim, SonineKind::diffusion, order), om, order, first.nD * om.omega(1, 1),
                          order_tol);
  out.status = worst(worst(out.status, out.eta.status), worst(out.kappa.status, out.nD.status));
  out.cross_sections = om.cross_sections;
  out.chi_evaluations = om.chi_evaluations;
  out.evaluations = om.evaluations;
  return out;
}

SonineTransportResult sonine_transport(const Potential& p, double T, int order, double order_tol,
                                       const CollisionOptions& opt) {
  require_index("sonine_transport", "order", order, max_sonine_order);
  const CollisionIntegralResult om = collision_integrals(p, T, sonine_lmax(p.dim(), order), sonine_smax(p.dim(), order), opt,
                                                    sonine_omega_indices(p.dim(), order));
  return sonine_transport(om, order, order_tol, opt);
}

std::vector<SonineTransportResult> sonine_transport(const Potential& p, const std::vector<double>& T, int order,
                                                    double order_tol, const CollisionOptions& opt) {
  require_index("sonine_transport", "order", order, max_sonine_order);
  const std::vector<CollisionIntegralResult> om = collision_integrals(
      p, T, sonine_lmax(p.dim(), order), sonine_smax(p.dim(), order), opt, sonine_omega_indices(p.dim(), order));
  std::vector<SonineTransportResult> out;
  out.reserve(om.size());
  for (const CollisionIntegralResult& o : om) out.push_back(sonine_transport(o, order, order_tol, opt));
  return out;
}

SonineValue sonine_value(const SonineSequenceResult& s, int order, Status stage, double rel_tol) {
  if (order < 0 || order > s.orders())
    throw InvalidArgument("sonine_value", "order", format_value(order), "must be 0 (converged) or 1 … " + format_value(s.orders()));
  const int top = s.orders();
  const int n = order > 0 ? order : s.converged_order > 0 ? s.converged_order : top;
  const double propagated = s.error.at(static_cast<std::size_t>(n - 1));
  const double tail = order > 0 ? 0.0 : std::abs(s.at(top) - s.at(n)) + (top > 1 ? std::abs(s.at(top) - s.at(top - 1)) : 0.0);
  SonineValue v{s.at(n), propagated + tail, n, order > 0 || s.converged_order > 0};
  // The stages' share of the error is the propagated part; the tail is the Sonine truncation's.
  v.status = worst(value_status(stage, v.value, propagated, rel_tol), s.status);
  if (!v.converged) v.status = worst(v.status, Status::max_iterations);
  return v;
}

std::vector<SonineOrderResult> transport_at_order(const Potential& p, const std::vector<double>& T,
                                                  const SonineOrderOptions& so, const CollisionOptions& opt) {
  static const char* fn = "transport_at_order";
  if (so.order != 0) require_index(fn, "order", so.order, max_sonine_order);
  require_index(fn, "max_order", so.max_order, max_sonine_order);
  if (so.order != 1) require_relative_tolerance(fn, "order_tol", so.order_tol);  // unused at first order
  std::vector<SonineOrderResult> out(T.size());
  if (so.order == 1) {
    const std::vector<TransportResult> first = first_order_transport(p, T, opt);
    for (std::size_t i = 0; i < T.size(); ++i) {
      const TransportResult& r = first[i];
      auto value = [&](double x, double error) {
        return SonineValue{x, error, 1, true, value_status(r.status, x, error, opt.rel_tol)};
      };
      SonineOrderResult& o = out[i];
      o.T = r.T, o.eta = value(r.eta, r.eta_error), o.kappa = value(r.kappa, r.kappa_error), o.nD = value(r.nD, r.nD_error);
      o.cross_sections = r.cross_sections, o.chi_evaluations = r.chi_evaluations, o.evaluations = r.evaluations;
      o.status = worst(worst(o.eta.status, o.kappa.status), o.nD.status);
    }
    return out;
  }
  const std::vector<SonineTransportResult> seq =
      sonine_transport(p, T, so.order == 0 ? so.max_order : so.order, so.order_tol, opt);
  for (std::size_t i = 0; i < T.size(); ++i) {
    const SonineTransportResult& r = seq[i];
    SonineOrderResult& o = out[i];
    o.T = r.T;
    const Status stage = r.first.status;  // the collision integrals' (the brackets' own are in each sequence)
    o.eta = sonine_value(r.eta, so.order, stage, opt.rel_tol);
    o.kappa = sonine_value(r.kappa, so.order, stage, opt.rel_tol);
    o.nD = sonine_value(r.nD, so.order, stage, opt.rel_tol);
    o.status = worst(worst(o.eta.status, o.kappa.status), o.nD.status);
    o.cross_sections = r.cross_sections, o.chi_evaluations = r.chi_evaluations, o.evaluations = r.evaluations;
  }
  return out;
}

}  // namespace ktc
