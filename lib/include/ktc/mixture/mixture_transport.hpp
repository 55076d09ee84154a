#pragma once
/// \file mixture_transport.hpp
/// Chapman–Enskog transport of a dilute gas mixture at Sonine order N, in D = 2 and 3: the
/// viscosity, the heat conductivity, the multicomponent diffusion coefficients (Maxwell–Stefan
/// and Fick), the thermal diffusion coefficients and ratios, with error estimates and the
/// convergence of each along N (docs/mixtures.md has the derivation and the conventions).
///
/// Each species' perturbation is expanded in the Sonine functions of ktc/dilute/mixture_brackets.hpp and
/// the linearised Boltzmann equations are solved by Galerkin's method, with
///
///     Λ_{kp,lq} = x_k δ_kl Σ_j x_j [F_p, F_q]'_kj + x_k x_l [F_p(W_k), F_q(W_l)]''_kl
///
/// (vector functions; the tensor matrix H for the viscosity likewise). Order N means, as in
/// Chapman & Cowling's ξ-th approximation and for one species:
///   - η and the diffusion coefficients: p = 0 … N − 1 (N functions per species);
///   - the conductivity κ (no diffusion fluxes): p = 1 … N;
///   - κ' (no diffusion forces), D_i^T, k_T,i: p = 0 … N (their first approximation needs p = 0, 1).
/// Every value is a density-free combination: η, κ, κ', D_i^T and k_T as they are, the diffusion
/// coefficients times the number density n. Definitions (V_i the diffusion velocity of species i
/// in the mass-average frame, d_i the diffusion forces, Σ d_i = 0, y_i the mass fractions):
///   - Maxwell–Stefan, symmetric:  d_i = Σ_j (x_i x_j / 𝒟_ij)(V_j − V_i) − k_T,i ∇ln T·(…): at
///     N = 1 𝒟_ij is the binary diffusion coefficient 3kT/(16 n μ_ij Ω_ij^(1,1)) (3D),
///     kT/(4√π n μ_ij Ω_ij^(1,1)) (2D), independent of composition; `binary_diffusion`;
///   - Fick, Hirschfelder–Curtiss–Bird's multicomponent D_ij (D_ii = 0, not symmetric), mass-average
///     frame: V_i = (n²/(n_i ρ)) Σ_j m_j D_ij d_j − D_i^T ∇ln T/(n_i m_i); `fick_diffusion`; for
///     two species D_12 = 𝒟_12;
///   - thermal diffusion ratios: without diffusion velocities d_i = −k_T,i ∇ln T (Σ k_T,i = 0;
///     k_T,i > 0: species i gathers on the cold side); for two species α_T = k_T,1/(x_1 x_2), the
///     factor of the first species relative to the second (> 0: the first to the cold side);
///   - κ: q = −κ ∇T when every V_i = 0 (the steady state; what a measurement gives), and κ' the
///     coefficient of ∇T when every d_i = 0, beside the enthalpy flux ((D+2)/2) kT Σ n_i V_i.
#include <ktc/dilute/collision.hpp>
#include <ktc/mixture/mixture.hpp>
#include <ktc/core/named_value.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <string>
#include <vector>

namespace ktc {

/// The collision integrals of every pair of a mixture at one temperature, each with its reduced
/// mass (CollisionOptions::mass = 2μ_ij).
struct MixtureOmega {
  double T = 0;
  int dim = 0;
  std::vector<double> mass;                    ///< per species
  std::vector<CollisionIntegralResult> pairs;  ///< (i, j), i ≤ j, row by row as Mixture's
  const CollisionIntegralResult& at(int i, int j) const;
  int species() const { return static_cast<int>(mass.size()); }
};

/// The sequences N = 1 … order of every coefficient at one temperature and composition.
/// S × S tables are indexed i·S + j (diagonal entries of `binary_diffusion` are empty; Fick's are
/// zero by definition).
struct MixtureTransportResult {
  double T = 0;
  int dim = 0, species = 0;
  std::vector<double> x;
  SonineSequenceResult eta, kappa, kappa_prime;
  std::vector<SonineSequenceResult> binary_diffusion, fick_diffusion;  ///< n𝒟_ij, n D_ij
  std::vector<SonineSequenceResult> thermal_diffusion;                 ///< D_i^T
  std::vector<SonineSequenceResult> thermal_diffusion_ratio;           ///< k_T,i
  long cross_sections = 0, chi_evaluations = 0, evaluations = 0;
  Status stage = Status::ok;   ///< the pairs' collision integrals'
  Status status = Status::ok;  ///< the worst of stage and every sequence's own (degenerate)

  const SonineSequenceResult& nD(int i, int j) const { return binary_diffusion.at(static_cast<std::size_t>(i * species + j)); }
  const SonineSequenceResult& fick(int i, int j) const { return fick_diffusion.at(static_cast<std::size_t>(i * species + j)); }
};

/// The highest order of a mixture computation (its vector brackets use Q^(l) up to l = N + 1).
inline constexpr int max_mixture_order = max_sonine_order;

/// The sequences from the pair collision integrals (which must hold the (l, s) of
/// mixture_omega_indices(dim, order)) at mole fractions x. `order_tol` is the convergence test's:
/// converged at N when every later step up to `order` is within order_tol·|value| plus the two
/// values' numerical errors. Throws InvalidArgument for a bad order, order_tol, x or omega.
MixtureTransportResult mixture_transport(const MixtureOmega& omega, const std::vector<double>& x, int order,
                                         double order_tol = 1e-6, double boltzmann = 1);

/// The (l, s) a mixture computation of `order` needs.
std::vector<OmegaIndex> mixture_omega_indices(int dim, int order);

/// Every pair's collision integrals at every T (one cross-section table per distinct pair
/// potential, shared across temperatures and across pairs of one potential, whose Ω differ only
/// by the reduced mass), controlled on every (l, s) of the order. Result [T index].
std::vector<MixtureOmega> mixture_collision_integrals(const Mixture& mixture, const std::vector<double>& T, int order,
                                                      const CollisionOptions& opt = {});

/// The coefficients at the requested order (SonineOrderOptions: 1 … max_mixture_order, or 0 for
/// the converged order of each, searched up to max_order), at every temperature and composition:
/// result[t · compositions + c]. Every value has its own status (SonineValue: the collision
/// integrals' judged against its error, degenerate for a matrix that is not positive definite,
/// max_iterations when order 0 found no converged order for it); `status` is the worst of them.
struct MixtureCoefficientsResult {
  double T = 0;
  std::vector<double> x;
  SonineValue eta, kappa, kappa_prime;
  std::vector<SonineValue> binary_diffusion, fick_diffusion, thermal_diffusion, thermal_diffusion_ratio;
  long cross_sections = 0, chi_evaluations = 0, evaluations = 0;
  Status status = Status::ok;
};
std::vector<MixtureCoefficientsResult> mixture_transport(const Mixture& mixture, const std::vector<double>& T,
                                                         const std::vector<std::vector<double>>& compositions,
                                                         const SonineOrderOptions& order = {},
                                                         const CollisionOptions& opt = {});

/// The values of one result at `order` (0: converged), as mixture_transport above, each with its
/// own status (sonine_value: the collision integrals' judged against its error at `tolerance`, the
/// Ω's relative tolerance); the row's status is the worst of them.
MixtureCoefficientsResult mixture_values(const MixtureTransportResult& r, int order, double rel_tol = 0);

/// The sign convention of k_T and α_T, as the apps print it ("# convention:", --help) and
/// Python's docstring states it (docs/mixtures.md).
inline constexpr const char* thermal_diffusion_convention =
    "kT_A > 0: species A gathers on the cold side (without diffusion velocities d_A = -kT_A grad ln T; "
    "the kT_A sum to 0); alphaT_A_B = kT_A/(x_A x_B), the thermal diffusion factor of A relative to B "
    "(two species): grad x_A = -alphaT_A_B x_A x_B grad ln T, so alphaT_A_B > 0: A to the cold side, B to the hot "
    "(alphaT_B_A = -alphaT_A_B)";

/// The Maxwell–Stefan diffusion coefficient at pressure p of the dilute (ideal) gas:
/// 𝒟 = n𝒟/n with n = p/(k_B T), i.e. nD · k_B T / p. In SI, p in Pa (3D) or N/m (2D) gives 𝒟 in
/// m²/s in either dimension; reduced units likewise (k_B = 1). Throws InvalidArgument unless p and
/// T are finite and > 0.
double diffusion_at_pressure(double nD, double T, double pressure, double boltzmann = 1);

/// Throws InvalidArgument (naming `function`) unless p is finite and > 0: the apps' --p, Python's p=.
void validate_pressure(const char* function, double pressure);

/// What mixture_columns names besides the values themselves.
struct MixtureColumnOptions {
  double pressure = 0;   ///< > 0: D_A_B = 𝒟_AB at this pressure (diffusion_at_pressure) beside each nD_A_B
  double boltzmann = 1;  ///< k_B of the pressure's n = p/(k_B T)
};

/// The values as named numbers, in the order and with the names ktc-mixture's columns and
/// Python's ktc.mixture_transport use: x_A … per species, then eta, kappa, kappa_prime, nD_A_B
/// (i < j; with a pressure each followed by D_A_B), fick_A_B (i ≠ j), DT_A, kT_A, alphaT_A_B (two
/// species only: A the first, B the second; thermal_diffusion_convention), each followed by its
/// `_error`, then eta_order, kappa_order, nD_order (the first pair's), kT_order, cross_sections,
/// evaluations. (The status is not a number: v.status.)
std::vector<NamedValue> mixture_columns(const Mixture& mixture, const MixtureCoefficientsResult& v,
                                        const MixtureColumnOptions& o = {});

}  // namespace ktc
