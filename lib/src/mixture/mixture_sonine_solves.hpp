#pragma once
// The Sonine–Galerkin solves of a dilute mixture (private to mixture/): the Galerkin matrices Λ
// and H with their error bounds, the frame of constants, and η, κ, the thermal problem (κ′, D_i^T,
// k_T,i) and the diffusion problem (Maxwell–Stefan, Fick) at one order N; the check of an order.
#include <ktc/dilute/mixture_brackets.hpp>
#include <ktc/mixture/mixture_transport.hpp>

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace ktc::detail::mixture_sonine {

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
Galerkin assemble(const MixtureOmega& om, const std::vector<double>& x, MixtureBracketKind kind, int size);

/// One value at one order.
struct Entry {
  double value = nan, error = nan, condition = nan;
};

void push(SonineSequenceResult& s, const Entry& e);

/// Everything the constants need: D, kT, c_D, the masses and mole fractions; the species' source
/// weights of η and κ (1 in the dilute gas, Enskog's K_i in a dense one: detail::weighted_eta_kappa).
struct Frame {
  int D = 0, S = 0;
  long double kT = 0, k = 0, cD = 0;
  std::vector<long double> m, x, eta_weight, kappa_weight;
};

/// η at order N: (kT/2)((D−1)(D+2)/c_D) Xᵀ H_N⁻¹ X, X = x on the p = 0 rows.
Entry viscosity(const Galerkin& H, const Frame& f, int N);

/// κ at order N (no diffusion velocities: p = 1 … N): k²T D(D+2)²/(4 c_D) gᵀ A⁻¹ g.
Entry conductivity(const Galerkin& L, const Frame& f, int N);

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

/// Throws unless 1 ≤ order ≤ max_mixture_order.
inline void check_order(const char* fn, int order) { require_index(fn, "order", order, max_mixture_order); }

}  // namespace ktc::detail::mixture_sonine
