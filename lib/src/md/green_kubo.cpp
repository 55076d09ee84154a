// Green–Kubo η, κ, D by equilibrium MD: see ktc/md/green_kubo.hpp. Here the sampler, the runs and
// their summary; the analysis of the correlations is md/green_kubo_analysis.cpp.
#include <ktc/md/green_kubo.hpp>

#include <ktc/md/correlator.hpp>
#include <ktc/md/finite_size.hpp>
#include <ktc/md/gk_plateau.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/md/target_error.hpp>
#include <ktc/core/parallel.hpp>

#include "core/blocking.hpp"
#include "md/green_kubo_detail.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
namespace ktc {

using detail::mean_error;
using detail::scaled;
using detail::stress_channels;
using detail::trimmed;
using detail::add_diffusion;

namespace {

using Series = std::vector<std::vector<double>>;  // one normalised correlation per block

/// What one run gives: its blocks (lags in units of dt) with, for D, the VACF and the MSD of each
/// block; and the run's RunInfo.
struct RunOutput {
  GreenKuboBlocks blocks;
  Series vacf, msd;
  RunInfo run;
};

/// Green–Kubo's sampler: the production cut into blocks of `per_block` steps, each with its own
/// multiple-tau correlators of the stress channels, the heat flux and (diffusion) the velocities
/// and unwrapped positions, fed every step.
class GreenKuboSampler : public Sampler {
 public:
  GreenKuboSampler(const GreenKuboOptions& opt, int dim, long per_block)
      : opt_(opt), dim_(dim), N_(static_cast<std::size_t>(opt.state.particles)), per_(per_block),
        max_lag_(static_cast<std::size_t>(std::ceil(opt.t_max / opt.state.dt))),
        buf_(std::max<std::size_t>(static_cast<std::size_t>(dim) * N_, 6)) {}

  void start(Simulation& sim) override {
    sim.want_atoms(true);
    open_block();
  }

  void sample(Simulation& sim, long k) override {
    double P[6], J[3];
    sim.pressure_tensor(P);
    stress_channels(P, dim_, buf_.data());
    block_->stress.add(buf_.data());
    sim.heat_flux(J);
    block_->heat.add(J);
    if (opt_.diffusion) {
      per_particle(sim.particles(), false);
      block_->vacf.add(buf_.data());
      per_particle(sim.particles(), true);
      block_->msd.add(buf_.data());
    }
    block_->T += sim.temperature();
    block_->pv += detail::virial_pressure_per_particle(sim.sums(), dim_, N_);
    if ((k + 1) % per_ == 0) close_block(sim);
  }

  RunOutput& output() { return out_; }

 private:
  struct Block {
    MultipleTauCorrelator stress, heat, vacf, msd;
    double T = 0, pv = 0;
  };

  void open_block() {
    using Kind = MultipleTauCorrelator::Kind;
    const std::size_t ns = dim_ == 2 ? 3 : 6, nv = opt_.diffusion ? static_cast<std::size_t>(dim_) * N_ : 1;
    block_.reset(new Block{MultipleTauCorrelator(ns, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(static_cast<std::size_t>(dim_), max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(nv, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(nv, max_lag_, Kind::squared_difference, opt_.points)});
  }

  /// The block's correlations in the coefficients' units (at the block's own temperature).
  void close_block(const Simulation& sim) {
    const double T = block_->T / static_cast<double>(per_), k = opt_.state.boltzmann, V = sim.volume();
    const double Nd = static_cast<double>(N_);
    GreenKuboBlocks& b = out_.blocks;
    b.T.push_back(T);
    b.pv_pot.push_back(block_->pv / static_cast<double>(per_));
    // The correlator's geometric grid may end beyond max_lag_: the lags up to t_max only, so that
    // every reported t (and the automatic cut-off) is one a user can state as --t-cut.
    const std::vector<double> lags = block_->stress.lags();
    const std::size_t n = static_cast<std::size_t>(
        std::upper_bound(lags.begin(), lags.end(), static_cast<double>(max_lag_)) - lags.begin());
    b.t = scaled(trimmed(lags, n), opt_.state.dt);
    b.eta.push_back(scaled(trimmed(block_->stress.values(), n), 1.0 / ((dim_ - 1) * (dim_ + 2) * V * k * T)));
    b.kappa.push_back(scaled(trimmed(block_->heat.values(), n), 1.0 / (dim_ * V * k * T * T)));
    if (opt_.diffusion) {
      out_.vacf.push_back(scaled(trimmed(block_->vacf.values(), n), 1.0 / (dim_ * Nd)));
      out_.msd.push_back(scaled(trimmed(block_->msd.values(), n), 1.0 / Nd));
    }
    open_block();
  }

  /// Velocities (or unwrapped positions) in the particles' original order, D per particle.
  void per_particle(const Particles& s, bool positions) {
    for (std::size_t k = 0; k < N_; ++k) {
      const std::size_t o = static_cast<std::size_t>(dim_) * s.id[k];
      for (std::size_t c = 0; c < static_cast<std::size_t>(dim_); ++c)
        buf_[o + c] = positions ? s.x[3 * k + c] + s.unwrap[3 * k + c] : s.v[3 * k + c];
    }
  }

  const GreenKuboOptions& opt_;
  int dim_;
  std::size_t N_;
  long per_;
  std::size_t max_lag_;
  std::vector<double> buf_;
  std::unique_ptr<Block> block_;
  RunOutput out_;
};

/// Run r of Green–Kubo (seed + r), block by block: equilibrated under the Gaussian thermostat,
/// Newton in production.
class GreenKuboRun {
 public:
  GreenKuboRun(const Potential& p, const GreenKuboOptions& opt, int r)
      : state_(seeded(opt.state, r)), sim_(p, state_, newton_production()), per_block_(detail::covering_block_length(opt.state.steps, opt.blocks)),
        sampler_(opt, p.dim(), per_block_) {
    sim_.begin(state_.equilibration, sampler_);
  }
  /// One more block; the run's RunInfo so far.
  void block() { out().run = sim_.produce(per_block_, sampler_); }
  RunOutput& out() { return sampler_.output(); }

 private:
  static MdState seeded(MdState s, int r) {
    s.seed += static_cast<std::uint64_t>(r);
    return s;
  }
  static Dynamics newton_production() {
    Dynamics d;
    d.newton_production = true;
    return d;
  }
  MdState state_;
  Simulation sim_;
  long per_block_;
  GreenKuboSampler sampler_;
};

}  // namespace

namespace {
/// Bytes of one MultipleTauCorrelator (md/correlator.cpp): per level a ring of points × channels,
/// an accumulator per channel, a sum and a count per point; and the number of its lags.
double correlator_bytes(double channels, double max_lag, int points, double& lags) {
  double levels = 1;
  for (double top = points - 1; top < max_lag; top *= 2) ++levels;
  lags = levels * points;
  return levels * (points * channels + channels + 2.0 * points) * 8;
}
}  // namespace

double green_kubo_run_memory(const GreenKuboOptions& o, const Potential& p) {
  const double D = p.dim(), N = static_cast<double>(o.state.particles), nv = o.diffusion ? D * N : 1;
  const double max_lag = std::ceil(o.t_max / o.state.dt);
  double lags = 0;
  const double block = correlator_bytes(D == 2 ? 3 : 6, max_lag, o.points, lags) + correlator_bytes(D, max_lag, o.points, lags) +
                       2 * correlator_bytes(nv, max_lag, o.points, lags);
  const double series = static_cast<double>(o.blocks) * lags * (o.diffusion ? 4 : 2) * 8;  // each block's correlations
  return md_memory_estimate(o.state, p) + block + D * N * 8 + series;
}

MdState green_kubo_state() {
  MdState s;
  s.steps = 200'000;
  s.equilibration = default_equilibration(s.steps);
  return s;
}

void validate_green_kubo(const GreenKuboOptions& o, const Potential& p) {
  validate("green_kubo", o.state);  // what follows is judged against a valid state
  check_all({[&] { validate_run("green_kubo", o.state, p); },
             [&] {
               detail::validate_gk_options("green_kubo", o);
               if (std::isfinite(p.range())) require_runs_memory("green_kubo", green_kubo_run_memory(o, p), o.runs);
             }});
}

namespace {

/// The result from the runs as they stand: their RunInfo, η and κ from all blocks so far, D.
GreenKuboResult summarise_runs(const Potential& p, const GreenKuboOptions& opt,
                               std::vector<std::unique_ptr<GreenKuboRun>>& runs) {
  GreenKuboResult res;
  res.density = opt.state.density;
  res.particles = opt.state.particles;
  std::vector<RunInfo> info;
  for (auto& r : runs) info.push_back(r->out().run);
  res.run = combine(info);
  if (res.run.status == Status::unstable) return res;
  GreenKuboBlocks all;
  Series vacf, msd;
  for (auto& r : runs) {
    const RunOutput& o = r->out();
    all.append(o.blocks);
    vacf.insert(vacf.end(), o.vacf.begin(), o.vacf.end());
    msd.insert(msd.end(), o.msd.begin(), o.msd.end());
  }
  summarise_blocks(all, opt.t_cut, gk_tail(p.dim()), res);
  if (opt.diffusion) add_diffusion(p.dim(), opt, all.t, vacf, msd, res);
  return res;
}

}  // namespace

GreenKuboResult green_kubo(const Potential& p, const GreenKuboOptions& opt) {
  validate_green_kubo(opt, p);
  std::vector<std::unique_ptr<GreenKuboRun>> runs(static_cast<std::size_t>(opt.runs));
  parallel_for(runs.size(), opt.threads, [&](std::size_t r) { runs[r].reset(new GreenKuboRun(p, opt, static_cast<int>(r))); });
  const long round_steps = detail::covering_block_length(opt.state.steps, opt.blocks) * opt.runs;
  RoundsUnderTarget rounds(opt.target, opt.blocks, round_steps);
  for (;;) {
    parallel_for(runs.size(), opt.threads, [&](std::size_t r) { runs[r]->block(); });
    GreenKuboResult res = summarise_runs(p, opt, runs);
    if (res.run.status == Status::unstable ||
        rounds.done({{"eta", res.eta.value, res.eta.error}, {"kappa", res.kappa.value, res.kappa.error}}, res.run)) {
      res.target = rounds.outcome();
      return res;
    }
  }
}

namespace detail {

/// The traceless symmetric part of Π as channels whose products sum to Π̄ : Π̄.
void stress_channels(const double P[6], int dim, double* out) {
  const double tr = (P[0] + P[1] + (dim == 3 ? P[2] : 0.0)) / dim, r2 = std::sqrt(2.0);
  out[0] = P[0] - tr;
  out[1] = P[1] - tr;
  if (dim == 2) {
    out[2] = r2 * P[3];
    return;
  }
  out[2] = P[2] - tr;
  out[3] = r2 * P[3], out[4] = r2 * P[4], out[5] = r2 * P[5];
}

void validate_gk_options(const char* fn, const GreenKuboOptions& o) {
  if (o.runs < 1) throw InvalidArgument(fn, "opt.runs", format_value(o.runs), "must be ≥ 1");
  if (o.blocks < 1) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 1");
  if (o.runs * o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "runs × blocks must be ≥ 2 for an error");
  if (o.runs > max_runs || o.blocks > max_runs)
    throw InvalidArgument(fn, "opt.runs", std::to_string(o.runs) + " × " + std::to_string(o.blocks),
                          "runs and blocks must each be at most " + std::to_string(max_runs));
  // The times and the target, each judged on its own and refused together (check_all).
  const long per_block = covering_block_length(o.state.steps, o.blocks);
  const double block = o.state.dt * static_cast<double>(per_block);
  check_all({[&] {
               if (o.points < 2 || o.points % 2)  // before anything sizes the correlators by it (0 looped)
                 throw InvalidArgument(fn, "opt.points", format_value(o.points), "must be even and ≥ 2");
             },
             [&] {
               require_positive(fn, "opt.t_max", o.t_max);
               if (o.t_max > block)
                 throw InvalidArgument(fn, "opt.t_max", format_value(o.t_max), "is longer than a block (" + format_value(block) + ")");
             },
             [&] {
               require_nonnegative(fn, "opt.t_cut", o.t_cut);
               if (o.t_cut > o.t_max)
                 throw InvalidArgument(fn, "opt.t_cut", format_value(o.t_cut), "is beyond t_max (" + format_value(o.t_max) + ")");
             },
             [&] { validate(fn, "opt.target", o.target, o.blocks, per_block * o.runs, {"eta", "kappa"}); }});
}

}  // namespace detail

}  // namespace ktc
