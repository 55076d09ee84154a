#pragma once
/// \file bird.hpp
/// Bird's stochastic solution of the Boltzmann equation for a homogeneous dilute gas, in D = 2
/// and 3: pairs are chosen with probability ∝ relative speed g (a majorant g_max = 2 max|v|
/// that only grows, so the selection is exact), the impact parameter is uniform over the range
/// (|b| on the line in 2D with a random sense of rotation; over the disk in 3D with a random
/// azimuth), and the relative velocity is rotated by χ(E, b) from a ktc::ChiTable.
///
/// Equilibrium collision chain (Hoover & Hess 1996, method 2). For f = f₀(1 + aψ) with
/// ψ = m v_x v_y / kT, the shear source −ε̇ N and the collisional loss balance:
/// each collision changes Σψ by Δ = −2δ, δ = [ψ₁ + ψ₂ − ψ₁' − ψ₂']/2; to first order in a,
/// E_f[Δ] = a E₀[Δ(ψ₁ + ψ₂)] = −(a/2) E₀[Δ²] (pre- and post-collision states are equally likely at
/// equilibrium), so dΣψ/dt = −NΓ₁ a ⟨δ²⟩ and a = −ε̇/(Γ₁⟨δ²⟩). With ⟨ψ²⟩ = 1, P_xy = P a and
///
///     η = P / (Γ₁ ⟨δ²⟩),   Γ₁ = n σ_tot ⟨g⟩  (2D: σ_tot = 2h, ⟨g⟩ = (πkT/m)^{1/2}, the paper's
///                                             Γ₁ = 2(Nh/V)(πkT/m)^{1/2}; 3D: πh², 4(kT/πm)^{1/2}).
///
/// The trial function ψ is the first Sonine term, so the expectation is *exactly* the first
/// Chapman–Enskog viscosity (ktc/dilute/chapman_enskog.hpp). The same argument with the heat-flux trial
/// function ψ_q = (mv²/2kT − (D+2)/2) v_x (⟨ψ_q²⟩ = (D+2)kT/2m, source ⟨ψ_q²⟩ ∂ln T/∂x at constant
/// pressure) gives κ = n k ⟨ψ_q²⟩² / (Γ₁⟨δ_q²⟩), the first-order conductivity. For lower variance
/// δ² is averaged over the equivalent components (2D: m v_x v_y and m(v_x² − v_y²)/2; 3D: the
/// three off-diagonal pairs; κ: every direction) — the expectation is the same by isotropy.
///
/// Nonequilibrium homogeneous shear (method 3): dv_x/dt = −ε̇ v_y between collisions (applied
/// exactly, particle by particle, when a particle is next used), collisions by the no-time-counter
/// scheme (N n σ_tot g_max Δt/2 candidates per interval Δt, each accepted with probability g/g_max),
/// and at the end of each interval the velocities rescaled to the kinetic energy (D/2)NkT, and
/// the shear stress recorded: η(ε̇) = −n kT ψ̄ / ε̇, ψ̄ the mean of m v_x v_y/kT. This solves the
/// Boltzmann equation itself, so as ε̇ → 0 it tends to the *converged* Chapman–Enskog viscosity
/// (ktc/dilute/sonine_transport.hpp), not to the first approximation. Time is in units of 1/Γ₁; the rate
/// is given as the paper's 2ε̇/Γ₁.
///
/// Both are deterministic for a given seed. Means and standard errors come from block averages
/// after the equilibration, by the blocking method: up to 64·`blocks` fine blocks are merged pairwise
/// down to `blocks` blocks and the largest standard error on the way is reported (a particle's
/// velocity is remembered for many collisions when scattering is weak, so fine blocks are
/// correlated). For the shear run the coarsest blocks should be much longer than the stress
/// relaxation time 1/(Γ₁⟨δ²⟩), reported as `relaxation_collisions`.
#include <ktc/bird/chi_table.hpp>
#include <ktc/core/error.hpp>

#include <cstdint>

namespace ktc {

/// BirdOptions::equilibration's "choose for me": 10 per particle (chain) or 10 stress relaxation
/// times (shear). Any other negative value is refused.
inline constexpr long automatic_equilibration = -1;
/// The most particles a chain takes (about 1.6 GB of velocities and indices in 3D).
inline constexpr long max_bird_particles = 50'000'000;
/// The most collisions of one estimate, equilibration included (10¹⁴: days of work; beyond it counts
/// would overflow).
inline constexpr long max_bird_collisions = 100'000'000'000'000L;

struct BirdOptions {
  long particles = 100000;    ///< N (2 … max_bird_particles)
  /// Collisions in the estimate, after the equilibration: 2·10⁶, the count behind the standard
  /// errors (0.1 … 0.2 %) of the Table 4 comparison in docs/apps.md (ktc-bird's default). The
  /// estimate takes whole fine blocks covering it — never fewer, at most a sixteenth more (the
  /// chain counts exactly; the shear run in steps of N·step/2 expected collisions each); the
  /// result's `collisions` says how many were counted.
  long collisions = 2000000;
  long equilibration = automatic_equilibration;  ///< collisions discarded first (≥ 0, or automatic)
  int blocks = 16;            ///< coarsest blocking level for the standard error (see below)
  std::uint64_t seed = 1;
  double mass = 1, boltzmann = 1;
};

/// Throws InvalidArgument for bad options (the checks every Bird function makes first; a caller
/// that builds a χ table may make them before it, since the table costs seconds).
void validate(const char* function, const BirdOptions& opt);

struct BirdEquilibriumResult {
  double T = 0;
  double eta = 0, eta_error = 0;
  double kappa = 0, kappa_error = 0;
  double delta2 = 0, delta2_error = 0;     ///< ⟨δ²⟩ over collisions (viscosity)
  double delta_q2 = 0, delta_q2_error = 0; ///< ⟨δ_q²⟩ (conductivity, ψ_q in units (kT/m)^{1/2})
  double collision_rate = 0;                ///< Γ₁/n = σ_tot ⟨g⟩ (per unit density)
  long collisions = 0, candidates = 0;      ///< accepted collisions counted (≥ opt.collisions); pairs examined
  long exact_chi = 0;                       ///< collisions whose χ was computed exactly
  double max_energy_error = 0;              ///< largest |ΔE|/E of a collision (rounding)
  double energy_drift = 0;                  ///< (E_kin,end − E_kin,start)/E_kin,start of the population
  double momentum_drift = 0;                ///< |Σ m v|/(N (m kT)^{1/2}) at the end (it starts at 0)
  Status status = Status::ok;
};

/// The equilibrium chain at temperature T for the table's potential. Throws InvalidArgument for
/// T ≤ 0, fewer than 2 particles, collisions < blocks, blocks < 2.
BirdEquilibriumResult bird_equilibrium(const ChiTable& table, double T, const BirdOptions& opt = {});

struct BirdShearOptions {
  /// 2000 particles, 2·10⁷ collisions (ktc-bird shear's defaults, docs/apps.md's Table 4 rows).
  BirdOptions bird{2000, 20000000, -1, 16, 1, 1, 1};
  double step = 0.5;  ///< Γ₁Δt between rescaling/measurements
};

struct BirdShearResult {
  double T = 0, rate = 0;       ///< rate = 2ε̇/Γ₁
  double eta = 0, eta_error = 0;
  double pxy_over_p = 0;        ///< ψ̄ = P_xy/P (mean)
  double normal_stress = 0;     ///< (P_xx − P_yy)/P (mean), a second-order effect
  /// collisions: accepted in the production (random; its expectation N·step/2 per production step
  /// ≥ opt.collisions); steps: all of them, equilibration included; production_steps: the measured ones
  long collisions = 0, candidates = 0, steps = 0, production_steps = 0, exact_chi = 0;
  long majorant_misses = 0;          ///< candidate pairs with g above the step's majorant (accepted)
  double relaxation_collisions = 0;  ///< collisions per stress relaxation time N/(2⟨δ²⟩)
  double block_relaxation_times = 0; ///< block length in relaxation times
  Status status = Status::ok;        ///< max_iterations if blocks are shorter than 2 relaxation times
                                     ///< or more than 1e-6 of the candidates missed the majorant
};

/// Homogeneous shear at temperature T and rate 2ε̇/Γ₁ = `rate` > 0. Throws InvalidArgument for
/// bad input.
BirdShearResult bird_shear(const ChiTable& table, double T, double rate, const BirdShearOptions& opt = {});

/// The χ table for Bird's estimators at temperatures in [T_min, T_max]: collision energies
/// 1e-4 kT_min … 40 kT_max (k = `boltzmann`; fewer than 2e-16 of the collisions of a Maxwell gas
/// have more than 40 kT, and the exact χ serves whatever falls outside). The one choice of
/// ktc-bird and ktc.bird_*. Throws InvalidArgument for 0 < T_min ≤ T_max violated.
ChiTable bird_chi_table(const Potential& p, double T_min, double T_max, double boltzmann = 1,
                        const ChiTableOptions& opt = {});

/// Γ₁/n = σ_tot ⟨g⟩ for range h: 2h (πkT/m)^{1/2} in 2D, 4πh²(kT/πm)^{1/2} in 3D.
double bird_collision_rate(int dim, double range, double T, double mass = 1, double boltzmann = 1);

}  // namespace ktc
