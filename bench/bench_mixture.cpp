// Mixtures (docs/mixtures.md, "Performance"): what S species at Sonine order N cost — the pairs'
// collision integrals against the brackets and the solve — and S single-species runs beside them.
//   build/bench/ktc-bench-mixture --benchmark_filter=. (each case once: the bracket cache is
//   process-wide, so BM_brackets builds its objects directly)
#include <ktc/dilute/mixture_brackets.hpp>
#include <ktc/mixture/mixture_transport.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <ktc/dilute/cross_section_cache.hpp>
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

// Every iteration measures the cold cost: the cache of tables (ktc/dilute/cross_section_cache.hpp) would
// otherwise serve every iteration after the first. bench_cache.cpp measures the cache itself.
const bool cold_tables = (ktc::set_cross_section_cache_capacity(0), true);


/// S Lucy species in 2D, ranges 1 … 1.6 and masses 1 … 3.8, unlike potentials by mean-range.
ktc::Mixture lucy_mixture(int S) {
  std::vector<ktc::MixtureSpecies> sp;
  for (int i = 0; i < S; ++i)
    sp.push_back({"S" + std::to_string(i), 1.0 + 0.7 * i, ktc::parse_potential("lucy:h=" + std::to_string(1 + 0.15 * i))});
  return ktc::Mixture(sp, ktc::MixingRule::mean_range);
}

/// Every pair's brackets (both kinds), built directly: S(S−1) ordered unlike pairs and the like one.
void BM_brackets(benchmark::State& state) {
  const int S = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  const ktc::Mixture mix = lucy_mixture(S);
  for (auto _ : state)
    for (int i = 0; i < S; ++i)
      for (int j = i; j < S; ++j) {
        const double mi = i == j ? 1 : mix.mass(i), mj = i == j ? 1 : mix.mass(j);
        for (auto kind : {ktc::MixtureBracketKind::vector, ktc::MixtureBracketKind::tensor}) {
          const int size = kind == ktc::MixtureBracketKind::vector ? N + 1 : N;
          const ktc::MixtureBrackets ij(2, kind, size, mi / (mi + mj), mj / (mi + mj));
          if (i != j) benchmark::DoNotOptimize(ktc::MixtureBrackets(2, kind, size, mj / (mi + mj), mi / (mi + mj), &ij));
          benchmark::DoNotOptimize(ij);
        }
      }
}

/// The pairs' collision integrals at one T (rtol 1e-10, every (l, s) of order N controlled).
void BM_pair_omega(benchmark::State& state) {
  const int S = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  const ktc::Mixture mix = lucy_mixture(S);
  long evaluations = 0;
  for (auto _ : state) {
    const auto om = ktc::mixture_collision_integrals(mix, {1.0}, N);
    for (const auto& p : om[0].pairs) evaluations += p.evaluations;
  }
  state.counters["evaluations"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}

/// Assembly and solve at every order 1 … N (brackets cached), one T and composition.
void BM_solve(benchmark::State& state) {
  const int S = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  const ktc::Mixture mix = lucy_mixture(S);
  const auto om = ktc::mixture_collision_integrals(mix, {1.0}, N);
  const std::vector<double> x(static_cast<std::size_t>(S), 1.0 / S);
  for (auto _ : state) benchmark::DoNotOptimize(ktc::mixture_transport(om[0], x, N));
}

/// S single-species Sonine runs at order N, one T: the cost a mixture is compared with.
void BM_single_species(benchmark::State& state) {
  const int S = static_cast<int>(state.range(0)), N = static_cast<int>(state.range(1));
  const ktc::Mixture mix = lucy_mixture(S);
  for (auto _ : state)
    for (int i = 0; i < S; ++i) benchmark::DoNotOptimize(ktc::sonine_transport(mix.pair(i, i), 1.0, N));
}

/// 1000 temperatures through shared tables, binary at order 4: Ω and solve together.
void BM_binary_1000_T(benchmark::State& state) {
  const ktc::Mixture mix = lucy_mixture(2);
  std::vector<double> T;
  for (int i = 0; i < 1000; ++i) T.push_back(0.1 * std::pow(100.0, i / 999.0));
  ktc::SonineOrderOptions so;
  so.order = 4;
  ktc::CollisionOptions opt;
  opt.threads = 2;
  for (auto _ : state) benchmark::DoNotOptimize(ktc::mixture_transport(mix, T, {{0.5, 0.5}}, so, opt));
}

}  // namespace

BENCHMARK(BM_brackets)->Args({2, 4})->Args({2, 8})->Args({5, 5})->Args({5, 8})->Args({8, 8})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_pair_omega)->Args({2, 8})->Args({5, 5})->Args({5, 8})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_solve)->Args({2, 8})->Args({5, 5})->Args({5, 8})->Args({8, 8})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_single_species)->Args({2, 8})->Args({5, 8})->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_binary_1000_T)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
