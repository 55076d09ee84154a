// Virial coefficients: time and potential evaluations per call.
// Run: build/bench/ktc-bench-virial --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/dilute/virial.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

template <bool Third>
void run(benchmark::State& state, const ktc::Potential& p, double T, double tol) {
  ktc::VirialOptions opt;
  opt.rel_tol = tol;
  long evals = 0, calls = 0;
  for (auto _ : state) {
    const ktc::VirialCoefficient b = Third ? ktc::third_virial(p, T, opt) : ktc::second_virial(p, T, opt);
    benchmark::DoNotOptimize(b.value);
    evals += b.evaluations, ++calls;
  }
  state.counters["pot_evals"] = static_cast<double>(evals) / static_cast<double>(calls);
}

void BM_B2_lucy2d(benchmark::State& s) { run<false>(s, ktc::Lucy(2), 1.0, 1e-10); }
void BM_B2_lj3d(benchmark::State& s) { run<false>(s, ktc::LennardJones(3), 1.0, 1e-10); }
void BM_B3_lucy2d_1e9(benchmark::State& s) { run<true>(s, ktc::Lucy(2), static_cast<double>(s.range(0)) / 10, 1e-9); }
void BM_B3_lucy3d_1e9(benchmark::State& s) { run<true>(s, ktc::Lucy(3), 1.0, 1e-9); }
void BM_B3_hard_disks(benchmark::State& s) { run<true>(s, ktc::HardSphere(2, 1.0), 1.0, 1e-10); }
void BM_B3_lj3d_1e9(benchmark::State& s) { run<true>(s, ktc::LennardJones(3), 1.0, 1e-9); }

}  // namespace

BENCHMARK(BM_B2_lucy2d)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_B2_lj3d)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_B3_lucy2d_1e9)->Arg(5)->Arg(35)->Arg(95)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B3_lucy3d_1e9)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B3_hard_disks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_B3_lj3d_1e9)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
