// Bird's equilibrium chain (ktc/bird/bird.hpp): the options' checks, the χ table and the
// collision rate, and η and κ from the chain's collisional changes (bird/bird_chain.hpp holds the
// gas and the collision; bird/bird_shear.cpp the shear run).
#include <ktc/bird/bird.hpp>

#include <ktc/core/interrupt.hpp>
#include <ktc/core/constants.hpp>

#include "bird/bird_chain.hpp"
#include "core/blocking.hpp"
#include "core/random.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ktc {

using detail::block_stats;
using detail::BlockStats;
using namespace detail::bird_chain;

void validate(const char* fn, const BirdOptions& o) {
  require_positive(fn, "opt.mass", o.mass);
  require_positive(fn, "opt.boltzmann", o.boltzmann);
  if (o.particles < 2) throw InvalidArgument(fn, "opt.particles", format_value(static_cast<double>(o.particles)), "must be ≥ 2");
  if (o.particles > max_bird_particles)
    throw InvalidArgument(fn, "opt.particles", std::to_string(o.particles),
                          "more than the " + std::to_string(max_bird_particles) + " a chain takes (memory)");
  if (o.equilibration < automatic_equilibration)
    throw InvalidArgument(fn, "opt.equilibration", std::to_string(o.equilibration),
                          "must be ≥ 0 (or automatic_equilibration, -1)");
  if (o.collisions > max_bird_collisions)
    throw InvalidArgument(fn, "opt.collisions", std::to_string(o.collisions),
                          "more than the " + std::to_string(max_bird_collisions) + " a chain takes");
  if (o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 2");
  if (o.collisions < o.blocks)
    throw InvalidArgument(fn, "opt.collisions", format_value(static_cast<double>(o.collisions)), "must be ≥ blocks");
  if (o.equilibration > max_bird_collisions - o.collisions)
    throw InvalidArgument(fn, "opt.equilibration", std::to_string(o.equilibration),
                          "equilibration + collisions exceed the " + std::to_string(max_bird_collisions) + " a chain takes");
}

ChiTable bird_chi_table(const Potential& p, double T_min, double T_max, double boltzmann, const ChiTableOptions& opt) {
  static const char* fn = "bird_chi_table";
  require_positive(fn, "T_min", T_min);
  require_positive(fn, "boltzmann", boltzmann);
  require_finite(fn, "T_max", T_max);
  if (!(T_max >= T_min)) throw InvalidArgument(fn, "T_max", format_value(T_max), "must be >= T_min");
  return ChiTable(p, 1e-4 * boltzmann * T_min, 40 * boltzmann * T_max, opt);
}

double bird_collision_rate(int dim, double range, double T, double mass, double boltzmann) {
  static const char* fn = "bird_collision_rate";
  require_dimension(fn, dim);
  require_positive(fn, "range", range);
  require_positive(fn, "T", T);
  require_positive(fn, "mass", mass);
  require_positive(fn, "boltzmann", boltzmann);
  const double kT = boltzmann * T;
  if (dim == 2) return 2 * range * std::sqrt(pi * kT / mass);
  return pi * range * range * 4 * std::sqrt(kT / (pi * mass));
}

namespace {

/// η and κ from the chain's block statistics of δ² and δ_q² (bird.hpp): η = kT/(Γ⟨δ²⟩),
/// κ = k (kT/m) ((D + 2)/2)² / (Γ⟨δ_q²⟩), Γ the collision rate per particle.
void chain_estimates(BirdEquilibriumResult& out, const BlockStats& s, const BlockStats& q, int dim, double h, double T,
                     const BirdOptions& opt) {
  const double kT = opt.boltzmann * T, m = opt.mass;
  out.delta2 = s.mean;
  out.delta2_error = s.stderr_;
  out.delta_q2 = q.mean;
  out.delta_q2_error = q.stderr_;
  out.collision_rate = bird_collision_rate(dim, h, T, m, opt.boltzmann);
  out.eta = kT / (out.collision_rate * s.mean);
  out.eta_error = out.eta * s.stderr_ / s.mean;
  const double c2 = 0.25 * (dim + 2) * (dim + 2);
  out.kappa = opt.boltzmann * (kT / m) * c2 / (out.collision_rate * q.mean);
  out.kappa_error = out.kappa * q.stderr_ / q.mean;
}

/// The production blocks of an equilibrium chain: the block means of δ² and δ_q², and the
/// candidate pairs drawn.
struct ChainBlocks {
  std::vector<double> d2, dq2;
  long candidates = 0;
};

/// The equilibrium chain: random pairs accepted with probability g / (2 max|v|) and collided;
/// after `equil` accepted collisions, each one's δ² and δ_q² (pair_deltas, β m = beta_m) summed into
/// `nfine` blocks of `per_block`. The majorant of |v|² is recomputed every `particles` collisions.
ChainBlocks run_chain(Gas& gas, Collider& collide, detail::Rng& rng, long particles, long equil, long per_block, long nfine,
                      double beta_m) {
  const int dim = gas.dim;
  const std::size_t N = gas.n;
  const double root_beta_m = std::sqrt(beta_m);
  ChainBlocks out;
  out.d2.resize(static_cast<std::size_t>(nfine)), out.dq2.resize(out.d2.size());
  long accepted = 0, candidates = 0;
  const long total = equil + per_block * nfine;
  long refresh = particles, in_block = per_block;  // countdowns (no division in the loop)
  std::size_t blk = 0;
  double sum_s = 0, sum_q = 0;
  while (accepted < total) {
    std::size_t i, j;
    random_pair(rng, N, i, j);
    if ((++candidates & 0xFFFFF) == 0) throw_if_interrupted();
    const double* vi = gas.at(i);
    const double* vj = gas.at(j);
    const double gx = vi[0] - vj[0], gy = vi[1] - vj[1], gz = vi[2] - vj[2];
    const double g2 = gx * gx + gy * gy + gz * gz;
    const double u = rng.uniform();
    if (u * u * 4 * gas.vmax2 >= g2) continue;  // accept with probability g / (2 max|v|)
    const bool counted = accepted >= equil;
    const double V[3] = {0.5 * (vi[0] + vj[0]), 0.5 * (vi[1] + vj[1]), 0.5 * (vi[2] + vj[2])};
    const double g_pre[3] = {gx, gy, gz};
    collide(gas, i, j, rng);
    // The majorant only grows with each collision; recomputing the true maximum every N
    // collisions keeps it tight (and still a bound at every moment).
    if (--refresh == 0) {
      refresh = particles;
      gas.refresh_vmax();
    }
    if (counted) {
      const double* wi = gas.at(i);
      const double* wj = gas.at(j);
      const double g_post[3] = {wi[0] - wj[0], wi[1] - wj[1], wi[2] - wj[2]};
      double s = 0, q = 0;
      pair_deltas(dim, V, g_pre, g_post, beta_m, root_beta_m, s, q);
      sum_s += s;
      sum_q += q;
      if (--in_block == 0) {
        in_block = per_block;
        out.d2[blk] = sum_s / static_cast<double>(per_block);
        out.dq2[blk] = sum_q / static_cast<double>(per_block);
        ++blk;
        sum_s = sum_q = 0;
      }
    }
    ++accepted;
  }
  out.candidates = candidates;
  return out;
}

}  // namespace

BirdEquilibriumResult bird_equilibrium(const ChiTable& table, double T, const BirdOptions& opt) {
  static const char* fn = "bird_equilibrium";
  validate(fn, T, opt);
  const Potential& p = table.potential();
  const int dim = p.dim();
  const double kT = opt.boltzmann * T, m = opt.mass, h = table.b_max();
  detail::Rng rng(opt.seed);
  const auto N = static_cast<std::size_t>(opt.particles);
  Gas gas = make_gas(dim, N, kT, m, rng);
  const double e_start = gas.kinetic2();
  Collider collide{table, h, m, dim};

  BirdEquilibriumResult out;
  out.T = T;
  const long equil = opt.equilibration >= 0 ? opt.equilibration : 10 * opt.particles;
  // Whole fine blocks covering the collisions asked (never fewer; at most a sixteenth more).
  const detail::FineBlocks fine = detail::covering_blocks(opt.collisions, opt.blocks);
  const long nfine = fine.count, per_block = fine.per;
  const ChainBlocks chain = run_chain(gas, collide, rng, opt.particles, equil, per_block, nfine, m / kT);
  chain_estimates(out, block_stats(chain.d2, opt.blocks), block_stats(chain.dq2, opt.blocks), dim, h, T, opt);
  out.collisions = per_block * nfine;
  out.candidates = chain.candidates;
  out.exact_chi = collide.exact;
  out.max_energy_error = collide.max_energy_error;
  out.energy_drift = gas.kinetic2() / e_start - 1;
  out.momentum_drift = gas.momentum_drift(kT, m);
  if (!std::isfinite(out.eta) || !std::isfinite(out.kappa)) out.status = Status::degenerate;
  return out;
}

}  // namespace ktc
