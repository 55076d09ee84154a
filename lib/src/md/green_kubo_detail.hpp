#pragma once
// Pieces of Green–Kubo shared by its one-species (md/green_kubo.cpp) and binary-mixture
// (md/green_kubo_binary.cpp) samplers. Private to the library.
#include <ktc/md/engine.hpp>
#include <ktc/md/green_kubo.hpp>

#include <cstddef>
#include <vector>

namespace ktc::detail {

/// The traceless symmetric part of Π as channels whose products sum to Π̄ : Π̄ (3 in 2D, 6 in 3D).
void stress_channels(const double P[6], int dim, double* out);
/// PV_pot/N of one force evaluation: the virial's trace over D N.
inline double virial_pressure_per_particle(const PairSums& q, int dim, std::size_t N) {
  const double* W = q.virial;
  return (W[0] + W[1] + (dim == 3 ? W[2] : 0.0)) / (dim * static_cast<double>(N));
}
/// The first n entries of v (all when shorter).
std::vector<double> trimmed(std::vector<double> v, std::size_t n);
/// v times c.
std::vector<double> scaled(std::vector<double> v, double c);
/// Mean and standard error of independent values.
TransportEstimate mean_error(const std::vector<double>& d);
/// D from the VACF (at t_cut, or where it is lost in its noise), D from the MSD (one normalised
/// correlation per block each), and in a cubic 3D box Yeh–Hummer's D∞ with res's η.
void add_diffusion(int dim, const GreenKuboOptions& opt, const std::vector<double>& t,
                   const std::vector<std::vector<double>>& vacf, const std::vector<std::vector<double>>& msd,
                   GreenKuboResult& res);
/// The options' checks (runs, blocks, t_max, t_cut, the target) beside the state's, each an InvalidArgument.
void validate_gk_options(const char* function, const GreenKuboOptions& o);

}  // namespace ktc::detail
