// Green–Kubo mutual diffusion of a binary mixture: see ktc/md/green_kubo_binary.hpp.
#include <ktc/md/green_kubo_binary.hpp>

#include <ktc/md/correlator.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/core/parallel.hpp>

#include "core/blocking.hpp"
#include "md/green_kubo_detail.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace ktc {

namespace {

using Series = std::vector<std::vector<double>>;  // one normalised correlation per block

/// One run's block values: the lag times and per block the correlations in the coefficients'
/// units (η, Đ_12, D_1, D_2; and in κ's units, 1/(D V k T²), the energy current's autocorrelation,
/// its cross-correlation with the interdiffusion current and the current's autocorrelation), the
/// mean temperature and PV_pot/N.
struct BinaryBlocks {
  std::vector<double> t;
  Series eta, D12, D1, D2;
  Series energy_energy, energy_current, current_current;
  std::vector<double> T, pv_pot;
  RunInfo run;
};

/// The binary's sampler: the production cut into blocks of `per_block` steps, each with its own
/// multiple-tau correlators of the stress channels, the interdiffusion current J, the energy
/// current Q, Q + sJ (whence the symmetric cross-correlation of Q and J; s = kT fixed in advance,
/// so that the two terms are of one size) and (diffusion) each species' velocities, fed every step.
class BinarySampler : public Sampler {
 public:
  BinarySampler(const GreenKuboOptions& opt, const MdMixture& m, int dim, long per_block)
      : opt_(opt), dim_(dim), N_{static_cast<std::size_t>(m.counts[0]), static_cast<std::size_t>(m.counts[1])},
        x1_(m.fraction(0)), x2_(m.fraction(1)), per_(per_block),
        max_lag_(static_cast<std::size_t>(std::ceil(opt.t_max / opt.state.dt))),
        s_(opt.state.boltzmann * opt.state.temperature) {}

  void start(Simulation& sim) override {
    sim.want_atoms(true);
    open_block();
  }

  void sample(Simulation& sim, long k) override {
    double P[6], channels[6], J[3], Q[3], mixed[3];
    sim.pressure_tensor(P);
    detail::stress_channels(P, dim_, channels);
    block_->stress.add(channels);
    current(sim.particles(), J);
    block_->current.add(J);
    sim.heat_flux(Q);
    for (int c = 0; c < 3; ++c) mixed[c] = Q[c] + s_ * J[c];
    block_->heat.add(Q);
    block_->mixed.add(mixed);
    if (opt_.diffusion) {
      species_velocities(sim.particles());
      block_->vacf1.add(v_[0].data());
      block_->vacf2.add(v_[1].data());
    }
    block_->T += sim.temperature();
    block_->pv += detail::virial_pressure_per_particle(sim.sums(), dim_, N_[0] + N_[1]);
    if ((k + 1) % per_ == 0) close_block(sim);
  }

  BinaryBlocks& output() { return out_; }

 private:
  struct Block {
    MultipleTauCorrelator stress, current, heat, mixed, vacf1, vacf2;
    double T = 0, pv = 0;
  };

  void open_block() {
    using Kind = MultipleTauCorrelator::Kind;
    const std::size_t d = static_cast<std::size_t>(dim_), ns = dim_ == 2 ? 3 : 6;
    const std::size_t n1 = opt_.diffusion ? d * N_[0] : 1, n2 = opt_.diffusion ? d * N_[1] : 1;
    block_.reset(new Block{MultipleTauCorrelator(ns, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(d, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(d, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(d, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(n1, max_lag_, Kind::product, opt_.points),
                           MultipleTauCorrelator(n2, max_lag_, Kind::product, opt_.points)});
  }

  /// J = x_2 V_1 − x_1 V_2 (D components).
  void current(const Particles& s, double J[3]) const {
    double V[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t c = 0; c < 3; ++c) V[s.species[i]][c] += s.v[3 * i + c];
    for (std::size_t c = 0; c < 3; ++c) J[c] = x2_ * V[0][c] - x1_ * V[1][c];
  }

  /// Each species' velocities, D per particle, in an order that follows the particles' original
  /// ids (the engine reorders them by cell; a correlator channel must stay one particle's).
  void species_velocities(const Particles& s) {
    if (slot_.empty()) number_particles(s);
    for (std::size_t k = 0; k < s.size(); ++k) {
      std::vector<double>& v = v_[s.species[k]];
      const std::size_t o = slot_[s.id[k]];
      for (std::size_t c = 0; c < static_cast<std::size_t>(dim_); ++c) v[o + c] = s.v[3 * k + c];
    }
  }

  /// The energy current's auto- and cross-correlations in κ's units: ⟨Q·J⟩ = (⟨(Q+sJ)·(Q+sJ)⟩ −
  /// ⟨Q·Q⟩ − s²⟨J·J⟩)/(2s), exact for the multiple-tau averages too (they are linear).
  void heat_correlations(const std::vector<double>& QQ, const std::vector<double>& mixed, const std::vector<double>& JJ,
                         double unit) {
    std::vector<double> QJ(QQ.size());
    for (std::size_t i = 0; i < QJ.size(); ++i) QJ[i] = (mixed[i] - QQ[i] - s_ * s_ * JJ[i]) / (2 * s_);
    out_.energy_energy.push_back(detail::scaled(QQ, unit));
    out_.energy_current.push_back(detail::scaled(QJ, unit));
    out_.current_current.push_back(detail::scaled(JJ, unit));
  }

  void number_particles(const Particles& s) {
    std::vector<std::uint8_t> species(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) species[s.id[k]] = s.species[k];
    std::size_t next[2] = {0, 0};
    slot_.resize(s.size());
    for (std::size_t id = 0; id < s.size(); ++id) slot_[id] = static_cast<std::size_t>(dim_) * next[species[id]]++;
    for (std::size_t a = 0; a < 2; ++a) v_[a].assign(static_cast<std::size_t>(dim_) * N_[a], 0.0);
  }

  /// The block's correlations in the coefficients' units (at the block's own temperature).
  void close_block(const Simulation& sim) {
    using detail::scaled;
    using detail::trimmed;
    const double T = block_->T / static_cast<double>(per_), k = opt_.state.boltzmann, V = sim.volume();
    const double N = static_cast<double>(N_[0] + N_[1]);
    BinaryBlocks& b = out_;
    b.T.push_back(T);
    b.pv_pot.push_back(block_->pv / static_cast<double>(per_));
    const std::vector<double> lags = block_->stress.lags();  // the lags up to t_max only (as green_kubo)
    const std::size_t n = static_cast<std::size_t>(
        std::upper_bound(lags.begin(), lags.end(), static_cast<double>(max_lag_)) - lags.begin());
    b.t = scaled(trimmed(lags, n), opt_.state.dt);
    b.eta.push_back(scaled(trimmed(block_->stress.values(), n), 1.0 / ((dim_ - 1) * (dim_ + 2) * V * k * T)));
    const std::vector<double> JJ = trimmed(block_->current.values(), n);
    b.D12.push_back(scaled(JJ, 1.0 / (dim_ * N * x1_ * x2_)));
    heat_correlations(trimmed(block_->heat.values(), n), trimmed(block_->mixed.values(), n), JJ, 1.0 / (dim_ * V * k * T * T));
    if (opt_.diffusion) {
      b.D1.push_back(scaled(trimmed(block_->vacf1.values(), n), 1.0 / (dim_ * static_cast<double>(N_[0]))));
      b.D2.push_back(scaled(trimmed(block_->vacf2.values(), n), 1.0 / (dim_ * static_cast<double>(N_[1]))));
    }
    open_block();
  }

  const GreenKuboOptions& opt_;
  int dim_;
  std::size_t N_[2];
  double x1_, x2_;
  long per_;
  std::size_t max_lag_;
  double s_;                        // kT: Q + sJ has two terms of one size
  std::vector<std::size_t> slot_;  // by original id: the first channel of the particle in its species' vector
  std::vector<double> v_[2];
  std::unique_ptr<Block> block_;
  BinaryBlocks out_;
};

/// Run r (seed + r): equilibrated under the Gaussian thermostat, Newton in production.
BinaryBlocks binary_run(const PairTable& t, const MdMixture& m, const GreenKuboOptions& opt, int r) {
  MdState s = opt.state;
  s.seed += static_cast<std::uint64_t>(r);
  Dynamics d;
  d.newton_production = true;
  Simulation sim(t, s, m, d);
  const long per_block = detail::covering_block_length(s.steps, opt.blocks);
  BinarySampler sampler(opt, m, t.dim(), per_block);
  const RunInfo info = sim.run(s.equilibration, per_block * opt.blocks, sampler);
  BinaryBlocks out = sampler.output();
  out.run = info;
  return out;
}

void append(BinaryBlocks& all, const BinaryBlocks& b) {
  if (all.t.empty()) all.t = b.t;
  for (auto [to, from] : {std::pair<Series*, const Series*>{&all.eta, &b.eta}, {&all.D12, &b.D12}, {&all.D1, &b.D1}, {&all.D2, &b.D2},
                          {&all.energy_energy, &b.energy_energy}, {&all.energy_current, &b.energy_current},
                          {&all.current_current, &b.current_current}})
    to->insert(to->end(), from->begin(), from->end());
  all.T.insert(all.T.end(), b.T.begin(), b.T.end());
  all.pv_pot.insert(all.pv_pot.end(), b.pv_pot.begin(), b.pv_pot.end());
}

/// One coefficient's running integral and value; its status and reason folded into the run's.
TransportEstimate coefficient(const std::vector<double>& t, const Series& blocks, double t_cut, const char* name, int dim,
                              RunningIntegral& running, RunInfo& run) {
  running = running_integrals(t, blocks);
  TransportEstimate e = automatic_value(running, blocks, t_cut, name, gk_tail(dim));
  if (e.status != Status::ok) {
    run.status = worst(run.status, e.status);
    run.reason += (run.reason.empty() ? "" : "; ") + e.reason;
  }
  if (!std::isfinite(e.value)) run.status = worst(run.status, Status::degenerate);
  run.status = check_error(run.status, e.value, e.error);
  return e;
}

/// The running mean of `blocks`' integrals at t_c (the last lag when t_c is not finite).
double integral_at(const std::vector<double>& t, const Series& blocks, double t_c) {
  return value_at_cut(running_integrals(t, blocks), std::isfinite(t_c) ? t_c : t.back()).value;
}

/// κ at zero diffusion flux: the blocks of ⟨Q'·Q'⟩ with Q' = Q − cJ and c = L_QJ/L_JJ, the heat
/// current uncorrelated with the interdiffusion current, so that ∫⟨Q'·Q'⟩ = L_QQ − L_QJ²/L_JJ.
/// c is taken from all blocks' integrals at t_c (Đ_12's cut-off); κ is stationary in c, so
/// c's own error enters at second order only.
Series heat_at_zero_diffusion_flux(const BinaryBlocks& b, double t_c, double& c) {
  c = integral_at(b.t, b.energy_current, t_c) / integral_at(b.t, b.current_current, t_c);
  Series out = b.energy_energy;
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = 0; k < out[i].size(); ++k)
      out[i][k] += c * (c * b.current_current[i][k] - 2 * b.energy_current[i][k]);
  return out;
}

BinaryGreenKuboResult summarise(const std::vector<BinaryBlocks>& runs, const MdMixture& m, const GreenKuboOptions& opt, int dim) {
  BinaryGreenKuboResult res;
  res.density = opt.state.density, res.particles = opt.state.particles;
  res.x1 = m.fraction(0), res.x2 = m.fraction(1);
  std::vector<RunInfo> info;
  for (const BinaryBlocks& r : runs) info.push_back(r.run);
  res.run = combine(info);
  if (res.run.status == Status::unstable) return res;
  BinaryBlocks all;
  for (const BinaryBlocks& r : runs) append(all, r);
  res.run.temperature = detail::mean_error(all.T).value;
  const TransportEstimate pv = detail::mean_error(all.pv_pot);
  res.PV_pot = pv.value, res.PV_pot_error = pv.error;
  res.D12 = coefficient(all.t, all.D12, opt.t_cut, "D12", dim, res.D12_t, res.run);
  res.eta = coefficient(all.t, all.eta, opt.t_cut, "eta", dim, res.eta_t, res.run);
  const Series heat = heat_at_zero_diffusion_flux(all, res.D12.t_cut, res.energy_per_current);
  res.kappa = coefficient(all.t, heat, opt.t_cut, "kappa", dim, res.kappa_t, res.run);
  if (opt.diffusion) {
    res.D1 = coefficient(all.t, all.D1, opt.t_cut, "D1", dim, res.D1_t, res.run);
    res.D2 = coefficient(all.t, all.D2, opt.t_cut, "D2", dim, res.D2_t, res.run);
  }
  return res;
}

void validate_binary(const PairTable& t, const MdMixture& m, const GreenKuboOptions& o) {
  const char* fn = "green_kubo_binary";
  if (t.species() != 2) throw InvalidArgument(fn, "table", std::to_string(t.species()) + " species", "a binary mixture has 2");
  validate(fn, o.state, m, t);  // what follows is judged against a valid state, and refused together
  check_all({[&] { validate_run(fn, o.state, m, t); }, [&] { detail::validate_gk_options(fn, o); }});
  if (o.target.error != 0)
    throw InvalidArgument(fn, "opt.target.error", format_value(o.target.error), "a target error is not offered for mixtures");
}

}  // namespace

BinaryGreenKuboResult green_kubo_binary(const PairTable& table, const MdMixture& mixture, const GreenKuboOptions& opt) {
  validate_binary(table, mixture, opt);
  std::vector<BinaryBlocks> runs(static_cast<std::size_t>(opt.runs));
  parallel_for(runs.size(), opt.threads,
               [&](std::size_t r) { runs[r] = binary_run(table, mixture, opt, static_cast<int>(r)); });
  return summarise(runs, mixture, opt, table.dim());
}

}  // namespace ktc
