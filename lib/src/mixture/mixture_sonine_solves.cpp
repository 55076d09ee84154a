// The Sonine–Galerkin solves of a dilute mixture: see mixture/mixture_sonine_solves.hpp.
#include "mixture/mixture_sonine_solves.hpp"

#include "core/scaled_condition.hpp"

#include <Eigen/Cholesky>

#include <cmath>

namespace ktc::detail::mixture_sonine {

namespace {

long double bilinear(const VectorL& y, const MatrixL& dA, const VectorL& z) {
  return y.cwiseAbs().dot(dA * z.cwiseAbs());
}

double condition(const MatrixL& b) { return detail::scaled_condition(b); }

/// g_k = x_k/√m_k on the p = 1 rows of a block that starts at p = `first`.
VectorL heat_source(const Frame& f, int rows, int first) {
  VectorL g = VectorL::Zero(rows);
  for (int k = 0; k < f.S; ++k) g((1 - first) * f.S + k) = f.x[static_cast<std::size_t>(k)] / std::sqrt(f.m[static_cast<std::size_t>(k)]);
  return g;
}

}  // namespace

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

void push(SonineSequenceResult& s, const Entry& e) {
  s.value.push_back(e.value);
  s.error.push_back(e.error);
  s.condition.push_back(e.condition);
}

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

namespace {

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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace ktc::detail::mixture_sonine
