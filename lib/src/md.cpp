#include <ktc/md.hpp>

#include "blocking.hpp"
#include "random.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ktc {

const char* to_string(Integrator i) noexcept { return i == Integrator::rk4 ? "rk4" : "verlet"; }
const char* to_string(Ensemble e) noexcept { return e == Ensemble::isokinetic ? "isokinetic" : "isoenergetic"; }

namespace {

inline double wrap(double a, double L) {
  a -= L * std::floor(a / L);
  return a >= L ? a - L : a;
}

/// Cell of each particle (cells of width L/nc, nc = ⌊L/rc⌋ per side), as one index.
inline std::vector<long> cell_keys(const std::vector<double>& x, int dim, double L, int nc) {
  const std::size_t n = x.size() / 3;
  const double cw = L / nc;
  std::vector<long> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = std::min<long>(nc - 1, static_cast<long>(wrap(x[3 * i], L) / cw));
    const long cy = std::min<long>(nc - 1, static_cast<long>(wrap(x[3 * i + 1], L) / cw));
    const long cz = dim == 3 ? std::min<long>(nc - 1, static_cast<long>(wrap(x[3 * i + 2], L) / cw)) : 0;
    key[i] = (cz * nc + cy) * nc + cx;
  }
  return key;
}

/// Calls f(i, j, dx, dy, dz, r²) once for every unordered pair within rc, minimum image,
/// positions three per particle. With cells (at least three per side) the particles are visited
/// cell by cell (a stable counting sort of their indices), each against the rest of its own cell
/// and the half stencil of neighbour cells after it; otherwise all pairs i < j.
template <class F>
void for_each_pair(const std::vector<double>& x, int dim, double L, double rc, bool use_cells, F&& f) {
  const std::size_t n = x.size() / 3;
  const double rc2 = rc * rc, half = 0.5 * L;
  // Minimum image for |d| < 1.5 L (positions in or near the box): one conditional shift.
  auto image = [L, half](double d) { return d > half ? d - L : (d < -half ? d + L : d); };
  auto visit = [&](std::size_t i, std::size_t j) {
    const double dx = image(x[3 * i] - x[3 * j]), dy = image(x[3 * i + 1] - x[3 * j + 1]),
                 dz = dim == 3 ? image(x[3 * i + 2] - x[3 * j + 2]) : 0.0;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 < rc2) f(i, j, dx, dy, dz, r2);
  };
  const int nc = static_cast<int>(L / rc);
  if (!use_cells || nc < 3) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) visit(i, j);
    return;
  }
  const int ncz = dim == 3 ? nc : 1;
  const std::size_t ncell = static_cast<std::size_t>(nc) * static_cast<std::size_t>(nc) * static_cast<std::size_t>(ncz);
  const std::vector<long> key = cell_keys(x, dim, L, nc);
  std::vector<std::size_t> start(ncell + 1, 0), order(n);
  for (long k : key) ++start[static_cast<std::size_t>(k) + 1];
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[static_cast<std::size_t>(key[i])]++] = i;
  }
  auto cell = [&](int cx, int cy, int cz) {
    cx = (cx + nc) % nc;
    cy = (cy + nc) % nc;
    cz = dim == 3 ? (cz + nc) % nc : 0;
    return static_cast<std::size_t>((cz * nc + cy) * nc + cx);
  };
  for (int cz = 0; cz < ncz; ++cz)
    for (int cy = 0; cy < nc; ++cy)
      for (int cx = 0; cx < nc; ++cx) {
        const std::size_t c = cell(cx, cy, cz);
        for (std::size_t a = start[c]; a < start[c + 1]; ++a) {
          for (std::size_t b = a + 1; b < start[c + 1]; ++b) visit(order[a], order[b]);
          for (int dz = dim == 3 ? -1 : 0; dz <= (dim == 3 ? 1 : 0); ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                if (!(dz > 0 || (dz == 0 && dy > 0) || (dz == 0 && dy == 0 && dx > 0))) continue;
                const std::size_t o = cell(cx + dx, cy + dy, cz + dz);
                for (std::size_t b = start[o]; b < start[o + 1]; ++b) visit(order[a], order[b]);
              }
        }
      }
}

void check_box(const char* fn, const Potential& p, double L) {
  if (!std::isfinite(p.range())) throw InvalidArgument(fn, "potential", p.spec(), "needs a finite range");
  if (p.core() > 0) throw InvalidArgument(fn, "potential", p.spec(), "a hard core has no forces to integrate");
  if (!(L >= 2 * p.range()))
    throw InvalidArgument(fn, "box", format_value(L), "must be at least two ranges wide (" + format_value(2 * p.range()) + ")");
}

/// A Verlet neighbour list: the pairs within rc + skin of reference positions, each with the
/// periodic shift of its minimum image frozen. Positions are not wrapped between rebuilds, so the
/// shifts stay valid; the list is rebuilt when a particle may have moved more than skin/2.
class NeighbourList {
 public:
  NeighbourList(int dim, double L, double rc, double skin) : dim_(dim), L_(L), rc_(rc), skin_(skin) {}

  /// True when two particles may have closed in by more than the skin since the build: the two
  /// largest displacements d1 ≥ d2 satisfy d1 + d2 + 2·extra > skin (extra: how far this step's
  /// force evaluations stray from x).
  bool stale(const std::vector<double>& x, double extra) const {
    if (ref_.empty()) return true;
    double d1 = 0, d2 = 0;
    for (std::size_t k = 0; k < x.size(); k += 3) {
      const double dx = x[k] - ref_[k], dy = x[k + 1] - ref_[k + 1], dz = x[k + 2] - ref_[k + 2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d > d2) {
        if (d > d1) {
          d2 = d1;
          d1 = d;
        } else {
          d2 = d;
        }
      }
    }
    return std::sqrt(d1) + std::sqrt(d2) + 2 * extra > skin_;
  }
  /// Wraps x into the box, sorts the particles by cell (x and v are permuted alike, so memory
  /// follows space), and rebuilds.
  void build(std::vector<double>& x, std::vector<double>& v) {
    for (double& c : x) c = wrap(c, L_);
    if (dim_ == 2)
      for (std::size_t k = 2; k < x.size(); k += 3) x[k] = 0;
    const std::size_t n = x.size() / 3;
    const std::vector<long> key = cell_keys(x, dim_, L_, std::max(1, static_cast<int>(L_ / (rc_ + skin_))));
    std::vector<std::size_t> perm(n);
    for (std::size_t k = 0; k < n; ++k) perm[k] = k;
    std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    std::vector<double> xs(x.size()), vs(v.size());
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t c = 0; c < 3; ++c) {
        xs[3 * k + c] = x[3 * perm[k] + c];
        vs[3 * k + c] = v[3 * perm[k] + c];
      }
    x.swap(xs);
    v.swap(vs);
    ref_ = x;
    i_.clear();
    j_.clear();
    shift_.clear();
    for_each_pair(x, dim_, L_, rc_ + skin_, true, [&](std::size_t a, std::size_t b, double dx, double dy, double dz, double) {
      i_.push_back(static_cast<std::uint32_t>(a));
      j_.push_back(static_cast<std::uint32_t>(b));
      shift_.push_back(x[3 * a] - x[3 * b] - dx);
      shift_.push_back(x[3 * a + 1] - x[3 * b + 1] - dy);
      shift_.push_back(x[3 * a + 2] - x[3 * b + 2] - dz);
    });
    ++builds_;
  }
  template <class Q>
  ForceSums forces(const Q& q, const std::vector<double>& x, std::vector<double>& f) const {
    return dim_ == 2 ? forces_d<2>(q, x, f) : forces_d<3>(q, x, f);
  }
  template <int D, class Q>
  ForceSums forces_d(const Q& q, const std::vector<double>& x, std::vector<double>& f) const {
    f.assign(x.size(), 0.0);
    ForceSums s;
    const double rc2 = rc_ * rc_;
    const std::size_t n = i_.size();
    const double* X = x.data();
    const double* S = shift_.data();
    double* F = f.data();
    double pot = 0, vir = 0;
    long pairs = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t a = 3 * static_cast<std::size_t>(i_[k]), b = 3 * static_cast<std::size_t>(j_[k]);
      double d[3], r2 = 0;
      for (int c = 0; c < D; ++c) {
        d[c] = X[a + c] - X[b + c] - S[3 * k + c];
        r2 += d[c] * d[c];
      }
      if (r2 >= rc2) continue;
      const double r = std::sqrt(r2);
      const double dp = q.dphi(r);
      const double fr = r > 0 ? -dp / r : 0.0;
      for (int c = 0; c < D; ++c) {
        F[a + c] += fr * d[c];
        F[b + c] -= fr * d[c];
      }
      pot += q.phi(r);
      vir -= r * dp;
      ++pairs;
    }
    s.potential = pot;
    s.virial = vir;
    s.pairs = pairs;
    return s;
  }
  long builds() const { return builds_; }

 private:
  int dim_;
  double L_, rc_, skin_;
  std::vector<double> ref_, shift_;
  std::vector<std::uint32_t> i_, j_;
  long builds_ = 0;
};

}  // namespace

ForceSums pair_forces(const Potential& p, const std::vector<double>& x, double L, std::vector<double>& f, bool cells) {
  check_box("pair_forces", p, L);
  f.assign(x.size(), 0.0);
  ForceSums s;
  const int dim = p.dim();
  std::visit(
      [&](const auto& q) {
        for_each_pair(x, dim, L, q.range(), cells, [&](std::size_t i, std::size_t j, double dx, double dy, double dz, double r2) {
          const double r = std::sqrt(r2);
          const double dp = q.dphi(r);
          const double fr = r > 0 ? -dp / r : 0.0;
          f[3 * i] += fr * dx;
          f[3 * i + 1] += fr * dy;
          f[3 * i + 2] += fr * dz;
          f[3 * j] -= fr * dx;
          f[3 * j + 1] -= fr * dy;
          f[3 * j + 2] -= fr * dz;
          s.potential += q.phi(r);
          s.virial -= r * dp;
          ++s.pairs;
        });
      },
      p.variant());
  return s;
}

std::vector<std::pair<std::size_t, std::size_t>> neighbour_pairs(const Potential& p, const std::vector<double>& x,
                                                                 double L, bool cells) {
  check_box("neighbour_pairs", p, L);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for_each_pair(x, p.dim(), L, p.range(), cells, [&](std::size_t i, std::size_t j, double, double, double, double) {
    out.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(out.begin(), out.end());
  return out;
}

MdResult molecular_dynamics(const Potential& p, const MdOptions& opt) {
  static const char* fn = "molecular_dynamics";
  if (opt.particles < 2) throw InvalidArgument(fn, "opt.particles", format_value(static_cast<double>(opt.particles)), "must be ≥ 2");
  require_positive(fn, "opt.density", opt.density);
  require_positive(fn, "opt.dt", opt.dt);
  require_positive(fn, "opt.mass", opt.mass);
  require_positive(fn, "opt.boltzmann", opt.boltzmann);
  if (opt.ensemble == Ensemble::isokinetic) require_positive(fn, "opt.temperature", opt.temperature);
  else require_finite(fn, "opt.energy", opt.energy);
  if (opt.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(opt.blocks), "must be ≥ 2");
  if (opt.steps < opt.blocks) throw InvalidArgument(fn, "opt.steps", format_value(static_cast<double>(opt.steps)), "must be ≥ blocks");
  if (opt.equilibration < 0) throw InvalidArgument(fn, "opt.equilibration", format_value(static_cast<double>(opt.equilibration)), "must be ≥ 0");
  const int dim = p.dim();
  const auto N = static_cast<std::size_t>(opt.particles);
  const double L = std::pow(static_cast<double>(N) / opt.density, 1.0 / dim);
  check_box(fn, p, L);
  const double m = opt.mass, kT_set = opt.boltzmann * opt.temperature;

  // Start: a square (cubic) lattice with a small random displacement, Maxwellian velocities.
  detail::Rng rng(opt.seed);
  std::vector<double> x(3 * N, 0.0), v(3 * N, 0.0), f;
  const auto side = static_cast<std::size_t>(std::ceil(std::pow(static_cast<double>(N), 1.0 / dim) - 1e-9));
  const double a = L / static_cast<double>(side);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t ix = i % side, iy = (i / side) % side, iz = i / (side * side);
    x[3 * i] = (static_cast<double>(ix) + 0.5 + 0.1 * (rng.uniform() - 0.5)) * a;
    x[3 * i + 1] = (static_cast<double>(iy) + 0.5 + 0.1 * (rng.uniform() - 0.5)) * a;
    if (dim == 3) x[3 * i + 2] = (static_cast<double>(iz) + 0.5 + 0.1 * (rng.uniform() - 0.5)) * a;
  }
  double mom[3] = {0, 0, 0};
  for (std::size_t i = 0; i < N; ++i)
    for (int k = 0; k < dim; ++k) {
      v[3 * i + static_cast<std::size_t>(k)] = rng.normal();
      mom[k] += v[3 * i + static_cast<std::size_t>(k)];
    }
  for (std::size_t i = 0; i < N; ++i)
    for (int k = 0; k < dim; ++k) v[3 * i + static_cast<std::size_t>(k)] -= mom[k] / static_cast<double>(N);

  MdResult out;
  out.density = opt.density;
  out.particles = opt.particles;
  out.ensemble = opt.ensemble;
  auto kinetic = [&]() {
    double s = 0;
    for (double u : v) s += u * u;
    return 0.5 * m * s;
  };
  auto set_kinetic = [&](double K) {
    const double k0 = kinetic();
    const double c = std::sqrt(K / k0);
    for (double& u : v) u *= c;
  };
  // Forces: through the neighbour list (skin > 0 and the box wide enough), else the cell list.
  const double skin = opt.skin * p.range();
  const bool use_list = skin > 0 && L >= 2 * (p.range() + skin);
  NeighbourList list(dim, L, p.range(), skin);
  auto forces = [&](std::vector<double>& pos, std::vector<double>& force) -> ForceSums {
    if (!use_list) return pair_forces(p, pos, L, force);
    return std::visit([&](const auto& q) { return list.forces(q, pos, force); }, p.variant());
  };
  if (use_list) list.build(x, v);
  ForceSums sums = forces(x, f);
  long force_evals = 1, pair_evals = sums.pairs;
  const double Nd = static_cast<double>(N);
  auto target_kinetic = [&](double phi) {
    return opt.ensemble == Ensemble::isokinetic ? 0.5 * dim * Nd * kT_set : opt.energy * Nd - phi;
  };
  if (!(target_kinetic(sums.potential) > 0))
    throw InvalidArgument(fn, "opt.energy", format_value(opt.energy),
                          "is below the potential energy per particle of the starting lattice (" +
                              format_value(sums.potential / Nd) + ")");
  set_kinetic(target_kinetic(sums.potential));
  const double E0 = sums.potential + kinetic();

  const bool gauss = opt.ensemble == Ensemble::isokinetic && opt.integrator == Integrator::rk4;
  std::vector<double> x0, v0, kx, kv, xs, vs, fs;
  // dv/dt = f/m − ζ v (ζ = 0 unless Gauss's isokinetic constraint)
  auto accel = [&](const std::vector<double>& vel, const std::vector<double>& force, std::vector<double>& out_a) {
    double zeta = 0;
    if (gauss) {
      double fv = 0, vv = 0;
      for (std::size_t k = 0; k < vel.size(); ++k) {
        fv += force[k] * vel[k];
        vv += vel[k] * vel[k];
      }
      zeta = fv / (m * vv);
    }
    out_a.resize(vel.size());
    for (std::size_t k = 0; k < vel.size(); ++k) out_a[k] = force[k] / m - zeta * vel[k];
  };

  const long nfine = detail::fine_blocks(opt.steps, opt.blocks);
  const long per_block = opt.steps / nfine;
  const long total = opt.equilibration + per_block * nfine;
  std::vector<double> b_phi(static_cast<std::size_t>(nfine), 0.0), b_kin(b_phi.size(), 0.0), b_vir(b_phi.size(), 0.0);
  double drift = 0;
  auto vmax = [&]() {
    double w = 0;
    for (std::size_t k = 0; k < 3 * N; k += 3) w = std::max(w, v[k] * v[k] + v[k + 1] * v[k + 1] + v[k + 2] * v[k + 2]);
    return std::sqrt(w);
  };
  for (long step = 0; step < total; ++step) {
    // The list must hold for every position this step evaluates forces at (Verlet: x itself;
    // RK4's stages lie within ~dt·|v| of x); rebuilding also wraps x into the box.
    if (use_list && list.stale(x, opt.integrator == Integrator::rk4 ? 1.5 * opt.dt * vmax() : 0.0)) {
      list.build(x, v);
      sums = forces(x, f);
      ++force_evals;
    }
    if (opt.integrator == Integrator::verlet) {
      for (std::size_t k = 0; k < 3 * N; ++k) v[k] += 0.5 * opt.dt * f[k] / m;
      for (std::size_t k = 0; k < 3 * N; ++k) x[k] = use_list ? x[k] + opt.dt * v[k] : wrap(x[k] + opt.dt * v[k], L);
      sums = forces(x, f);
      for (std::size_t k = 0; k < 3 * N; ++k) v[k] += 0.5 * opt.dt * f[k] / m;
      ++force_evals;
      pair_evals += sums.pairs;
    } else {
      x0 = x;
      v0 = v;
      std::vector<double> sx(3 * N, 0.0), sv(3 * N, 0.0);
      const double w[4] = {1, 2, 2, 1}, c[4] = {0, 0.5, 0.5, 1};
      xs = x0;
      vs = v0;
      fs = f;
      for (int st = 0; st < 4; ++st) {
        if (st > 0) {
          for (std::size_t k = 0; k < 3 * N; ++k) {
            xs[k] = x0[k] + c[st] * opt.dt * kx[k];
            vs[k] = v0[k] + c[st] * opt.dt * kv[k];
          }
          const ForceSums s = forces(xs, fs);
          ++force_evals;
          pair_evals += s.pairs;
        }
        kx = vs;
        accel(vs, fs, kv);
        for (std::size_t k = 0; k < 3 * N; ++k) {
          sx[k] += w[st] * kx[k];
          sv[k] += w[st] * kv[k];
        }
      }
      for (std::size_t k = 0; k < 3 * N; ++k) {
        x[k] = use_list ? x0[k] + opt.dt / 6 * sx[k] : wrap(x0[k] + opt.dt / 6 * sx[k], L);
        v[k] = v0[k] + opt.dt / 6 * sv[k];
      }
      sums = forces(x, f);
      ++force_evals;
      pair_evals += sums.pairs;
    }
    const double K = kinetic();
    drift = std::max(drift, std::abs(sums.potential + K - E0) / std::abs(E0));
    if (opt.rescale) {
      const double Kt = target_kinetic(sums.potential);
      if (!(Kt > 0)) {
        out.status = Status::degenerate;
        break;
      }
      set_kinetic(Kt);
    }
    if (step >= opt.equilibration) {
      const auto blk = static_cast<std::size_t>((step - opt.equilibration) / per_block);
      const double inv = 1.0 / (Nd * static_cast<double>(per_block));
      b_phi[blk] += sums.potential * inv;
      b_kin[blk] += kinetic() * inv;
      b_vir[blk] += sums.virial / dim * inv;
    }
  }
  const detail::BlockStats sp = detail::block_stats(b_phi, opt.blocks), sk = detail::block_stats(b_kin, opt.blocks),
                           sv = detail::block_stats(b_vir, opt.blocks);
  out.E_pot = sp.mean;
  out.E_pot_stderr = sp.stderr_;
  out.E_kin = sk.mean;
  out.E_kin_stderr = sk.stderr_;
  out.PV_pot = sv.mean;
  out.PV_pot_stderr = sv.stderr_;
  out.PV_kin = 2.0 / dim * sk.mean;
  out.PV_kin_stderr = 2.0 / dim * sk.stderr_;
  out.temperature = 2 * sk.mean / (dim * opt.boltzmann);
  out.energy_drift = drift;
  double P[3] = {0, 0, 0};
  for (std::size_t i = 0; i < N; ++i)
    for (int k = 0; k < 3; ++k) P[k] += v[3 * i + static_cast<std::size_t>(k)];
  const double kTend = std::max(out.temperature * opt.boltzmann, 1e-300);
  out.momentum = m * std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]) / (Nd * std::sqrt(m * kTend));
  out.steps = total;
  out.list_builds = list.builds();
  out.force_evaluations = force_evals;
  out.pair_evaluations = pair_evals;
  for (double q : {out.E_pot, out.E_kin, out.PV_pot})
    if (!std::isfinite(q)) out.status = Status::degenerate;
  return out;
}

}  // namespace ktc
