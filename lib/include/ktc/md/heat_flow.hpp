#pragma once
/// \file md/heat_flow.hpp
/// Heat conductivity by a heat flow: Müller-Plathe's reverse non-equilibrium MD (J. Chem. Phys.
/// 106, 6082 (1997)), the inhomogeneous steady state between a hot and a cold layer that Hoover
/// & Hess (1996) suggest.
///
/// The box is cut into `slabs` layers across x. After the thermostatted equilibration the run is
/// Newtonian (velocity Verlet, NVE); every `swap_every` steps the fastest particle of the cold
/// layer (layer 0) and the slowest particle of the hot layer (layer slabs/2) exchange their
/// velocities — equal masses, so momentum and energy are conserved exactly, and the energy moved,
/// ΔE = ½m(v_fast² − v_slow²), is known. Heat flows back through both halves of the periodic box:
/// the flux is J = Σ ΔE / (2 t A), A = L^{D−1}. The temperature profile is the kinetic
/// temperature per layer; the gradient is the least-squares slope over the layers at least two
/// away from the exchange layers, on both halves (sign-folded). κ = J/|dT/dx|.
///
/// The first fifth of the production is the approach to the steady state and is discarded; the
/// rest is cut into blocks, J and dT/dx are averaged per block and their standard errors (by
/// blocking) combine into κ's. The linear region and the size of the temperature difference are
/// reported, so that a reader can check that the response is linear (ΔT ≪ T).
#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>
#include <ktc/potential/potential.hpp>

#include <string>
#include <vector>

namespace ktc {

/// The fewest particles per layer, on average, that a temperature profile is measured from.
inline constexpr long min_particles_per_slab = 4;

/// The heat-flow state: MdState's, in a box four times as long along x as across (the gradient
/// runs along x; ktc-md-transport heat's default elongation).
MdState heat_flow_state();

struct HeatFlowOptions {
  MdState state = heat_flow_state();
  int slabs = 32;         ///< layers across x (even, ≥ 12, at most N / min_particles_per_slab)
  long swap_every = 20;   ///< steps between velocity exchanges
  int blocks = 8;         ///< coarsest blocking level of the errors
  /// Precision on demand (ktc/md/target_error.hpp): coarse blocks (of the measured four fifths /
  /// blocks) are added until κ reaches target.error.
  TargetRequest target;
};

/// The heat flow (NaN until the run has finished). `run`: its temperature the mean kinetic
/// temperature of the measured blocks' layers, its energy drift over the NVE part.
struct HeatFlowResult {
  double density = 0;
  long particles = 0;
  double kappa = not_measured, kappa_error = not_measured;
  double flux = not_measured, flux_error = not_measured;          ///< J: energy per unit time and cross-section
  double gradient = not_measured, gradient_error = not_measured;  ///< |dT/dx| in the linear region
  double T_hot = not_measured, T_cold = not_measured;           ///< the exchange layers' mean temperatures
  std::vector<double> slab_x, slab_T;     ///< layer centres and mean temperatures
  long swaps = 0;
  RunInfo run;
  TargetOutcome target;  ///< how a run under a target error ended (requested false without one)
};

/// Throws InvalidArgument for a bad state (validate_run: the time step and the memory too), slabs
/// odd, < 12 or too many for N, swap_every < 1, blocks < 2 or too few steps for them. A run that
/// leaves its sane range stops with Status::unstable (md/state.hpp).
HeatFlowResult heat_flow(const Potential& p, const HeatFlowOptions& opt);

/// The checks of heat_flow (shared with the LAMMPS engine).
void validate_heat_flow(const HeatFlowOptions& opt);

/// One block's sums: the energy moved from the cold to the hot layer and, per layer, Σ m v² and
/// the particle count (summed over the block's samples).
struct HeatBlock {
  double moved = 0;
  std::vector<double> mv2, count;
  explicit HeatBlock(int slabs) : mv2(static_cast<std::size_t>(slabs), 0.0), count(mv2) {}
};

/// Flux, gradient, κ and the profile from the blocks (box length L across the layers, cross-section
/// `area`, block duration t_block): the one place both engines (native and LAMMPS) turn blocks
/// into a result.
void summarise_heat_blocks(const std::vector<HeatBlock>& blocks, const HeatFlowOptions& opt, int dim, double L,
                           double area, double t_block, HeatFlowResult& r);

}  // namespace ktc
