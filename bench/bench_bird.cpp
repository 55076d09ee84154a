// Bird's estimators: collisions per second (the targets: ≥ 2e7/s per core for the
// equilibrium chain, ≥ 1e7/s for shear, Lucy 2D), the χ-table look-up and its build.
// Run: build/bench/ktc-bench-bird --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/bird/bird.hpp>
#include <ktc/bird/chi_table.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace {

const ktc::ChiTable& lucy_table() {
  static const auto t = std::make_unique<ktc::ChiTable>(ktc::Lucy(2), 1e-6, 400);
  return *t;
}

/// range(0): 100 T.
void BM_equilibrium_chain(benchmark::State& state) {
  const double T = static_cast<double>(state.range(0)) / 100;
  ktc::BirdOptions o;
  o.collisions = 1000000;
  o.equilibration = 0;
  long collisions = 0, candidates = 0, exact = 0;
  for (auto _ : state) {
    const ktc::BirdEquilibriumResult r = ktc::bird_equilibrium(lucy_table(), T, o);
    benchmark::DoNotOptimize(r.eta);
    collisions += r.collisions;
    candidates += r.candidates;
    exact += r.exact_chi;
    ++o.seed;
  }
  state.counters["collisions_per_s"] = benchmark::Counter(static_cast<double>(collisions), benchmark::Counter::kIsRate);
  state.counters["candidates_per_collision"] = static_cast<double>(candidates) / static_cast<double>(collisions);
  state.counters["exact_chi_fraction"] = static_cast<double>(exact) / static_cast<double>(collisions);
}

/// range(0): 100 T, range(1): 1e4 × rate.
void BM_shear(benchmark::State& state) {
  const double T = static_cast<double>(state.range(0)) / 100, rate = static_cast<double>(state.range(1)) * 1e-4;
  ktc::BirdShearOptions o;
  o.bird.collisions = 2000000;
  o.bird.equilibration = 0;
  long collisions = 0;
  for (auto _ : state) {
    const ktc::BirdShearResult r = ktc::bird_shear(lucy_table(), T, rate, o);
    benchmark::DoNotOptimize(r.eta);
    collisions += r.collisions;
    ++o.bird.seed;
  }
  state.counters["collisions_per_s"] = benchmark::Counter(static_cast<double>(collisions), benchmark::Counter::kIsRate);
}

/// χ look-ups at equilibrium-collision energies of T = 1 and uniform b.
void BM_chi_lookup(benchmark::State& state) {
  std::mt19937_64 rng(1);
  std::gamma_distribution<double> energy(1.5, 1.0);  // E/kT of 2D collisions ∝ E^{1/2} e^{−E}
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> E(4096), b(4096);
  for (std::size_t i = 0; i < E.size(); ++i) {
    E[i] = energy(rng);
    b[i] = u(rng);
  }
  const ktc::ChiTable& t = lucy_table();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t.chi(E[k], b[k]));
    k = (k + 1) & 4095;
  }
}

void BM_chi_table_build(benchmark::State& state) {
  ktc::ChiTableOptions o;
  o.threads = static_cast<int>(state.range(0));
  long evals = 0;
  for (auto _ : state) {
    const ktc::ChiTable t(ktc::Lucy(2), 1e-6, 400, o);
    evals += t.build_chi_evaluations();
  }
  state.counters["chi_evaluations"] = static_cast<double>(evals) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_equilibrium_chain)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_shear)->Args({1, 2000})->Args({100, 100})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_chi_lookup);
BENCHMARK(BM_chi_table_build)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
