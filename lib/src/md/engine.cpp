// The pair-force engine of the MD: see ktc/md/engine.hpp and docs/design.md, "Dense fluid".
#include <ktc/md/engine.hpp>

#include <ktc/core/error.hpp>
#include <ktc/md/state.hpp>

#include "md/masses.hpp"
#include "md/pair_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

namespace ktc {

namespace {

void check_engine(const Potential& p, const Box& L) {
  const char* fn = "PairEngine";
  if (!std::isfinite(p.range())) throw InvalidArgument(fn, "potential", p.spec(), "needs a finite range");
  if (p.core() > 0) throw InvalidArgument(fn, "potential", p.spec(), "a hard core has no forces to integrate");
  for (int d = 0; d < p.dim(); ++d)
    if (!(L[static_cast<std::size_t>(d)] >= 2 * p.range()))
      throw InvalidArgument(fn, "box", format_value(L[static_cast<std::size_t>(d)]),
                            "must be at least two ranges wide (" + format_value(2 * p.range()) + ")");
}

inline int image_code(int nx, int ny, int nz) { return (nx + 1) + 3 * (ny + 1) + 9 * (nz + 1); }

/// Permutes the per-particle arrays of s by perm (new k ← old perm[k]).
void permute(Particles& s, const std::vector<std::size_t>& perm) {
  const std::size_t n = s.size();
  std::vector<double> x(3 * n), v(3 * n), u(3 * n);
  std::vector<std::uint32_t> id(n);
  std::vector<std::uint8_t> species(s.species.empty() ? 0 : n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t o = perm[k];
    for (std::size_t c = 0; c < 3; ++c) {
      x[3 * k + c] = s.x[3 * o + c];
      v[3 * k + c] = s.v[3 * o + c];
      u[3 * k + c] = s.unwrap[3 * o + c];
    }
    id[k] = s.id[o];
    if (!species.empty()) species[k] = s.species[o];
  }
  s.x.swap(x);
  s.v.swap(v);
  s.unwrap.swap(u);
  s.id.swap(id);
  s.species.swap(species);
}

}  // namespace

namespace detail {
/// A mixture's particles carry one species each.
void require_species(const char* fn, const Particles& s) {
  if (s.species.size() != s.size())
    throw InvalidArgument(fn, "particles.species", std::to_string(s.species.size()) + " entries",
                          "a mixture needs one species per particle (" + std::to_string(s.size()) + ")");
}

}  // namespace detail

PairEngine::PairEngine(const Potential& p, double L, double skin) : PairEngine(p, Box{L, L, L}, skin) {}

PairEngine::PairEngine(const PairTable& t, const Box& L, double skin) : PairEngine(t.widest(), L, skin) {
  if (t.species() > 1) table_ = &t;
}

PairEngine::PairEngine(const Potential& p, const Box& L, double skin) : p_(p), dim_(p.dim()), L_(L), rc_(p.range()) {
  if (dim_ == 2) L_[2] = std::max(L_[2], 2 * rc_);  // unused in 2D
  check_engine(p, L_);
  require_nonnegative("PairEngine", "skin", skin);
  const double shortest = dim_ == 2 ? std::min(L_[0], L_[1]) : std::min({L_[0], L_[1], L_[2]});
  skin_ = std::min(skin * rc_, 0.5 * shortest - rc_);  // a pair meets at most one image within rc + skin
}

/// Cells at least r_c + skin wide, and not many more than two per particle (a short-ranged
/// potential in a dilute box would otherwise ask for billions).
PairEngine::Cells PairEngine::cells(std::size_t particles) const {
  Cells g;
  const double V = dim_ == 2 ? L_[0] * L_[1] : L_[0] * L_[1] * L_[2];
  const double per = std::pow(V / (2 * static_cast<double>(std::max<std::size_t>(particles, 1))), 1.0 / dim_);
  for (std::size_t d = 0; d < 3; ++d) {
    const double by_range = std::floor(L_[d] / (rc_ + skin_)), by_count = std::ceil(L_[d] / per);
    g.n[d] = d == 2 && dim_ == 2 ? 1 : static_cast<int>(std::min(by_range, std::max(3.0, by_count)));
    g.w[d] = L_[d] / g.n[d];
  }
  return g;
}

PairEngine::ImageShifts PairEngine::shifts() const {
  ImageShifts t{};
  for (int nz = -1; nz <= 1; ++nz)
    for (int ny = -1; ny <= 1; ++ny)
      for (int nx = -1; nx <= 1; ++nx) {
        double* s = t.s[image_code(nx, ny, nz)];
        s[0] = nx * L_[0] + ny * delta_;
        s[1] = ny * L_[1];
        s[2] = nz * L_[2];
      }
  return t;
}

bool PairEngine::refresh(Particles& s, double extra) {
  if (!stale(s, extra)) return false;
  rebuild(s);
  return true;
}

bool PairEngine::stale(const Particles& s, double extra) const {
  if (ref_.size() != s.x.size()) return true;
  const double affine = (delta_ - delta_ref_) / L_[1];
  double d1 = 0, d2 = 0;
  for (std::size_t k = 0; k < s.x.size(); k += 3) {
    const double ux = s.x[k] - ref_[k] - affine * ref_[k + 1], uy = s.x[k + 1] - ref_[k + 1], uz = s.x[k + 2] - ref_[k + 2];
    const double u = ux * ux + uy * uy + uz * uz;
    if (u > d2) {
      d2 = std::min(u, d1);
      d1 = std::max(u, d1);
    }
  }
  return std::sqrt(d1) + std::sqrt(d2) + std::abs(affine) * (rc_ + skin_) + 2 * extra > skin_;
}

void PairEngine::rebuild(Particles& s) {
  const std::size_t n = s.size();
  delta_ -= L_[0] * std::round(delta_ / L_[0]);  // the same images, δ in [−Lx/2, Lx/2]
  for (std::size_t k = 0; k < 3 * n; k += 3) {
    const double ny = std::floor(s.x[k + 1] / L_[1]);
    s.x[k + 1] -= ny * L_[1], s.unwrap[k + 1] += ny * L_[1];
    s.x[k] -= ny * delta_, s.unwrap[k] += ny * delta_;
    for (std::size_t c : {std::size_t{0}, std::size_t{2}}) {
      if (c == 2 && dim_ == 2) continue;
      const double m = std::floor(s.x[k + c] / L_[c]);
      s.x[k + c] -= m * L_[c], s.unwrap[k + c] += m * L_[c];
    }
    for (std::size_t c = 0; c < 3; ++c) {  // rounding can leave a coordinate at L
      if (s.x[k + c] >= L_[c]) s.x[k + c] = 0;
      // A position that is not finite (or so large that wrapping lost it) must never become a
      // cell index: the run has left its sane range.
      if (!(s.x[k + c] >= 0 && s.x[k + c] < std::max(L_[c], 1.0)) || !std::isfinite(s.unwrap[k + c]))
        throw UnstableRun("a particle position is not finite", -1);
    }
  }
  const Cells g = cells(n);
  if (g.n[0] >= 3 && g.n[1] >= 3 && (dim_ == 2 || g.n[2] >= 3)) build_cells(s, g);
  else build_all_pairs(s);
  ref_ = s.x;
  delta_ref_ = delta_;
  ++builds_;
}

/// Lists the pairs (a, b), b in [b0, b1), within r_c + skin through the image row (ny, nz) — the
/// inner loop of every list build. Every candidate is written and the count advanced only for those
/// within range: no branch on the distance (unpredictable, it cost a third of the build).
template <int D>
void PairEngine::scan(const Particles& s, std::size_t a, std::size_t b0, std::size_t b1, int ny, int nz) {
  if (listed_ + (b1 - b0) > nb_.size()) {
    nb_.resize(std::max(2 * nb_.size(), listed_ + (b1 - b0) + 1024));
    code_.resize(nb_.size());
  }
  const double rcut2 = (rc_ + skin_) * (rc_ + skin_), Lx = L_[0], hx = 0.5 * L_[0];
  const double* X = s.x.data();
  const double xa = X[3 * a] - ny * delta_, ya = X[3 * a + 1] - ny * L_[1], za = X[3 * a + 2] - nz * L_[2];
  const int row = image_code(0, ny, nz);
  std::uint32_t* nb = nb_.data();
  std::uint8_t* code = code_.data();
  std::size_t m = listed_;
  for (std::size_t b = b0; b < b1; ++b) {
    double dx = xa - X[3 * b];  // in (−1.5 Lx, 1.5 Lx): x wrapped, |δ| ≤ Lx/2
    const int nx = dx > hx ? 1 : (dx < -hx ? -1 : 0);
    dx -= nx * Lx;
    const double dy = ya - X[3 * b + 1], dz = D == 3 ? za - X[3 * b + 2] : 0.0;
    nb[m] = static_cast<std::uint32_t>(b);
    code[m] = static_cast<std::uint8_t>(row + nx);
    m += dx * dx + dy * dy + dz * dz < rcut2;
  }
  listed_ = m;
}

void PairEngine::start_list(std::size_t n) {
  start_.assign(n + 1, 0);
  listed_ = 0;
}

/// The rows' lengths set, the arrays cut to the pairs listed, and the kernel's row buffers sized.
void PairEngine::finish_list() {
  nb_.resize(listed_);
  code_.resize(listed_);
  std::size_t longest = 0;
  for (std::size_t a = 0; a + 1 < start_.size(); ++a) longest = std::max<std::size_t>(longest, start_[a + 1] - start_[a]);
  near_j_.resize(longest + 1);
  near_d_.resize(4 * (longest + 1));
}

void PairEngine::build_all_pairs(const Particles& s) {
  const std::size_t n = s.size();
  start_list(n);
  const int zr = dim_ == 3 ? 1 : 0;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b)
      for (int nz = -zr; nz <= zr; ++nz)
        for (int ny = -1; ny <= 1; ++ny) dim_ == 2 ? scan<2>(s, a, b, b + 1, ny, nz) : scan<3>(s, a, b, b + 1, ny, nz);
    start_[a + 1] = static_cast<std::uint32_t>(listed_);
  }
  finish_list();
}

/// Cells of width L/nc ≥ r_c + skin: the particles are sorted by cell, then each particle is
/// paired with the later particles of its own cell and every particle of its half stencil. A pair
/// may then be listed in the row of either particle; the kernel does not mind.
void PairEngine::build_cells(Particles& s, const Cells& g) {
  const std::size_t n = s.size();
  const int ncx = g.n[0], ncy = g.n[1], ncz = g.n[2];
  auto cell_of = [&](std::size_t k) {
    auto c = [&](std::size_t d) { return std::min(g.n[d] - 1, static_cast<int>(s.x[3 * k + d] / g.w[d])); };
    return (c(2) * ncy + c(1)) * ncx + c(0);
  };
  const std::size_t ncell = static_cast<std::size_t>(ncx) * static_cast<std::size_t>(ncy) * static_cast<std::size_t>(ncz);
  std::vector<std::uint32_t> cstart(ncell + 1, 0);
  std::vector<int> key(n);
  for (std::size_t k = 0; k < n; ++k) ++cstart[static_cast<std::size_t>(key[k] = cell_of(k)) + 1];
  for (std::size_t c = 0; c < ncell; ++c) cstart[c + 1] += cstart[c];
  std::vector<std::size_t> perm(n);
  {
    std::vector<std::uint32_t> fill(cstart.begin(), cstart.end() - 1);
    for (std::size_t k = 0; k < n; ++k) perm[fill[static_cast<std::size_t>(key[k])]++] = k;
  }
  permute(s, perm);
  start_list(n);
  for (int cz = 0; cz < ncz; ++cz)
    for (int cy = 0; cy < ncy; ++cy)
      for (int cx = 0; cx < ncx; ++cx) {
        const std::size_t c = static_cast<std::size_t>((cz * ncy + cy) * ncx + cx);
        const Stencil st = half_stencil(cx, cy, cz, g);
        for (std::size_t a = cstart[c]; a < cstart[c + 1]; ++a) {
          if (dim_ == 2) scan_stencil<2>(s, a, cstart, c, st);
          else scan_stencil<3>(s, a, cstart, c, st);
          start_[a + 1] = static_cast<std::uint32_t>(listed_);
        }
      }
  finish_list();
}

/// Particle a (in cell c) against the later particles of its cell and every particle of the stencil.
template <int D>
void PairEngine::scan_stencil(const Particles& s, std::size_t a, const std::vector<std::uint32_t>& cstart, std::size_t c,
                              const Stencil& st) {
  scan<D>(s, a, a + 1, cstart[c + 1], 0, 0);
  for (int k = 0; k < st.count; ++k) scan<D>(s, a, cstart[st.cell[k].cell], cstart[st.cell[k].cell + 1], st.cell[k].ny, st.cell[k].nz);
}

/// The cells after (cx, cy, cz) whose particles a particle of that cell is paired with, each
/// once: the next cell in its row, the whole next row (three cells, or four when the row lies
/// across the sliding y boundary and is offset by ∓δ in x), and in 3D the whole next plane.
PairEngine::Stencil PairEngine::half_stencil(int cx, int cy, int cz, const Cells& g) const {
  Stencil out{};
  const int ncx = g.n[0], ncy = g.n[1], ncz = g.n[2];
  auto add_row = [&](int ry, int rz, int lo, int hi) {
    const int ny = ry < 0 ? -1 : (ry >= ncy ? 1 : 0), wy = ry - ny * ncy;
    const int nz = rz >= ncz ? 1 : 0, wz = rz - nz * ncz;
    if (ny != 0) {  // the image row is shifted by ny·δ: the x-cells it covers move by −ny·δ/w
      const int shift = static_cast<int>(std::floor(-ny * delta_ / g.w[0]));
      lo = cx - 1 + shift, hi = lo + 3;
    }
    const int first = out.count;
    for (int rx = lo; rx <= hi; ++rx) {
      const int wx = ((rx % ncx) + ncx) % ncx;
      const std::size_t cell = static_cast<std::size_t>((wz * ncy + wy) * ncx + wx);
      bool seen = false;
      for (int k = first; k < out.count; ++k) seen = seen || out.cell[k].cell == cell;
      if (!seen) out.cell[out.count++] = {cell, ny, nz};
    }
  };
  add_row(cy, cz, cx + 1, cx + 1);
  add_row(cy + 1, cz, cx - 1, cx + 1);
  if (dim_ == 3)
    for (int dy = -1; dy <= 1; ++dy) add_row(cy + dy, cz + 1, cx - 1, cx + 1);
  return out;
}

PairSums PairEngine::compute(const Particles& s, std::vector<double>& f, AtomSums* atoms) const {
  if (table_) return compute_table(s, f, atoms);
  return std::visit(
      [&](const auto& q) {
        if constexpr (std::is_same_v<std::decay_t<decltype(q)>, TruncatedPotential>) {
          return std::visit(
              [&](const auto& b) {
                using B = std::decay_t<decltype(b)>;
                return run_kernel(detail::TruncatedKernel<B>{b, q.cut(), q.energy_offset(), q.force_offset()}, s, f, atoms);
              },
              q.base().variant());
        } else {
          return run_kernel(q, s, f, atoms);
        }
      },
      p_.variant());
}

PairSums direct_pair_forces(const Potential& p, const std::vector<double>& x, double L, double offset,
                            std::vector<double>& f) {
  return direct_pair_forces(p, x, Box{L, L, L}, offset, f);
}

PairSums direct_pair_forces(const Potential& p, const std::vector<double>& x, const Box& box, double offset,
                            std::vector<double>& f) {
  check_engine(p, box);
  return direct_pair_forces(PairTable(p), {}, x, box, offset, f);
}

PairSums direct_pair_forces(const PairTable& t, const std::vector<std::uint8_t>& species, const std::vector<double>& x,
                            const Box& box, double offset, std::vector<double>& f) {
  check_engine(t.widest(), box);
  const double Lx = box[0], Ly = box[1], Lz = box[2];
  const std::size_t n = x.size() / 3;
  const int zr = t.dim() == 3 ? 1 : 0;
  auto species_of = [&](std::size_t a) { return species.empty() ? 0 : static_cast<int>(species.at(a)); };
  f.assign(x.size(), 0.0);
  PairSums s;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const Potential& p = t.potential(species_of(a), species_of(b));
      const double rc = p.range();
      const double ry = x[3 * a + 1] - x[3 * b + 1], rz = x[3 * a + 2] - x[3 * b + 2];
      const int ny0 = static_cast<int>(std::round(ry / Ly)), nz0 = zr ? static_cast<int>(std::round(rz / Lz)) : 0;
      for (int nz = nz0 - zr; nz <= nz0 + zr; ++nz)
        for (int ny = ny0 - 1; ny <= ny0 + 1; ++ny) {
          double dx = x[3 * a] - x[3 * b] - ny * offset;
          dx -= Lx * std::round(dx / Lx);
          const double dy = ry - ny * Ly, dz = zr ? rz - nz * Lz : 0.0, r = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (r >= rc) continue;
          const double fr = r > 0 ? -p.dphi(r) / r : 0.0, d[3] = {dx, dy, dz};
          for (std::size_t c = 0; c < 3; ++c) f[3 * a + c] += fr * d[c], f[3 * b + c] -= fr * d[c];
          for (int i = 0; i < 3; ++i)
            for (int j = i; j < 3; ++j) s.virial[voigt(i, j)] += fr * d[i] * d[j];
          s.potential += p.phi(r);
          ++s.pairs;
        }
    }
  return s;
}

namespace {

template <class Mass>
void heat_flux_of(const Particles& s, const AtomSums& a, const Mass& mass, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double* v = &s.v[3 * i];
    const double* W = &a.virial[6 * i];
    const double e = 0.5 * mass(i) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + a.energy[i];
    for (int c = 0; c < 3; ++c) {
      double wv = 0;
      for (int b = 0; b < 3; ++b) wv += W[voigt(c, b)] * v[b];
      out[c] += e * v[c] + wv;
    }
  }
}

template <class Mass>
void kinetic_tensor_of(const Particles& s, const Mass& mass, double out[6]) {
  std::fill(out, out + 6, 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double* v = &s.v[3 * i];
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) out[voigt(a, b)] += mass(i) * v[a] * v[b];
  }
}

}  // namespace

void heat_flux(const Particles& s, const AtomSums& a, double mass, double out[3]) { heat_flux_of(s, a, detail::UniformMass{mass}, out); }

void heat_flux(const Particles& s, const AtomSums& a, const std::vector<double>& species_mass, double out[3]) {
  detail::require_species("heat_flux", s);
  heat_flux_of(s, a, detail::SpeciesMass{species_mass, s.species}, out);
}

void kinetic_tensor(const Particles& s, double mass, double out[6]) { kinetic_tensor_of(s, detail::UniformMass{mass}, out); }

void kinetic_tensor(const Particles& s, const std::vector<double>& species_mass, double out[6]) {
  detail::require_species("kinetic_tensor", s);
  kinetic_tensor_of(s, detail::SpeciesMass{species_mass, s.species}, out);
}

}  // namespace ktc
