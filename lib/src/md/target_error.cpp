// Precision on demand: the stopping rule of ktc/md/target_error.hpp.
#include <ktc/core/error.hpp>
#include <ktc/md/target_error.hpp>

#include "core/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ktc {

const char* to_string(StopReason r) noexcept {
  switch (r) {
    case StopReason::target_reached: return "target_reached";
    case StopReason::max_steps: return "max_steps";
  }
  return "?";
}

StopReason stop_reason_from_string(const std::string& name) {
  return detail::enum_from_string("stop_reason_from_string", name, {StopReason::target_reached, StopReason::max_steps});
}

TargetErrorController::TargetErrorController(const TargetRequest& target, const TargetBlocks& blocks)
    : error_(target.error), max_steps_(target.max_steps), b_(blocks) {
  const char* fn = "TargetErrorController";
  require_relative_tolerance(fn, "target.error", error_);
  if (b_.min_blocks < 2) throw InvalidArgument(fn, "blocks.min_blocks", std::to_string(b_.min_blocks), "must be ≥ 2");
  if (b_.block_steps < 1)
    throw InvalidArgument(fn, "blocks.block_steps", std::to_string(b_.block_steps), "must be ≥ 1");
  if (max_steps_ / b_.block_steps < b_.min_blocks)
    throw InvalidArgument(fn, "target.max_steps", std::to_string(max_steps_),
                          "allows fewer than min_blocks (" + std::to_string(b_.min_blocks) + ") blocks of " +
                              std::to_string(b_.block_steps) + " steps");
}

TargetErrorResult TargetErrorController::after_block(const std::vector<TargetEstimate>& estimates) {
  const char* fn = "TargetErrorController::after_block";
  if (estimates.empty()) throw InvalidArgument(fn, "estimates", "{}", "needs at least one coefficient");
  if (stopped_) throw InvalidArgument(fn, "estimates", estimates.front().name, "the run has already stopped");
  TargetErrorResult r;
  r.blocks = ++blocks_;
  r.steps = static_cast<long>(blocks_) * b_.block_steps;
  r.progress = target_progress(estimates, error_);
  bool reached = blocks_ >= b_.min_blocks;
  for (const TargetEstimate& e : estimates)
    reached = reached && std::isfinite(e.value) && std::isfinite(e.value_error) &&
              e.value_error <= error_ * std::abs(e.value) && e.value != 0;
  if (reached)
    r.stop = true, r.reason = StopReason::target_reached;
  else if (r.steps > max_steps_ - b_.block_steps)  // the next block would exceed the budget
    r.stop = true, r.reason = StopReason::max_steps;
  stopped_ = r.stop;
  return r;
}

const char* stop_name(const TargetOutcome& t) noexcept { return t.requested ? to_string(t.reason) : "steps"; }

std::vector<std::string> stop_names() {
  return {stop_name(TargetOutcome{}), to_string(StopReason::target_reached), to_string(StopReason::max_steps)};
}

void validate(const char* fn, const std::string& name, const TargetRequest& t, int min_rounds, long round_steps,
              const std::vector<std::string>& measured) {
  if (!(t.error >= 0 && t.error < 1))
    throw InvalidArgument(fn, name + ".error", format_value(t.error), "must be in [0, 1) (0: no target)");
  std::string names;
  for (const std::string& m : measured) names += (names.empty() ? "" : ", ") + m;
  for (const std::string& c : t.coefficients)
    if (std::find(measured.begin(), measured.end(), c) == measured.end())
      throw InvalidArgument(fn, name + ".coefficients", c, "is not measured here (" + names + ")");
  if (t.max_steps < 1) throw InvalidArgument(fn, name + ".max_steps", std::to_string(t.max_steps), "must be ≥ 1");
  if (t.error == 0) return;
  const long rounds = std::max(2, min_rounds);
  if (round_steps < 1 || t.max_steps / round_steps < rounds)
    throw InvalidArgument(fn, name + ".max_steps", std::to_string(t.max_steps),
                          "allows fewer than the stated " + std::to_string(rounds) + " rounds of " +
                              std::to_string(round_steps) + " production steps");
}

RoundsUnderTarget::RoundsUnderTarget(const TargetRequest& t, int min_rounds, long round_steps)
    : t_(t), min_rounds_(min_rounds) {
  if (t.error == 0) return;
  controller_.emplace(t, TargetBlocks{std::max(2, min_rounds), round_steps});
  out_.requested = true;
}

bool RoundsUnderTarget::done(const std::vector<TargetEstimate>& estimates, RunInfo& run) {
  ++out_.rounds;
  if (!controller_) return out_.rounds >= min_rounds_;
  std::vector<TargetEstimate> wanted;
  for (const TargetEstimate& e : estimates)
    if (t_.coefficients.empty() || std::find(t_.coefficients.begin(), t_.coefficients.end(), e.name) != t_.coefficients.end())
      wanted.push_back(e);
  const TargetErrorResult r = controller_->after_block(wanted);
  out_.progress = r.progress;
  if (t_.progress) t_.progress(r.progress);
  if (!r.stop) return false;
  out_.reason = r.reason;
  if (r.reason == StopReason::max_steps && run.status != Status::unstable) {
    run.status = worst(run.status, Status::inaccurate);
    run.reason += (run.reason.empty() ? "" : "; ") + std::string("target error not reached within max_steps (") +
                  std::to_string(t_.max_steps) + "): " + r.progress;
  }
  return true;
}

std::string target_progress(const std::vector<TargetEstimate>& estimates, double target_error) {
  std::string s;
  char buf[128];
  for (const TargetEstimate& e : estimates) {
    std::snprintf(buf, sizeof buf, "%s%s %.3g ± %.2g %%", s.empty() ? "" : ", ", e.name.c_str(), e.value,
                  100 * e.value_error / std::abs(e.value));
    s += buf;
  }
  std::snprintf(buf, sizeof buf, " (target %g %%)", 100 * target_error);
  return s + buf;
}

}  // namespace ktc
