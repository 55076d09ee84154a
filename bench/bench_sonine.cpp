// Higher Chapman–Enskog approximations: time and work for η_N, κ_N (N = 1 … order).
//   - Lucy 2D at one temperature, order 8 (the Ω^(l,s) it needs share one γ-pass over the cross
//     sections); range(0) is −log10 of the collision-integral tolerance.
//   - Lucy 2D at the 7 Table 4 temperatures through one cross-section table, order 11.
//   - hard spheres at order 10 from closed-form Ω (the bracket coefficients cached after the first
//     call), and the one-off cost of building the coefficients.
// Run: build/bench/ktc-bench-sonine --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/dilute/sonine_transport.hpp>

#include <ktc/dilute/cross_section_cache.hpp>
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

// Every iteration measures the cold cost: the cache of tables (ktc/dilute/cross_section_cache.hpp) would
// otherwise serve every iteration after the first. bench_cache.cpp measures the cache itself.
const bool cold_tables = (ktc::set_cross_section_cache_capacity(0), true);


void report(benchmark::State& state, long q, long chi, long evals, long calls) {
  state.counters["Q_evals"] = static_cast<double>(q) / static_cast<double>(calls);
  state.counters["chi_evals"] = static_cast<double>(chi) / static_cast<double>(calls);
  state.counters["pot_evals"] = static_cast<double>(evals) / static_cast<double>(calls);
}

void BM_lucy_order8_one_T(benchmark::State& state) {
  const ktc::Potential lucy = ktc::Lucy(2);
  ktc::CollisionOptions opt;
  opt.rel_tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const double T = 1.0;
  ktc::sonine_transport(lucy, T, 8, 1e-6, opt);  // coefficients built once, outside the timing
  long q = 0, chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const ktc::SonineTransportResult r = ktc::sonine_transport(lucy, T, 8, 1e-6, opt);
    benchmark::DoNotOptimize(r.eta.value.back());
    q += r.cross_sections, chi += r.chi_evaluations, ev += r.evaluations, ++calls;
  }
  report(state, q, chi, ev, calls);
}

void BM_lucy_table4_order11(benchmark::State& state) {
  const ktc::Potential lucy = ktc::Lucy(2);
  ktc::CollisionOptions opt;
  opt.rel_tol = 1e-8;
  const std::vector<double> T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};
  opt.threads = static_cast<int>(state.range(0));
  ktc::sonine_transport(lucy, T, ktc::max_sonine_order, 1e-6, opt);
  long q = 0, chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const auto r = ktc::sonine_transport(lucy, T, ktc::max_sonine_order, 1e-6, opt);
    benchmark::DoNotOptimize(r.back().eta.value.back());
    q += r[0].cross_sections, chi += r[0].chi_evaluations, ev += r[0].evaluations, ++calls;
  }
  report(state, q, chi, ev, calls);
}

void BM_hard_spheres_order10(benchmark::State& state) {
  const int N = 10;
  ktc::sonine_transport(ktc::hard_sphere_collision_integrals(3, 1.0, ktc::sonine_lmax(3, N), ktc::sonine_smax(3, N), 1.0), N);
  for (auto _ : state) {
    const ktc::CollisionIntegralResult om =
        ktc::hard_sphere_collision_integrals(3, 1.0, ktc::sonine_lmax(3, N), ktc::sonine_smax(3, N), 1.0);
    const ktc::SonineTransportResult r = ktc::sonine_transport(om, N);
    benchmark::DoNotOptimize(r.kappa.value.back());
  }
}

void BM_bracket_coefficients(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const ktc::SonineBrackets b(3, ktc::SonineKind::viscosity, N);
    benchmark::DoNotOptimize(b.lmax());
  }
}

}  // namespace

BENCHMARK(BM_lucy_order8_one_T)->Arg(6)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_lucy_table4_order11)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_hard_spheres_order10)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_bracket_coefficients)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
