#pragma once
/// \file chi_table.hpp
/// A fast deflection angle χ(E, b) for Monte Carlo: a precomputed table with a measured error
/// bound, and the exact χ (ktc/dilute/scattering.hpp) as the fallback wherever the table is not good
/// enough or not defined.
///
/// Representation. s = (√β + 1 − √(1 − β))/2, β = b/b_max (b_max the potential's range), on a
/// uniform grid: s ∝ √β at b → 0, where χ turns fast near E = φ(0), and 1 − s ∝ √(1 − β) at
/// b → b_max, where the soft wall of a cold collision sits (its width (E/A)^{1/3} for
/// φ ≈ A(1 − r)³ becomes ∝ (E/A)^{1/6} in s); two square roots per look-up; E on a uniform grid in ln E, or, for a soft
/// core with φ(0) inside [E_min, E_max], in x = ln(E/(φ(0) − E)) below φ(0) and ln(E − φ(0))
/// above (logarithmic toward the barrier top from both sides; the grids stop at φ(0)(1 ∓ 1e-6), so
/// no stencil straddles the head-on transition). χ is interpolated by a local 4×4-point (bicubic
/// Lagrange) stencil in (x, s). Every cell is checked at its centre against
/// the exact χ when the table is built; a cell whose check error exceeds `abs_tol` is marked, and χ
/// there is computed exactly. The reported bound is four times the largest check error of the
/// unmarked cells (tests measure the true worst error on random points against it).
///
/// Outside [E_min, E_max], in marked cells, and in the φ(0) gap, chi() calls the exact χ; the
/// number of such calls is not tracked here (the table is immutable and shared by threads) —
/// `exact_cell_fraction()` tells how much of the table is marked.
///
/// Hard disks and spheres need no table: χ = 2 arccos(b/σ) in closed form.
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/dilute/scattering.hpp>

#include <cstdint>
#include <vector>

namespace ktc {

struct ChiTableOptions {
  int energy_nodes = 1024;  ///< nodes in the energy variable (shared between the two sides of φ(0))
  int b_nodes = 512;        ///< nodes in s (see above)
  double abs_tol = 1e-6;    ///< χ error (radians) beyond which a cell's centre uses the exact χ
  ScatteringOptions exact{1e-10, 200};  ///< options of the exact χ (nodes, checks and fallback)
  int threads = 1;         ///< workers for the build (the table does not depend on their number)
};

class ChiTable {
 public:
  /// Throws InvalidArgument for a potential without a finite range, 0 < E_min < E_max violated,
  /// or bad options.
  ChiTable(const Potential& p, double E_min, double E_max, const ChiTableOptions& opt = {});

  /// χ(E, |b|) for E > 0, 0 ≤ |b| ≤ b_max (larger |b|: 0). `exact`, when given, is set to true
  /// if the exact χ was computed (left alone otherwise).
  double chi(double E, double b, bool* exact = nullptr) const;

  double b_max() const { return b_max_; }
  double E_min() const { return e_min_; }
  double E_max() const { return e_max_; }
  /// Four times the largest centre-check error of the cells the table serves (0 for the closed form).
  double error_bound() const { return bound_; }
  double exact_cell_fraction() const { return exact_fraction_; }
  long build_chi_evaluations() const { return build_evaluations_; }
  bool closed_form() const { return closed_form_; }
  const Potential& potential() const { return p_; }

 private:
  /// Which energy variable a grid uses (see x_of).
  enum class Side {
    whole,  ///< no soft core in range: x = ln E
    below,  ///< below φ(0): x = ln(E/(φ(0) − E))
    above,  ///< above φ(0): x = ln(E − φ(0))
  };
  struct Grid {
    Side side = Side::whole;
    double x0 = 0, dx = 1;  ///< energy variable of node 0, spacing
    int nx = 0;
    std::vector<double> v;       ///< [i·nb + j]
    std::vector<std::uint8_t> exact;  ///< per cell [i·(nb−1) + j]
  };
  double interpolate(const Grid& g, double x, double s) const;
  double exact_chi(double E, double b) const;
  void layout_grids(double E_min, double E_max);  ///< the energy grids, split around φ(0) of a soft core
  long fill_nodes();                              ///< exact χ at every node; returns the χ count
  long check_centres();                           ///< marks cells the stencil misses; returns the χ count
  double x_of(Side side, double E) const;
  double e_of(Side side, double x) const;
  double b_of(double s) const;
  double s_of(double b) const;

  Potential p_;
  ChiTableOptions opt_;
  double b_max_ = 0, e_min_ = 0, e_max_ = 0, phi0_ = 0;
  double db_ = 1;
  int nb_ = 0;
  double gap_lo_ = 0, gap_hi_ = 0;  ///< exact χ for E in (gap_lo, gap_hi)
  Grid lo_, hi_;                    ///< below and above φ(0) (hi_ only, when no soft core is in range)
  double bound_ = 0, exact_fraction_ = 0;
  long build_evaluations_ = 0;
  bool closed_form_ = false;
};

}  // namespace ktc
