#pragma once
/// \file md/transverse_current.hpp
/// The wavenumber-dependent shear viscosity η(k) by equilibrium MD from the transverse-current
/// autocorrelation, and its k → 0 extrapolation.
///
/// The box is elongated along x (MdState::elongation = Lx/Ly, Ly = Lz). For the three wavevectors
/// along x, k_n = 2π n/Lx (n = 1, 2, 3), the transverse current of each velocity component a ⟂ x
/// (y in 2D; y and z in 3D) is
///
///   j_a(k, t) = Σ_i m c_{a,i} exp(i k x_i),
///
/// its real and imaginary parts (the cos and sin channels) being equivalent. Its normalised
/// autocorrelation, averaged over the components, both channels and the time origins,
///
///   c(t) = ⟨Re[j(k, t) j*(k, 0)]⟩ / ⟨|j(k, 0)|²⟩,
///
/// decays hydrodynamically like exp(−η k² t/ρ_m) (ρ_m = m N/V, the mass density). The memory
/// function's value at s = 0 is the viscosity at k:
///
///   η(k) = ρ_m / (k² ∫_0^∞ c(t) dt),
///
/// the integral (trapezoid rule) taken for mode n up to the lag t_max/n (the last lag at or
/// before it). Hydrodynamically mode n decays in τ_n = ρ_m/(η(k_n) k_n²), n² times faster than
/// mode 1 at constant η; η(k) falls with k, so τ_n falls more slowly than 1/n², and t_max/n keeps
/// mode n's end at least as many of its decay times away as mode 1's while η(k_n) ≥ η(k_1)/n.
/// The higher modes so do not add the noise of a long tail that has long decayed (with one t_max
/// for all, mode 3 of a short Lucy 2D run came out 4 ± 60; with t_max/n², mode 2 of another had
/// not decayed, c = 0.12 ± 0.02 at its end). t_max is mode 1's. The normalisation is the measured
/// ⟨|j(k, 0)|²⟩ (the correlation's own value at lag 0), not its equipartition value N m kT per
/// component and channel pair: the two agree in equilibrium, but the measured one cancels the
/// statistical error of C(0) against that of C(t) and is independent of the mean temperature.
///
/// The run: the Gaussian thermostat through the equilibration, the kinetic energy reset to (D/2)
/// N kT, then Newton (velocity Verlet, NVE) through `blocks` blocks of ⌈steps/blocks⌉ steps. Each
/// block has its own multiple-tau correlators (ktc/md/correlator.hpp; one per mode, 2(D − 1)
/// channels, transverse_points points per level), fed every step, so that its time origins lie
/// inside the block and its lags are ≤ t_max. Errors: η(k) is taken from the mean of the blocks'
/// correlations (each block's C(t) averaged, then normalised by the averaged C(0)); its standard
/// error, and those of the integral and of c_end, are the jackknife over the blocks (the analysis repeated leaving out
/// each block) — the ratio ρ_m/(k² ∫c) is not averaged block by block, which would be biased by the blocks' noise in
/// the denominator.
///
/// Whether the correlation has decayed by its end: each mode reports its integral up to its end
/// t_end (≤ t_max/n) and c_end = c(t_end) with their errors. The truncated tail of an
/// exponential makes η too high by the factor 1/(1 − c_end), so a mode is inaccurate when
/// |c_end| > max_transverse_c_end (5 %) *and* |c_end| > 3 × its error (a c_end within its noise
/// of zero is noise; its size is already in η's error). A mode is degenerate when the integral is
/// not positive or not finite, and inaccurate by check_error otherwise.
///
/// The k → 0 extrapolation: weighted least squares η(k) = η0 − a k² over the three modes (weights
/// 1/error²; the modes share a run, and their small correlation is neglected), η0's error from the
/// fit's covariance (not scaled by χ²); inaccurate by check_error or when the χ² probability (one
/// degree of freedom) is below min_fit_probability (ktc/md/sllod.hpp). In 3D this is η, to compare
/// with Green–Kubo's (ktc/md/green_kubo.hpp). In 2D there is no k → 0 limit: the stress
/// correlation's 1/t tail makes η(k) grow like ln(1/k), and η0 is only the intercept of the form
/// over these three k's. The result's status (run.status) is the worst of the run's, the modes'
/// and the fit's.
#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/state_point_method.hpp>
#include <ktc/potential/potential.hpp>

#include <array>
#include <vector>

namespace ktc {

/// The modes measured: k_n = 2π n/Lx, n = 1 … transverse_modes.
inline constexpr int transverse_modes = 3;

/// Points per level of the correlators (averaging 2): the lag grid's spacing is at most 2/64 of
/// the lag, so that the trapezoid rule's error on an exponential is ≈ 10⁻⁴ of the integral.
inline constexpr int transverse_points = 64;

/// The largest |c(t_end)| a mode is reported ok with (unless within 3 errors of zero).
inline constexpr double max_transverse_c_end = 0.05;

/// The transverse current's state unless told otherwise: green_kubo_state()'s (N = 1024, ρ = 4,
/// kT = 1, 200000 production steps after default_equilibration of them) in a box four times as
/// long along x as across (Lucy 2D: Lx = 32, Ly = 8, k_1 = 2π/32 = 0.196).
MdState transverse_current_state();

struct TransverseCurrentOptions {
  MdState state = transverse_current_state();
  int blocks = 8;  ///< blocks, each with its own correlators (≥ 2: the jackknife)
  /// Longest lag of the correlations and the end of mode 1's integral (mode n's: t_max/n). At the
  /// default state (Lucy 2D, N = 1024, Lx = 32, k_1 = 0.196; η(k_1) ≈ 3.1, ρ_m = 4) mode 1 decays
  /// in ρ_m/(η k_1²) ≈ 33: measured in 10⁶ steps (8 blocks, seed 1), c_1 = 0.50 at t = 23,
  /// 0.084 at 82 and 0.028 at 113, so that 120 (≈ 3.6 decay times, within a block of 250) leaves
  /// c_1(t_max) ≈ 0.02, a truncation of about 2 % (c_2(60) and c_3(40) are below 0.01). Its noise
  /// at the default length is larger (the defaults, seed 1: c_1(t_max) = −0.005 ± 0.125, η(k) =
  /// 3.43 ± 0.82, 3.14 ± 0.53, 3.15 ± 0.64 at k_1, k_2, k_3, 28 s of CPU): the small k is slow to
  /// average, and a precise η(k_1) needs several times the default steps.
  double t_max = 120;
};

/// One mode: its wavenumber, η(k) and the correlation's integral and end value, each with its
/// jackknife error; the correlation itself (mean over the blocks, normalised) on the result's t.
struct TransverseMode {
  double k = not_measured;
  double eta = not_measured, eta_error = not_measured;
  double t_end = not_measured;                                    ///< the last lag ≤ t_max/n: the integral's end
  double integral = not_measured, integral_error = not_measured;  ///< ∫_0^t_end c dt
  double c_end = not_measured, c_end_error = not_measured;        ///< c(t_end)
  std::vector<double> c;                                          ///< on the result's t up to t_end
  Status status = Status::ok;
};

/// η(k) of the three modes and η0 (NaN until the run has finished). `run`: its temperature the
/// production's mean, its energy drift the NVE production's; its status the worst of the run's,
/// the modes' and the fit's.
struct TransverseCurrentResult {
  double density = 0;
  long particles = 0;
  double mass_density = not_measured;  ///< ρ_m = m N/V
  std::vector<double> t;               ///< the correlations' lags
  std::array<TransverseMode, transverse_modes> modes;
  double eta0 = not_measured, eta0_error = not_measured;    ///< η(k) = η0 − a k²
  double slope = not_measured, slope_error = not_measured;  ///< a
  double chi2 = not_measured;                               ///< the fit's χ² (one degree of freedom)
  Status fit_status = Status::ok;
  RunInfo run;
};

/// ρ_m/(k² ∫ c dt) of one normalised correlation c on the lags t (trapezoid rule; t[0] = 0):
/// the analysis of one mode.
double transverse_current_viscosity(double k, double rho_m, const std::vector<double>& t, const std::vector<double>& c);

/// One mode from its blocks' unnormalised correlations C_b(t) on the lags t: η from their mean,
/// the jackknife errors and the status (above). Needs ≥ 2 blocks.
TransverseMode transverse_mode(double k, double rho_m, const std::vector<double>& t,
                               const std::vector<std::vector<double>>& blocks);

/// Fills the k → 0 fit (eta0, slope, chi2, fit_status) from the modes (needs positive errors;
/// NaN and degenerate otherwise).
void transverse_current_extrapolate(TransverseCurrentResult& r);

/// Throws InvalidArgument for a bad state (validate_run: the time step and the memory too),
/// blocks < 2, a non-positive t_max, one shorter than dt or longer than a block less one step, more blocks than steps,
/// or a potential in fewer than 2 dimensions.
void validate_transverse_current(const TransverseCurrentOptions& opt, const Potential& p);

/// η(k) and η0 by the transverse current (above). A run that leaves its sane range stops with
/// Status::unstable and NaN values.
TransverseCurrentResult transverse_current(const Potential& p, const TransverseCurrentOptions& opt);

/// The transverse current described once: options blocks, t_max; the columns N, k1,
/// eta_k1, eta_k1_error, c_end1, … k3 …, eta0, eta0_error, T_measured, energy_drift, steps,
/// status. Native engine only, one run per state point.
const StatePointMethod<TransverseCurrentOptions, TransverseCurrentResult>& transverse_current_method();

}  // namespace ktc
