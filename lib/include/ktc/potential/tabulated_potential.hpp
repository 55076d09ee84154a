#pragma once
/// \file tabulated_potential.hpp
/// A pair potential from a table of φ(r): a user's own φ at C++ speed, from Python
/// (`ktc.tabulated_potential`) or from a file for the apps (`--potential table:file=PATH[,dim=3]`).
///
/// The table r_0 = 0 < r_1 < … < r_{n−1} = range, φ(range) = 0, is interpolated by a clamped cubic
/// spline (C²): φ′(0) = 0 (a smooth radial function), φ′(range) from a four-point one-sided
/// difference. The spline's interpolation error is estimated by the spline through every other
/// point: |S_h − S_2h|/15 at the fine midpoints (fourth order). What is evaluated is then the
/// lowest-degree least-squares Chebyshev series (degree ≤ min(n/3, 160)) that stays within four
/// times that of the spline — smooth everywhere, which the adaptive quadratures of the collision
/// chain need (the spline's knots cost them ~300× the evaluations) — or the spline itself when no
/// series does (rough data). `interpolation_error` = the spline's estimate + the series' largest
/// deviation from the spline (absolute, in φ's units): what a result computed with the tabulated
/// potential can be trusted to beyond its own error estimates.
/// Tables must start at r = 0: a soft core like the SPH kernels (steep or singular cores are not
/// tabulable this way).
#include <ktc/potential/potential.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace ktc {

struct TabulatedPotentialInfo {
  double interpolation_error = 0;  ///< max |S_h − S_2h|/15 (absolute)
  double max_phi = 0;              ///< max |φ| of the table
  int points = 0;
  bool uniform = false;
  int chebyshev_degree = 0;  ///< the smooth representation's degree (0: the spline itself)
};

/// The limits of a table, each refused with InvalidArgument beyond it. Files: at most
/// `max_table_bytes` (16 MiB) and `max_table_rows` data rows. The spline's error falls as h⁴: a
/// uniform table of Lucy's φ has a stated relative error of 2e-10 at 401 points and 2e-14 at 4001,
/// so 10⁵ points are 25 times what a double can use; 16 MiB holds them at 17 digits (40 bytes a
/// row) with room for comments.
/// The file is read with that bound (never trusting its stated size), so /dev/zero, /dev/urandom
/// or a stream that never ends is refused after at most 16 MiB, not swallowed.
constexpr std::size_t max_table_bytes = std::size_t{16} << 20;
constexpr std::size_t max_table_rows = 100000;  ///< also the most points `tabulated_potential` takes
constexpr std::size_t min_table_rows = 8;       ///< the fewest: the end slope needs 4, the error estimate's coarse spline 4

/// Throws InvalidArgument for fewer than `min_table_rows` or more than `max_table_rows` points,
/// sizes that differ, r not strictly increasing, r_0 ≠ 0, a non-finite value, φ = 0 at every r,
/// φ(range) not 0 (|φ| > 1e-12 max|φ|), or values whose spline overflows a double (steps of r too small for the
/// steps of φ). Memory and time are linear in the points: the least-squares fit of the series
/// uses at most 4096 of them (every k-th of a longer table, both ends kept; its matrix at most
/// 4096 × 161 doubles, 5.3 MB), while its deviation from the spline is checked at every point.
Potential tabulated_potential(const std::vector<double>& r, const std::vector<double>& phi, int dim = 2,
                              TabulatedPotentialInfo* info = nullptr);

/// The same from a text file of two columns r φ per line, separated by blanks (spaces, tabs; CRLF
/// line ends allowed); blank lines and lines whose first non-blank character is '#' are skipped.
/// The potential's spec is "table:file=PATH,dim=D". Throws InvalidArgument naming the file (and
/// the line) for a path that cannot be opened or read, a directory, more than `max_table_bytes`,
/// a NUL or other control byte (a binary file), a row of other than two fields, a field that is
/// not wholly a finite number (`parse_finite_number`: "1.2abc", nan, inf, 1e400 refused), r not
/// strictly increasing, more than `max_table_rows` rows, and every fault `tabulated_potential`
/// refuses.
Potential load_tabulated_potential(const std::string& path, int dim = 2, TabulatedPotentialInfo* info = nullptr);

/// "table:file=PATH[,dim=D]" (in either order; the path may not contain commas): parse_potential
/// of a spec whose name is "table" (the same grammar and errors, ktc/potential/potential_spec.hpp).
Potential parse_table_spec(const std::string& spec, int default_dim = 2);

}  // namespace ktc
