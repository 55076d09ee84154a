// Repeated calls (issue 31): Lennard-Jones η at 50 temperatures, T* = 0.8 … 10, Sonine order 3,
// rtol 1e-10 — the notebook case KineticGas caches — on a first call (the cache cleared before
// every iteration: the table is built) and on a repeated call (served by the cache of tables,
// ktc/dilute/cross_section_cache.hpp: only the γ-quadratures over the table).
// Run: build/bench/ktc-bench-cache --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/dilute/cross_section_cache.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <benchmark/benchmark.h>

#include <vector>

namespace {

std::vector<double> temperatures() {
  std::vector<double> T;
  for (int i = 0; i < 50; ++i) T.push_back(0.8 + (10 - 0.8) * i / 49.0);
  return T;
}

std::vector<ktc::SonineOrderResult> eta_order3(int threads) {
  ktc::SonineOrderOptions so;
  so.order = 3;
  ktc::CollisionOptions opt;
  opt.threads = threads;
  return ktc::transport_at_order(ktc::LennardJones(3), temperatures(), so, opt);
}

void BM_lj_eta_50T_order3_first(benchmark::State& state) {
  long evaluations = 0;
  for (auto _ : state) {
    ktc::clear_cross_section_cache();
    const auto r = eta_order3(static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(r.back().eta.value);
    evaluations = r.front().evaluations;
  }
  state.counters["pot_evals"] = static_cast<double>(evaluations);
}

void BM_lj_eta_50T_order3_repeated(benchmark::State& state) {
  ktc::clear_cross_section_cache();
  eta_order3(static_cast<int>(state.range(0)));  // the first call, outside the timing
  long evaluations = 0;
  for (auto _ : state) {
    const auto r = eta_order3(static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(r.back().eta.value);
    evaluations = r.front().evaluations;
  }
  state.counters["pot_evals"] = static_cast<double>(evaluations);
  state.counters["hits"] = static_cast<double>(ktc::cross_section_cache_stats().hits);
}

}  // namespace

BENCHMARK(BM_lj_eta_50T_order3_first)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_lj_eta_50T_order3_repeated)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
