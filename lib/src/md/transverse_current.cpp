// η(k) by the transverse current: see ktc/md/transverse_current.hpp. Here the sampler, the
// analysis of the blocks' correlations, the run and the description.
#include <ktc/md/transverse_current.hpp>

#include <ktc/core/constants.hpp>
#include <ktc/md/correlator.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/md/sllod.hpp>

#include "core/blocking.hpp"

#include <boost/math/special_functions/gamma.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace ktc {

MdState transverse_current_state() {
  MdState s;
  s.steps = 200'000;
  s.equilibration = default_equilibration(s.steps);
  s.elongation = 4;
  return s;
}

void validate_transverse_current(const TransverseCurrentOptions& o, const Potential& p) {
  const char* fn = "transverse_current";
  validate(fn, o.state);  // what follows is judged against a valid state
  const long per_block = detail::covering_block_length(o.state.steps, std::max(o.blocks, 1));
  const double block = o.state.dt * static_cast<double>(per_block);
  check_all({[&] { validate_run(fn, o.state, p); },
             [&] {
               if (p.dim() < 2)
                 throw InvalidArgument(fn, "p", std::to_string(p.dim()) + "D", "has no transverse current");
             },
             [&] {
               if (o.blocks < 2)
                 throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 2 for an error");
               if (o.blocks > o.state.steps)
                 throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks),
                                       "exceeds the steps (" + format_value(static_cast<double>(o.state.steps)) + ")");
             },
             [&] {
               require_positive(fn, "opt.t_max", o.t_max);
               if (o.t_max < o.state.dt)
                 throw InvalidArgument(fn, "opt.t_max", format_value(o.t_max),
                                       "is shorter than dt (" + format_value(o.state.dt) + ")");
               if (o.t_max > block - o.state.dt)  // a lag needs an origin in the block: at most its length less a step
                 throw InvalidArgument(
                     fn, "opt.t_max", format_value(o.t_max),
                     "is longer than a block less one step (" + format_value(block - o.state.dt) + ")");
             }});
}

namespace {

using Series = std::vector<std::vector<double>>;  // one unnormalised correlation per block

/// The sampler: the production cut into blocks of `per_block` steps, each with one multiple-tau
/// correlator per mode over the channels (Re, Im) × (components ⟂ x), fed every step.
class TransverseSampler : public Sampler {
 public:
  TransverseSampler(const TransverseCurrentOptions& opt, int dim, double Lx, long per_block)
      : opt_(opt),
        dim_(dim),
        ch_(2 * static_cast<std::size_t>(dim - 1)),
        k1_(2 * pi / Lx),
        per_(per_block),
        max_lag_(static_cast<std::size_t>(std::floor(opt.t_max / opt.state.dt * (1 + 1e-12)))),
        buf_(transverse_modes * ch_) {}

  void start(Simulation&) override { open_block(); }

  void sample(Simulation& sim, long k) override {
    currents(sim.particles());
    for (std::size_t n = 0; n < transverse_modes; ++n) corr_[n]->add(&buf_[n * ch_]);
    if ((k + 1) % per_ == 0) close_block();
  }

  const std::vector<double>& t() const { return t_; }
  const Series& blocks(std::size_t n) const { return blocks_[n]; }

 private:
  void open_block() {
    for (auto& c : corr_)
      c = std::make_unique<MultipleTauCorrelator>(ch_, max_lag_, MultipleTauCorrelator::Kind::product,
                                                  transverse_points);
  }

  /// The block's correlations at the lags ≤ t_max (the correlator's grid may end beyond).
  void close_block() {
    const std::vector<double> lags = corr_[0]->lags();
    std::size_t n = static_cast<std::size_t>(std::upper_bound(lags.begin(), lags.end(), static_cast<double>(max_lag_)) -
                                             lags.begin());
    if (!t_.empty()) n = std::min(n, t_.size());  // every block has the same length, so the same lags
    t_.assign(lags.begin(), lags.begin() + static_cast<std::ptrdiff_t>(n));
    for (double& x : t_) x *= opt_.state.dt;
    for (std::size_t m = 0; m < transverse_modes; ++m) {
      std::vector<double> v = corr_[m]->values();
      v.resize(n);
      blocks_[m].push_back(std::move(v));
    }
    open_block();
  }

  /// j_a(k_n) = Σ m c_a exp(i k_n x), n = 1, 2, 3 (the powers of exp(i k_1 x)), into buf_.
  void currents(const Particles& s) {
    std::fill(buf_.begin(), buf_.end(), 0.0);
    const double m = opt_.state.mass;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double th = k1_ * s.x[3 * i];
      double e[2 * transverse_modes] = {std::cos(th), std::sin(th)};
      for (std::size_t n = 1; n < transverse_modes; ++n) {
        e[2 * n] = e[2 * n - 2] * e[0] - e[2 * n - 1] * e[1];
        e[2 * n + 1] = e[2 * n - 1] * e[0] + e[2 * n - 2] * e[1];
      }
      for (std::size_t a = 0; a + 1 < static_cast<std::size_t>(dim_); ++a) {
        const double mv = m * s.v[3 * i + a + 1];
        for (std::size_t n = 0; n < transverse_modes; ++n) {
          buf_[n * ch_ + 2 * a] += mv * e[2 * n];
          buf_[n * ch_ + 2 * a + 1] += mv * e[2 * n + 1];
        }
      }
    }
  }

  const TransverseCurrentOptions& opt_;
  int dim_;
  std::size_t ch_;
  double k1_;
  long per_;
  std::size_t max_lag_;
  std::vector<double> buf_, t_;
  std::array<std::unique_ptr<MultipleTauCorrelator>, transverse_modes> corr_;
  std::array<Series, transverse_modes> blocks_;
};

std::vector<double> scaled_copy(std::vector<double> v, double c) {
  for (double& x : v) x *= c;
  return v;
}

/// η, the integral and c_end of one mean (unnormalised) correlation.
struct ModeValues {
  double eta, integral, c_end;
};

ModeValues mode_values(double k, double rho_m, const std::vector<double>& t, std::vector<double> C) {
  const double C0 = C[0];
  for (double& x : C) x /= C0;
  const double I = running_integral(t, C).back();
  return {rho_m / (k * k * I), I, C.back()};
}

}  // namespace

double transverse_current_viscosity(double k, double rho_m, const std::vector<double>& t,
                                    const std::vector<double>& c) {
  const char* fn = "transverse_current_viscosity";
  if (t.size() < 2 || c.size() != t.size())
    throw InvalidArgument(fn, "c", format_value(static_cast<double>(c.size())), "needs ≥ 2 lags, as many as t");
  require_positive(fn, "k", k);
  return rho_m / (k * k * running_integral(t, c).back());
}

TransverseMode transverse_mode(double k, double rho_m, const std::vector<double>& t, const Series& blocks) {
  const std::size_t B = blocks.size(), L = t.size();
  const bool short_block =
      std::any_of(blocks.begin(), blocks.end(), [&](const std::vector<double>& b) { return b.size() < L; });
  if (B < 2 || L < 2 || short_block)
    throw InvalidArgument("transverse_mode", "blocks", format_value(static_cast<double>(B)),
                          "needs ≥ 2 blocks of ≥ 2 lags, each as long as t");
  std::vector<double> sum(L, 0.0);
  for (const auto& b : blocks)
    for (std::size_t l = 0; l < L; ++l) sum[l] += b[l];
  TransverseMode m;
  m.k = k, m.t_end = t.back();
  const ModeValues all = mode_values(k, rho_m, t, scaled_copy(sum, 1.0 / static_cast<double>(B)));
  // The jackknife: the analysis leaving out each block in turn.
  std::vector<ModeValues> jack;
  for (const auto& b : blocks) {
    std::vector<double> C(L);
    for (std::size_t l = 0; l < L; ++l) C[l] = (sum[l] - b[l]) / static_cast<double>(B - 1);
    jack.push_back(mode_values(k, rho_m, t, C));
  }
  const auto error = [&](double ModeValues::*f) {
    double mean = 0, ss = 0;
    for (const ModeValues& j : jack) mean += j.*f / static_cast<double>(B);
    for (const ModeValues& j : jack) ss += (j.*f - mean) * (j.*f - mean);
    return std::sqrt(ss * static_cast<double>(B - 1) / static_cast<double>(B));
  };
  m.eta = all.eta, m.eta_error = error(&ModeValues::eta);
  m.integral = all.integral, m.integral_error = error(&ModeValues::integral);
  m.c_end = all.c_end, m.c_end_error = error(&ModeValues::c_end);
  m.c = scaled_copy(sum, 1.0 / sum[0]);
  if (!(m.integral > 0) || !std::isfinite(m.eta)) m.status = Status::degenerate;
  m.status = check_error(m.status, m.eta, m.eta_error);
  if (std::abs(m.c_end) > max_transverse_c_end && std::abs(m.c_end) > 3 * m.c_end_error)
    m.status = worst(m.status, Status::inaccurate);
  return m;
}

void transverse_current_extrapolate(TransverseCurrentResult& r) {
  r.eta0 = r.eta0_error = r.slope = r.slope_error = r.chi2 = not_measured;
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (const TransverseMode& m : r.modes) {
    if (!(m.eta_error > 0) || !std::isfinite(m.eta) || !std::isfinite(m.eta_error)) {
      r.fit_status = Status::degenerate;
      return;
    }
    const double x = m.k * m.k, w = 1 / (m.eta_error * m.eta_error);
    S += w, Sx += w * x, Sy += w * m.eta, Sxx += w * x * x, Sxy += w * x * m.eta;
  }
  const double det = S * Sxx - Sx * Sx;
  r.eta0 = (Sxx * Sy - Sx * Sxy) / det, r.slope = -(S * Sxy - Sx * Sy) / det;  // η = η0 − a k²
  r.eta0_error = std::sqrt(Sxx / det), r.slope_error = std::sqrt(S / det);
  r.chi2 = 0;
  for (const TransverseMode& m : r.modes) {
    const double res = (m.eta - r.eta0 + r.slope * m.k * m.k) / m.eta_error;
    r.chi2 += res * res;
  }
  const double dof = transverse_modes - 2;
  r.fit_status = check_error(Status::ok, r.eta0, r.eta0_error);
  if (!(boost::math::gamma_q(dof / 2, r.chi2 / 2) >= min_fit_probability))
    r.fit_status = worst(r.fit_status, Status::inaccurate);
}

namespace {

/// The modes (mode n + 1 on the lags ≤ t_max/(n + 1)), the fit and the status (with the reason
/// of the first that is not ok).
void summarise(const TransverseSampler& s, double t_max, TransverseCurrentResult& r) {
  r.t = s.t();
  Status& st = r.run.status;
  for (std::size_t n = 0; n < transverse_modes; ++n) {
    TransverseMode& m = r.modes[n];
    const double end = t_max / static_cast<double>(n + 1) * (1 + 1e-12);  // mode n + 1's end
    const std::size_t L =
        std::max<std::size_t>(2, static_cast<std::size_t>(std::upper_bound(r.t.begin(), r.t.end(), end) - r.t.begin()));
    const std::vector<double> t(r.t.begin(), r.t.begin() + static_cast<std::ptrdiff_t>(L));
    Series blocks = s.blocks(n);
    for (auto& b : blocks) b.resize(L);
    m = transverse_mode(m.k, r.mass_density, t, blocks);
    if (m.status != Status::ok && st == Status::ok)
      r.run.reason = "mode " + std::to_string(n + 1) + ": eta(k) = " + format_value(m.eta) + " +- " +
                     format_value(m.eta_error) + ", c(" + format_value(m.t_end) + ") = " + format_value(m.c_end) +
                     " +- " + format_value(m.c_end_error) + " (ok: |c| <= " + format_value(max_transverse_c_end) +
                     " or 3 errors; a longer t_max?)";
    st = worst(st, m.status);
  }
  transverse_current_extrapolate(r);
  if (r.fit_status != Status::ok && st == Status::ok)
    r.run.reason = "the k -> 0 fit: eta0 = " + format_value(r.eta0) + " +- " + format_value(r.eta0_error) +
                   ", chi2 = " + format_value(r.chi2);
  st = worst(st, r.fit_status);
}

}  // namespace

TransverseCurrentResult transverse_current(const Potential& p, const TransverseCurrentOptions& opt) {
  validate_transverse_current(opt, p);
  const MdState& st = opt.state;
  Dynamics d;
  d.newton_production = true;
  Simulation sim(p, st, d);
  const long per = detail::covering_block_length(st.steps, opt.blocks);
  const double Lx = sim.sides()[0];
  TransverseSampler sampler(opt, p.dim(), Lx, per);
  TransverseCurrentResult r;
  r.density = st.density, r.particles = st.particles;
  r.mass_density = st.mass * static_cast<double>(st.particles) / sim.volume();
  for (std::size_t n = 0; n < transverse_modes; ++n) r.modes[n].k = 2 * pi * static_cast<double>(n + 1) / Lx;
  r.run = sim.run(st.equilibration, per * opt.blocks, sampler);
  if (r.run.status == Status::unstable) return r;
  summarise(sampler, opt.t_max, r);
  return r;
}

// The description (ktc/core/method.hpp).
namespace {

using O = TransverseCurrentOptions;
using R = TransverseCurrentResult;

template <std::size_t n>
double k_of(const R& r) {
  return r.modes[n].k;
}
template <std::size_t n>
double eta_of(const R& r) {
  return r.modes[n].eta;
}
template <std::size_t n>
double eta_error_of(const R& r) {
  return r.modes[n].eta_error;
}
template <std::size_t n>
double c_end_of(const R& r) {
  return r.modes[n].c_end;
}

template <std::size_t n>
void mode_columns(std::vector<MethodColumn<R>>& c) {
  const std::string s = std::to_string(n + 1);
  c.emplace_back("k" + s, "wavenumber 2 pi " + s + "/Lx", ColumnGetter<R>(&k_of<n>));
  c.emplace_back("eta_k" + s, "shear viscosity at k" + s, ColumnGetter<R>(&eta_of<n>));
  c.emplace_back("eta_k" + s + "_error", "its standard error (jackknife over the blocks)",
                 ColumnGetter<R>(&eta_error_of<n>));
  c.emplace_back("c_end" + s, "the normalised correlation at its integral's end, t_max/" + s + " (decayed?)",
                 ColumnGetter<R>(&c_end_of<n>));
}

std::vector<MethodColumn<R>> transverse_current_columns() {
  std::vector<MethodColumn<R>> c;
  c.emplace_back("N", "particles", ColumnGetter<R>(+[](const R& r) { return r.particles; }));
  mode_columns<0>(c);
  mode_columns<1>(c);
  mode_columns<2>(c);
  c.emplace_back("eta0", "eta(k) = eta0 - a k^2 at k = 0 (weighted least squares)",
                 ColumnGetter<R>(+[](const R& r) { return r.eta0; }));
  c.emplace_back("eta0_error", "its standard error", ColumnGetter<R>(+[](const R& r) { return r.eta0_error; }));
  c.emplace_back("T_measured", "the measured temperature",
                 ColumnGetter<R>(+[](const R& r) { return r.run.temperature; }));
  c.emplace_back("energy_drift", "relative energy drift",
                 ColumnGetter<R>(+[](const R& r) { return r.run.energy_drift; }));
  c.emplace_back("steps", "steps run", ColumnGetter<R>(+[](const R& r) { return r.run.steps; }));
  c.emplace_back("status", "the run's status", ColumnGetter<R>(+[](const R& r) { return r.run.status; }));
  return c;
}

std::vector<MethodOption<O>> transverse_current_options() {
  return {
      {"blocks", "blocks, each with its own correlators (the jackknife's)", OptionKind::count, field(&O::blocks)},
      {"t_max", "longest correlation lag and end of the integrals", OptionKind::positive, field(&O::t_max), true},
  };
}

}  // namespace

const StatePointMethod<TransverseCurrentOptions, TransverseCurrentResult>& transverse_current_method() {
  static const Method<O, R> description{
      "transverse_current", "equilibrium MD and the transverse-current correlation (eta(k), k = 2 pi n/Lx, and eta0)",
      transverse_current_options(), transverse_current_columns()};
  static const StatePointMethod<O, R> m{description, &transverse_current, &validate_transverse_current, &O::state};
  return m;
}

}  // namespace ktc
