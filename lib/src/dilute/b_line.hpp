#pragma once
// The b-line of a cross section Q^(l)(E) (private to dilute/cross_section.cpp): its geometry
// (break points, the tail split, the wall radius, the orbits) and its pieces, each mapped to a unit
// interval of one global quadrature.
#include <ktc/dilute/cross_section.hpp>
#include <ktc/potential/potential.hpp>

#include <vector>

namespace ktc::detail::b_line {

/// The b-line of Q^(l)(E): break points, the tail split b_s, the wall radius and the orbits.
struct BGeometry {
  Orbits orb;
  double rw = 0;               ///< radius inside which φ > E (0: not needed or none)
  double b_s = 0;              ///< end of the finite part (the range, or the tail split)
  std::vector<double> breaks;  ///< ascending, from 0 to b_s
};

/// Breaks where χ(b) turns fast: knots' impact parameters, the soft core's head-on width, the soft
/// wall, orbiting and ridge impact parameters; and the tail split of an infinite range.
BGeometry b_geometry(const Potential& p, double E, long& evals);

/// One piece of the b-line, mapped to a unit interval of one global adaptive quadrature (so
/// refinement goes where the error of the whole is, not where a small piece misses a relative
/// target of its own).
enum class PieceMap {
  linear,     ///< b = a + (c − a)t
  quadratic,  ///< b = c t² from 0: χ(b) carries b³ ln b terms there (∫ r^k dr/√(r² − b²))
  orbit,      ///< b = a + side·c·e^{−U1 t}, c the half-width next to an orbiting a
  tail,       ///< b = a/t beyond the tail split
};
struct Piece {
  PieceMap map;
  double a, c, side;
};
/// One side of an orbiting b_c: b = b_c + side·half·e^{−u}.
struct OrbitSide {
  double bc, side, half;
};

/// One side of an orbiting b_c: χ(u) = c − A u + O(e^{−u} u) as u → ∞ (logarithmic divergence),
/// so χ is computed for u ≤ U1 and continued beyond (`CrossSectionIntegral::orbit_tail`), where its
/// weight is below e^{−U1} of the segment's. From above b_c (b > b_c, where the turning point is
/// the near-double root) χ stays accurate close to b_c: U1 = 22. From below, U1 follows the target,
/// ln(1/rel_tol) − 8 within [14, 22]: the continuation error falls like e^{−U1}, and χ's cost near
/// b_c grows with U1 (since χ stops at its rounding noise, u ≈ 22 is reachable). At rel_tol 1e-11
/// (Ω to 1e-10) U1 ≈ 17: Lennard-Jones η at T* = 0.5 then converges (its error was 4.6e-10 with
/// U1 = 14) for ~35 % more evaluations; at 1e-9 and looser nothing changes.
double orbit_cutoff(double side, double rel_tol);

/// The pieces of g's b-line (a tail piece beyond the split for an infinite range) and the sides of
/// its orbiting b_c.
void make_pieces(const BGeometry& g, bool infinite_range, std::vector<Piece>& pieces, std::vector<OrbitSide>& sides);

}  // namespace ktc::detail::b_line
