#include <ktc/mixture/mixture_transport.hpp>

#include <ktc/dilute/mixture_brackets.hpp>

#include "mixture/mixture_solve.hpp"
#include "core/scaled_condition.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ktc {

namespace {

using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// A Galerkin matrix and its error bound, indexed p·S + k (so that a truncation in p is a
/// leading block).
struct Galerkin {
  MatrixL A, dA;
  int S = 0;
};

/// Λ (vector) or H (tensor) with `size` functions per species.
Galerkin assemble(const MixtureOmega& om, const std::vector<double>& x, MixtureBracketKind kind, int size) {
  const int S = om.species();
  Galerkin g;
  g.S = S;
  g.A = MatrixL::Zero(S * size, S * size);
  g.dA = MatrixL::Zero(S * size, S * size);
  const long double eps = std::numeric_limits<long double>::epsilon() * 4;
  auto add = [&](int r, int c, long double w, const SonineBrackets::Value& v) {
    g.A(r, c) += w * v.value;
    g.dA(r, c) += std::fabs(w) * (v.error + eps * v.magnitude);
  };
  for (int k = 0; k < S; ++k)
    for (int j = 0; j < S; ++j) {
      const double mk = om.mass[static_cast<std::size_t>(k)], mj = om.mass[static_cast<std::size_t>(j)];
      const MixtureBrackets& br = k == j ? mixture_brackets(om.dim, kind, size, 0.5, 0.5)
                                         : mixture_brackets(om.dim, kind, size, mk / (mk + mj), mj / (mk + mj));
      const CollisionIntegralResult& o = om.at(k, j);
      const long double xk = x[static_cast<std::size_t>(k)], xj = x[static_cast<std::size_t>(j)];
      for (int p = 0; p < size; ++p)
        for (int q = 0; q < size; ++q) {
          add(p * S + k, q * S + k, xk * xj, bracket_value(br.prime(p, q), o));
          add(p * S + k, q * S + j, xk * xj, bracket_value(br.double_prime(p, q), o));
        }
    }
  g.A = 0.5L * (g.A + g.A.transpose());  // exact up to rounding; removes it
  return g;
}

long double bilinear(const VectorL& y, const MatrixL& dA, const VectorL& z) {
  return y.cwiseAbs().dot(dA * z.cwiseAbs());
}

double condition(const MatrixL& b) { return detail::scaled_condition(b); }

/// One value at one order.
struct Entry {
  double value = nan, error = nan, condition = nan;
};

void push(SonineSequenceResult& s, const Entry& e) {
  s.value.push_back(e.value);
  s.error.push_back(e.error);
  s.condition.push_back(e.condition);
}

/// Everything the constants need: D, kT, c_D, the masses and mole fractions; the species' source
/// weights of η and κ (1 in the dilute gas, Enskog's K_i in a dense one: detail::weighted_eta_kappa).
struct Frame {
  int D = 0, S = 0;
  long double kT = 0, k = 0, cD = 0;
  std::vector<long double> m, x, eta_weight, kappa_weight;
};

/// η at order N: (kT/2)((D−1)(D+2)/c_D) Xᵀ H_N⁻¹ X, X = x on the p = 0 rows.
Entry viscosity(const Galerkin& H, const Frame& f, int N) {
  const int n = f.S * N;
  const MatrixL A = H.A.topLeftCorner(n, n);
  const Eigen::LLT<MatrixL> llt(A);
  if (llt.info() != Eigen::Success) return {};
  VectorL X = VectorL::Zero(n);
  for (int k = 0; k < f.S; ++k) X(k) = f.eta_weight[static_cast<std::size_t>(k)] * f.x[static_cast<std::size_t>(k)];
  const VectorL y = llt.solve(X);
  const long double c = f.kT / 2 * (f.D - 1) * (f.D + 2) / f.cD;
  return {static_cast<double>(c * X.dot(y)), static_cast<double>(c * bilinear(y, H.dA.topLeftCorner(n, n), y)),
          condition(A)};
}

/// g_k = x_k/√m_k on the p = 1 rows of a block that starts at p = `first`.
VectorL heat_source(const Frame& f, int rows, int first) {
  VectorL g = VectorL::Zero(rows);
  for (int k = 0; k < f.S; ++k) g((1 - first) * f.S + k) = f.x[static_cast<std::size_t>(k)] / std::sqrt(f.m[static_cast<std::size_t>(k)]);
  return g;
}

/// κ at order N (no diffusion velocities: p = 1 … N): k²T D(D+2)²/(4 c_D) gᵀ A⁻¹ g.
Entry conductivity(const Galerkin& L, const Frame& f, int N) {
  const int n = f.S * N;
  const MatrixL A = L.A.block(f.S, f.S, n, n);
  const Eigen::LLT<MatrixL> llt(A);
  if (llt.info() != Eigen::Success) return {};
  VectorL g = heat_source(f, n, 1);
  for (int k = 0; k < f.S; ++k) g(k) *= f.kappa_weight[static_cast<std::size_t>(k)];
  const VectorL y = llt.solve(g);
  const long double c = f.k * f.kT * f.D * (f.D + 2) * (f.D + 2) / (4 * f.cD);
  return {static_cast<double>(c * g.dot(y)), static_cast<double>(c * bilinear(y, L.dA.block(f.S, f.S, n, n), y)),
          condition(A)};
}

/// The thermal problem at order N (p = 0 … N, no diffusion forces): κ', D_i^T and k_T,i.
struct Thermal {
  Entry kappa_prime;
  std::vector<Entry> DT, kT;
};

Thermal thermal(const Galerkin& L, const Frame& f, int N);

/// The Maxwell–Stefan and Fick coefficients at order N (p = 0 … N − 1).
struct Diffusion {
  std::vector<Entry> ms, fick;  ///< S × S
};

Diffusion diffusion(const Galerkin& L, const Frame& f, int N);

/// The momentum null vector (√m_k on the p = 0 rows, normalised) of a vector block of n rows.
VectorL momentum(const Frame& f, int n) {
  VectorL v = VectorL::Zero(n);
  for (int k = 0; k < f.S; ++k) v(k) = std::sqrt(f.m[static_cast<std::size_t>(k)]);
  return v / v.norm();
}

/// M + c v vᵀ: positive definite where M is positive semi-definite with null vector v, and its
/// inverse is M's pseudo-inverse on vectors orthogonal to v.
MatrixL regularised(const MatrixL& M, const VectorL& v) {
  return M + (M.trace() / M.rows()) * v * v.transpose();
}

Thermal thermal(const Galerkin& L, const Frame& f, int N) {
  const int S = f.S, n = S * (N + 1), r = S * N;
  Thermal out;
  out.DT.resize(static_cast<std::size_t>(S));
  out.kT.resize(static_cast<std::size_t>(S));
  const MatrixL M = L.A.topLeftCorner(n, n), dM = L.dA.topLeftCorner(n, n);
  const VectorL v = momentum(f, n);
  const MatrixL R = regularised(M, v);
  const Eigen::LLT<MatrixL> llt(R);
  const Eigen::LLT<MatrixL> lltA(M.block(S, S, r, r));
  if (llt.info() != Eigen::Success || lltA.info() != Eigen::Success) return out;
  const VectorL g = heat_source(f, n, 0);
  const long double ck = f.k * f.kT * f.D * (f.D + 2) * (f.D + 2) / (4 * f.cD);
  const long double ch = f.D * (f.D + 2) / (2 * f.cD) * std::sqrt(2 * f.kT);
  const VectorL y = llt.solve(g), a = ch * y;
  const double cond = condition(R), condA = condition(M.block(S, S, r, r));
  out.kappa_prime = {static_cast<double>(ck * g.dot(y)), static_cast<double>(ck * bilinear(y, dM, y)), cond};
  // D_i^T from a in the mass-average frame (w·a = 0, w = x_k √m_k); k_T from the p ≥ 1 solution z.
  VectorL w = VectorL::Zero(n);
  for (int k = 0; k < S; ++k) w(k) = f.x[static_cast<std::size_t>(k)] * std::sqrt(f.m[static_cast<std::size_t>(k)]);
  const VectorL af = a - v * (w.dot(a) / w.dot(v));
  const VectorL z = lltA.solve(ch * g.tail(r));
  const MatrixL X10 = lltA.solve(M.block(S, 0, r, S));  // A⁻¹ M_10
  VectorL Z = VectorL::Zero(n);
  Z.tail(r) = z;
  for (int k = 0; k < S; ++k) {
    const long double mk = f.m[static_cast<std::size_t>(k)], xk = f.x[static_cast<std::size_t>(k)];
    const long double cd = -xk / 2 * std::sqrt(2 * f.kT * mk);
    VectorL e = VectorL::Zero(n);
    e(k) = cd;
    const VectorL yk = llt.solve(e - w * (v.dot(e) / w.dot(v)));
    out.DT[static_cast<std::size_t>(k)] = {static_cast<double>(cd * af(k)), static_cast<double>(bilinear(yk, dM, a)), cond};
    const long double ct = f.cD / f.D * std::sqrt(mk / (2 * f.kT));
    VectorL Y = VectorL::Zero(n);
    Y(k) = 1;
    Y.tail(r) = -X10.col(k);
    out.kT[static_cast<std::size_t>(k)] = {static_cast<double>(ct * M.row(k).tail(r).dot(z)),
                                           static_cast<double>(ct * bilinear(Y, dM, Z)), condA};
  }
  return out;
}

/// The Schur complement of the velocity rows (p = 0) of the leading n × n block, and for each
/// species the vector Y_k with S_kl = Y_kᵀ M Y_l (the error of S_kl is Y_kᵀ δM Y_l).
struct VelocityBlock {
  MatrixL S, dS, Y;
  bool ok = false;
};

VelocityBlock velocity_block(const Galerkin& L, const Frame& f, int N) {
  const int S = f.S, n = S * N, r = n - S;
  VelocityBlock out;
  const MatrixL M = L.A.topLeftCorner(n, n), dM = L.dA.topLeftCorner(n, n);
  out.Y = MatrixL::Zero(n, S);
  out.Y.topRows(S) = MatrixL::Identity(S, S);
  if (r > 0) {
    const Eigen::LLT<MatrixL> llt(M.block(S, S, r, r));
    if (llt.info() != Eigen::Success) return out;
    out.Y.bottomRows(r) = -llt.solve(M.block(S, 0, r, S));
  }
  out.S = out.Y.transpose() * M * out.Y;
  out.dS = out.Y.cwiseAbs().transpose() * dM * out.Y.cwiseAbs();
  out.ok = true;
  return out;
}

Diffusion diffusion(const Galerkin& L, const Frame& f, int N) {
  const int S = f.S;
  Diffusion out;
  out.ms.resize(static_cast<std::size_t>(S * S));
  out.fick.resize(static_cast<std::size_t>(S * S));
  const VelocityBlock vb = velocity_block(L, f, N);
  if (!vb.ok) return out;
  // d = G V with G_kl = −(c_D/(D kT)) √(m_k m_l) S_kl (per unit density); 𝒟_kl = x_k x_l / G_kl.
  MatrixL G(S, S), dG(S, S);
  for (int k = 0; k < S; ++k)
    for (int l = 0; l < S; ++l) {
      const long double c = f.cD / (f.D * f.kT) * std::sqrt(f.m[static_cast<std::size_t>(k)] * f.m[static_cast<std::size_t>(l)]);
      G(k, l) = -c * vb.S(k, l);
      dG(k, l) = c * vb.dS(k, l);
    }
  const MatrixL ones = MatrixL::Ones(S, S);
  // G is negative semi-definite with null vector 1 (S is a Schur complement of Λ ≥ 0): −G + c 11ᵀ is
  // positive definite, and its inverse, negated, is G's inverse on forces that sum to zero.
  const Eigen::LLT<MatrixL> lltG(-G + (-G.trace() / S) * ones);
  if (lltG.info() != Eigen::Success) return out;
  const MatrixL Rinv = -lltG.solve(MatrixL::Identity(S, S));
  VectorL y(S);
  long double mbar = 0;
  for (int k = 0; k < S; ++k) mbar += f.x[static_cast<std::size_t>(k)] * f.m[static_cast<std::size_t>(k)];
  for (int k = 0; k < S; ++k) y(k) = f.x[static_cast<std::size_t>(k)] * f.m[static_cast<std::size_t>(k)] / mbar;
  const MatrixL P = MatrixL::Identity(S, S) - VectorL::Ones(S) * y.transpose();
  const MatrixL K = P * Rinv, dK = P.cwiseAbs() * (Rinv.cwiseAbs() * dG * Rinv.cwiseAbs());
  const double cond = static_cast<double>(S > 1 ? condition(vb.S + (vb.S.trace() / S) * VectorL::Ones(S) * VectorL::Ones(S).transpose()) : 1.0);
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < S; ++j) {
      if (i == j) {
        out.fick[static_cast<std::size_t>(i * S + j)] = {0, 0, cond};
        continue;
      }
      const long double xi = f.x[static_cast<std::size_t>(i)], xj = f.x[static_cast<std::size_t>(j)];
      const long double d = xi * xj / G(i, j);
      out.ms[static_cast<std::size_t>(i * S + j)] = {static_cast<double>(d), static_cast<double>(std::fabs(d) * dG(i, j) / std::fabs(G(i, j))), cond};
      const long double c = xi * mbar / f.m[static_cast<std::size_t>(j)];
      out.fick[static_cast<std::size_t>(i * S + j)] = {static_cast<double>(c * (K(i, j) - K(i, i))),
                                                       static_cast<double>(std::fabs(c) * (dK(i, j) + dK(i, i))), cond};
    }
  return out;
}

}  // namespace

const CollisionIntegralResult& MixtureOmega::at(int i, int j) const {
  const int S = species();
  if (i > j) std::swap(i, j);
  return pairs.at(static_cast<std::size_t>(i * S - i * (i - 1) / 2 + (j - i)));
}

namespace {

void check_order(const char* fn, int order) { require_index(fn, "order", order, max_mixture_order); }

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

/// Converged at N when every later step is within tol·|x| plus the two values' errors (a step
/// below the numerical error cannot be told from none: k_T of identical species is zero).
void converge(SonineSequenceResult& s, double tol) {
  for (int N = s.orders(); N >= 2; --N) {
    const std::size_t i = static_cast<std::size_t>(N - 1);
    const double step = std::abs(s.value[i] - s.value[i - 1]);
    if (!(step <= tol * std::abs(s.value[i]) + s.error[i] + s.error[i - 1])) break;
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

MixtureTransportResult mixture_transport(const MixtureOmega& om, const std::vector<double>& x, int order, double tol,
                                         double boltzmann) {
  static const char* fn = "mixture_transport";
  check_order(fn, order);
  require_relative_tolerance(fn, "tol", tol);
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
    converge(*s, tol);
    if (std::any_of(s->value.begin(), s->value.end(), [](double v) { return !std::isfinite(v); })) s->status = Status::degenerate;
    out.status = worst(out.status, s->status);
  }
  return out;
}

namespace detail {

EtaKappaSequences weighted_eta_kappa(const MixtureOmega& om, const std::vector<double>& x, int order, double tol,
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
  converge(out.eta, tol), converge(out.kappa, tol);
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

namespace {

CollisionIntegralResult scaled(CollisionIntegralResult r, double factor) {
  for (double& v : r.value) v *= factor;
  for (double& e : r.error) e *= factor;
  return r;
}

/// One pair potential's Ω at every T for particles of mass 1 (reduced mass 1/2): closed form for
/// hard disks and spheres, else one shared cross-section table.
std::vector<CollisionIntegralResult> unit_mass_omega(const Potential& p, const std::vector<double>& T, int lmax, int smax,
                                                     const CollisionOptions& opt, const std::vector<OmegaIndex>& idx,
                                                     int threads) {
  if (const auto* hs = std::get_if<HardSphere>(&p.variant())) {
    std::vector<CollisionIntegralResult> out;
    for (double t : T) out.push_back(hard_sphere_collision_integrals(p.dim(), t, lmax, smax, hs->sigma(), 1, opt.boltzmann));
    return out;
  }
  CollisionOptions o = opt;
  o.mass = 1;
  return collision_integrals(p, T, lmax, smax, o, idx, threads);
}

}  // namespace

std::vector<MixtureOmega> mixture_collision_integrals(const Mixture& mix, const std::vector<double>& T, int order,
                                                      const CollisionOptions& opt, int threads) {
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
        done.emplace_back(shareable ? p.spec() : std::string(), unit_mass_omega(p, T, lmax, smax, o, idx, threads));
        it = done.end() - 1;
      }
      const double factor = 1 / std::sqrt(2 * mix.reduced_mass(i, j));
      for (std::size_t t = 0; t < T.size(); ++t) out[t].pairs.push_back(scaled(it->second[t], factor));
    }
  return out;
}

MixtureValues mixture_values(const MixtureTransportResult& r, int order, double tolerance) {
  MixtureValues v;
  v.T = r.T, v.x = r.x;
  v.cross_sections = r.cross_sections, v.chi_evaluations = r.chi_evaluations, v.evaluations = r.evaluations;
  auto take = [&](const SonineSequenceResult& s) {
    if (s.value.empty()) return SonineValue{nan, nan, 0, true, Status::ok};
    const SonineValue x = sonine_value(s, order, r.stage, tolerance);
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

std::vector<MixtureValues> mixture_transport(const Mixture& mix, const std::vector<double>& T,
                                             const std::vector<std::vector<double>>& compositions,
                                             const SonineOrderOptions& so, const CollisionOptions& opt, int threads) {
  static const char* fn = "mixture_transport";
  if (so.order != 0) check_order(fn, so.order);
  require_index(fn, "max_order", so.max_order, max_mixture_order);
  require_relative_tolerance(fn, "tol", so.tol);
  if (compositions.empty()) throw InvalidArgument(fn, "compositions", "empty", "needs at least one composition");
  for (const auto& x : compositions) check_mole_fractions(fn, x, mix.size());
  const int order = so.order == 0 ? so.max_order : so.order;
  const std::vector<MixtureOmega> om = mixture_collision_integrals(mix, T, order, opt, threads);
  std::vector<MixtureValues> out;
  for (const MixtureOmega& o : om)
    for (const auto& x : compositions)
      out.push_back(mixture_values(mixture_transport(o, x, order, so.tol, opt.boltzmann), so.order, opt.rel_tol));
  return out;
}

double diffusion_at_pressure(double nD, double T, double pressure, double boltzmann) {
  validate_pressure("diffusion_at_pressure", pressure);
  require_positive("diffusion_at_pressure", "T", T);
  return nD * boltzmann * T / pressure;
}

void validate_pressure(const char* function, double pressure) { require_positive(function, "p", pressure); }

std::vector<NamedValue> mixture_columns(const Mixture& mix, const MixtureValues& v, const MixtureColumnOptions& o) {
  const int S = mix.size();
  auto name = [&](int i) { return mix.species(i).name; };
  const auto at = [S](int i, int j) { return static_cast<std::size_t>(i * S + j); };
  std::vector<NamedValue> out;
  for (int i = 0; i < S; ++i) out.push_back({"x_" + name(i), v.x.at(static_cast<std::size_t>(i))});
  auto both = [&out](const std::string& n, const SonineValue& s) {
    out.push_back({n, s.value});
    out.push_back({n + "_error", s.error});
  };
  both("eta", v.eta), both("kappa", v.kappa), both("kappa_prime", v.kappa_prime);
  for (int i = 0; i < S; ++i)
    for (int j = i + 1; j < S; ++j) {
      const std::string pair = name(i) + "_" + name(j);
      const SonineValue& nD = v.binary_diffusion[at(i, j)];
      both("nD_" + pair, nD);
      if (o.pressure > 0) {
        const double per = diffusion_at_pressure(1, v.T, o.pressure, o.boltzmann);  // 1/n
        both("D_" + pair, {nD.value * per, nD.error * per, nD.order, nD.converged, nD.status});
      }
    }
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < S; ++j)
      if (i != j) both("fick_" + name(i) + "_" + name(j), v.fick_diffusion[at(i, j)]);
  for (int i = 0; i < S; ++i) both("DT_" + name(i), v.thermal_diffusion[static_cast<std::size_t>(i)]);
  for (int i = 0; i < S; ++i) both("kT_" + name(i), v.thermal_diffusion_ratio[static_cast<std::size_t>(i)]);
  if (S == 2) {
    const double x12 = v.x[0] * v.x[1];
    const SonineValue& k = v.thermal_diffusion_ratio[0];
    both("alphaT_" + name(0) + "_" + name(1), {k.value / x12, k.error / x12, k.order, k.converged, k.status});
  }
  const int nd_order = S > 1 ? v.binary_diffusion[at(0, 1)].order : 0;
  out.push_back({"eta_order", static_cast<double>(v.eta.order), true});
  out.push_back({"kappa_order", static_cast<double>(v.kappa.order), true});
  out.push_back({"nD_order", static_cast<double>(nd_order), true});
  out.push_back({"kT_order", static_cast<double>(v.thermal_diffusion_ratio[0].order), true});
  out.push_back({"cross_sections", static_cast<double>(v.cross_sections), true});
  out.push_back({"evaluations", static_cast<double>(v.evaluations), true});
  return out;
}

}  // namespace ktc
