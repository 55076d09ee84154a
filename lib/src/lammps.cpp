// The LAMMPS engine: see ktc/lammps.hpp.
#include <ktc/lammps.hpp>

#include <ktc/md_state.hpp>
#include <ktc/parallel.hpp>

#include "blocking.hpp"
#include "lattice.hpp"
#include "random.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace ktc {

namespace {

namespace fs = std::filesystem;
const double nan_value = std::numeric_limits<double>::quiet_NaN();

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// A working directory: the given one (kept) or a fresh temporary one (removed).
class WorkDir {
 public:
  WorkDir(const std::string& given, const std::string& sub) {
    if (!given.empty()) {
      path_ = fs::path(given) / sub;
      fs::create_directories(path_);
      return;
    }
    std::string tmpl = (fs::temp_directory_path() / "ktc-lammps-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw Error("lammps: cannot create a temporary directory");
    path_ = tmpl;
    owned_ = true;
  }
  ~WorkDir() {
    std::error_code ec;
    if (owned_) fs::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  fs::path operator/(const std::string& f) const { return path_ / f; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool owned_ = false;
};

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw Error("lammps: cannot write " + p.string());
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string log_tail(const fs::path& log) {
  std::ifstream in(log);
  std::string line, tail;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (std::size_t k = lines.size() > 8 ? lines.size() - 8 : 0; k < lines.size(); ++k) tail += "\n  " + lines[k];
  return tail;
}

void run_lammps(const WorkDir& dir, const LammpsOptions& lo) {
  const std::string mpi = lo.ranks > 1 ? "mpirun --allow-run-as-root -np " + std::to_string(lo.ranks) + " " : "";
  const std::string cmd = "cd " + quoted(dir.path().string()) + " && " + mpi + quoted(lo.executable) +
                          " -in in.ktc -log log.lammps -screen none > lmp.out 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw Error("lammps: `" + lo.executable + "` failed (status " + std::to_string(rc) + "):" + log_tail(dir / "log.lammps"));
}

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

/// The lines every deck starts with: units, box from the data file, the table, the list, velocities.
std::string deck_head(const Potential& p, const MdState& s, const LammpsOptions& lo) {
  std::ostringstream o;
  o << "units lj\ndimension " << p.dim() << "\natom_style atomic\nboundary p p p\nread_data start.data\n"
    << "pair_style table linear " << lo.table_points << "\npair_coeff 1 1 pot.table KTC " << num(p.range()) << "\n"
    << "neighbor " << num(s.skin * p.range()) << " bin\nneigh_modify every 1 delay 0 check yes\n"
    << "timestep " << num(s.dt) << "\nthermo 0\n"
    << "velocity all create " << num(s.temperature) << ' ' << (s.seed % 900000000 + 1) << " dist gaussian mom yes rot no\n";
  return o.str();
}

std::vector<std::vector<double>> numbers(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::vector<double>> out(1);
  for (double v; in >> v;) out[0].push_back(v);
  return out;
}

/// `fix ave/correlate` output: per window, the rows (index, lag, count, values...).
std::vector<std::vector<std::vector<double>>> read_correlate(const fs::path& f) {
  std::ifstream in(f);
  if (!in) throw Error("lammps: no correlation output " + f.string());
  std::vector<std::vector<std::vector<double>>> windows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<double> head = numbers(line)[0];
    if (head.size() != 2) throw Error("lammps: unexpected line in " + f.string() + ": " + line);
    std::vector<std::vector<double>> rows;
    for (long r = 0; r < static_cast<long>(head[1]) && std::getline(in, line); ++r) rows.push_back(numbers(line)[0]);
    if (head[0] > 0) windows.push_back(rows);  // LAMMPS also writes an empty window at step 0
  }
  return windows;
}

/// `fix ave/time` output: the rows (step, values...).
std::vector<std::vector<double>> read_ave_time(const fs::path& f) {
  std::ifstream in(f);
  if (!in) throw Error("lammps: no averages output " + f.string());
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(numbers(line)[0]);
  return rows;
}

void write_inputs(const WorkDir& dir, const Potential& p, const MdState& s, const LammpsOptions& lo, bool triclinic,
                  const std::string& deck) {
  write_file(dir / "pot.table", lammps_table(p, lo.table_points));
  write_file(dir / "start.data", data_file(p, s, triclinic));
  write_file(dir / "in.ktc", deck);
}

}  // namespace

bool lammps_available(const LammpsOptions& lo) {
  const std::string probe = "command -v " + quoted(lo.executable) + " > /dev/null 2>&1" +
                            (lo.ranks > 1 ? std::string(" && command -v mpirun > /dev/null 2>&1") : std::string());
  return std::system(probe.c_str()) == 0;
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

namespace {

std::string gk_deck(const Potential& p, const GreenKuboOptions& opt, const LammpsOptions& lo, long block, long nrep) {
  const MdState& s = opt.state;
  const int dim = p.dim();
  std::ostringstream o;
  o << deck_head(p, s, lo) << "fix eq all nve\nfix eqt all temp/rescale 1 " << num(s.temperature) << ' ' << num(s.temperature)
    << " 0 1.0\n";
  if (dim == 2) o << "fix 2d all enforce2d\n";
  o << "run " << s.equilibration << "\nreset_timestep 0\nunfix eqt\nunfix eq\nvelocity all scale " << num(s.temperature) << "\nfix nve all nve\n"
    << "compute ke all ke/atom\ncompute pe all pe/atom\ncompute st all stress/atom NULL virial\n"
    << "compute flux all heat/flux ke pe st\ncompute P all pressure thermo_temp\ncompute Pv all pressure NULL virial\n";
  const char* stress2[] = {"c_P[4]", "0.5*(c_P[1]-c_P[2])"};
  const char* stress3[] = {"c_P[4]", "c_P[5]", "c_P[6]", "0.5*(c_P[1]-c_P[2])", "0.5*(c_P[2]-c_P[3])"};
  const int ns = dim == 2 ? 2 : 5;
  std::string values;
  for (int k = 0; k < ns; ++k) {
    o << "variable s" << k << " equal " << (dim == 2 ? stress2[k] : stress3[k]) << "\n";
    values += " v_s" + std::to_string(k);
  }
  for (int k = 0; k < dim; ++k) {
    o << "variable j" << k << " equal c_flux[" << k + 1 << "]\n";
    values += " v_j" + std::to_string(k);
  }
  o << "fix cor all ave/correlate 1 " << nrep << ' ' << block << values << " type auto ave one file corr.dat\n"
    << "fix avg all ave/time 1 " << block << ' ' << block << " c_thermo_temp c_Pv file thermo.dat\n"
    << "run " << block * opt.blocks << "\n";
  return o.str();
}

/// One LAMMPS run's blocks: the normalised η and κ correlations, T and PV_pot/N per block.
struct LammpsBlocks {
  std::vector<double> t;
  std::vector<std::vector<double>> eta, kappa;
  std::vector<double> T, pv;
};

LammpsBlocks gk_blocks(const WorkDir& dir, const Potential& p, const MdState& s) {
  const int dim = p.dim(), ns = dim == 2 ? 2 : 5;
  double L[3];
  box_sides(s, dim, L);
  const double V = dim == 2 ? L[0] * L[1] : L[0] * L[1] * L[2], N = static_cast<double>(s.particles), k = s.boltzmann;
  const auto windows = read_correlate(dir / "corr.dat");
  const auto means = read_ave_time(dir / "thermo.dat");
  if (windows.empty() || means.size() < windows.size()) throw Error("lammps: fewer blocks than expected in " + dir.path().string());
  LammpsBlocks b;
  for (const auto& row : windows.front()) b.t.push_back(row[1] * s.dt);
  const double dof = (dim * N - dim) / (dim * N);  // LAMMPS' T counts D N − D degrees of freedom, ktc's D N
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const double T = means[w][1] * dof;
    std::vector<double> ce, ck;
    for (const auto& row : windows[w]) {
      double se = 0, sk = 0;
      for (int c = 0; c < ns; ++c) se += row[3 + static_cast<std::size_t>(c)];
      for (int c = 0; c < dim; ++c) sk += row[3 + static_cast<std::size_t>(ns + c)];
      ce.push_back(V / (k * T) * se / ns);
      ck.push_back(sk / (dim * V * k * T * T));
    }
    b.eta.push_back(ce), b.kappa.push_back(ck), b.T.push_back(T), b.pv.push_back(means[w][2] * V / N);
  }
  return b;
}


}  // namespace

GreenKuboResult lammps_green_kubo(const Potential& p, const GreenKuboOptions& opt, const LammpsOptions& lo) {
  GreenKuboOptions o = opt;
  o.diffusion = false;
  const long block = o.state.steps / o.blocks, nrep = static_cast<long>(std::ceil(o.t_max / o.state.dt)) + 1;
  if (block < nrep - 1 || block < 1)
    throw InvalidArgument("lammps_green_kubo", "opt.t_max", format_value(o.t_max), "is longer than a block");
  std::vector<LammpsBlocks> runs(static_cast<std::size_t>(o.runs));
  parallel_for(runs.size(), o.threads, [&](std::size_t r) {
    GreenKuboOptions ro = o;
    ro.state.seed += r;
    WorkDir dir(lo.workdir, "run" + std::to_string(r));
    write_inputs(dir, p, ro.state, lo, false, gk_deck(p, ro, lo, block, nrep));
    run_lammps(dir, lo);
    runs[r] = gk_blocks(dir, p, ro.state);
  });
  std::vector<std::vector<double>> eta, kappa;
  std::vector<double> T, pv;
  for (const auto& b : runs) {
    eta.insert(eta.end(), b.eta.begin(), b.eta.end());
    kappa.insert(kappa.end(), b.kappa.begin(), b.kappa.end());
    T.insert(T.end(), b.T.begin(), b.T.end());
    pv.insert(pv.end(), b.pv.begin(), b.pv.end());
  }
  GreenKuboResult res;
  res.density = o.state.density, res.particles = o.state.particles;
  summarise_blocks(runs.front().t, eta, kappa, T, pv, o.t_cut, res);
  res.D.value = res.D.error = res.D_msd.value = res.D_msd.error = nan_value;
  res.energy_drift = nan_value;
  res.steps = (o.state.equilibration + block * o.blocks) * o.runs;
  return res;
}

namespace {

std::string shear_deck(const Potential& p, const SllodOptions& opt, const LammpsOptions& lo, long per, long nfine) {
  const MdState& s = opt.state;
  double L[3];
  box_sides(s, p.dim(), L);
  std::ostringstream o;
  o << deck_head(p, s, lo) << "velocity all ramp vx 0.0 " << num(opt.rate * L[1]) << " y 0.0 " << num(L[1]) << " sum yes units box\n"
    << "compute tdef all temp/deform\nfix nvt all nvt temp " << num(s.temperature) << ' ' << num(s.temperature) << ' '
    << num(100 * s.dt) << "\nfix_modify nvt temp tdef\nfix def all deform 1 xy erate " << num(opt.rate) << " remap v flip yes\n";
  if (p.dim() == 2) o << "fix 2d all enforce2d\n";
  o << "compute P all pressure tdef\ncompute Pv all pressure NULL virial\n"
    << "variable pxy equal c_P[4]\nvariable n1 equal c_P[1]-c_P[2]\nvariable n2 equal c_P[2]-c_P[3]\n"
    << "run " << s.equilibration << "\nreset_timestep 0\nfix avg all ave/time 1 " << per << ' ' << per << " v_pxy v_n1 v_n2 c_tdef c_Pv file shear.dat\n"
    << "run " << per * nfine << "\n";
  return o.str();
}

}  // namespace

SllodResult lammps_shear(const Potential& p, const SllodOptions& opt, const LammpsOptions& lo) {
  if (!(opt.rate > 0)) throw InvalidArgument("lammps_shear", "opt.rate", format_value(opt.rate), "must be > 0");
  if (opt.blocks < 2 || opt.state.steps < opt.blocks)
    throw InvalidArgument("lammps_shear", "opt.blocks", format_value(opt.blocks), "must be ≥ 2 and ≤ steps");
  const long nfine = detail::fine_blocks(opt.state.steps, opt.blocks), per = opt.state.steps / nfine;
  WorkDir dir(lo.workdir, "shear");
  write_inputs(dir, p, opt.state, lo, true, shear_deck(p, opt, lo, per, nfine));
  run_lammps(dir, lo);
  const auto rows = read_ave_time(dir / "shear.dat");
  if (rows.size() < static_cast<std::size_t>(nfine)) throw Error("lammps: fewer blocks than expected in " + dir.path().string());
  std::vector<double> pxy, n1, n2, T, pv;
  double L[3];
  box_sides(opt.state, p.dim(), L);
  const double V = p.dim() == 2 ? L[0] * L[1] : L[0] * L[1] * L[2];
  const double N = static_cast<double>(opt.state.particles), D = p.dim(), dof = (D * N - D) / (D * N);
  for (const auto& r : rows)
    pxy.push_back(r[1]), n1.push_back(r[2]), n2.push_back(r[3]), T.push_back(r[4] * dof), pv.push_back(r[5] * V / N);
  const auto bs = [&](const std::vector<double>& v) { return detail::block_stats(v, opt.blocks); };
  const detail::BlockStats a = bs(pxy), b = bs(n1), c = bs(n2), t = bs(T), q = bs(pv);
  SllodResult r;
  r.density = opt.state.density, r.rate = opt.rate, r.particles = opt.state.particles, r.temperature = t.mean;
  r.P_xy = a.mean, r.P_xy_err = a.stderr_, r.eta = -a.mean / opt.rate, r.eta_err = a.stderr_ / opt.rate;
  r.N1 = b.mean, r.N1_err = b.stderr_;
  r.N2 = p.dim() == 3 ? c.mean : nan_value, r.N2_err = p.dim() == 3 ? c.stderr_ : nan_value;
  r.PV_pot = q.mean, r.PV_pot_err = q.stderr_, r.momentum = nan_value;
  r.steps = opt.state.equilibration + per * nfine;
  for (double x : {r.P_xy, r.temperature})
    if (!std::isfinite(x)) r.status = Status::degenerate;
  return r;
}

namespace {

/// Müller-Plathe in LAMMPS: `fix thermal/conductivity` (the hottest particle of the lowest layer
/// and the coldest of the middle one swap velocities every `swap` steps, as the native engine),
/// the layer temperatures by `fix ave/chunk ... temp` (every step, one output per block) and the
/// energy moved by `fix ave/time` on the fix's cumulative scalar, read at each block's end (its
/// value at the start of production goes to moved0.dat).
std::string heat_deck(const Potential& p, const HeatFlowOptions& opt, const LammpsOptions& lo, long transient, long per,
                      long nfine) {
  const MdState& s = opt.state;
  std::ostringstream o;
  o << deck_head(p, s, lo) << "fix nvt all nvt temp " << num(s.temperature) << ' ' << num(s.temperature) << ' '
    << num(100 * s.dt) << "\n";
  if (p.dim() == 2) o << "fix 2d all enforce2d\n";
  o << "run " << s.equilibration << "\nunfix nvt\nvelocity all scale " << num(s.temperature) << "\nfix nve all nve\n";
  if (p.dim() == 2) o << "unfix 2d\nfix 2d all enforce2d\n";
  o << "reset_timestep 0\nfix mp all thermal/conductivity " << opt.swap_every << " x " << opt.slabs << " swap 1\n"
    << "run " << transient << "\nprint \"$(f_mp:%.17g)\" file moved0.dat\n"
    << "compute layers all chunk/atom bin/1d x lower " << num(1.0 / opt.slabs) << " units reduced\n"
    << "fix prof all ave/chunk 1 " << per << ' ' << per << " layers temp file profile.dat format \" %.17g\"\n"
    << "fix moved all ave/time " << per << " 1 " << per << " f_mp file moved.dat format \" %.17g\"\n"
    << "run " << per * nfine << "\n";
  return o.str();
}

/// `fix ave/chunk` output after timestep `after`: per block, the rows (chunk, coordinate, count,
/// temperature).
std::vector<std::vector<std::vector<double>>> read_chunks(const fs::path& f, long after) {
  std::ifstream in(f);
  if (!in) throw Error("lammps: no layer profile " + f.string());
  std::vector<std::vector<std::vector<double>>> blocks;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<double> head = numbers(line)[0];
    if (head.size() != 3) throw Error("lammps: unexpected line in " + f.string() + ": " + line);
    std::vector<std::vector<double>> rows;
    for (long r = 0; r < static_cast<long>(head[1]) && std::getline(in, line); ++r) rows.push_back(numbers(line)[0]);
    if (head[0] > static_cast<double>(after)) blocks.push_back(rows);
  }
  return blocks;
}

double read_number(const fs::path& f) {
  std::ifstream in(f);
  double x = nan_value;
  if (!(in >> x)) throw Error("lammps: no number in " + f.string());
  return x;
}

}  // namespace

HeatFlowResult lammps_heat_flow(const Potential& p, const HeatFlowOptions& opt, const LammpsOptions& lo) {
  validate_heat_flow(opt);
  const MdState& s = opt.state;
  // Fix thermal/conductivity's value may be read only on multiples of its period: the transient and
  // the blocks are whole numbers of exchanges.
  const long transient = std::max(1L, s.steps / 5 / opt.swap_every) * opt.swap_every;
  const long swaps = (s.steps - transient) / opt.swap_every, nfine = detail::fine_blocks(swaps, opt.blocks);
  const long per = swaps / nfine * opt.swap_every;
  WorkDir dir(lo.workdir, "heat");
  write_inputs(dir, p, s, lo, false, heat_deck(p, opt, lo, transient, per, nfine));
  run_lammps(dir, lo);
  // Production starts at timestep `transient` (reset to 0 before it); LAMMPS may also write a row there.
  const auto prof = read_chunks(dir / "profile.dat", transient);
  std::vector<std::vector<double>> moved;
  for (const auto& row : read_ave_time(dir / "moved.dat"))
    if (row.size() == 2 && row[0] > static_cast<double>(transient)) moved.push_back(row);
  if (prof.size() < static_cast<std::size_t>(nfine) || moved.size() < static_cast<std::size_t>(nfine))
    throw Error("lammps: fewer blocks than expected in " + dir.path().string());
  const double dk = p.dim() * s.boltzmann;
  std::vector<HeatBlock> blocks;
  double before = read_number(dir / "moved0.dat");
  for (long b = 0; b < nfine; ++b) {
    const auto& rows = prof[static_cast<std::size_t>(b)];
    if (rows.size() != static_cast<std::size_t>(opt.slabs))
      throw Error("lammps: the profile has " + std::to_string(rows.size()) + " layers, not " + std::to_string(opt.slabs));
    HeatBlock h(opt.slabs);
    for (std::size_t l = 0; l < rows.size(); ++l) h.count[l] = rows[l][2], h.mv2[l] = rows[l][3] * dk * rows[l][2];
    const double after = moved[static_cast<std::size_t>(b)][1];
    h.moved = after - before, before = after;
    blocks.push_back(h);
  }
  double L[3];
  box_sides(s, p.dim(), L);
  const double area = p.dim() == 2 ? L[1] : L[1] * L[2];
  HeatFlowResult r;
  summarise_heat_blocks(blocks, opt, p.dim(), L[0], area, static_cast<double>(per) * s.dt, r);
  r.swaps = (transient + per * nfine) / opt.swap_every;
  r.steps = s.equilibration + transient + per * nfine;
  r.energy_drift = nan_value;
  return r;
}

}  // namespace ktc
