#pragma once
/// \file gk_plateau.hpp
/// The plateau of a Green–Kubo running integral, with an error and an honest "there is none".
///
/// **Method**: the time-decomposition method of Zhang, Otani & Maginn, J. Chem. Theory Comput. 11,
/// 3537 (2015), doi:10.1021/acs.jctc.5b00351. From the running integrals I_b(t) of independent
/// blocks (one per block; the blocks of ktc's Green–Kubo are TDM's independent trajectories):
///
///  1. the mean Ī(t) and its standard error s(t) over the blocks;
///  2. the fit window [0, t_w]: up to the last lag before s(t) first exceeds
///     `window_fraction` · |Ī(t)| (TDM: where the standard deviation reaches 40 % of the mean; here
///     on the standard error, so that the window does not depend on how a run is cut into blocks
///     and grows as blocks are added; 40 % of the standard deviation over n blocks is 40 %/√n of
///     the standard error, so the default 10 % is TDM's rule at n = 16, ktc's 2 runs × 8 blocks);
///  3. s(t) ≈ a t^β by least squares in (ln t, ln s) over the window (TDM's power law);
///  4. the weighted least-squares fit of
///        Ī(t) ≈ A [w (1 − e^{−t/τ1}) + (1 − w)(1 − e^{−t/τ2})]
///     (TDM's double exponential, normalised so that the asymptote A is a parameter), each lag
///     weighted by its trapezoid width Δt_k — the lags of the multiple-tau correlator are
///     geometric, TDM's uniform — times 1/(a t^β)^weight_exponent (TDM: 1/t^β, exponent 1). The
///     model is linear in A w and A (1 − w): for each (ln τ1, ln τ2) those two come from a 2 × 2
///     weighted linear fit (variable projection), and (ln τ1, ln τ2) are found by a grid then
///     Nelder–Mead, both bounded (`max_iterations`);
///  5. value = A. Its error: the jackknife over blocks (the fit repeated leaving out each block,
///     on the same window and weights) and, in quadrature, the misfit — the root mean square of
///     Ī − fit over the second half of the window (in ln t), which is where a model that does not
///     describe the tail shows; with a good model it is a fraction of s(t_w).
///
/// The slowest time is bounded by t_w/5 (99 % of its exponential's integral inside the window), so
/// the value is a property of the data, not an extrapolation far beyond them.
///
/// **No plateau**: `tail_slope` = dI/d ln t by least squares over the last decade of the window
/// ([t_w/10, t_w]), block by block, with its standard error. When it exceeds `tail_slope_sigmas`
/// (3) standard errors *and* the fit follows it only with its slowest time at that bound, the
/// running integral still rises where the window ends in a way no resolved exponential describes:
/// `plateau` is false and the status inaccurate, with the reason. This is the 2D case, where the
/// correlations decay like 1/t and I grows like ln t: report the running integral at a stated
/// cut-off and the tail's slope. (A slow exponential that the data resolve is a plateau — the fit
/// takes a slow time inside the bound; one that the window does not resolve is reported as none:
/// then t_max is too short.)
///
/// **When not to use**: for a correlation that oscillates about zero for a long time (a solid, a
/// strongly bound liquid) two exponentials do not describe I(t); the misfit then grows and says so.
/// Use a stated cut-off there. Bias: the fit is to the mean of the blocks, so the asymptote carries
/// a bias of the order of the squared relative error of the mean (negligible next to the error).
///
/// Cheap: about 1800 evaluations of the 2 × 2 fit over the window (`fit_evaluations`) for 16
/// blocks and 100 lags — a few milliseconds.
#include <ktc/core/error.hpp>

#include <string>
#include <vector>

namespace ktc {

struct GkPlateauOptions {
  double window_fraction = 0.1;  ///< the window ends before the standard error of Ī exceeds this fraction of |Ī|
  double weight_exponent = 1;    ///< lags weighted by Δt/(a t^β)^this (TDM: 1)
  int min_blocks = 4;            ///< fewer blocks: status degenerate (the jackknife needs some)
  int min_window_lags = 8;       ///< fewer positive lags in the window: status degenerate
  int max_iterations = 300;      ///< Nelder–Mead iterations per fit (the full fit and each jackknife refit)
  double tail_slope_sigmas = 3;  ///< no plateau when the tail slope exceeds this many standard errors
};

struct GkPlateauResult {
  double value = 0;            ///< the fit's asymptote A (the coefficient's units)
  double value_error = 0;      ///< √(jackknife_error² + misfit_error²)
  double jackknife_error = 0;  ///< the jackknife standard error over blocks
  double misfit_error = 0;     ///< RMS of Ī − fit over the second half (in ln t) of the window
  double t_cut = 0;            ///< the window end t_w
  double extrapolation = 0;    ///< A − fit(t_w): how much of the value lies beyond the data
  double tau_fast = 0, tau_slow = 0;  ///< the fit's two times (τ_fast ≤ τ_slow)
  double slow_fraction = 0;    ///< the slow exponential's share of A (1 − w or w)
  double tail_slope = 0;       ///< dĪ/d ln t over [t_w/10, t_w] (least squares)
  double tail_slope_error = 0; ///< its standard error over blocks
  double tail_slope_fit = 0;   ///< the fit's dI/d ln t over the same lags
  bool plateau = false;        ///< not (a significant tail slope with the slow time at its bound; above)
  int blocks = 0;
  long fit_evaluations = 0;    ///< evaluations of the 2 × 2 linear fit over the window
  Status status = Status::ok;  ///< ok; degenerate (too few blocks or lags); inaccurate (no plateau); max_iterations
  std::string reason;          ///< why the status is not ok; empty when ok
};

/// The plateau of running integrals `block_integrals[b][k]` = I_b(t[k]) of independent blocks (the
/// same lags t, increasing, t ≥ 0; I_b(0) = 0 as for any running integral). Throws
/// InvalidArgument for lags not increasing or negative, fewer than 2 lags, a block of another
/// length, non-finite values, or bad options (window_fraction in (0, 1), weight_exponent ≥ 0,
/// min_blocks ≥ 3, min_window_lags ≥ 4, max_iterations ≥ 1).
GkPlateauResult gk_plateau(const std::vector<double>& t, const std::vector<std::vector<double>>& block_integrals,
                           const GkPlateauOptions& opt = {});

}  // namespace ktc
