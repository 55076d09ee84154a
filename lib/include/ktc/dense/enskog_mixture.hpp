#pragma once
/// \file md/enskog_mixture.hpp
/// Enskog's dense-gas theory for mixtures of hard disks (2D) and hard spheres (3D): the contact
/// values of the pair distribution, the equation of state and the first Enskog approximation of
/// the binary diffusion coefficients, and the equivalent hard-body mixture of a soft one (the
/// one-species recipe of ktc/dense/enskog.hpp, with one rule for the diameters).
///
/// With number densities n_k, diameters σ_k, σ_ij = (σ_i + σ_j)/2, d_ij = σ_i σ_j/(σ_i + σ_j):
///   - 3D, Boublík (J. Chem. Phys. 53, 471 (1970)) and Mansoori, Carnahan, Starling & Leland
///     (J. Chem. Phys. 54, 1523 (1971)), ξ_l = (π/6) Σ_k n_k σ_k^l:
///       χ_ij = 1/(1 − ξ_3) + 3 d_ij ξ_2/(1 − ξ_3)² + 2 d_ij² ξ_2²/(1 − ξ_3)³;
///   - 2D, Jenkins & Mancini (J. Appl. Mech. 54, 27 (1987)), φ = (π/4) Σ_k n_k σ_k²,
///     ξ_1 = (π/4) Σ_k n_k σ_k:   χ_ij = 1/(1 − φ) + (9/8) d_ij ξ_1/(1 − φ)²;
/// both are Carnahan–Starling's and Henderson's one-species values for equal diameters. The
/// pressure is PV/NkT = 1 + n Σ_ij x_i x_j b_ij χ_ij with b_ij = πσ_ij²/2 (2D), 2πσ_ij³/3 (3D), and
/// Enskog's first approximation of the Maxwell–Stefan coefficients is 𝒟_ij = 𝒟_ij^0/χ_ij.
///
/// The equivalent hard-body mixture of a soft one at density n and mole fractions x: diameters
/// σ_k = s·h_k proportional to the like potentials' ranges h_k (the rule), the one factor s set by
/// 1 + n Σ x_i x_j b_ij χ_ij = (1/nk)(∂P/∂T)_V, the measured thermal-pressure ratio.
///
/// Enskog's viscosity and heat conductivity of a hard-body mixture at Sonine order N (the revised
/// Enskog theory; López de Haro, Cohen & Kincaid, J. Chem. Phys. 78, 2746 (1983) in 3D, the same
/// derivation in D dimensions; docs/mixtures.md, "Enskog"): the dilute Sonine system with each
/// pair's brackets times χ_ij and species i's source and flux times
///   K_i^η = 1 + (4/(D+2)) Σ_j n_j b_ij χ_ij M_ji,   K_i^κ = 1 + (12/(D+2)) Σ_j n_j b_ij χ_ij M_ij M_ji
/// (M_ij = m_i/(m_i + m_j)), plus the purely collisional transfer of the local Maxwellian,
///   η_c = (2B_D/((D+2)π)) Σ_ij n_i n_j χ_ij σ_ij^{D+1} (2π μ_ij kT)^{1/2},
///   κ_c = (2B_D/π) k Σ_ij n_i n_j χ_ij σ_ij^{D+1} (2π μ_ij kT)^{1/2}/(m_i + m_j),
/// with B_D = b_ij/σ_ij^D (π/2, 2π/3); κ at zero diffusion flux. One species: K^η = 1 + 2bnχ/(D+2),
/// K^κ = 1 + 3bnχ/(D+2), and at first order the ratios of ktc/dense/enskog.hpp with the first
/// approximation's constants.
#include <ktc/core/error.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <vector>

namespace ktc {

/// χ_ij, row-major S × S, for diameters `sigma` and number densities `n` (per species).
/// Throws InvalidArgument for a bad dim, sizes that differ, a negative density or a diameter
/// that is not positive, or a packing fraction ≥ 1.
std::vector<double> mixture_contact_values(int dim, const std::vector<double>& sigma, const std::vector<double>& n);

/// PV/NkT − 1 = n Σ_ij x_i x_j b_ij χ_ij of the hard-body mixture.
double hard_mixture_excess_pressure(int dim, const std::vector<double>& sigma, const std::vector<double>& n);

struct EquivalentHardMixture {
  std::vector<double> sigma;  ///< per species
  std::vector<double> chi;    ///< χ_ij, S × S
  double packing = 0;
  /// 𝒟_ij/𝒟_ij^0 = 1/χ_ij (S × S; the diagonal is the self-diffusion ratio of each species' tracer)
  std::vector<double> diffusion_ratio;
  Status status = Status::ok;  ///< degenerate when the thermal-pressure excess is ≤ 0 (no hard body)
};

/// The hard-body mixture with diameters ∝ `ranges` whose excess pressure is
/// thermal_pressure_ratio − 1 at total density `density` and mole fractions x (bisection on the
/// packing fraction to rounding).
struct HardMixtureTransportResult {
  SonineSequenceResult eta, kappa;  ///< orders 1 … N: the whole (kinetic, collisional transfer, Maxwellian)
  double eta_maxwellian = 0, kappa_maxwellian = 0;  ///< η_c, κ_c (in every order's value)
  std::vector<double> K_eta, K_kappa;  ///< per species
  std::vector<double> chi;             ///< χ_ij used, S × S
  /// 𝒟_ij/𝒟_ij^0 = 1/χ_ij, Enskog's first approximation of the Maxwell–Stefan coefficients
  std::vector<double> diffusion_ratio;
  Status status = Status::ok;
};

/// Enskog's η and κ of hard disks (2D) or spheres (3D) with diameters `sigma`, masses `mass` and
/// number densities `n` (per species) at temperature T, orders 1 … `order` (≤ max_mixture_order);
/// χ_ij from mixture_contact_values, or `chi` (S × S, symmetric) when given. `order_tol` marks each
/// sequence's converged order (as mixture_transport's: every later step within order_tol·|value|). Throws
/// InvalidArgument for bad sizes, diameters, masses, densities (at least one positive), T, order,
/// order_tol or χ.
HardMixtureTransportResult enskog_mixture_transport(int dim, const std::vector<double>& sigma,
                                                    const std::vector<double>& mass, const std::vector<double>& n,
                                                    double T, int order, double boltzmann = 1,
                                                    const std::vector<double>& chi = {},
                                                    double order_tol = SonineOrderOptions{}.order_tol);

EquivalentHardMixture equivalent_hard_mixture(int dim, double density, const std::vector<double>& x,
                                              const std::vector<double>& ranges, double thermal_pressure_ratio);

}  // namespace ktc
