#pragma once
/// \file chapman_enskog.hpp
/// Chapman–Enskog transport coefficients of a dilute gas in D = 2 and D = 3, first approximation
/// (one Sonine polynomial), from the collision integrals of ktc/dilute/collision.hpp:
///
///     3D: η = 5kT / (8 Ω^(2,2)),        κ = (15/4)(k/m) η,   nD = 3kT / (8 m Ω^(1,1))
///     2D: η = kT / (2√π Ω^(2,2)),       κ = 4 (k/m) η,        nD = kT / (2√π m Ω^(1,1))
///
/// (3D: Hirschfelder, Curtiss & Bird 1954, Eqs. 8.2-10, 8.2-31, 8.2-44 with μ = m/2.) The 2D
/// viscosity is Hoover & Hess (1996) Eq. for ω_η: η = P/ω_η with ω_η = 2(N/V)(kT/m)^{1/2}
/// ∫γ⁶e^{−γ²}dγ ∫sin²χ db; the 2D conductivity ratio 4 is Sengers' (quoted by Gass 1971), and the
/// 2D self-diffusion follows from the momentum-transfer cross section as in 3D. In general D the
/// first-order ratio (m/k)κ/η is D(D+2)/(2(D−1)). Hard disks give η = (1/2σ)(mkT/π)^{1/2},
/// κ = (2k/σ)(kT/πm)^{1/2}, nD = (1/2σ)(kT/πm)^{1/2}; hard spheres η = (5/16σ²)(mkT/π)^{1/2}.
/// nD is the self-diffusion coefficient times the number density (independent of density).
#include <ktc/dilute/collision.hpp>

#include <vector>

namespace ktc {

/// First-approximation transport coefficients with error estimates.
struct TransportResult {
  double T = 0;
  double eta = 0, eta_error = 0;
  double kappa = 0, kappa_error = 0;
  double nD = 0, nD_error = 0;  ///< n·D: number density × self-diffusion coefficient
  long cross_sections = 0, chi_evaluations = 0, evaluations = 0;
  Status status = Status::ok;
};

/// (m/k) κ/η at first order: D(D+2)/(2(D−1)) — 4 in 2D, 15/4 in 3D.
double first_order_eucken_ratio(int dim);

/// (m/k) κ/η of two kinetic models of the collision operator, for comparison with the Boltzmann
/// value (Hoover & Hess 1996 quote 2 and 4/3 in 2D). The Krook–Boltzmann (BGK) equation relaxes
/// every moment at one rate 1/τ: η = nkTτ, κ = ((D+2)/2)(k/m) nkTτ, ratio (D+2)/2. The Fokker–Planck
/// (Rayleigh–Kramers) operator ζ∇_v·(v f + (kT/m)∇_v f) has Hermite eigenfunctions: the traceless
/// v°v decays at 2ζ and the heat flux (v² − (D+2)kT/m)v at 3ζ, so η = nkT/(2ζ),
/// κ = ((D+2)/2)(k/m) nkT/(3ζ), ratio (D+2)/3.
double bgk_eucken_ratio(int dim);
double fokker_planck_eucken_ratio(int dim);

/// η, κ, nD from collision integrals that include (l, s) = (1, 1) and (2, 2).
TransportResult first_order_transport(const CollisionIntegralResult& omega, const CollisionOptions& opt = {});

/// η, κ, nD at temperature T. The γ-quadrature is controlled on Ω^(2,2), so η and κ meet
/// opt.rel_tol; nD comes from the same nodes with its own error estimate (Q^(1) has a
/// δ ln|δ| singularity at E = φ(0) for a soft core, so nD can be less accurate: compute
/// collision_integrals(p, T, 1, 1, opt) for a controlled Ω^(1,1)).
TransportResult first_order_transport(const Potential& p, double T, const CollisionOptions& opt = {});

/// The same at many temperatures, sharing one cross-section table (ktc/dilute/cross_section_table.hpp)
/// over the energies all of them need: the cross sections are paid for once, each temperature
/// then costs a γ-quadrature over table look-ups. The table's nodes and then the temperatures are
/// processed by opt.threads workers; the result does not depend on their number. Each TransportResult reports the
/// table's total work in its counters (the same numbers in every row). Throws InvalidArgument for an empty list or a
/// bad T.
std::vector<TransportResult> first_order_transport(const Potential& p, const std::vector<double>& T,
                                                   const CollisionOptions& opt = {});

}  // namespace ktc
