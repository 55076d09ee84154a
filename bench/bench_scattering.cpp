// χ(E, b) for Lucy's 2D potential: time per call and potential evaluations per call.
// Run: build/bench/ktc-bench-scattering --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <ktc/potential/potential.hpp>
#include <ktc/dilute/scattering.hpp>

#include <benchmark/benchmark.h>

#include <vector>

namespace {

/// A grid of (E, b) over the range that matters for η(T) at T = 0.01 … 10: both sides of φ(0).
std::vector<std::pair<double, double>> grid() {
  std::vector<std::pair<double, double>> g;
  for (double E : {0.01, 0.1, 0.5, 1.0, 1.5, 1.59, 1.6, 2.0, 5.0, 20.0, 100.0})
    for (int i = 1; i <= 20; ++i) g.emplace_back(E, 0.05 * i - 0.025);
  return g;
}

void run(benchmark::State& state, const ktc::Potential& p, double tol) {
  const auto g = grid();
  ktc::ScatteringOptions opt;
  opt.abs_tol = tol;
  std::size_t i = 0;
  long evals = 0, calls = 0;
  for (auto _ : state) {
    const auto& [E, b] = g[i];
    const ktc::DeflectionResult d = ktc::deflection(p, E, b, opt);
    benchmark::DoNotOptimize(d.chi);
    evals += d.evaluations;
    ++calls;
    i = (i + 1) % g.size();
  }
  state.counters["evals_per_call"] = static_cast<double>(evals) / static_cast<double>(calls);
}

void BM_chi_lucy_1e12(benchmark::State& s) { run(s, ktc::Lucy(2), 1e-12); }
void BM_chi_lucy_1e13(benchmark::State& s) { run(s, ktc::Lucy(2), 1e-13); }
void BM_chi_lucy_1e10(benchmark::State& s) { run(s, ktc::Lucy(2), 1e-10); }
void BM_chi_wendland_c4_1e12(benchmark::State& s) { run(s, ktc::WendlandC4(2), 1e-12); }
void BM_chi_lj_1e12(benchmark::State& s) { run(s, ktc::LennardJones(), 1e-12); }

}  // namespace

BENCHMARK(BM_chi_lucy_1e10);
BENCHMARK(BM_chi_lucy_1e12);
BENCHMARK(BM_chi_lucy_1e13);
BENCHMARK(BM_chi_wendland_c4_1e12);
BENCHMARK(BM_chi_lj_1e12);
BENCHMARK_MAIN();
