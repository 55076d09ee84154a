#pragma once
/// \file dense/enskog_md.hpp
/// Enskog's theory of the dense fluid for any potential, with the hard body chosen by MD: the
/// thermal pressure (1/ρk)(∂P/∂T)_V = 1 + (1/k) ∂(PV_pot/N)/∂T by a central difference of two
/// isokinetic MD runs at T(1 ∓ dT) (velocity Verlet; ktc/md/eos.hpp), the hard body of the same
/// thermal pressure (ktc/dense/enskog.hpp: equivalent_hard_body), and Enskog's ratios applied to the
/// converged dilute Chapman–Enskog values (ktc/dilute/sonine_transport.hpp) — η = η0 · η/η0 and
/// likewise κ, D (docs/md_transport.md, "Enskog"). Errors: the thermal pressure's (from the two
/// runs' blocking errors) carried through the hard body as half the spread of the ratios at ±1σ,
/// plus the dilute value's own.
#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/state_point_method.hpp>
#include <ktc/potential/potential.hpp>

namespace ktc {

struct EnskogMdOptions {
  MdState state;
  double dT = 0.25;       ///< relative temperature step of the thermal-pressure difference, in (0, 1)
  double rel_tol = 1e-8;  ///< relative tolerance of the dilute Chapman–Enskog values' collision integrals
};

/// NaN where not measured (a run that did not finish: no thermal pressure, no hard body). With no
/// equivalent hard body (a thermal-pressure ratio at or below 1: status degenerate) the hard body is
/// the point (sigma 0, chi 1) and eta, kappa, D are the dilute values.
struct EnskogMdResult {
  double density = 0;
  long particles = 0;
  double eta = not_measured, eta_error = not_measured, kappa = not_measured, kappa_error = not_measured;
  double D = not_measured, D_error = not_measured;
  double eta0 = not_measured, kappa0 = not_measured, D0 = not_measured;  ///< the dilute (converged) values
  double sigma = not_measured, packing = not_measured, chi = not_measured;  ///< the equivalent hard body
  double thermal_pressure_ratio = not_measured, thermal_pressure_error = not_measured;
  /// The two EOS runs combined; its status the worst of theirs, the hard body's and the dilute
  /// values' (one not converged: inaccurate), with the reason of the worst.
  RunInfo run;
};

/// The thermal-pressure ratio and its error from two runs at s.temperature (1 ∓ dT) on the seeds
/// s.seed and s.seed + 1; `runs` receives their RunInfos.
std::pair<double, double> thermal_pressure_ratio(const Potential& p, const MdState& s, double dT, RunInfo runs[2]);

/// Throws InvalidArgument for a bad state (validate_run), dT outside (0, 1), rel_tol outside (0, 1).
void validate_enskog_md(const EnskogMdOptions& opt, const Potential& p);
EnskogMdResult enskog_md(const Potential& p, const EnskogMdOptions& opt);

const StatePointMethod<EnskogMdOptions, EnskogMdResult>& enskog_md_method();

}  // namespace ktc
