// The decks' shared parts: see md/lammps/decks.hpp.
#include "md/lammps/decks.hpp"

#include <ktc/md/state.hpp>

#include "core/random.hpp"
#include "md/lattice.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

namespace ktc::detail::lammps {

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

namespace {

/// ktc's lattice start as a LAMMPS data file (triclinic with zero tilt when asked).
std::string data_file(const Potential& p, const MdState& s, bool triclinic) {
  const int dim = p.dim();
  double L[3];
  box_sides(s, dim, L);
  detail::Rng rng(s.seed);
  std::vector<double> x;
  detail::lattice_positions(rng, static_cast<std::size_t>(s.particles), dim, L, x);
  std::ostringstream o;
  o.precision(17);
  o << "ktc start\n\n" << s.particles << " atoms\n1 atom types\n\n0 " << L[0] << " xlo xhi\n0 " << L[1] << " ylo yhi\n";
  if (dim == 3) o << "0 " << L[2] << " zlo zhi\n";
  else o << "-0.5 0.5 zlo zhi\n";
  if (triclinic) o << "0 0 0 xy xz yz\n";
  o << "\nMasses\n\n1 " << s.mass << "\n\nAtoms # atomic\n\n";
  for (long i = 0; i < s.particles; ++i) {
    const std::size_t k = 3 * static_cast<std::size_t>(i);
    o << i + 1 << " 1 " << x[k] << ' ' << x[k + 1] << ' ' << x[k + 2] << '\n';
  }
  return o.str();
}

}  // namespace

std::string deck_head(const Potential& p, const MdState& s, const LammpsOptions& lo) {
  std::ostringstream o;
  o << "units lj\ndimension " << p.dim() << "\natom_style atomic\nboundary p p p\nread_data " << file::data << "\n"
    << "pair_style table linear " << lo.table_points << "\npair_coeff 1 1 " << file::table << " KTC " << num(p.range()) << "\n"
    << "neighbor " << num(s.skin * p.range()) << " bin\nneigh_modify every 1 delay 0 check yes\n"
    << "timestep " << num(s.dt) << "\nthermo 0\n"
    << "velocity all create " << num(s.temperature) << ' ' << (s.seed % 900000000 + 1) << " dist gaussian mom yes rot no\n";
  return o.str();
}

/// A fresh start in `dir`: ktc's old files removed, then the table, the data file and the deck.
void write_inputs(const WorkDir& dir, const Potential& p, const MdState& s, const LammpsOptions& lo, bool triclinic,
                  const std::string& deck) {
  clear_own_files(dir);
  write_file(dir / file::table, lammps_table(p, lo.table_points));
  write_file(dir / file::data, data_file(p, s, triclinic));
  write_file(dir / file::deck, deck);
}

void refuse_target(const char* fn, const TargetRequest& t) {
  if (t.error != 0)
    throw InvalidArgument(fn, "opt.target.error", format_value(t.error),
                          "a target error is for the native engine only (LAMMPS runs its stated length)");
}

}  // namespace ktc::detail::lammps
