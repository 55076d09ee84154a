// Green–Kubo mutual diffusion and heat conductivity of a Lucy binary against the dilute
// Chapman–Enskog values, converged in the Sonine order (docs/md_transport.md, "Mixtures"):
// species A = Lucy h = 1, m = 1; B = Lucy h = 1.5, m = 2; unlike pairs Lucy h = 1.25 (the mean
// range); or, with `identical`, two species that are both A (then D12 = N/(N − 1) D). kT = 1, equal counts, 8 blocks per run, the value at t_cut = t_max.
//   binary_diffusion DIM RHO N STEPS T_MAX DT RUNS [identical]
// Build in the source tree: g++ -O2 -std=c++17 -Ilib/include examples/binary_diffusion.cpp build/lib/libktc.a -pthread
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/mixture/mixture_transport.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

/// The dilute Chapman–Enskog values at kT = 1 and the run's composition, converged in the Sonine order.
ktc::MixtureCoefficientsResult chapman_enskog(const ktc::Potential& aa, const ktc::Potential& ab,
                                              const ktc::Potential& bb, double m2, double x1) {
  const ktc::Mixture mix({{"A", 1.0, aa}, {"B", m2, bb}}, ktc::MixingRule::none, {{{0, 1}, ab}});
  ktc::SonineOrderOptions order;
  order.order = 0;
  return ktc::mixture_transport(mix, {1.0}, {{x1, 1 - x1}}, order).at(0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 8) {
    std::fprintf(stderr, "usage: binary_diffusion DIM RHO N STEPS T_MAX DT RUNS [identical]\n");
    return 2;
  }
  const int dim = std::atoi(argv[1]);
  const bool identical = argc > 8 && std::string(argv[8]) == "identical";
  const double m2 = identical ? 1 : 2;
  const ktc::Potential aa = ktc::Lucy(dim, 1.0), ab = identical ? aa : ktc::Lucy(dim, 1.25), bb = identical ? aa : ktc::Lucy(dim, 1.5);
  const ktc::PairTable table(2, {aa, ab, ab, bb});
  ktc::GreenKuboOptions o;
  o.state.particles = std::atol(argv[3]), o.state.density = std::atof(argv[2]), o.state.temperature = 1;
  o.state.steps = std::atol(argv[4]), o.state.equilibration = o.state.steps / 10;
  o.state.dt = std::atof(argv[6]), o.state.skin = 1;
  o.t_max = o.t_cut = std::atof(argv[5]);
  o.runs = std::atoi(argv[7]), o.blocks = 8, o.threads = 1;
  const ktc::MdMixture mixture{{o.state.particles / 2, o.state.particles - o.state.particles / 2}, {1.0, m2}};
  const auto start = std::chrono::steady_clock::now();
  const ktc::BinaryGreenKuboResult r = ktc::green_kubo_binary(table, mixture, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ktc::MixtureCoefficientsResult ce = chapman_enskog(aa, ab, bb, m2, r.x1);
  const double n = o.state.density, N = static_cast<double>(o.state.particles);
  const double D12_ce = ce.binary_diffusion.at(1).value / n, kappa_ce = ce.kappa.value;
  const double D = r.x1 * r.D1.value + r.x2 * r.D2.value;
  std::printf("dim rho N steps runs t_cut D12 D12_error CE D12/CE ratio_error N/(N-1)D kappa kappa_error CE kappa/CE ratio_error"
              " c eta eta_error CE T status seconds\n");
  std::printf("%d %g %ld %ld %d %g %.5g %.3g %.5g %.4f %.4f %.5g %.5g %.3g %.5g %.4f %.4f %.4g %.5g %.3g %.5g %.4f %s %.1f\n", dim,
              n, o.state.particles, o.state.steps, o.runs, r.D12.t_cut, r.D12.value, r.D12.error, D12_ce, r.D12.value / D12_ce,
              r.D12.error / D12_ce, N / (N - 1) * D, r.kappa.value, r.kappa.error, kappa_ce, r.kappa.value / kappa_ce,
              r.kappa.error / kappa_ce, r.energy_per_current, r.eta.value, r.eta.error, ce.eta.value, r.run.temperature,
              ktc::to_string(r.run.status), seconds);
  return r.run.status == ktc::Status::ok ? 0 : 3;
}
