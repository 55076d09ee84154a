// SLLOD shear viscosity: see ktc/md/sllod.hpp.
#include <ktc/md/sllod.hpp>

#include <ktc/md/simulation.hpp>

#include "core/blocking.hpp"

#include <boost/math/special_functions/gamma.hpp>

#include <cmath>
#include <limits>

namespace ktc {

namespace {

/// The production's fine blocks (`per` steps each, blocks · 2^k of them) and a round: one coarse
/// block, of the stated blocks' length.
struct Rounds {
  explicit Rounds(const SllodOptions& o) {
    const detail::FineBlocks fine = detail::covering_blocks(o.state.steps, o.blocks);
    per = fine.per, round = per * (fine.count / o.blocks);
  }
  long per, round;
};

void validate_shear(const SllodOptions& o, const Potential& p) {
  const char* fn = "sllod_shear";
  validate_run(fn, o.state, p);
  require_finite(fn, "opt.rate", o.rate);
  if (o.rate != 0 && !(std::abs(o.rate) * o.state.dt >= min_shear_per_step))
    throw InvalidArgument(fn, "opt.rate", format_value(o.rate),
                          "too small to shear the fluid: |rate|·dt must be 0 or at least " + format_value(min_shear_per_step) +
                              " (|rate| >= " + format_value(min_shear_per_step / o.state.dt) + " at dt = " + format_value(o.state.dt) + ")");
  if (o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 2");
  if (o.state.steps < o.blocks) throw InvalidArgument(fn, "opt.state.steps", format_value(static_cast<double>(o.state.steps)), "must be ≥ blocks");
  if (o.rate == 0 && o.target.error != 0)
    throw InvalidArgument(fn, "opt.target.error", format_value(o.target.error), "needs a nonzero rate (eta is not measured at 0)");
  validate(fn, "opt.target", o.target, o.blocks, Rounds(o).round, {"eta"});
}

/// SLLOD's sampler: block sums of the per-step P_xy, N1, N2 and PV_pot/N.
class ShearSampler : public Sampler {
 public:
  explicit ShearSampler(long per_block) : per_(per_block) {}

  void sample(Simulation& sim, long k) override {
    double P[6];
    sim.pressure_tensor(P);
    const auto b = static_cast<std::size_t>(k / per_);
    if (b >= pxy_.size()) pxy_.resize(b + 1, 0.0), n1_.resize(b + 1, 0.0), n2_.resize(b + 1, 0.0), pv_.resize(b + 1, 0.0);
    const double w = 1.0 / static_cast<double>(per_), V = sim.volume(), N = static_cast<double>(sim.state().particles);
    const int D = sim.dim();
    pxy_[b] += w * P[3] / V;
    n1_[b] += w * (P[0] - P[1]) / V;
    n2_[b] += w * (D == 3 ? P[1] - P[2] : 0.0) / V;
    const double* W = sim.sums().virial;
    pv_[b] += w * (W[0] + W[1] + (D == 3 ? W[2] : 0.0)) / (D * N);
  }

  void summarise(const SllodOptions& opt, int dim, SllodResult& r) const {
    const auto bs = [&](const std::vector<double>& v) { return detail::block_stats(v, opt.blocks); };
    const detail::BlockStats pxy = bs(pxy_), n1 = bs(n1_), n2 = bs(n2_), pv = bs(pv_);
    r.P_xy = pxy.mean, r.P_xy_error = pxy.stderr_;
    if (opt.rate != 0) r.eta = -pxy.mean / opt.rate, r.eta_error = pxy.stderr_ / std::abs(opt.rate);
    r.N1 = n1.mean, r.N1_error = n1.stderr_;
    if (dim == 3) r.N2 = n2.mean, r.N2_error = n2.stderr_;
    r.PV_pot = pv.mean, r.PV_pot_error = pv.stderr_;
    Status& st = r.run.status;
    for (double q : {r.P_xy, r.run.temperature, r.PV_pot})
      if (!std::isfinite(q)) st = worst(st, Status::degenerate);
    if (opt.rate != 0) st = check_error(st, r.eta, r.eta_error);
  }

 private:
  long per_;
  std::vector<double> pxy_, n1_, n2_, pv_;
};

}  // namespace

SllodResult sllod_shear(const Potential& p, const SllodOptions& opt) {
  validate_shear(opt, p);
  const MdState& st = opt.state;
  Simulation sim(p, st, {opt.thermostat, opt.rate});
  const Rounds rounds_of(opt);
  ShearSampler sampler(rounds_of.per);
  SllodResult r;
  r.density = st.density, r.rate = opt.rate, r.particles = st.particles;
  sim.begin(st.equilibration, sampler);
  RoundsUnderTarget rounds(opt.target, opt.blocks, rounds_of.round);
  for (;;) {
    r.run = sim.produce(rounds_of.round, sampler);
    if (r.run.status == Status::unstable) break;
    sampler.summarise(opt, p.dim(), r);
    if (rounds.done({{"eta", r.eta, r.eta_error}}, r.run)) break;
  }
  r.target = rounds.outcome();
  return r;
}

ZeroRateFitResult zero_rate_viscosity(const std::vector<SllodResult>& runs, double exponent) {
  const char* fn = "zero_rate_viscosity";
  require_positive(fn, "exponent", exponent);
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (const SllodResult& r : runs) {
    if (r.rate == 0 || !(r.eta_error > 0))
      throw InvalidArgument(fn, "runs", format_value(r.rate), "every run needs a nonzero rate and a positive error");
    const double x = std::pow(std::abs(r.rate), exponent), w = 1 / (r.eta_error * r.eta_error);
    S += w, Sx += w * x, Sy += w * r.eta, Sxx += w * x * x, Sxy += w * x * r.eta;
  }
  const double det = S * Sxx - Sx * Sx;
  if (runs.size() < 2 || !(det > 0)) throw InvalidArgument(fn, "runs", format_value(static_cast<double>(runs.size())), "needs two distinct rates");
  ZeroRateFitResult f;
  f.exponent = exponent;
  f.eta0 = (Sxx * Sy - Sx * Sxy) / det, f.slope = (S * Sxy - Sx * Sy) / det;
  f.eta0_error = std::sqrt(Sxx / det), f.slope_error = std::sqrt(S / det);
  double chi2 = 0;
  for (const SllodResult& r : runs) {
    const double res = (r.eta - f.eta0 - f.slope * std::pow(std::abs(r.rate), exponent)) / r.eta_error;
    chi2 += res * res;
  }
  const double dof = static_cast<double>(runs.size()) - 2;
  f.chi2_dof = dof > 0 ? chi2 / dof : std::numeric_limits<double>::quiet_NaN();
  f.status = check_error(Status::ok, f.eta0, f.eta0_error);
  if (dof > 0 && !(boost::math::gamma_q(dof / 2, chi2 / 2) >= min_fit_probability)) f.status = Status::inaccurate;
  return f;
}

}  // namespace ktc
