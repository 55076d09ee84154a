#pragma once
/// \file md/sllod.hpp
/// Shear viscosity by non-equilibrium MD: the SLLOD equations of motion in planar Couette flow
/// u_x = γ̇ y with Lees–Edwards sliding-brick boundaries (ktc/md/engine.hpp), 2D and 3D,
///
///   ṙ = c + γ̇ y x̂,   m ċ = F − γ̇ m c_y x̂ − α m c,
///
/// where c is the peculiar velocity and α the thermostat on it (ktc/md/state.hpp: Gauss's
/// isokinetic constraint, the paper's rescaling, or none). η(γ̇) = −⟨P_xy⟩/γ̇; the normal-stress
/// differences N1 = ⟨P_xx − P_yy⟩ and, in 3D, N2 = ⟨P_yy − P_zz⟩. Averages over the production steps
/// after the equilibration (also sheared), with standard errors by blocking (Flyvbjerg & Petersen).
///
/// Not Debian LAMMPS' `fix nvt/sllod` (2021/2022), which applies the γ̇ c_y coupling twice (the
/// issue's trap (a)): here the coupling enters each kick exactly once and a test checks that on an
/// ideal gas Σ c_x c_y changes by exactly −γ̇ Σ c_y² dt per step.
///
/// zero_rate_viscosity: weighted least squares η(γ̇) = η0 + a γ̇^e over the rates given (e = 1 by
/// default; SLLOD's η is even in γ̇, and mode coupling predicts η0 − A γ̇^{1/2} in 3D and a
/// logarithm in 2D, so the fit form is a choice the caller states), with η0's standard error.
#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>
#include <ktc/potential/potential.hpp>

#include <string>
#include <vector>

namespace ktc {

/// The least nonzero shear per step |γ̇|·dt (√ε of a double, about 1.5e-8): the relative size of
/// the rate's terms in a step (γ̇ c_y dt against c, γ̇ y dt against the box). Below it they carry
/// fewer than half a double's digits — at 1e-300 none, the run is equilibrium MD and −⟨P_xy⟩/γ̇ its
/// noise over the rate (η = −2.6e299 ± 5.7e298 was reported ok) — so sllod_shear refuses such a rate.
inline constexpr double min_shear_per_step = 1.4901161193847656e-08;

struct SllodOptions {
  MdState state;
  double rate = 0.1;  ///< γ̇ (any sign; 0 is equilibrium MD under the same integrator)
  Thermostat thermostat = Thermostat::gaussian;
  int blocks = 16;  ///< coarsest blocking level of the standard errors
  /// Precision on demand (ktc/md/target_error.hpp): coarse blocks (steps/blocks each) are added
  /// until η reaches target.error; a nonzero rate only.
  TargetRequest target;
};

/// SLLOD's stresses (NaN until the run has finished; the temperature of the peculiar motion and the
/// momentum at the end are in `run`).
struct SllodResult {
  double density = 0, rate = 0;
  long particles = 0;
  double eta = not_measured, eta_error = not_measured;  ///< −⟨P_xy⟩/γ̇ (NaN at γ̇ = 0)
  double P_xy = not_measured, P_xy_error = not_measured;
  double N1 = not_measured, N1_error = not_measured, N2 = not_measured, N2_error = not_measured;  ///< N2: NaN in 2D
  double PV_pot = not_measured, PV_pot_error = not_measured;  ///< potential part of PV/N (trace)
  RunInfo run;
  TargetOutcome target;  ///< how a run under a target error ended (requested false without one)
};

/// Throws InvalidArgument for a bad state, blocks < 2, steps < blocks, or 0 < |rate|·dt < min_shear_per_step.
SllodResult sllod_shear(const Potential& p, const SllodOptions& opt);

struct ZeroRateFitResult {
  double eta0 = 0, eta0_error = 0, slope = 0, slope_error = 0;
  double chi2_dof = 0;  ///< NaN with two rates
  double exponent = 1;
  /// ok, or inaccurate when η0 fails check_error or the fit's χ² is beyond what its errors allow:
  /// a probability below min_fit_probability of a χ² as large (the form η0 + a γ̇^e does not
  /// describe the rates, or their errors are too small to be true).
  Status status = Status::ok;
};

/// The least χ² probability (upper tail, the fit's degrees of freedom) of a fit reported ok.
inline constexpr double min_fit_probability = 1e-3;

/// Needs at least two results at distinct nonzero rates with positive errors.
ZeroRateFitResult zero_rate_viscosity(const std::vector<SllodResult>& runs, double exponent = 1);

}  // namespace ktc
