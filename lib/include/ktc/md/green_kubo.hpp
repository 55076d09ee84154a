#pragma once
/// \file md/green_kubo.hpp
/// Shear viscosity η, heat conductivity κ and self-diffusion D of the dense fluid by equilibrium
/// MD and the Green–Kubo relations (docs/design.md, "Dense fluid"; docs/methods.md):
///
///   η = 1/((D−1)(D+2) V kT) ∫ ⟨Π̄(0) : Π̄(t)⟩ dt,  Π̄ the traceless symmetric part of the pressure
///       tensor times V (all its equivalent components: xy and (xx − yy)/2 in 2D, five in 3D);
///   κ = 1/(D V k T²) ∫ ⟨J(0)·J(t)⟩ dt,  J V = Σ_i e_i v_i + Σ_i W_i v_i (ktc/md/engine.hpp);
///   D = 1/(D N) ∫ Σ_i ⟨v_i(0)·v_i(t)⟩ dt, and from the mean-square displacement,
///       D_msd = the slope of ⟨|Δr|²⟩/(2D) over the last half of the lags.
///
/// Each of `runs` independent runs (seed + run; run in parallel on `threads`) is equilibrated with
/// the Gaussian thermostat, its kinetic energy reset to (D/2) N kT, then continued by Newton
/// (velocity Verlet, NVE) through `blocks` blocks of ⌈steps/blocks⌉ steps (never shorter than asked); each block has its own
/// multiple-tau correlators (ktc/md/correlator.hpp) sampled every step. Errors are standard errors
/// over the runs × blocks block values.
///
/// The cut-off: the integrals are reported against the cut-off time t (running integrals). With
/// t_cut > 0 the value is the mean running integral at t_cut (the first lag at or after it),
/// status ok. With t_cut = 0 (automatic) η and κ are the plateau of the blocks' running integrals
/// by the time-decomposition method (ktc/md/gk_plateau.hpp: value, error, its window end as t_cut,
/// `plateau`, the tail slope dI/d ln t with its error), which is not biased low as the first noise
/// crossing is. When gk_plateau finds no plateau or cannot fit (fewer than 4 blocks or 8 lags in
/// its window), the value falls back to the old rule — the integral at the first lag from which
/// the mean correlation stays within twice its standard error for three consecutive lags — with
/// the tail slope and the reason. In 3D, or when the fit failed, that estimate (and the result,
/// run.status, the worst of them) is inaccurate: give t_cut or run longer. In 2D the correlations
/// decay like 1/t at long times and the integrals grow like ln t (Alder & Wainwright): no plateau
/// is the physics, the value is a property of its cut-off and of N (larger boxes cut the tail off
/// later), and the result is ok with t_cut and the tail slope beside the value — report all three.
/// D (the VACF) keeps the first-noise rule for t_cut = 0.
#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>
#include <ktc/potential/potential.hpp>

#include <string>
#include <vector>

namespace ktc {

/// Green–Kubo's state unless told otherwise: MdState's with 200000 production steps per run after
/// default_equilibration of them — η and κ to about 5 % for Lucy's fluid in 2D at ρ = 4, kT = 1
/// (N = 1024), in about a minute on 2 cores (docs/md_transport.md).
MdState green_kubo_state();

struct GreenKuboOptions {
  MdState state = green_kubo_state();
  int runs = 2;       ///< independent runs
  int blocks = 8;     ///< blocks per run
  double t_max = 4;   ///< longest lag of the correlations (the lags reported are those ≤ t_max)
  double t_cut = 0;   ///< cut-off of the integrals; 0: automatic (above)
  int threads = 1;
  bool diffusion = true;  ///< the VACF and MSD (D·N more correlator channels)
  int points = 16;        ///< correlator points per level (averaging 2)
  /// Precision on demand (ktc/md/target_error.hpp): rounds of one block per run are added until η
  /// and κ (at the automatic or stated cut-off) reach target.error; native engine only.
  TargetRequest target;
};

/// A running Green–Kubo integral in the coefficient's units: the correlation (normalised like the
/// integrand), its integral up to t, and their standard errors.
struct RunningIntegral {
  std::vector<double> t, acf, acf_error, integral, integral_error;
};

struct TransportEstimate {
  double value = not_measured, error = not_measured;
  double t_cut = not_measured;  ///< the cut-off the value is taken at (the plateau's window end when automatic)
  bool plateau = false;         ///< the value is gk_plateau's asymptote (automatic cut-off, a plateau found)
  double tail_slope = not_measured, tail_slope_error = not_measured;  ///< dI/d ln t at the window's end (automatic only)
  Status status = Status::ok;   ///< ok; inaccurate with the automatic cut-off when no plateau (3D) or too short a run to fit
  std::string reason;           ///< why the value is not a plateau (automatic cut-off); empty otherwise
};

/// Bytes one Green–Kubo run holds (its Simulation's md_memory_estimate, a block's correlators —
/// with diffusion 2·D·N channels of them —, its sample buffer and its blocks' correlations). All
/// `runs` are held at once: green_kubo refuses runs × this beyond max_md_memory, before anything is
/// allocated (--runs 100000 grew past 4.8 GB into bad_alloc).
double green_kubo_run_memory(const GreenKuboOptions& opt, const Potential& p);

/// The most runs, and the most blocks per run, of one Green–Kubo call (each block holds its own
/// correlators: beyond this the memory, not the statistics, is the limit).
inline constexpr int max_runs = 100'000;

/// Green–Kubo's coefficients (NaN until the runs have finished). `run`: the runs together
/// (combine); its temperature the mean over the blocks, its energy drift the largest of the NVE
/// productions'.
struct GreenKuboResult {
  double density = 0;
  long particles = 0;
  double PV_pot = not_measured, PV_pot_error = not_measured;  ///< potential part of PV/N from the pressure-tensor trace
  TransportEstimate eta, kappa, D, D_msd;
  /// Yeh–Hummer's D∞ = D + ξ kT/(6π η L) (ktc/md/finite_size.hpp) from this run's D (VACF), η and
  /// measured kT (run.temperature); NaN in 2D, in an elongated box, without diffusion or with a non-finite or non-positive η.
  double D_inf = not_measured, D_inf_error = not_measured;
  RunningIntegral eta_t, kappa_t, D_t;
  RunInfo run;
  TargetOutcome target;  ///< how a run under a target error ended (requested false without one)
};

/// Mean and standard error over blocks of a correlation (one vector per block, on the times t)
/// and of its running integral (trapezoid rule). Shared by the native and the LAMMPS engine.
RunningIntegral running_integrals(const std::vector<double>& t, const std::vector<std::vector<double>>& blocks);

/// The integral at t_cut (the first lag at or after it), or with t_cut = 0 where the correlation
/// is first lost in its noise (above; the fallback rule).
TransportEstimate value_at_cut(const RunningIntegral& r, double t_cut);

/// What the running integrals do at long times: converge (3D) or grow like ln t (2D, the 1/t
/// tail of the correlations).
enum class GkTail { converges, logarithmic };
inline GkTail gk_tail(int dim) { return dim == 2 ? GkTail::logarithmic : GkTail::converges; }

/// With t_cut > 0 value_at_cut(r, t_cut); with t_cut = 0 gk_plateau over the blocks' running
/// integrals (`blocks`: the per-block correlations on r.t, integrated by the trapezoid rule as in
/// running_integrals). When it finds no plateau or cannot fit, the value is value_at_cut(r, 0)
/// with the tail slope and a reason (`name` prefixes it); the status is inaccurate, except for no
/// plateau with GkTail::logarithmic, where a rising tail is expected: ok, the value at its stated
/// cut-off (t_cut) beside the slope.
TransportEstimate automatic_value(const RunningIntegral& r, const std::vector<std::vector<double>>& blocks, double t_cut,
                                  const std::string& name, GkTail tail = GkTail::converges);

/// The independent block estimates of one or more runs: the lag times; per block the correlations
/// of η and κ in the coefficients' units, the mean temperature and PV_pot/N.
struct GreenKuboBlocks {
  std::vector<double> t;
  std::vector<std::vector<double>> eta, kappa;
  std::vector<double> T, pv_pot;
  /// Adds another run's blocks (on the same lags).
  void append(const GreenKuboBlocks& b);
};

/// Fills η, κ (running integrals and the values at t_cut), the mean temperature (run.temperature),
/// PV_pot/N with its error and the status (degenerate, inaccurate) from the blocks — the one place
/// both engines (native and LAMMPS) turn blocks into a result.
void summarise_blocks(const GreenKuboBlocks& b, double t_cut, GkTail tail, GreenKuboResult& res);

/// Throws InvalidArgument for a bad state (ktc/md/state.hpp), runs or blocks < 1 (2 in all) or
/// beyond max_runs, a non-positive t_max, t_max longer than a block, t_cut beyond t_max, or a potential the engine cannot integrate.
GreenKuboResult green_kubo(const Potential& p, const GreenKuboOptions& opt);

/// What green_kubo refuses before it runs, every independent refusal at once (check_all: a time
/// step and a t_max that are both wrong in one message): for a caller that checks every state
/// point before the first run.
void validate_green_kubo(const GreenKuboOptions& opt, const Potential& p);

}  // namespace ktc
