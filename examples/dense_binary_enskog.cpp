// The dense check of issue 22 (docs/md_transport.md, "Mixtures"): Green–Kubo interdiffusion of a
// two-kernel Lucy mixture in 2D at nh² = 4 against the dilute Chapman–Enskog value times Enskog's
// ratio 1/χ_12 of the equivalent hard-disk mixture. Species A = Lucy h = 1, m = 1; B = Lucy
// h = 1.5, m = 2; unlike pairs Lucy h = 1.25 (the mean range); x = ½, kT = 1.
//   1. the thermal-pressure ratio (1/nk)(∂P/∂T)_V = 1 + (1/k) ∂(PV_pot/N)/∂T by a central difference
//      of two isokinetic (Gaussian) runs of the mixture at T(1 ± 0.25), PV_pot/N = (1/DN) tr W from
//      the mixture Simulation's virial, its error from 16 block means (EOS_STEPS each);
//   2. equivalent_hard_mixture (diameters ∝ the ranges 1, 1.5) → χ_12, the Enskog ratio 1/χ_12
//      (its error from the ratio ± its error);
//   3. green_kubo_binary at the same state: Đ_12, D_A, D_B (8 blocks per run, the value at T_CUT, the
//      running integral printed up to T_MAX);
//   4. mixture_transport (converged Sonine order) → n𝒟_12^CE / n.
//   dense_binary_enskog N EOS_STEPS GK_STEPS T_CUT T_MAX DT RUNS
// The run of docs/md_transport.md ("Dense: …"; 5.5 min of one core):
//   ./dense_binary_enskog 256 100000 2000000 10 20 0.02 2
// Build in the source tree:
//   g++ -O2 -std=c++17 -Ilib/include examples/dense_binary_enskog.cpp build/lib/libktc.a -pthread -o dense_binary_enskog
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_transport.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

namespace {

constexpr double density = 4, kT = 1, dT = 0.25;
constexpr int eos_blocks = 16;

struct Setup {
  long particles = 256, eos_steps = 0, gk_steps = 0;
  double t_cut = 0, t_max = 0, dt = 0;
  int runs = 2;
};

ktc::PairTable lucy_table() {
  const ktc::Potential aa = ktc::Lucy(2, 1.0), ab = ktc::Lucy(2, 1.25), bb = ktc::Lucy(2, 1.5);
  return ktc::PairTable(2, {aa, ab, ab, bb});
}

ktc::MdMixture equal_counts(long n) { return {{n / 2, n - n / 2}, {1.0, 2.0}}; }

ktc::MdState md_state(const Setup& s, double T, long steps, std::uint64_t seed) {
  ktc::MdState st;
  st.particles = s.particles, st.density = density, st.temperature = T, st.dt = s.dt;
  st.steps = steps, st.equilibration = steps / 10, st.seed = seed;
  return st;
}

/// Block means of PV_pot/N = tr W / (D N) over the production.
class VirialSampler : public ktc::Sampler {
 public:
  VirialSampler(long steps) : per_(steps / eos_blocks), sum_(eos_blocks, 0.0) {}
  void sample(ktc::Simulation& sim, long k) override {
    const long b = k / per_;
    if (b >= eos_blocks) return;
    const double* W = sim.sums().virial;
    sum_[static_cast<std::size_t>(b)] += (W[0] + W[1]) / (2.0 * static_cast<double>(sim.state().particles) * per_);
  }
  /// The mean and its standard error over the blocks.
  std::pair<double, double> mean_error() const {
    double m = 0, v = 0;
    for (double x : sum_) m += x / eos_blocks;
    for (double x : sum_) v += (x - m) * (x - m) / (eos_blocks - 1);
    return {m, std::sqrt(v / eos_blocks)};
  }

 private:
  long per_;
  std::vector<double> sum_;
};

/// PV_pot/N of the mixture at kT = T under the Gaussian thermostat, with its block error.
std::pair<double, double> mixture_virial(const Setup& s, const ktc::PairTable& table, double T, std::uint64_t seed) {
  const ktc::MdState st = md_state(s, T, s.eos_steps, seed);
  const ktc::MdMixture mix = equal_counts(s.particles);
  ktc::validate_run("dense_binary_enskog", st, mix, table);
  ktc::Simulation sim(table, st, mix);  // Dynamics{}: Gaussian thermostat, velocity Verlet
  VirialSampler sampler(s.eos_steps);
  sim.run(st.equilibration, s.eos_steps, sampler);
  return sampler.mean_error();
}

/// (1/nk)(∂P/∂T)_V and its error by the central difference at T(1 ± dT).
std::pair<double, double> thermal_pressure_ratio(const Setup& s, const ktc::PairTable& table) {
  const auto lo = mixture_virial(s, table, kT * (1 - dT), 11), hi = mixture_virial(s, table, kT * (1 + dT), 12);
  std::printf("PV_pot/N at kT = %.2f: %.5f +- %.5f; at kT = %.2f: %.5f +- %.5f\n", kT * (1 - dT), lo.first, lo.second,
              kT * (1 + dT), hi.first, hi.second);
  const double h = 2 * dT * kT;
  return {1 + (hi.first - lo.first) / h, std::hypot(lo.second, hi.second) / h};
}

ktc::EquivalentHardMixture hard_mixture(double ratio) {
  return ktc::equivalent_hard_mixture(2, density, {0.5, 0.5}, {1.0, 1.5}, ratio);
}

ktc::BinaryGreenKuboResult green_kubo(const Setup& s, const ktc::PairTable& table) {
  ktc::GreenKuboOptions o;
  o.state = md_state(s, kT, s.gk_steps, 1);
  o.state.skin = 0.3;
  o.t_max = s.t_max, o.t_cut = s.t_cut;
  o.runs = s.runs, o.blocks = 8, o.threads = 1;
  return ktc::green_kubo_binary(table, equal_counts(s.particles), o);
}

/// Converged Chapman–Enskog n𝒟_12 / n of the dilute mixture (value, error).
std::pair<double, double> dilute_D12() {
  const ktc::Mixture m = ktc::parse_mixture({"A=lucy:h=1", "B=lucy:h=1.5;m=2"}, {}, "mean-range");
  ktc::SonineOrderOptions order;
  order.order = 0;
  const ktc::MixtureCoefficientsResult v = ktc::mixture_transport(m, {kT}, {{0.5, 0.5}}, order).at(0);
  const ktc::SonineValue& nD = v.binary_diffusion.at(1);
  std::printf("CE n D12 = %.6g +- %.2g (order %d, converged %d)\n", nD.value, nD.error, nD.order, nD.converged ? 1 : 0);
  return {nD.value / density, nD.error / density};
}

/// The running integral Đ_12(t) at about t = 0.5, 1, 2, 3, 4, … (how flat it is at the cut-off).
void print_running(const ktc::RunningIntegral& I) {
  std::printf("running D12(t):");
  double next = 0.5;
  for (std::size_t k = 0; k < I.t.size(); ++k)
    if (I.t[k] >= next) {
      std::printf("  t %.2f: %.4f +- %.4f", I.t[k], I.integral[k], I.integral_error[k]);
      next = next < 1 ? 1 : next + 1;
    }
  std::printf("\n");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 8) {
    std::fprintf(stderr, "usage: dense_binary_enskog N EOS_STEPS GK_STEPS T_CUT T_MAX DT RUNS\n");
    return 2;
  }
  Setup s;
  s.particles = std::atol(argv[1]), s.eos_steps = std::atol(argv[2]), s.gk_steps = std::atol(argv[3]);
  s.t_cut = std::atof(argv[4]), s.t_max = std::atof(argv[5]), s.dt = std::atof(argv[6]), s.runs = std::atoi(argv[7]);
  const ktc::PairTable table = lucy_table();

  auto t0 = std::chrono::steady_clock::now();
  const auto [ratio, ratio_error] = thermal_pressure_ratio(s, table);
  const ktc::EquivalentHardMixture h = hard_mixture(ratio), hi = hard_mixture(ratio + ratio_error),
                                   lo = hard_mixture(ratio - ratio_error);
  const double enskog = h.diffusion_ratio[1], enskog_error = 0.5 * std::abs(lo.diffusion_ratio[1] - hi.diffusion_ratio[1]);
  std::printf("thermal-pressure ratio %.4f +- %.4f (%.0f s); sigma_A %.4f sigma_B %.4f packing %.4f chi_12 %.5f "
              "1/chi_12 %.5f +- %.5f status %s\n",
              ratio, ratio_error, seconds_since(t0), h.sigma[0], h.sigma[1], h.packing, h.chi[1], enskog, enskog_error,
              ktc::to_string(h.status));

  t0 = std::chrono::steady_clock::now();
  const ktc::BinaryGreenKuboResult r = green_kubo(s, table);
  const double gk_seconds = seconds_since(t0);
  const auto [ce, ce_error] = dilute_D12();
  const double ratio_gk = r.D12.value / ce, ratio_gk_error = r.D12.error / ce;
  std::printf("GK: N %ld steps %ld x %d dt %g t_cut %g T %.4f drift %.2g status %s (%.0f s)\n", r.particles, s.gk_steps,
              s.runs, s.dt, r.D12.t_cut, r.run.temperature, r.run.energy_drift, ktc::to_string(r.run.status), gk_seconds);
  std::printf("GK D12 %.5g +- %.3g   CE nD12/n %.5g   GK/CE %.4f +- %.4f   1/chi_12 %.4f +- %.4f   GK/(CE/chi_12) %.4f\n",
              r.D12.value, r.D12.error, ce, ratio_gk, ratio_gk_error, enskog, enskog_error, ratio_gk / enskog);
  std::printf("D_A %.5g +- %.3g   D_B %.5g +- %.3g   eta %.5g +- %.3g   PV_pot/N %.5f +- %.5f\n", r.D1.value, r.D1.error,
              r.D2.value, r.D2.error, r.eta.value, r.eta.error, r.PV_pot, r.PV_pot_error);
  print_running(r.D12_t);
  return r.run.status == ktc::Status::ok && h.status == ktc::Status::ok ? 0 : 3;
}
