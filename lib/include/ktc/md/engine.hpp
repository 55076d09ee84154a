#pragma once
/// \file md/engine.hpp
/// The pair-force engine of ktc's MD, every method's (docs/design.md, "Dense fluid"): forces, the potential
/// part of the pressure tensor and, on request, the per-particle energies and virials behind the
/// microscopic heat flux, for any finite-range pair potential in D = 2 and 3, in a periodic square
/// (cubic) or rectangular box with Lees–Edwards sliding-brick boundaries.
///
/// Lees–Edwards convention: the periodic image of a particle at (x, y, z) across the upper y
/// boundary sits at (x + δ, y + L, z); δ = γ̇ L t for a shear flow u_x = γ̇ y. δ = 0 is the ordinary
/// periodic box.
///
/// Layout (for speed; the MD issue found the pair loop bound by scattered loads and stores): the
/// particles are sorted by cell at every list build (so memory follows space), positions and
/// velocities are three doubles per particle (z = 0 in 2D), and the neighbour list is a half list
/// per particle (compressed rows: for particle i some of the j within range + skin, every pair once, each with a one-byte
/// image code, so the periodic shift is a table lookup that follows δ). Newton's third law halves the
/// pair work. Positions are not wrapped between builds, so the image codes stay valid. Neither hot
/// loop branches on a distance (an unpredictable branch): the list scan writes every candidate and
/// advances its count for those within range + skin, and the pair loop compacts a row's partners
/// within the range the same way before computing their forces.
///
/// List validity, exact under shear: with u_k the displacement of particle k since the build minus
/// the affine part (Δδ/L) y_k x̂, the separation of any listed pair changes by at most
/// |u_a| + |u_b| + |Δδ| (r_c + skin)/L; the list is rebuilt when that bound for the two largest |u|
/// may exceed the skin.
#include <ktc/md/pair_table.hpp>
#include <ktc/potential/potential.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace ktc {

/// The particles: positions and velocities (three per particle), the shift that wrapping into the
/// box has applied (x + unwrap is the unwrapped position), each particle's original index (the
/// engine reorders particles by cell) and, in a mixture, each particle's species (0 … S − 1; empty
/// for one species), which moves with the particle as its id does.
struct Particles {
  std::vector<double> x, v, unwrap;
  std::vector<std::uint32_t> id;
  std::vector<std::uint8_t> species;
  std::size_t size() const { return id.size(); }
};

/// Sums of one force evaluation, extensive. virial[ab] = Σ_pairs d_a F_b (d = r_i − r_j, F the
/// force on i), components xx, yy, zz, xy, xz, yz; the potential part of the pressure tensor is
/// virial/V and its trace/D is PV_pot.
struct PairSums {
  double potential = 0;
  double virial[6] = {0, 0, 0, 0, 0, 0};
  long pairs = 0;  ///< pairs within the range
};

/// Per-particle quantities for the heat flux (all indexed like the particles): e_i = ½ Σ_j φ(r_ij)
/// and the symmetric W_i = ½ Σ_j d_ij ⊗ F_ij (six components xx, yy, zz, xy, xz, yz each), so
/// that the heat flux is J V = Σ_i (½ m v_i² + e_i) v_i + Σ_i W_i · v_i (Irving–Kirkwood for pairs).
struct AtomSums {
  std::vector<double> energy, virial;
};

/// Index of a symmetric tensor component (a, b ∈ {0, 1, 2}) in the six-slot layout above.
constexpr int voigt(int a, int b) { return a == b ? a : (a + b == 1 ? 3 : (a + b == 2 ? 4 : 5)); }

/// Box sides Lx, Ly, Lz (Lz unused in 2D).
using Box = std::array<double, 3>;

class PairEngine {
 public:
  /// skin in units of the range (a fraction; 0 is allowed). Throws InvalidArgument for a potential
  /// without a finite range, with a hard core, or a box narrower than two ranges.
  PairEngine(const Potential& p, double L, double skin = 0.3);
  /// A rectangular box: the shear offset δ is along x and slides across the y boundary.
  PairEngine(const Potential& p, const Box& sides, double skin = 0.3);
  /// A mixture: pair (i, j) interacts by table.potential(species_i, species_j), cut at its own
  /// range; the cells and the list follow table.range(). The particles must carry their species
  /// (Particles::species). With one species this is the engine of that potential. The table must
  /// outlive the engine. Throws as above for the widest potential.
  PairEngine(const PairTable& table, const Box& sides, double skin = 0.3);

  int dim() const { return dim_; }
  const Box& sides() const { return L_; }
  double range() const { return rc_; }
  /// The Lees–Edwards offset δ (any real; continuous in time between builds).
  void set_offset(double delta) { delta_ = delta; }
  double offset() const { return delta_; }

  /// Rebuilds the list when it may be stale (see the file comment): `extra` is how far this step's
  /// force evaluations may stray from the current positions. Returns whether it rebuilt.
  bool refresh(Particles& s, double extra = 0);
  /// Whether refresh would rebuild: the list may miss a pair at positions up to `extra` from s's.
  bool stale(const Particles& s, double extra = 0) const;
  /// Wraps the particles into the box (Lees–Edwards in y), sorts them by cell and rebuilds.
  void rebuild(Particles& s);

  /// Forces into f (3 per particle) and the sums; with `atoms` also the per-particle energies and
  /// virials. The list must be fresh (refresh or rebuild first).
  PairSums compute(const Particles& s, std::vector<double>& f, AtomSums* atoms = nullptr) const;

  long builds() const { return builds_; }
  std::size_t listed_pairs() const { return listed_; }

 private:
  struct ImageShifts {
    double s[27][3];
  };
  ImageShifts shifts() const;
  struct StencilCell {
    std::size_t cell;
    int ny, nz;
  };
  struct Cells {
    int n[3];
    double w[3];
  };
  Cells cells(std::size_t particles) const;
  struct Stencil {
    StencilCell cell[17];  // 2D: 1 + 4; 3D: 1 + 4 + 3 · 4
    int count;
  };
  Stencil half_stencil(int cx, int cy, int cz, const Cells& g) const;
  void build_cells(Particles& s, const Cells& g);
  void build_all_pairs(const Particles& s);
  void start_list(std::size_t particles);
  void finish_list();
  template <int D>
  void scan(const Particles& s, std::size_t a, std::size_t b0, std::size_t b1, int ny, int nz);
  template <int D>
  std::size_t near(const double* X, std::size_t i, const ImageShifts& sh) const;
  template <int D>
  void scan_stencil(const Particles& s, std::size_t a, const std::vector<std::uint32_t>& cstart, std::size_t c,
                    const Stencil& st);
  PairSums compute_table(const Particles& s, std::vector<double>& f, AtomSums* atoms) const;
  template <class Q>
  PairSums run_kernel(const Q& q, const Particles& s, std::vector<double>& f, AtomSums* atoms) const;
  template <int D, bool Atoms, class Q>
  PairSums kernel(const Q& q, const Particles& s, std::vector<double>& f, AtomSums* atoms) const;
  template <int D>
  void unpack(std::size_t n, std::vector<double>& f, AtomSums& at) const;

  const Potential& p_;
  const PairTable* table_ = nullptr;  // a mixture's (more than one species); null: p_ alone
  int dim_;
  Box L_;
  double rc_, skin_, delta_ = 0, delta_ref_ = 0;
  std::vector<double> ref_;                  // positions at the build
  std::vector<std::uint32_t> start_, nb_;    // compressed rows of j > i
  std::vector<std::uint8_t> code_;           // image code (nx+1) + 3(ny+1) + 9(nz+1)
  std::size_t listed_ = 0;                   // pairs listed (nb_ and code_ may hold more while building)
  mutable std::vector<double> scratch_;      // the kernel's packed per-particle records
  mutable std::vector<std::uint32_t> near_j_;  // the kernel's row buffers: partners within range
  mutable std::vector<double> near_d_;         // and their separations and r²
  long builds_ = 0;
};

/// Reference: forces and sums by all pairs over the Lees–Edwards images (no list), for tests.
PairSums direct_pair_forces(const Potential& p, const std::vector<double>& x, double L, double offset,
                            std::vector<double>& f);
PairSums direct_pair_forces(const Potential& p, const std::vector<double>& x, const Box& sides, double offset,
                            std::vector<double>& f);

/// Reference for a mixture: all pairs, pair (a, b) by table.potential(species[a], species[b]).
PairSums direct_pair_forces(const PairTable& table, const std::vector<std::uint8_t>& species, const std::vector<double>& x,
                            const Box& sides, double offset, std::vector<double>& f);

/// The heat flux J V from the particles, their forces' per-particle sums and the mass (3 components).
void heat_flux(const Particles& s, const AtomSums& a, double mass, double out[3]);
/// The same in a mixture: particle i has the mass species_mass[s.species[i]].
void heat_flux(const Particles& s, const AtomSums& a, const std::vector<double>& species_mass, double out[3]);

/// The kinetic part Σ m v_a v_b (six components as above) of the pressure tensor times V.
void kinetic_tensor(const Particles& s, double mass, double out[6]);
/// The same in a mixture (per-particle masses as in heat_flux).
void kinetic_tensor(const Particles& s, const std::vector<double>& species_mass, double out[6]);

}  // namespace ktc
