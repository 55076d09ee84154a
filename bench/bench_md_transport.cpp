// Transport MD: atom-steps per second of the Green–Kubo production (velocity Verlet, NVE, the
// pressure tensor and the heat flux every step, correlated by the multiple-tau correlator; no
// VACF), Lucy 2D, N = 1024, Δt = 0.01, at ρ = 4 and 10 — the same systems as bench_md.cpp (the
// EOS engine) and bench/lammps_compare.sh (LAMMPS with the same computes active); and Lennard-Jones
// cut at 2.5σ (energy-shifted) at its triple point, T* = 0.722, ρ* = 0.8442, N = 864, Δt = 0.005 —
// the test fluid of the field (bench/lammps_compare_transport.sh compares both with LAMMPS).
// Run: build/bench/ktc-bench-md-transport --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <ktc/md/green_kubo.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <benchmark/benchmark.h>

namespace {

/// The Green–Kubo production of `o` for `p`, repeated: atom-steps per second, pairs per atom and
/// steps per list build as counters.
void run_green_kubo(benchmark::State& state, const ktc::Potential& p, const ktc::GreenKuboOptions& o) {
  long atom_steps = 0, builds = 0, pairs = 0, forces = 0;
  for (auto _ : state) {
    const ktc::GreenKuboResult r = ktc::green_kubo(p, o);
    benchmark::DoNotOptimize(r.eta.value);
    atom_steps += r.run.steps * o.state.particles;
    builds += r.run.list_builds;
    pairs += r.run.pair_evaluations;
    forces += r.run.force_evaluations;
  }
  state.counters["steps_per_list_build"] = static_cast<double>(atom_steps / o.state.particles) / static_cast<double>(builds);
  state.counters["atom_steps_per_s"] = benchmark::Counter(static_cast<double>(atom_steps), benchmark::Counter::kIsRate);
  state.counters["pairs_per_atom"] =
      static_cast<double>(pairs) / static_cast<double>(forces) / static_cast<double>(o.state.particles);
}

/// range(0): ρ.
void BM_green_kubo_lucy(benchmark::State& state) {
  ktc::GreenKuboOptions o;
  o.state.particles = 1024;
  o.state.density = static_cast<double>(state.range(0));
  o.state.steps = 2000;
  o.state.equilibration = 0;
  o.runs = 1, o.blocks = 2, o.t_max = 1, o.diffusion = false;
  run_green_kubo(state, ktc::Lucy(2), o);
}


void BM_green_kubo_lj_triple_point(benchmark::State& state) {
  ktc::GreenKuboOptions o;
  o.state.particles = 864, o.state.density = 0.8442, o.state.temperature = 0.722, o.state.dt = 0.005;
  o.state.steps = 2000, o.state.equilibration = 0;
  o.runs = 1, o.blocks = 2, o.t_max = 1, o.diffusion = false;
  run_green_kubo(state, ktc::parse_potential("lj:dim=3,rc=2.5,shift=energy"), o);
}

}  // namespace

BENCHMARK(BM_green_kubo_lucy)->Arg(4)->Arg(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_green_kubo_lj_triple_point)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
