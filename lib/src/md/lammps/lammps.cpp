// The LAMMPS engine: see ktc/md/lammps/lammps.hpp. LAMMPS is run as an untrusted program
// (docs/md_transport.md, "LAMMPS as an untrusted program"). Beside this file: the work directory
// (work_dir), the process (run_lammps, subprocess), the reader of its output (output_reader), the
// decks' shared parts (decks) and the three methods (lammps_green_kubo, lammps_shear,
// lammps_heat_flow); here the checks of the options, the availability test and the table.
#include <ktc/md/lammps/lammps.hpp>

#include "md/lammps/decks.hpp"
#include "md/lammps/subprocess.hpp"

#include <cmath>
#include <sstream>

namespace ktc {

using detail::lammps::num;

void validate(const char* function, const LammpsOptions& lo) {
  if (lo.executable.empty()) throw InvalidArgument(function, "lo.executable", "\"\"", "must name the LAMMPS program");
  if (lo.ranks < 1) throw InvalidArgument(function, "lo.ranks", format_value(lo.ranks), "must be ≥ 1");
  if (lo.table_points < 2) throw InvalidArgument(function, "lo.table_points", format_value(lo.table_points), "must be ≥ 2");
  if (!(std::isfinite(lo.timeout) && lo.timeout >= 0))
    throw InvalidArgument(function, "lo.timeout", format_value(lo.timeout), "must be finite and ≥ 0: seconds, 0 for no limit");
  if (!(std::isfinite(lo.kill_grace) && lo.kill_grace >= 0))
    throw InvalidArgument(function, "lo.kill_grace", format_value(lo.kill_grace), "must be finite and ≥ 0 seconds");
}

bool lammps_available(const LammpsOptions& lo) {
  return detail::program_available(lo.executable) && (lo.ranks <= 1 || detail::program_available("mpirun"));
}

std::string lammps_table(const Potential& p, int points, double r_min_fraction) {
  if (!std::isfinite(p.range()) || p.core() > 0)
    throw InvalidArgument("lammps_table", "potential", p.spec(), "needs a finite range and no hard core");
  if (points < 2) throw InvalidArgument("lammps_table", "points", format_value(points), "must be ≥ 2");
  const double rc = p.range(), lo = r_min_fraction * rc;
  std::ostringstream o;
  o.precision(17);
  o << "# " << p.spec() << ": E = phi(r), F = -phi'(r) (ktc)\n\nKTC\nN " << points << " R " << num(lo) << ' ' << num(rc) << "\n\n";
  for (int i = 0; i < points; ++i) {
    const double r = i + 1 == points ? rc : lo + (rc - lo) * i / (points - 1);
    const double e = r < rc ? p.phi(r) : 0.0, f = r < rc ? -p.dphi(r) : 0.0;
    o << i + 1 << ' ' << r << ' ' << e << ' ' << f << '\n';
  }
  return o.str();
}

}  // namespace ktc
