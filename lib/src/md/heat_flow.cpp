// Heat conductivity by Müller-Plathe's reverse NEMD: see ktc/md/heat_flow.hpp.
#include <ktc/md/heat_flow.hpp>

#include <ktc/md/simulation.hpp>

#include "core/blocking.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ktc {

MdState heat_flow_state() {
  MdState s;
  s.elongation = 4;
  return s;
}

namespace {

/// The unmeasured transient (a fifth of the steps), the measured fine blocks (`per` steps each,
/// blocks · 2^k of them) and a round: one coarse block, of the stated blocks' length.
struct HeatRounds {
  explicit HeatRounds(const HeatFlowOptions& o) : transient(o.state.steps / 5) {
    const long measured = o.state.steps - transient;  // every fine block holds at least one exchange
    const detail::FineBlocks fine = detail::covering_blocks(measured, o.blocks, measured / o.swap_every);
    per = fine.per, round = per * (fine.count / o.blocks);
  }
  long transient, per = 0, round = 0;
};

}  // namespace

void validate_heat_flow(const HeatFlowOptions& o) {
  const char* fn = "heat_flow";
  validate(fn, o.state);
  if (o.slabs < 12 || o.slabs % 2) throw InvalidArgument(fn, "opt.slabs", format_value(o.slabs), "must be even and ≥ 12");
  if (o.slabs > o.state.particles / min_particles_per_slab)
    throw InvalidArgument(fn, "opt.slabs", format_value(o.slabs),
                          "leaves fewer than " + std::to_string(min_particles_per_slab) + " particles per layer on average");
  if (o.swap_every < 1) throw InvalidArgument(fn, "opt.swap_every", format_value(static_cast<double>(o.swap_every)), "must be ≥ 1");
  if (o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 2");
  const long measured = o.state.steps - o.state.steps / 5;
  if (measured < o.blocks * o.swap_every)
    throw InvalidArgument(fn, "opt.state.steps", format_value(static_cast<double>(o.state.steps)),
                          "must give every block (four fifths of the steps / blocks) at least one exchange");
  validate(fn, "opt.target", o.target, o.blocks, HeatRounds(o).round, {"kappa"});
}

namespace {

/// |dT/dx| of one block: the least-squares slope of T against the distance from the cold layer,
/// over the layers at least two away from both exchange layers, both halves together.
double block_gradient(const HeatBlock& b, double L, double dk) {
  const std::size_t S = b.mv2.size();
  const double w = L / static_cast<double>(S), xc = 0.5 * w;
  double n = 0, su = 0, sT = 0, suu = 0, suT = 0;
  for (std::size_t l = 2; l + 2 <= S; ++l) {
    if (l + 2 > S / 2 && l < S / 2 + 2) continue;
    const double x = (static_cast<double>(l) + 0.5) * w, u = l < S / 2 ? x - xc : L + xc - x;
    const double T = b.mv2[l] / (dk * std::max(b.count[l], 1.0));
    n += 1, su += u, sT += T, suu += u * u, suT += u * T;
  }
  return (n * suT - su * sT) / (n * suu - su * su);
}

}  // namespace

void summarise_heat_blocks(const std::vector<HeatBlock>& blocks, const HeatFlowOptions& opt, int dim, double L,
                           double area, double t_block, HeatFlowResult& r) {
  const std::size_t S = static_cast<std::size_t>(opt.slabs);
  const double dk = dim * opt.state.boltzmann;
  std::vector<double> J, g;
  HeatBlock all(opt.slabs);
  for (const HeatBlock& b : blocks) {
    J.push_back(b.moved / (2 * area * t_block));
    g.push_back(block_gradient(b, L, dk));
    for (std::size_t l = 0; l < S; ++l) all.mv2[l] += b.mv2[l], all.count[l] += b.count[l];
  }
  const detail::BlockStats js = detail::block_stats(J, opt.blocks), gs = detail::block_stats(g, opt.blocks);
  r.density = opt.state.density, r.particles = opt.state.particles;
  r.flux = js.mean, r.flux_error = js.stderr_, r.gradient = gs.mean, r.gradient_error = gs.stderr_;
  r.kappa = js.mean / gs.mean;
  r.kappa_error = std::abs(r.kappa) * std::hypot(js.stderr_ / js.mean, gs.stderr_ / gs.mean);
  double mv2 = 0, cnt = 0;
  r.slab_x.clear(), r.slab_T.clear();
  for (std::size_t l = 0; l < S; ++l) {
    r.slab_x.push_back((static_cast<double>(l) + 0.5) * L / static_cast<double>(S));
    r.slab_T.push_back(all.mv2[l] / (dk * std::max(all.count[l], 1.0)));
    mv2 += all.mv2[l], cnt += all.count[l];
  }
  r.run.temperature = mv2 / (dk * cnt);
  r.T_cold = r.slab_T.front(), r.T_hot = r.slab_T[S / 2];
  Status& st = r.run.status;
  if (!std::isfinite(r.kappa) || !(gs.mean > 0)) st = worst(st, Status::degenerate);
  st = check_error(st, r.kappa, r.kappa_error);
}

namespace {

/// Müller-Plathe's sampler: every swap_every production steps the exchange; after the transient,
/// the energy moved and the layer profile into blocks of `per_block` steps.
class HeatFlowSampler : public Sampler {
 public:
  HeatFlowSampler(const HeatFlowOptions& opt, double Lx, long transient, long per_block)
      : opt_(opt), S_(static_cast<std::size_t>(opt.slabs)), Lx_(Lx), transient_(transient), per_(per_block) {}

  void sample(Simulation& sim, long k) override {
    HeatBlock* b = k >= transient_ ? &block((k - transient_) / per_) : nullptr;
    if ((k + 1) % opt_.swap_every == 0) {
      const double dE = exchange(sim.particles());
      ++swaps_;
      if (b) b->moved += dE;
    }
    if (b) profile(sim.particles(), *b);
  }

  const std::vector<HeatBlock>& blocks() const { return blocks_; }
  long swaps() const { return swaps_; }

 private:
  std::size_t slab_of(double x) const {
    const double w = x - Lx_ * std::floor(x / Lx_);
    return std::min(S_ - 1, static_cast<std::size_t>(w / Lx_ * static_cast<double>(S_)));
  }
  static double speed2(const double* v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }
  HeatBlock& block(long i) {
    while (static_cast<long>(blocks_.size()) <= i) blocks_.emplace_back(opt_.slabs);
    return blocks_[static_cast<std::size_t>(i)];
  }

  /// The fastest particle of the cold layer and the slowest of the hot layer swap velocities;
  /// returns the kinetic energy moved from cold to hot (0 if a layer is empty or nothing to gain).
  double exchange(Particles& s) const {
    std::size_t fast = s.size(), slow = s.size();
    double vf = -1, vs = 1e300;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::size_t l = slab_of(s.x[3 * k]);
      const double v2 = speed2(&s.v[3 * k]);
      if (l == 0 && v2 > vf) vf = v2, fast = k;
      if (l == S_ / 2 && v2 < vs) vs = v2, slow = k;
    }
    if (fast == s.size() || slow == s.size() || !(vf > vs)) return 0;
    for (std::size_t c = 0; c < 3; ++c) std::swap(s.v[3 * fast + c], s.v[3 * slow + c]);
    return 0.5 * opt_.state.mass * (vf - vs);
  }

  void profile(const Particles& s, HeatBlock& b) const {
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::size_t l = slab_of(s.x[3 * k]);
      b.mv2[l] += opt_.state.mass * speed2(&s.v[3 * k]);
      b.count[l] += 1;
    }
  }

  const HeatFlowOptions& opt_;
  std::size_t S_;
  double Lx_;
  long transient_, per_, swaps_ = 0;
  std::vector<HeatBlock> blocks_;
};

}  // namespace

HeatFlowResult heat_flow(const Potential& p, const HeatFlowOptions& opt) {
  validate_heat_flow(opt);
  validate_run("heat_flow", opt.state, p);
  const MdState& st = opt.state;
  Dynamics d;
  d.newton_production = true;
  Simulation sim(p, st, d);
  const HeatRounds rounds_of(opt);
  const long transient = rounds_of.transient, per = rounds_of.per;
  const double L = sim.sides()[0];
  HeatFlowSampler sampler(opt, L, transient, per);
  HeatFlowResult r;
  r.density = st.density, r.particles = st.particles;
  sim.begin(st.equilibration, sampler);
  r.run = sim.produce(transient, sampler);
  RoundsUnderTarget rounds(opt.target, opt.blocks, rounds_of.round);
  while (r.run.status != Status::unstable) {
    r.run = sim.produce(rounds_of.round, sampler);
    if (r.run.status == Status::unstable) break;
    r.swaps = sampler.swaps();
    summarise_heat_blocks(sampler.blocks(), opt, p.dim(), L, sim.volume() / L, static_cast<double>(per) * st.dt, r);
    if (rounds.done({{"kappa", r.kappa, r.kappa_error}}, r.run)) break;
  }
  r.target = rounds.outcome();
  return r;
}

}  // namespace ktc
