// The analysis of Green–Kubo correlations (ktc/md/green_kubo.hpp): running integrals and their
// value at a cut or at the plateau, D from the VACF and the MSD, the summary of a run's blocks, and
// the small statistics shared with md/green_kubo_binary.cpp (md/green_kubo_detail.hpp).
#include <ktc/md/green_kubo.hpp>

#include <ktc/md/correlator.hpp>
#include <ktc/md/finite_size.hpp>
#include <ktc/md/gk_plateau.hpp>

#include "md/green_kubo_detail.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace ktc {

using detail::mean_error;
using detail::scaled;
using detail::trimmed;

namespace {

using Series = std::vector<std::vector<double>>;  // one normalised correlation per block

}  // namespace

RunningIntegral running_integrals(const std::vector<double>& t, const std::vector<std::vector<double>>& blocks) {
  RunningIntegral r;
  r.t = t;
  const std::size_t n = t.size(), nb = blocks.size();
  r.acf.assign(n, 0.0), r.acf_error = r.integral = r.integral_error = r.acf;
  Series ints;
  for (const auto& c : blocks) ints.push_back(running_integral(t, c));
  auto stats = [&](const Series& s, std::vector<double>& mean, std::vector<double>& err) {
    for (std::size_t k = 0; k < n; ++k) {
      double m = 0, ss = 0;
      for (const auto& b : s) m += b[k];
      m /= static_cast<double>(nb);
      for (const auto& b : s) ss += (b[k] - m) * (b[k] - m);
      mean[k] = m;
      err[k] = nb > 1 ? std::sqrt(ss / static_cast<double>(nb - 1) / static_cast<double>(nb)) : 0.0;
    }
  };
  stats(blocks, r.acf, r.acf_error);
  stats(ints, r.integral, r.integral_error);
  return r;
}

TransportEstimate value_at_cut(const RunningIntegral& r, double t_cut) {
  TransportEstimate e;
  std::size_t k = r.t.size() - 1;
  if (t_cut > 0) {
    k = static_cast<std::size_t>(std::lower_bound(r.t.begin(), r.t.end(), t_cut) - r.t.begin());
    k = std::min(k, r.t.size() - 1);
  } else {
    for (std::size_t j = 1; j + 2 < r.t.size(); ++j)
      if (std::abs(r.acf[j]) < 2 * r.acf_error[j] && std::abs(r.acf[j + 1]) < 2 * r.acf_error[j + 1] &&
          std::abs(r.acf[j + 2]) < 2 * r.acf_error[j + 2]) {
        k = j;
        break;
      }
  }
  e.value = r.integral[k], e.error = r.integral_error[k], e.t_cut = r.t[k];
  return e;
}

TransportEstimate automatic_value(const RunningIntegral& r, const std::vector<std::vector<double>>& blocks, double t_cut,
                                  const std::string& name, GkTail tail) {
  if (t_cut > 0) return value_at_cut(r, t_cut);
  TransportEstimate e = value_at_cut(r, 0);
  Series ints;
  bool finite = r.t.size() >= 2;
  for (const auto& c : blocks) {
    ints.push_back(running_integral(r.t, c));
    for (double x : ints.back()) finite = finite && std::isfinite(x);
  }
  if (!finite) {  // the caller's finiteness check marks the result degenerate
    e.status = Status::degenerate, e.reason = name + ": non-finite running integrals, no plateau fit";
    return e;
  }
  const GkPlateauResult p = gk_plateau(r.t, ints);
  e.tail_slope = p.tail_slope, e.tail_slope_error = p.tail_slope_error;
  if (p.plateau && p.status == Status::ok) {
    e.plateau = true;
    e.value = p.value, e.error = p.value_error, e.t_cut = p.t_cut;
    return e;
  }
  std::ostringstream noise;
  noise << "; the value at the first noise crossing, t = " << e.t_cut;
  e.reason = name + ": " + (p.status == Status::ok ? "no plateau" : p.reason) + noise.str();
  // A 2D running integral that still rises like ln t is the physics (the 1/t tail), not a failure:
  // the value at the stated (first-noise) cut-off with the tail's slope is the result. A run too
  // short or too noisy to fit (gk_plateau degenerate: too few blocks or lags) is inaccurate in
  // either dimension, as is no plateau in 3D.
  const bool expected = tail == GkTail::logarithmic && p.status == Status::inaccurate && !p.plateau;
  e.status = expected ? Status::ok : Status::inaccurate;
  return e;
}

namespace {

/// D from the slope of the MSD over the last half of the lags, block by block.
TransportEstimate msd_diffusion(const std::vector<double>& t, const std::vector<std::vector<double>>& msd, int dim) {
  std::vector<double> d;
  const double t0 = 0.5 * t.back();
  for (const auto& m : msd) {
    double st = 0, sm = 0, stt = 0, stm = 0, n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t0) st += t[k], sm += m[k], stt += t[k] * t[k], stm += t[k] * m[k], n += 1;
    d.push_back((n * stm - st * sm) / (n * stt - st * st) / (2 * dim));
  }
  TransportEstimate e = mean_error(d);
  e.t_cut = t.back();
  return e;
}

}  // namespace

namespace detail {

/// D from the VACF (at t_cut, or where it is lost in its noise), D from the MSD, and in a cubic
/// 3D box Yeh–Hummer's D∞ with this run's η.
void add_diffusion(int dim, const GreenKuboOptions& opt, const std::vector<double>& t, const std::vector<std::vector<double>>& vacf,
                   const std::vector<std::vector<double>>& msd, GreenKuboResult& res) {
  res.D_t = running_integrals(t, vacf);
  res.D = value_at_cut(res.D_t, opt.t_cut);
  res.D_msd = msd_diffusion(t, msd, dim);
  const MdState& s = opt.state;
  if (dim == 3 && s.elongation == 1 && std::isfinite(res.D.value) && std::isfinite(res.D.error) && res.eta.value > 0 &&
      std::isfinite(res.eta.value) && std::isfinite(res.eta.error) && res.eta.error >= 0) {
    const double L = std::cbrt(static_cast<double>(s.particles) / s.density);
    // kT of the production as measured (Newton's equations: it differs from the set T by the
    // switch's fluctuation), as D and η are.
    const YehHummerResult yh =
        yeh_hummer(res.D.value, res.D.error, res.eta.value, res.eta.error, s.boltzmann * res.run.temperature, L, 3, 1.0);
    res.D_inf = yh.D, res.D_inf_error = yh.D_error;
  }
}

}  // namespace detail

void GreenKuboBlocks::append(const GreenKuboBlocks& b) {
  if (t.empty()) t = b.t;
  eta.insert(eta.end(), b.eta.begin(), b.eta.end());
  kappa.insert(kappa.end(), b.kappa.begin(), b.kappa.end());
  T.insert(T.end(), b.T.begin(), b.T.end());
  pv_pot.insert(pv_pot.end(), b.pv_pot.begin(), b.pv_pot.end());
}

void summarise_blocks(const GreenKuboBlocks& b, double t_cut, GkTail tail, GreenKuboResult& res) {
  res.run.temperature = mean_error(b.T).value;
  const TransportEstimate pve = mean_error(b.pv_pot);
  res.PV_pot = pve.value, res.PV_pot_error = pve.error;
  res.eta_t = running_integrals(b.t, b.eta);
  res.kappa_t = running_integrals(b.t, b.kappa);
  res.eta = automatic_value(res.eta_t, b.eta, t_cut, "eta", tail);
  res.kappa = automatic_value(res.kappa_t, b.kappa, t_cut, "kappa", tail);
  Status& st = res.run.status;
  for (const TransportEstimate* q : {&res.eta, &res.kappa})
    if (q->status != Status::ok) {
      st = worst(st, q->status);
      res.run.reason += (res.run.reason.empty() ? "" : "; ") + q->reason;
    }
  for (double q : {res.eta.value, res.kappa.value, res.run.temperature})
    if (!std::isfinite(q)) st = worst(st, Status::degenerate);
  st = check_error(check_error(st, res.eta.value, res.eta.error), res.kappa.value, res.kappa.error);
}

namespace detail {

std::vector<double> trimmed(std::vector<double> v, std::size_t n) {
  v.resize(std::min(n, v.size()));
  return v;
}

std::vector<double> scaled(std::vector<double> v, double c) {
  for (double& x : v) x *= c;
  return v;
}

/// Mean and standard error of independent values.
TransportEstimate mean_error(const std::vector<double>& d) {
  TransportEstimate e;
  e.value = 0;
  for (double x : d) e.value += x;
  e.value /= static_cast<double>(d.size());
  double ss = 0;
  for (double x : d) ss += (x - e.value) * (x - e.value);
  e.error = d.size() > 1 ? std::sqrt(ss / static_cast<double>(d.size() - 1) / static_cast<double>(d.size())) : 0.0;
  return e;
}

}  // namespace detail

}  // namespace ktc
