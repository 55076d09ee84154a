// First Chapman–Enskog viscosity: time and work (Q evaluations, χ evaluations, potential
// evaluations) per temperature, per Table 4, and for a 50-temperature Lennard-Jones table.
// Run: build/bench/ktc-bench-viscosity --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/tabulated_potential.hpp>

#include <ktc/dilute/cross_section_cache.hpp>
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

// Every iteration measures the cold cost: the cache of tables (ktc/dilute/cross_section_cache.hpp) would
// otherwise serve every iteration after the first. bench_cache.cpp measures the cache itself.
const bool cold_tables = (ktc::set_cross_section_cache_capacity(0), true);


const std::vector<double> kTable4{0.01, 0.03, 0.1, 0.3, 1, 3, 10};

void report(benchmark::State& state, long q, long chi, long evals, long calls, double per) {
  state.counters["Q_evals"] = static_cast<double>(q) / static_cast<double>(calls) / per;
  state.counters["chi_evals"] = static_cast<double>(chi) / static_cast<double>(calls) / per;
  state.counters["pot_evals"] = static_cast<double>(evals) / static_cast<double>(calls) / per;
}

/// One temperature, direct nested quadrature (counters per temperature).
void BM_eta_lucy_direct(benchmark::State& state) {
  const ktc::Potential lucy = ktc::Lucy(2);
  ktc::CollisionOptions opt;
  opt.rel_tol = 1e-10;
  const double T = kTable4[static_cast<std::size_t>(state.range(0))];
  long q = 0, chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const ktc::TransportResult t = ktc::first_order_transport(lucy, T, opt);
    benchmark::DoNotOptimize(t.eta);
    q += t.cross_sections, chi += t.chi_evaluations, ev += t.evaluations, ++calls;
  }
  report(state, q, chi, ev, calls, 1);
  state.SetLabel("T = " + std::to_string(T));
}

/// Table 4 (7 temperatures) through one shared cross-section table; range(0) threads.
void BM_eta_lucy_table4(benchmark::State& state) {
  const ktc::Potential lucy = ktc::Lucy(2);
  ktc::CollisionOptions opt;
  opt.rel_tol = 1e-10, opt.threads = static_cast<int>(state.range(0));
  long q = 0, chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const auto t = ktc::first_order_transport(lucy, kTable4, opt);
    benchmark::DoNotOptimize(t.back().eta);
    q += t[0].cross_sections, chi += t[0].chi_evaluations, ev += t[0].evaluations, ++calls;
  }
  report(state, q, chi, ev, calls, 7);  // per temperature
}

/// Lennard-Jones 12-6, 3D, 50 temperatures T* = 0.5 … 10 (geometric), first order; range(0) is
/// −log10 of the relative tolerance, range(1) threads.
void BM_eta_lj_table50(benchmark::State& state) {
  const ktc::Potential lj = ktc::LennardJones(3);
  std::vector<double> T;
  for (int i = 0; i < 50; ++i) T.push_back(0.5 * std::pow(20.0, i / 49.0));
  ktc::CollisionOptions opt;
  opt.rel_tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  opt.threads = static_cast<int>(state.range(1));
  long q = 0, chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const auto t = ktc::first_order_transport(lj, T, opt);
    benchmark::DoNotOptimize(t.back().eta);
    q += t[0].cross_sections, chi += t[0].chi_evaluations, ev += t[0].evaluations, ++calls;
  }
  report(state, q, chi, ev, calls, 50);
}

/// One cross section Q^(1,2)(E) for Lucy 2D at rel_tol 1e-12.
void BM_cross_section_lucy(benchmark::State& state) {
  const ktc::Potential lucy = ktc::Lucy(2);
  const std::vector<double> E{1e-4, 0.1, 1.0, 1.5, 2.0, 10.0, 100.0};
  std::size_t i = 0;
  long chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const ktc::CrossSectionResult c = ktc::cross_sections(lucy, E[i], 2);
    benchmark::DoNotOptimize(c.Q[2]);
    chi += c.chi_evaluations, ev += c.evaluations, ++calls;
    i = (i + 1) % E.size();
  }
  report(state, calls, chi, ev, calls, 1);
}

/// A kernel as a table of 401 points of its φ (ktc::tabulated_potential) against the built-in:
/// range(0) = 0 Lucy's table, 1 Lucy, 2 the truncated Gaussian's table, 3 the truncated Gaussian;
/// Table 4 through one shared cross-section table, one thread. The issue-15 goal is the table
/// within 2× the built-in's time. The table is built outside the loop.
void BM_eta_table4_tabulated_vs_builtin(benchmark::State& state) {
  const bool table = state.range(0) % 2 == 0;
  const ktc::Potential k = state.range(0) < 2 ? ktc::Potential(ktc::Lucy(2)) : ktc::parse_potential("gaussian");
  std::vector<double> r(401), phi(401);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = static_cast<double>(i) / 400.0, phi[i] = k.phi(r[i]);
  phi.back() = 0;
  ktc::TabulatedPotentialInfo info;
  const ktc::Potential p = table ? ktc::tabulated_potential(r, phi, 2, &info) : k;
  ktc::CollisionOptions opt;
  opt.rel_tol = 1e-10;
  long q = 0, chi = 0, ev = 0, calls = 0;
  for (auto _ : state) {
    const auto t = ktc::first_order_transport(p, kTable4, opt);
    benchmark::DoNotOptimize(t.back().eta);
    q += t[0].cross_sections, chi += t[0].chi_evaluations, ev += t[0].evaluations, ++calls;
  }
  report(state, q, chi, ev, calls, 7);
  state.SetLabel(k.name() + (table ? " table, degree " + std::to_string(info.chebyshev_degree) : " built-in"));
}

}  // namespace

/// η for 1000 temperatures 0.01 … 10 (geometric), one shared table: the C++ side of the Python
/// per-call-overhead comparison (bench/bench_python.py makes the same call through ktc.transport).
void BM_eta_lucy_1000T(benchmark::State& state) {
  std::vector<double> T(1000);
  for (std::size_t k = 0; k < T.size(); ++k) T[k] = 0.01 * std::pow(1000.0, static_cast<double>(k) / 999.0);
  for (auto _ : state) benchmark::DoNotOptimize(ktc::first_order_transport(ktc::Lucy(2), T));
}

BENCHMARK(BM_cross_section_lucy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_eta_lucy_direct)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_eta_lucy_table4)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_eta_lj_table50)->Args({6, 1})->Args({6, 2})->Args({8, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_eta_table4_tabulated_vs_builtin)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_eta_lucy_1000T)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
