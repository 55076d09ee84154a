// Precision on demand (ktc/md/target_error.hpp): the stopping rule with a fake estimator whose
// error falls like 1/√blocks, the budget, the enum's spelling, and the bias of sequential stopping.
#include <ktc/core/error.hpp>
#include <ktc/md/target_error.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace ktc;

namespace {

/// Runs the controller with an estimator that after n blocks says value ± error0/√n.
TargetErrorResult run_fake(const TargetRequest& t, const TargetBlocks& b, double value, double error0,
                           int* calls = nullptr) {
  TargetErrorController c(t, b);
  TargetErrorResult r;
  int n = 0;
  do {
    ++n;
    r = c.after_block({{"eta", value, error0 / std::sqrt(n)}, {"kappa", 2 * value, error0 / std::sqrt(n)}});
  } while (!r.stop);
  if (calls) *calls = n;
  return r;
}

}  // namespace

TEST_CASE("target error: stops at the first block whose error is within the target", "[target_error]") {
  TargetRequest t;
  t.error = 0.02, t.max_steps = 1'000'000;
  TargetBlocks b;
  b.block_steps = 500;
  // η = 3.5 ± 1.4/√n: 1.4/√n ≤ 0.07 at n = 400 exactly (κ = 7 is reached earlier, at n = 100).
  int calls = 0;
  const TargetErrorResult r = run_fake(t, b, 3.5, 1.4 * (1 - 1e-12), &calls);
  CHECK(r.reason == StopReason::target_reached);
  CHECK(r.blocks == 400);
  CHECK(calls == 400);
  CHECK(r.steps == 400 * 500L);
  CHECK(r.progress == "eta 3.5 ± 2 %, kappa 7 ± 1 % (target 2 %)");
  // Already within the target at the first block: the minimum of blocks still runs.
  CHECK(run_fake(t, b, 3.5, 1e-6).blocks == default_target_min_blocks);
}

TEST_CASE("target error: the budget stops a run that cannot reach the target", "[target_error]") {
  TargetRequest t;
  t.error = 0.02, t.max_steps = 10'000;
  const TargetBlocks b{default_target_min_blocks, 300};
  const TargetErrorResult r = run_fake(t, b, 3.5, 1.4);
  CHECK(r.reason == StopReason::max_steps);
  CHECK(r.blocks == 33);  // 33 · 300 = 9900 ≤ 10⁴ < 34 · 300
  CHECK(r.steps == 9900);
  CHECK(r.steps + b.block_steps > t.max_steps);
  // A value of zero, or a NaN error, never reaches a relative target.
  TargetErrorController c(t, b);
  TargetErrorResult z;
  do z = c.after_block({{"D", 0.0, 0.0}, {"eta", 1.0, std::nan("")}}); while (!z.stop);
  CHECK(z.reason == StopReason::max_steps);
  CHECK_THROWS_AS(c.after_block({{"D", 1.0, 0.0}}), InvalidArgument);  // after the stop
}

TEST_CASE("target error: the enum's spelling and bad options", "[target_error]") {
  for (StopReason s : {StopReason::target_reached, StopReason::max_steps}) CHECK(stop_reason_from_string(to_string(s)) == s);
  CHECK(std::string(to_string(StopReason::target_reached)) == "target_reached");
  CHECK_THROWS_AS(stop_reason_from_string("budget"), InvalidArgument);
  TargetRequest t;
  t.error = 0.02;
  const TargetBlocks b{default_target_min_blocks, 1000};
  CHECK_THROWS_AS(TargetErrorController(TargetRequest{}, b), InvalidArgument);  // error 0: no target to control
  TargetRequest bad = t;
  bad.error = 1;
  CHECK_THROWS_AS(TargetErrorController(bad, b), InvalidArgument);
  bad = t;
  bad.max_steps = 7 * b.block_steps;  // fewer than min_blocks = 8 blocks
  CHECK_THROWS_AS(TargetErrorController(bad, b), InvalidArgument);
  CHECK_THROWS_AS(TargetErrorController(t, TargetBlocks{default_target_min_blocks, 0}), InvalidArgument);
  CHECK_THROWS_AS(TargetErrorController(t, TargetBlocks{1, 1000}), InvalidArgument);
  TargetErrorController c(t, b);
  CHECK_THROWS_AS(c.after_block({}), InvalidArgument);
}

namespace {

struct SequentialStop {
  double bias = 0, bias_error = 0, coverage = 0, mean_blocks = 0;
};

/// `repeats` runs under the controller with Gaussian blocks of mean 1 and spread `spread`, the
/// estimate after n blocks their mean and standard error: the stopped mean's bias (with its
/// standard error over the repeats) and how often |mean − 1| ≤ its error (68 % if unbiased).
SequentialStop sequential_stop(double target, int min_blocks, double spread, int repeats) {
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> block(1.0, spread);
  SequentialStop s;
  double sq = 0;
  for (int rep = 0; rep < repeats; ++rep) {
    TargetRequest t;
    t.error = target, t.max_steps = 100'000;
    TargetErrorController c(t, TargetBlocks{min_blocks, 1});
    double sum = 0, sum2 = 0, mean = 0, error = 0;
    for (int n = 1;; ++n) {
      const double x = block(rng);
      sum += x, sum2 += x * x, mean = sum / n;
      error = n > 1 ? std::sqrt(std::max(0.0, sum2 - n * mean * mean) / (n - 1) / n) : std::nan("");
      if (c.after_block({{"eta", mean, error}}).stop) {
        s.mean_blocks += n;
        break;
      }
    }
    s.bias += mean - 1, sq += (mean - 1) * (mean - 1), s.coverage += std::abs(mean - 1) <= error;
  }
  s.bias /= repeats, s.coverage /= repeats, s.mean_blocks /= repeats;
  s.bias_error = std::sqrt((sq / repeats - s.bias * s.bias) / repeats);
  return s;
}

}  // namespace

TEST_CASE("target error: the bias of sequential stopping is a small fraction of the error", "[target_error]") {
  // Blocks of relative spread 0.3, target 5 %: about 34 blocks. The stopped mean is biased high
  // (a high mean has a smaller relative error and stops sooner), by ≈ 2E² to first order.
  const SequentialStop e5 = sequential_stop(0.05, 8, 0.3, 4000);
  const SequentialStop e25 = sequential_stop(0.025, 8, 0.3, 4000);
  const SequentialStop few = sequential_stop(0.05, 2, 0.3, 4000);
  INFO("E = 5 %, 8 blocks: bias " << e5.bias << " ± " << e5.bias_error << ", coverage " << e5.coverage << ", blocks "
                                  << e5.mean_blocks);
  INFO("E = 2.5 %, 8 blocks: bias " << e25.bias << " ± " << e25.bias_error << ", coverage " << e25.coverage);
  INFO("E = 5 %, 2 blocks: bias " << few.bias << " ± " << few.bias_error << ", coverage " << few.coverage);
  CHECK(e5.bias > 3 * e5.bias_error);  // the bias is real (the test can see it) ...
  CHECK(e5.bias < 0.25 * 0.05);        // ... and below a quarter of the target error
  CHECK(e25.bias < 0.5 * e5.bias);     // it falls faster than E (≈ E²)
  CHECK(e5.coverage > 0.6);            // the error at the stop is nearly honest (68 % nominal)
  CHECK(few.coverage < e5.coverage - 0.05);  // with 2 blocks it is not: why min_blocks is 8
  CHECK(few.bias > e5.bias);
}
