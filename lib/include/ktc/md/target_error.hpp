#pragma once
/// \file target_error.hpp
/// Precision on demand: run blocks until every requested coefficient's error is at most a target
/// fraction of its value, or until the step budget would be exceeded.
///
/// One request type, `TargetRequest` (in every MD method's options: error, max_steps, the
/// coefficients, a progress hook), with the one set of defaults: error 0 (no target: the run is its
/// stated length) and max_steps default_target_max_steps (2·10⁶ production steps over all runs).
/// The controller takes the request's error and max_steps and, separately, the blocks it counts
/// (`TargetBlocks`: min_blocks, default 8, and block_steps, the steps of one block or round).
///
/// The controller is told, after each block, the current estimates (value and error over all blocks
/// so far) and decides: stop with `target_reached` when at least `min_blocks` blocks are done and
/// every estimate has value_error ≤ error · |value|; stop with `max_steps` when one more block
/// would go beyond `max_steps`; otherwise continue. A value of 0 or a non-finite error never reaches
/// the target.
///
/// **The bias of sequential stopping.** The number of blocks depends on the data: a run whose error
/// estimate happens to be low, or whose |value| happens to be high, stops earlier. The first are
/// fluctuations of relative size ≈ 1/√(2(n − 1)) (the standard error's own), the second of the
/// value's relative error ≈ E: the stopped mean is biased by a fraction of its own error (of order
/// E² |value|), and the error at the stop is slightly optimistic. With few blocks the standard
/// error itself is unreliable — with 2 or 3 blocks it is below half its true size in 38 % and 22 %
/// of runs (χ² with 1 and 2 degrees of freedom), and a run stops there with a wrong error — which is
/// what `min_blocks` guards against (default 8, 7 degrees of freedom: below half in 2.8 % of runs).
/// Measured (tests/test_target_error.cpp, Gaussian blocks of relative spread 0.3, E = 5 %,
/// 4000 repeats) is in docs/md_transport.md, "Precision and cut-off".
#include <ktc/md/state.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ktc {

/// What ended a run under a target error.
enum class StopReason {
  target_reached,  ///< every requested error ≤ target · |value|
  max_steps,       ///< the next block would have exceeded max_steps
};
/// "target_reached", "max_steps".
const char* to_string(StopReason r) noexcept;
/// The reason named `name` (the spelling of to_string); throws InvalidArgument listing the names otherwise.
StopReason stop_reason_from_string(const std::string& name);

/// What a user asks of an MD method's length (GreenKuboOptions::target, SllodOptions::target,
/// HeatFlowOptions::target). With error = 0 the run is its stated length (MdState::steps). With
/// error > 0 the stated length is cut into its blocks, and whole rounds of one more block (per run)
/// are added until every coefficient the method measures has error ≤ error · |value| (at least the
/// stated blocks: min_blocks), or until the next round would take the production steps, summed over
/// runs, beyond max_steps; the result's `target` says which ended it, and a target not reached is
/// status inaccurate.
inline constexpr long default_target_max_steps = 2'000'000;
struct TargetRequest {
  double error = 0;                           ///< relative, in (0, 1); 0: no target
  long max_steps = default_target_max_steps;  ///< with a target: the production budget over all runs
  /// The coefficients the target applies to, by their column names ("eta", "kappa"); empty: every
  /// coefficient the method measures.
  std::vector<std::string> coefficients;
  /// Called after each round with the progress line ("eta 3.41 ± 2.9 % (target 2 %)"); may be empty.
  std::function<void(const std::string&)> progress;
};

inline constexpr int default_target_min_blocks = 8;

/// The blocks a TargetErrorController counts (the methods: their rounds, RoundsUnderTarget).
struct TargetBlocks {
  int min_blocks = default_target_min_blocks;  ///< never stop for the target before this many blocks (≥ 2)
  long block_steps = 1;                        ///< steps of one block (≥ 1): the budget counts blocks · block_steps
};

/// How a run under a target ended (every zero `requested` when no target was given).
struct TargetOutcome {
  bool requested = false;
  StopReason reason = StopReason::max_steps;  ///< meaningful when requested
  int rounds = 0;                             ///< rounds of blocks done
  std::string progress;                       ///< the last progress line
};

/// What ended the run, as the apps' `stop` column and Python's `.stop` spell it: "steps" (its
/// stated length, no target), "target_reached" or "max_steps".
const char* stop_name(const TargetOutcome& t) noexcept;
/// Every stop_name, in the order of the codes Python returns ("steps", then each StopReason).
std::vector<std::string> stop_names();

/// One requested coefficient as it stands after a block.
struct TargetEstimate {
  std::string name;  ///< as printed in the progress line ("eta", "kappa", "D")
  double value = 0, value_error = 0;
};

struct TargetErrorResult {
  bool stop = false;
  StopReason reason = StopReason::max_steps;  ///< meaningful when stop
  int blocks = 0;                             ///< blocks done
  long steps = 0;                             ///< blocks · block_steps
  std::string progress;                       ///< "eta 3.41 ± 2.9 % (target 2 %)"
};

/// Decides after each block, from the request's error and max_steps (its coefficients and progress
/// hook are RoundsUnderTarget's). Throws InvalidArgument for an error outside (0, 1) (a target is
/// needed), min_blocks < 2, block_steps < 1, or max_steps < min_blocks · block_steps.
class TargetErrorController {
 public:
  TargetErrorController(const TargetRequest& target, const TargetBlocks& blocks);
  /// One more block is done; `estimates` over all blocks so far (at least one). Throws
  /// InvalidArgument for an empty list or a call after a stop.
  TargetErrorResult after_block(const std::vector<TargetEstimate>& estimates);

 private:
  double error_;
  long max_steps_;
  TargetBlocks b_;
  int blocks_ = 0;
  bool stopped_ = false;
};

/// Throws InvalidArgument (naming `fn` and `name`.error / .max_steps / .coefficients) for an error
/// outside [0, 1), a coefficient not among the method's `measured`, or, with a target, a max_steps
/// that does not allow `min_rounds` rounds of `round_steps` steps.
void validate(const char* fn, const std::string& name, const TargetRequest& t, int min_rounds, long round_steps,
              const std::vector<std::string>& measured);

/// The round loop of an MD method under a TargetRequest (already validated): after each round of
/// blocks the method calls done() with its estimates over all blocks so far.
class RoundsUnderTarget {
 public:
  /// `min_rounds`: the stated blocks (at least 2 with a target); `round_steps`: production steps of
  /// one round summed over the runs.
  RoundsUnderTarget(const TargetRequest& t, int min_rounds, long round_steps);
  /// True when the method stops: without a target after min_rounds rounds; with one when the
  /// controller says so — then a target not reached makes `run` inaccurate with the reason. Calls
  /// the request's progress hook with the progress line.
  bool done(const std::vector<TargetEstimate>& estimates, RunInfo& run);
  const TargetOutcome& outcome() const { return out_; }

 private:
  TargetRequest t_;
  int min_rounds_;
  std::optional<TargetErrorController> controller_;
  TargetOutcome out_;
};

/// "eta 3.41 ± 2.9 %, kappa 10.2 ± 4.1 % (target 2 %)": each value to 3 significant digits, its
/// relative error in per cent to 2.
std::string target_progress(const std::vector<TargetEstimate>& estimates, double target_error);

}  // namespace ktc
