#pragma once
// What Bird's equilibrium chain and his shear run share (private to bird/): the gas of velocities,
// the random pair, one binary collision through the χ table, the trial functions' collisional
// changes, and the check of T with the options.
#include <ktc/bird/bird.hpp>
#include <ktc/core/constants.hpp>

#include "core/random.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ktc::detail::bird_chain {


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
inline Gas make_gas(int dim, std::size_t n, double kT, double m, detail::Rng& rng) {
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

/// The checks of a chain's T and options.
inline void validate(const char* fn, double T, const BirdOptions& o) {
  require_positive(fn, "T", T);
  ktc::validate(fn, o);
}

}  // namespace ktc::detail::bird_chain
