// Bird's shear run (ktc/bird/bird.hpp, bird_shear): the stress relaxation time from a short
// equilibrium chain, then the sheared chain (ShearRun) and its η and N₁.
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

namespace {

/// The stress relaxation time in collisions, N/(2⟨δ²⟩), from a short equilibrium chain.
double relaxation_collisions(const ChiTable& table, double T, const BirdOptions& opt) {
  BirdOptions probe = opt;
  probe.collisions = std::max<long>(50000, 20L * opt.blocks);
  probe.equilibration = 0;
  probe.seed = opt.seed ^ 0x5bd1e995ULL;
  probe.particles = std::min<long>(opt.particles, 2000);
  const BirdEquilibriumResult eq = bird_equilibrium(table, T, probe);
  return static_cast<double>(opt.particles) / (2 * eq.delta2);
}

/// Homogeneous shear by NTC in time steps: exact lazy shear per particle, isokinetic rescaling
/// after every step, block sums of P_xy and N_1 = P_xx − P_yy (over p = nkT).
class ShearRun {
 public:
  ShearRun(const ChiTable& table, double T, double rate, const BirdShearOptions& sopt, double relax)
      : opt_(sopt.bird), dim_(table.potential().dim()), N_(static_cast<std::size_t>(opt_.particles)),
        kT_(opt_.boltzmann * T), m_(opt_.mass), h_(table.b_max()),
        gamma1_(bird_collision_rate(dim_, h_, T, m_, opt_.boltzmann)),  // n σ_tot ⟨g⟩, n = 1
        sigma_tot_(dim_ == 2 ? 2 * h_ : pi * h_ * h_), dt_(sopt.step / gamma1_), edot_(0.5 * rate * gamma1_),
        rng_(opt_.seed), gas_(make_gas(dim_, N_, kT_, m_, rng_)), collide_{table, h_, m_, dim_}, t_last_(N_, 0.0) {
    // Units: number density n = 1 of collision partners, so Γ₁ = σ_tot⟨g⟩ and time is in 1/Γ₁.
    per_step_ = 0.5 * static_cast<double>(opt_.particles) * sopt.step;  // expected collisions
    const long equil = opt_.equilibration >= 0 ? opt_.equilibration : static_cast<long>(10 * relax);
    equil_steps_ = static_cast<long>(std::ceil(static_cast<double>(equil) / per_step_));
    // The production: whole fine blocks of steps covering the collisions asked (their expected
    // count, N·step/2 per step; never fewer steps, at most a sixteenth more).
    const long prod = std::max<long>(opt_.blocks, static_cast<long>(std::ceil(static_cast<double>(opt_.collisions) / per_step_)));
    const detail::FineBlocks fine = detail::covering_blocks(prod, opt_.blocks);
    nfine_ = fine.count, steps_per_block_ = fine.per;
    pxy_.assign(static_cast<std::size_t>(nfine_), 0.0);
    nxy_ = pxy_;
  }

  void run(BirdShearResult& out) {
    const long total = equil_steps_ + steps_per_block_ * nfine_;
    for (long step = 0; step < total; ++step) {
      throw_if_interrupted();
      collisions(step >= equil_steps_);
      t0_ += dt_;
      for (std::size_t i = 0; i < N_; ++i) advance(i, t0_);
      thermostat();
      if (step >= equil_steps_) sample(static_cast<std::size_t>((step - equil_steps_) / steps_per_block_));
    }
    const BlockStats s = block_stats(pxy_, opt_.blocks), q = block_stats(nxy_, opt_.blocks);
    out.pxy_over_p = s.mean;
    out.normal_stress = q.mean;
    out.eta = -kT_ * s.mean / edot_;  // n = 1
    out.eta_error = kT_ * s.stderr_ / edot_;
    out.collisions = accepted_;
    out.candidates = candidates_;
    out.steps = total;
    out.production_steps = steps_per_block_ * nfine_;
    out.exact_chi = collide_.exact;
    // The coarsest blocks the error analysis uses, in relaxation times.
    out.block_relaxation_times =
        static_cast<double>(steps_per_block_ * nfine_ / opt_.blocks) * per_step_ / out.relaxation_collisions;
    out.majorant_misses = misses_;
  }

 private:
  void advance(std::size_t i, double t) {  // dv_x/dt = −ε̇ v_y, exactly
    double* a = gas_.at(i);
    a[0] -= edot_ * (t - t_last_[i]) * a[1];
    t_last_[i] = t;
  }

  /// One step's NTC candidates against a majorant of the relative speed over the step.
  void collisions(bool production) {
    const double gmax = 2 * std::sqrt(gas_.vmax2) * (1 + edot_ * dt_) * 1.05;
    const double want = static_cast<double>(opt_.particles) * sigma_tot_ * gmax * dt_ / 2 + carry_;
    const long M = static_cast<long>(want);
    carry_ = want - static_cast<double>(M);
    for (long k = 0; k < M; ++k) {
      const double t = t0_ + dt_ * (static_cast<double>(k) + 0.5) / static_cast<double>(M);
      std::size_t i, j;
      random_pair(rng_, N_, i, j);
      // A step's candidates grow with the rate (the majorant's 1 + ε̇Δt): 10⁸ and more at very
      // high rates, so the interrupt is polled within the step (every 2¹⁶ candidates, ~ms).
      if ((++candidates_ & 0xFFFF) == 0) throw_if_interrupted();
      advance(i, t);
      advance(j, t);
      const double* a = gas_.at(i);
      const double* c = gas_.at(j);
      const double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
      const double g2 = gx * gx + gy * gy + gz * gz;
      const double u = rng_.uniform() * gmax;
      if (g2 > gmax * gmax) ++misses_;  // accepted (probability capped at 1): a tiny bias, counted
      else if (u * u >= g2) continue;
      collide_(gas_, i, j, rng_);
      if (production) ++accepted_;
    }
  }

  void thermostat() {
    gas_.scale(std::sqrt(dim_ * static_cast<double>(N_) * kT_ / m_ / gas_.kinetic2()));
    gas_.refresh_vmax();
  }

  void sample(std::size_t blk) {
    double sxy = 0, sn = 0;
    for (std::size_t i = 0; i < N_; ++i) {
      const double* a = gas_.at(i);
      sxy += a[0] * a[1];
      sn += a[0] * a[0] - a[1] * a[1];
    }
    const double beta_m = m_ / kT_, n = static_cast<double>(N_), spb = static_cast<double>(steps_per_block_);
    pxy_[blk] += beta_m * sxy / n / spb;
    nxy_[blk] += beta_m * sn / n / spb;
  }

  const BirdOptions& opt_;
  int dim_;
  std::size_t N_;
  double kT_, m_, h_, gamma1_, sigma_tot_, dt_, edot_;
  detail::Rng rng_;
  Gas gas_;
  Collider collide_;
  std::vector<double> t_last_, pxy_, nxy_;
  double per_step_ = 0, carry_ = 0, t0_ = 0;
  long equil_steps_ = 0, nfine_ = 1, steps_per_block_ = 1, accepted_ = 0, candidates_ = 0, misses_ = 0;
};

}  // namespace

BirdShearResult bird_shear(const ChiTable& table, double T, double rate, const BirdShearOptions& sopt) {
  static const char* fn = "bird_shear";
  const BirdOptions& opt = sopt.bird;
  validate(fn, T, opt);
  require_positive(fn, "rate", rate);
  require_positive(fn, "opt.step", sopt.step);
  BirdShearResult out;
  out.T = T;
  out.rate = rate;
  out.relaxation_collisions = relaxation_collisions(table, T, opt);
  ShearRun(table, T, rate, sopt, out.relaxation_collisions).run(out);
  if (out.block_relaxation_times < 2 || static_cast<double>(out.majorant_misses) > 1e-6 * static_cast<double>(out.candidates))
    out.status = Status::max_iterations;
  if (!std::isfinite(out.eta)) out.status = Status::degenerate;
  return out;
}

}  // namespace ktc
