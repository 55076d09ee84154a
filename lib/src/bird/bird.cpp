#include <ktc/bird/bird.hpp>

#include <ktc/core/interrupt.hpp>
#include <ktc/core/constants.hpp>

#include "core/blocking.hpp"
#include "core/random.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ktc {

namespace {

/// A homogeneous population of N velocities, three components per particle (z = 0 in 2D), so a
/// particle is one cache line at most.
struct Gas {
  int dim = 2;
  std::size_t n = 0;
  std::vector<double> v;  ///< [3i + k]
  double vmax2 = 0;       ///< a bound on max |v|² (only grows between rescalings)

  double* at(std::size_t i) { return &v[3 * i]; }
  const double* at(std::size_t i) const { return &v[3 * i]; }
  double speed2(std::size_t i) const {
    const double* a = at(i);
    return a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  }
  double kinetic2() const {  // Σ v²
    double s = 0;
    for (double x : v) s += x * x;
    return s;
  }
  void scale(double f) {
    for (double& x : v) x *= f;
    vmax2 *= f * f;
  }
  /// The majorant reset to the true maximum.
  void refresh_vmax() {
    vmax2 = 0;
    for (std::size_t i = 0; i < n; ++i) vmax2 = std::max(vmax2, speed2(i));
  }
  /// |Σ v| / (N (kT/m)^{1/2}): the drift of the total momentum.
  double momentum_drift(double kT, double m) const {
    double px = 0, py = 0, pz = 0;
    for (std::size_t i = 0; i < n; ++i) px += v[3 * i], py += v[3 * i + 1], pz += v[3 * i + 2];
    return std::sqrt(px * px + py * py + pz * pz) / (static_cast<double>(n) * std::sqrt(kT / m));
  }
};

/// Maxwellian velocities with zero total momentum and kinetic energy exactly (D/2) N kT.
Gas make_gas(int dim, std::size_t n, double kT, double m, detail::Rng& rng) {
  Gas g;
  g.dim = dim;
  g.n = n;
  detail::maxwellian_velocities(rng, n, dim, std::sqrt(kT / m), g.v);
  g.scale(std::sqrt(dim * static_cast<double>(n) * kT / m / g.kinetic2()));
  g.refresh_vmax();
  return g;
}

/// A uniformly random ordered pair i ≠ j from one 64-bit draw.
inline void random_pair(detail::Rng& rng, std::uint64_t n, std::size_t& i, std::size_t& j) {
  const std::uint64_t r = rng.next();
  i = static_cast<std::size_t>(((r >> 32) * n) >> 32);
  j = static_cast<std::size_t>(((r & 0xffffffffULL) * (n - 1)) >> 32);
  if (j >= i) ++j;
}

/// One binary collision of i and j: impact parameter, χ from the table, rotation of the relative
/// velocity; momentum and energy are conserved to rounding.
struct Collider {
  const ChiTable& table;
  double h, mass;
  int dim;
  long exact = 0;
  double max_energy_error = 0;

  void operator()(Gas& g, std::size_t i, std::size_t j, detail::Rng& rng) {
    double* a = g.at(i);
    double* c = g.at(j);
    const double gx = a[0] - c[0], gy = a[1] - c[1], gz = a[2] - c[2];
    const double g2 = gx * gx + gy * gy + gz * gz;
    const double E = 0.25 * mass * g2;
    double nx, ny, nz = 0;
    bool ex = false;
    if (dim == 2) {
      const std::uint64_t r = rng.next();
      const double b = h * static_cast<double>(r >> 11) * 0x1.0p-53;
      const double chi = table.chi(E, b, &ex);
      const double co = std::cos(chi), si = (r & 1) ? std::sin(chi) : -std::sin(chi);
      nx = co * gx - si * gy;
      ny = si * gx + co * gy;
    } else {
      const double b = h * std::sqrt(rng.uniform());
      const double eps = 2 * pi * rng.uniform();
      const double chi = table.chi(E, b, &ex);
      const double co = std::cos(chi), si = std::sin(chi), ce = std::cos(eps), se = std::sin(eps);
      const double gm = std::sqrt(g2), gp = std::sqrt(gy * gy + gz * gz);
      if (gp > 1e-12 * gm) {
        nx = gx * co + si * se * gp;
        ny = gy * co + si * (gm * ce * gz - gx * gy * se) / gp;
        nz = gz * co - si * (gm * ce * gy + gx * gz * se) / gp;
      } else {
        nx = gx * co;
        ny = gm * si * ce;
        nz = gm * si * se;
      }
    }
    if (ex) ++exact;
    const double n2 = nx * nx + ny * ny + nz * nz;
    if (g2 > 0) max_energy_error = std::max(max_energy_error, std::abs(n2 - g2) / g2);
    const double cx = 0.5 * (a[0] + c[0]), cy = 0.5 * (a[1] + c[1]), cz = 0.5 * (a[2] + c[2]);
    a[0] = cx + 0.5 * nx;
    a[1] = cy + 0.5 * ny;
    a[2] = cz + 0.5 * nz;
    c[0] = cx - 0.5 * nx;
    c[1] = cy - 0.5 * ny;
    c[2] = cz - 0.5 * nz;
    g.vmax2 = std::max(g.vmax2, std::max(g.speed2(i), g.speed2(j)));
  }
};

/// The squared collisional changes of the trial functions, averaged over their equivalent
/// components, from the pair's centre-of-mass velocity V and relative velocities g (before) and
/// g' (after). With v₁,₂ = V ± g/2 (V and |g| conserved):
///   Σ m v_a v_b/kT = (m/kT)(2V_aV_b + g_a g_b/2)          ⇒ δ_ab = (m/kT)(g_a g_b − g'_a g'_b)/4,
///   Σ m (v_x² − v_y²)/2kT                                 ⇒ δ_d = (m/kT)[(g_x² − g_y²) − (g'_x² − g'_y²)]/8,
///   Σ (mv²/2kT − (D+2)/2) v_k = (…)·2V_k + (m/2kT)(V·g) g_k ⇒ δ_q,k = (m/4kT)[(V·g)g_k − (V·g')g'_k](m/kT)^{1/2}.
inline void pair_deltas(int dim, const double V[3], const double g[3], const double h[3], double beta_m,
                        double root_beta_m, double& s2, double& q2) {
  if (dim == 2) {
    const double dxy = 0.25 * beta_m * (g[0] * g[1] - h[0] * h[1]);
    const double dd = 0.125 * beta_m * ((g[0] * g[0] - g[1] * g[1]) - (h[0] * h[0] - h[1] * h[1]));
    s2 = 0.5 * (dxy * dxy + dd * dd);
  } else {
    const double a = 0.25 * beta_m * (g[0] * g[1] - h[0] * h[1]);
    const double b = 0.25 * beta_m * (g[0] * g[2] - h[0] * h[2]);
    const double c = 0.25 * beta_m * (g[1] * g[2] - h[1] * h[2]);
    s2 = (a * a + b * b + c * c) / 3;
  }
  const double vg = V[0] * g[0] + V[1] * g[1] + V[2] * g[2], vh = V[0] * h[0] + V[1] * h[1] + V[2] * h[2];
  const double f = 0.25 * beta_m * root_beta_m;
  double q = 0;
  for (int k = 0; k < dim; ++k) {
    const double d = f * (vg * g[k] - vh * h[k]);
    q += d * d;
  }
  q2 = q / dim;
}

using detail::block_stats;
using detail::BlockStats;

void validate(const char* fn, double T, const BirdOptions& o) {
  require_positive(fn, "T", T);
  validate(fn, o);
}

}  // namespace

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
  const double beta_m = m / kT, root_beta_m = std::sqrt(beta_m);

  BirdEquilibriumResult out;
  out.T = T;
  const long equil = opt.equilibration >= 0 ? opt.equilibration : 10 * opt.particles;
  // Whole fine blocks covering the collisions asked (never fewer; at most a sixteenth more).
  const detail::FineBlocks fine = detail::covering_blocks(opt.collisions, opt.blocks);
  const long nfine = fine.count, per_block = fine.per;
  std::vector<double> d2(static_cast<std::size_t>(nfine)), dq2(d2.size());
  long accepted = 0, candidates = 0;
  const long total = equil + per_block * nfine;
  long refresh = opt.particles, in_block = per_block;  // countdowns (no division in the loop)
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
      refresh = opt.particles;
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
        d2[blk] = sum_s / static_cast<double>(per_block);
        dq2[blk] = sum_q / static_cast<double>(per_block);
        ++blk;
        sum_s = sum_q = 0;
      }
    }
    ++accepted;
  }
  chain_estimates(out, block_stats(d2, opt.blocks), block_stats(dq2, opt.blocks), dim, h, T, opt);
  out.collisions = per_block * nfine;
  out.candidates = candidates;
  out.exact_chi = collide.exact;
  out.max_energy_error = collide.max_energy_error;
  out.energy_drift = gas.kinetic2() / e_start - 1;
  out.momentum_drift = gas.momentum_drift(kT, m);
  if (!std::isfinite(out.eta) || !std::isfinite(out.kappa)) out.status = Status::degenerate;
  return out;
}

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
