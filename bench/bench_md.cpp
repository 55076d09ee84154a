// Molecular dynamics: atom-steps per second (velocity Verlet, Δt = 0.01, Lucy 2D, N = 1024) at
// ρ = 4 and 10, and a Table 3 state point with the paper's RK4. bench/lammps_compare.sh runs the
// same systems in LAMMPS and prints the ratio.
// Run: build/bench/ktc-bench-md --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/md/eos.hpp>

#include <benchmark/benchmark.h>

namespace {

/// range(0): ρ; range(1): 0 Verlet, 1 RK4.
void BM_md_lucy(benchmark::State& state) {
  ktc::EosOptions o;
  o.state.particles = 1024;
  o.state.density = static_cast<double>(state.range(0));
  o.state.temperature = 1;
  o.integrator = state.range(1) ? ktc::Integrator::rk4 : ktc::Integrator::verlet;
  o.state.dt = state.range(1) ? 0.02 : 0.01;
  o.state.steps = 1000;
  o.state.equilibration = 0;
  long atom_steps = 0, pairs = 0, forces = 0, builds = 0;
  for (auto _ : state) {
    const ktc::EosResult r = ktc::md_eos(ktc::Lucy(2), o);
    benchmark::DoNotOptimize(r.PV_pot);
    atom_steps += r.run.steps * o.state.particles;
    pairs += r.run.pair_evaluations;
    forces += r.run.force_evaluations;
    builds += r.run.list_builds;
  }
  state.counters["steps_per_list_build"] = static_cast<double>(atom_steps / o.state.particles) / static_cast<double>(builds);
  state.counters["atom_steps_per_s"] = benchmark::Counter(static_cast<double>(atom_steps), benchmark::Counter::kIsRate);
  state.counters["pairs_per_atom"] = static_cast<double>(pairs) / static_cast<double>(forces) / 1024.0;
}

}  // namespace

BENCHMARK(BM_md_lucy)->Args({4, 0})->Args({10, 0})->Args({4, 1})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
