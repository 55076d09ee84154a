// The LAMMPS engine: see ktc/md/lammps/lammps.hpp. LAMMPS is run as an untrusted program
// (docs/md_transport.md, "LAMMPS as an untrusted program"): the process side is md/subprocess.hpp,
// the reading of its output files below checks every row, every column and every block.
#include <ktc/md/lammps/lammps.hpp>

#include <ktc/md/state.hpp>
#include <ktc/core/parallel.hpp>

#include "core/blocking.hpp"
#include "md/lattice.hpp"
#include "core/random.hpp"
#include "md/lammps/subprocess.hpp"

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace ktc {

namespace {

namespace fs = std::filesystem;

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// The files ktc writes into a work directory or reads back from it — the only ones it removes.
namespace file {
constexpr const char* deck = "in.ktc";
constexpr const char* data = "start.data";
constexpr const char* table = "pot.table";
constexpr const char* log = "log.lammps";
constexpr const char* screen = "lmp.out";  ///< lmp's stdout and stderr
constexpr const char* corr = "corr.dat";
constexpr const char* thermo = "thermo.dat";
constexpr const char* shear = "shear.dat";
constexpr const char* moved0 = "moved0.dat";
constexpr const char* moved = "moved.dat";
constexpr const char* profile = "profile.dat";
constexpr const char* const all[] = {deck, data, table, log, screen, corr, thermo, shear, moved0, moved, profile};
}  // namespace file

/// A working directory: the given one (kept) or a fresh temporary one (removed).
class WorkDir {
 public:
  WorkDir(const std::string& given, const std::string& sub) {
    if (!given.empty()) {
      path_ = fs::path(given) / sub;
      std::error_code ec;
      fs::create_directories(path_, ec);
      if (ec || !fs::is_directory(path_))
        throw Error("lammps: cannot create the work directory " + path_.string() + (ec ? ": " + ec.message() : ""));
      return;
    }
    std::string tmpl = (fs::temp_directory_path() / "ktc-lammps-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw Error("lammps: cannot create a temporary directory " + tmpl);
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
  out.close();
  if (!out) throw Error("lammps: cannot write " + p.string());
}

/// Removes ktc's own files (file::all) left in the directory by an earlier run, so that nothing
/// read after this run can be that run's; any other file stays.
void clear_own_files(const WorkDir& dir) {
  for (const char* name : file::all) {
    std::error_code ec;
    fs::remove(dir / name, ec);
    if (ec) throw Error("lammps: " + (dir / name).string() + ": cannot remove the previous run's file: " + ec.message());
  }
}

// ---- running lmp ---------------------------------------------------------------------------

/// Text from another program made safe for a one-line message: control bytes as '?', at most `max`.
std::string printable(const std::string& s, std::size_t max = 160) {
  std::string out;
  for (char c : s.substr(0, max)) out += static_cast<unsigned char>(c) < 32 || c == 127 ? '?' : c;
  return s.size() > max ? out + "..." : out;
}

/// The last three non-empty lines of log.lammps and of lmp.out (from their last 4 KiB), on one
/// line: "; the end of log.lammps: a | b | c".
std::string log_tail(const WorkDir& dir) {
  std::string tail;
  for (const char* name : {file::log, file::screen}) {
    std::ifstream in(dir / name, std::ios::binary | std::ios::ate);
    if (!in) continue;
    const std::streamoff size = in.tellg(), from = size > 4096 ? size - 4096 : 0;
    in.seekg(from);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
    if (lines.empty()) continue;
    tail += std::string("; the end of ") + name + ":";
    for (std::size_t k = lines.size() > 3 ? lines.size() - 3 : 0; k < lines.size(); ++k)
      tail += (tail.back() == ':' ? " " : " | ") + printable(lines[k]);
  }
  return tail.empty() ? "; log.lammps and lmp.out are empty or missing" : tail;
}

/// `lmp -in in.ktc -log log.lammps -screen none`, under `mpirun ... -np R` for R > 1 ranks, as
/// an argument vector (no shell); a relative path to lmp made absolute (lmp starts in the work dir).
std::vector<std::string> lmp_argv(const LammpsOptions& lo) {
  std::string exe = lo.executable;
  if (exe.find('/') != std::string::npos) exe = fs::absolute(exe).string();
  std::vector<std::string> argv;
  if (lo.ranks > 1) argv = {"mpirun", "--allow-run-as-root", "-np", std::to_string(lo.ranks)};
  argv.insert(argv.end(), {exe, "-in", file::deck, "-log", file::log, "-screen", "none"});
  return argv;
}

/// Runs LAMMPS on the deck in `dir` (md/subprocess.hpp: no shell, its own process group, lo.timeout,
/// stopped on an interrupt or when lo.cancel or `cancel` is set) and checks that it exited with status 0 and
/// wrote every file of `outputs`; throws Error saying how it ended, with the end of its logs.
void run_lammps(const WorkDir& dir, const LammpsOptions& lo, std::initializer_list<const char*> outputs,
                const std::atomic<bool>* cancel = nullptr) {
  detail::ProgramRun run;
  run.argv = lmp_argv(lo);
  run.workdir = dir.path().string();
  run.output = file::screen;
  run.timeout = lo.timeout, run.grace = lo.kill_grace, run.cancel = {lo.cancel, cancel};
  const detail::ProgramEnd end = detail::run_program(run);
  const std::string who = "lammps: `" + lo.executable + "`" + (lo.ranks > 1 ? " (under mpirun)" : "");
  if (!end.ok()) throw Error(who + " " + detail::describe(end, run) + log_tail(dir));
  for (const char* name : outputs)
    if (!fs::is_regular_file(dir / name))
      throw Error("lammps: " + (dir / name).string() + ": not written (`" + lo.executable + "` exited with status 0)" + log_tail(dir));
}

// ---- reading LAMMPS' output: every row, every column, every block ------------------------------

[[noreturn]] void fail_at(const fs::path& f, long line, const std::string& what) {
  throw Error("lammps: " + f.string() + ": " + what + " (line " + std::to_string(line) + ")");
}

/// A whole field as a finite number: "1.2abc", "nan", "inf", "1e400" and "" are not numbers.
bool parse_finite(const std::string& field, double& x) {
  const char* b = field.data();
  const char* e = b + field.size();
  const auto [end, ec] = std::from_chars(b, e, x);
  return ec == std::errc() && end == e && std::isfinite(x);
}

/// A LAMMPS output file, read line by line; every error names the file and the line.
class OutputFile {
 public:
  explicit OutputFile(const fs::path& f) : path_(f), in_(f, std::ios::binary) {
    if (!in_) throw Error("lammps: " + f.string() + ": cannot be read");
  }
  /// The numbers of the next line that is not a comment ('#'); false at the end of the file.
  bool next(std::vector<double>& fields) {
    std::string line;
    while (read_line(line)) {
      if (line[0] == '#') continue;
      fields.clear();
      std::istringstream words(line);
      for (std::string w; words >> w;) {
        double x;
        if (!parse_finite(w, x)) fail("\"" + printable(w, 40) + "\" is not a finite number");
        fields.push_back(x);
      }
      if (fields.empty()) fail("an empty line");
      return true;
    }
    return false;
  }
  /// A field that must be a whole number ≥ 0 (a timestep, a count).
  long whole(double x, const char* what) const {
    if (!(x >= 0 && x < 9e15 && x == std::floor(x))) fail(std::string(what) + " " + format_value(x) + " is not a whole number ≥ 0");
    return static_cast<long>(x);
  }
  [[noreturn]] void fail(const std::string& what) const { fail_at(path_, line_, what); }
  const fs::path& path() const { return path_; }
  long line() const { return line_; }

 private:
  static constexpr std::size_t max_line = 1 << 16;
  /// The next line; a last line without its newline is a cut write, an error.
  bool read_line(std::string& s) {
    s.clear();
    std::streambuf& b = *in_.rdbuf();
    for (;;) {
      const auto c = b.sbumpc();
      if (c == std::char_traits<char>::eof()) {
        if (s.empty()) return false;
        fail_at(path_, line_ + 1, "the last line has no end (a cut write?)");
      }
      if (c == '\n') {
        ++line_;
        return true;
      }
      if (s.size() == max_line) fail_at(path_, line_ + 1, "a line longer than " + std::to_string(max_line) + " characters");
      s.push_back(static_cast<char>(c));
    }
  }
  fs::path path_;
  std::ifstream in_;
  long line_ = 0;
};

/// One output block: a row of `fix ave/time` (its values after the timestep) or one window of
/// `fix ave/correlate` / `fix ave/chunk` (its rows, index first); its timestep and first line.
struct Block {
  long step = 0, line = 0;
  std::vector<std::vector<double>> rows;
};

/// The blocks of one output file and its length in lines.
struct Output {
  fs::path path;
  long lines = 0;
  std::vector<Block> blocks;
};

/// `fix ave/time` output: every row the timestep and exactly `values` numbers.
Output read_time_averages(const fs::path& f, std::size_t values) {
  OutputFile in(f);
  Output out{f, 0, {}};
  for (std::vector<double> v; in.next(v);) {
    if (v.size() != values + 1) in.fail(std::to_string(v.size()) + " columns, expected " + std::to_string(values + 1));
    out.blocks.push_back({in.whole(v[0], "the timestep"), in.line(), {std::vector<double>(v.begin() + 1, v.end())}});
  }
  out.lines = in.line();
  return out;
}

/// The shape of a windowed output: `fix ave/correlate` (header "timestep rows") or `fix
/// ave/chunk` (header "timestep chunks total-count"), each header followed by exactly `rows` rows.
struct WindowLayout {
  std::size_t header_fields;  ///< 2 (ave/correlate) or 3 (ave/chunk)
  long rows;                  ///< the lags (ave/correlate: Nrepeat) or the layers (ave/chunk)
  std::size_t columns;        ///< numbers per row, the first the row's index 1 … rows
  bool lag_column;            ///< the second is the lag in steps, index − 1 (ave/correlate, Nevery 1)
};

Output read_windows(const fs::path& f, const WindowLayout& w) {
  OutputFile in(f);
  Output out{f, 0, {}};
  for (std::vector<double> v; in.next(v);) {
    if (v.size() != w.header_fields)
      in.fail(std::to_string(v.size()) + " numbers where a window header of " + std::to_string(w.header_fields) + " was expected");
    Block b{in.whole(v[0], "the timestep"), in.line(), {}};
    if (const long n = in.whole(v[1], "the row count"); n != w.rows)
      in.fail("the window header says " + std::to_string(n) + " rows, expected " + std::to_string(w.rows));
    for (long r = 0; r < w.rows; ++r) {
      if (!in.next(v))
        in.fail("the file ends after " + std::to_string(r) + " of the " + std::to_string(w.rows) + " rows the header at line " +
                std::to_string(b.line) + " announces");
      if (v.size() != w.columns) in.fail(std::to_string(v.size()) + " columns, expected " + std::to_string(w.columns));
      if (v[0] != static_cast<double>(r + 1)) in.fail("row index " + format_value(v[0]) + ", expected " + std::to_string(r + 1));
      if (w.lag_column && v[1] != static_cast<double>(r)) in.fail("lag " + format_value(v[1]) + ", expected " + std::to_string(r));
      b.rows.push_back(v);
    }
    out.blocks.push_back(std::move(b));
  }
  out.lines = in.line();
  return out;
}

/// The `count` production blocks of an output: timesteps first + k·period for k = 1 … count, in
/// order. A block at `first` itself is passed over (LAMMPS writes one when a run starts on a
/// multiple of the output period); any other timestep, a missing block or one too many is an error.
std::vector<Block> production(const Output& o, long first, long period, long count) {
  std::vector<Block> out;
  std::size_t k = !o.blocks.empty() && o.blocks[0].step == first ? 1 : 0;
  for (; k < o.blocks.size(); ++k) {
    const Block& b = o.blocks[k];
    const long expected = first + period * static_cast<long>(out.size() + 1);
    if (static_cast<long>(out.size()) == count)
      fail_at(o.path, b.line, "a block at timestep " + std::to_string(b.step) + " after the last expected one (" +
                                  std::to_string(first + period * count) + ")");
    if (b.step != expected) fail_at(o.path, b.line, "timestep " + std::to_string(b.step) + ", expected " + std::to_string(expected));
    out.push_back(b);
  }
  if (static_cast<long>(out.size()) < count)
    fail_at(o.path, o.lines, "the file ends after " + std::to_string(out.size()) + " of the " + std::to_string(count) +
                                 " blocks expected (the last at timestep " + std::to_string(first + period * count) + ")");
  return out;
}

/// A file of exactly one number on one line (`print ... file`).
double read_single_number(const fs::path& f) {
  OutputFile in(f);
  std::vector<double> v;
  if (!in.next(v)) in.fail("no number");
  if (v.size() != 1) in.fail(std::to_string(v.size()) + " numbers, expected one");
  const double x = v[0];
  if (in.next(v)) in.fail("more than the one number expected");
  return x;
}

// ---- decks -------------------------------------------------------------------------------------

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

}  // namespace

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
  o << "fix cor all ave/correlate 1 " << nrep << ' ' << block << values << " type auto ave one file " << file::corr << "\n"
    << "fix avg all ave/time 1 " << block << ' ' << block << " c_thermo_temp c_Pv file " << file::thermo << "\n"
    << "run " << block * opt.blocks << "\n";
  return o.str();
}

/// One LAMMPS run's blocks: the normalised η and κ correlations, T and PV_pot/N per block.
/// The blocks of a Green–Kubo run: `blocks` windows of ave/correlate (nrep lags of the ns stress
/// and dim heat-flux channels) and of ave/time (T, P_virial), one every `block` steps.
GreenKuboBlocks gk_blocks(const WorkDir& dir, const Potential& p, const MdState& s, long block, long nrep, int blocks) {
  const int dim = p.dim(), ns = dim == 2 ? 2 : 5;
  double L[3];
  box_sides(s, dim, L);
  const double V = dim == 2 ? L[0] * L[1] : L[0] * L[1] * L[2], N = static_cast<double>(s.particles), k = s.boltzmann;
  const Output corr = read_windows(dir / file::corr, {2, nrep, static_cast<std::size_t>(3 + ns + dim), true});
  const Output thermo = read_time_averages(dir / file::thermo, 2);
  const std::vector<Block> windows = production(corr, 0, block, blocks), means = production(thermo, 0, block, blocks);
  GreenKuboBlocks b;
  for (long r = 0; r < nrep; ++r) b.t.push_back(static_cast<double>(r) * s.dt);
  const double dof = (dim * N - dim) / (dim * N);  // LAMMPS' T counts D N − D degrees of freedom, ktc's D N
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const std::vector<double>& mean = means[w].rows[0];
    if (!(mean[0] > 0)) fail_at(thermo.path, means[w].line, "temperature " + format_value(mean[0]) + " is not > 0");
    const double T = mean[0] * dof;
    std::vector<double> ce, ck;
    for (const auto& row : windows[w].rows) {
      double se = 0, sk = 0;
      for (int c = 0; c < ns; ++c) se += row[3 + static_cast<std::size_t>(c)];
      for (int c = 0; c < dim; ++c) sk += row[3 + static_cast<std::size_t>(ns + c)];
      ce.push_back(V / (k * T) * se / ns);
      ck.push_back(sk / (dim * V * k * T * T));
    }
    b.eta.push_back(ce), b.kappa.push_back(ck), b.T.push_back(T), b.pv_pot.push_back(mean[1] * V / N);
  }
  return b;
}

/// The checks of lammps_green_kubo beyond validate(LammpsOptions): the state, runs, blocks, t_max.
void validate_gk(const char* fn, const GreenKuboOptions& o) {
  validate(fn, o.state);
  if (o.runs < 1) throw InvalidArgument(fn, "opt.runs", format_value(o.runs), "must be ≥ 1");
  if (o.blocks < 1) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 1");
  if (o.runs * o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "runs × blocks must be ≥ 2 for an error");
  require_positive(fn, "opt.t_max", o.t_max);
}

}  // namespace

namespace {

/// The LAMMPS engine runs its stated length: a target error is the native engine's.
void refuse_target(const char* fn, const TargetRequest& t) {
  if (t.error != 0)
    throw InvalidArgument(fn, "opt.target.error", format_value(t.error),
                          "a target error is for the native engine only (LAMMPS runs its stated length)");
}

}  // namespace

GreenKuboResult lammps_green_kubo(const Potential& p, const GreenKuboOptions& opt, const LammpsOptions& lo) {
  const char* fn = "lammps_green_kubo";
  validate(fn, lo);
  validate_gk(fn, opt);
  refuse_target(fn, opt.target);
  GreenKuboOptions o = opt;
  o.diffusion = false;
  const long block = detail::covering_block_length(o.state.steps, o.blocks), nrep = static_cast<long>(std::ceil(o.t_max / o.state.dt)) + 1;
  if (block < nrep - 1 || block < 1)
    throw InvalidArgument(fn, "opt.t_max", format_value(o.t_max), "is longer than a block");
  std::vector<GreenKuboBlocks> runs(static_cast<std::size_t>(o.runs));
  // One run failed: the loop's stop flag stops the others (their lmp too) and starts no more.
  parallel_for(runs.size(), o.threads, [&](std::size_t r, const std::atomic<bool>& failed) {
    GreenKuboOptions ro = o;
    ro.state.seed += r;
    WorkDir dir(lo.workdir, "run" + std::to_string(r));
    write_inputs(dir, p, ro.state, lo, false, gk_deck(p, ro, lo, block, nrep));
    run_lammps(dir, lo, {file::corr, file::thermo}, &failed);
    runs[r] = gk_blocks(dir, p, ro.state, block, nrep, o.blocks);
  });
  GreenKuboBlocks all;
  for (const GreenKuboBlocks& b : runs) all.append(b);
  GreenKuboResult res;
  res.density = o.state.density, res.particles = o.state.particles;
  summarise_blocks(all, o.t_cut, gk_tail(p.dim()), res);  // D, D_msd, the drift: not measured
  res.run.steps = (o.state.equilibration + block * o.blocks) * o.runs;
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
    << "run " << s.equilibration << "\nreset_timestep 0\nfix avg all ave/time 1 " << per << ' ' << per
    << " v_pxy v_n1 v_n2 c_tdef c_Pv file " << file::shear << "\n"
    << "run " << per * nfine << "\n";
  return o.str();
}

}  // namespace

SllodResult lammps_shear(const Potential& p, const SllodOptions& opt, const LammpsOptions& lo) {
  const char* fn = "lammps_shear";
  validate(fn, lo);
  validate(fn, opt.state);
  refuse_target(fn, opt.target);
  if (!(opt.rate > 0)) throw InvalidArgument(fn, "opt.rate", format_value(opt.rate), "must be > 0");
  if (opt.blocks < 2 || opt.state.steps < opt.blocks)
    throw InvalidArgument(fn, "opt.blocks", format_value(opt.blocks), "must be ≥ 2 and ≤ steps");
  // Whole fine blocks covering the steps asked, as the native engine's (md/sllod.cpp).
  const detail::FineBlocks fine = detail::covering_blocks(opt.state.steps, opt.blocks);
  const long nfine = fine.count, per = fine.per;
  WorkDir dir(lo.workdir, "shear");
  write_inputs(dir, p, opt.state, lo, true, shear_deck(p, opt, lo, per, nfine));
  run_lammps(dir, lo, {file::shear});
  // Production starts at timestep 0; with per = 1 LAMMPS also writes the start's sample there.
  const Output out = read_time_averages(dir / file::shear, 5);
  const std::vector<Block> rows = production(out, 0, per, nfine);
  std::vector<double> pxy, n1, n2, T, pv;
  double L[3];
  box_sides(opt.state, p.dim(), L);
  const double V = p.dim() == 2 ? L[0] * L[1] : L[0] * L[1] * L[2];
  const double N = static_cast<double>(opt.state.particles), D = p.dim(), dof = (D * N - D) / (D * N);
  for (const Block& b : rows) {
    const std::vector<double>& r = b.rows[0];
    if (!(r[3] > 0)) fail_at(out.path, b.line, "temperature " + format_value(r[3]) + " is not > 0");
    pxy.push_back(r[0]), n1.push_back(r[1]), n2.push_back(r[2]), T.push_back(r[3] * dof), pv.push_back(r[4] * V / N);
  }
  const auto bs = [&](const std::vector<double>& v) { return detail::block_stats(v, opt.blocks); };
  const detail::BlockStats a = bs(pxy), b = bs(n1), c = bs(n2), t = bs(T), q = bs(pv);
  SllodResult r;
  r.density = opt.state.density, r.rate = opt.rate, r.particles = opt.state.particles, r.run.temperature = t.mean;
  r.P_xy = a.mean, r.P_xy_error = a.stderr_, r.eta = -a.mean / opt.rate, r.eta_error = a.stderr_ / opt.rate;
  r.N1 = b.mean, r.N1_error = b.stderr_;
  r.N2 = p.dim() == 3 ? c.mean : not_measured, r.N2_error = p.dim() == 3 ? c.stderr_ : not_measured;
  r.PV_pot = q.mean, r.PV_pot_error = q.stderr_;  // the momentum: not measured
  r.run.steps = opt.state.equilibration + per * nfine;
  for (double x : {r.P_xy, r.run.temperature, r.PV_pot})
    if (!std::isfinite(x)) r.run.status = Status::degenerate;
  r.run.status = check_error(r.run.status, r.eta, r.eta_error);  // as the native engine (md/sllod.cpp)
  return r;
}

namespace {

/// Müller-Plathe in LAMMPS: `fix thermal/conductivity` (the hottest particle of the lowest layer
/// and the coldest of the middle one swap velocities every `swap` steps, as the native engine),
/// the layer temperatures by `fix ave/chunk ... temp` (every step, one output per block) and the
/// energy moved by `fix ave/time` on the fix's cumulative scalar, read at each block's end (its
/// value at the start of production goes to moved0.dat). The production starts at timestep 0 again:
/// LAMMPS writes on multiples of a block's length, which the transient need not be (the transient
/// is a whole number of exchanges, so the exchanges keep their phase).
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
    << "run " << transient << "\nprint \"$(f_mp:%.17g)\" file " << file::moved0 << "\nreset_timestep 0\n"
    << "compute layers all chunk/atom bin/1d x lower " << num(1.0 / opt.slabs) << " units reduced\n"
    << "fix prof all ave/chunk 1 " << per << ' ' << per << " layers temp file " << file::profile << " format \" %.17g\"\n"
    << "fix moved all ave/time " << per << " 1 " << per << " f_mp file " << file::moved << " format \" %.17g\"\n"
    << "run " << per * nfine << "\n";
  return o.str();
}

/// The heat-flow blocks: per block the layer counts and temperatures (ave/chunk rows: layer,
/// coordinate, count, temperature) and the energy moved since the previous block.
std::vector<HeatBlock> heat_blocks(const WorkDir& dir, const HeatFlowOptions& opt, int dim, long per, long nfine) {
  // Production starts at timestep 0 (reset after the transient); LAMMPS may also write a row there.
  const Output prof_out = read_windows(dir / file::profile, {3, opt.slabs, 4, false});
  const Output moved_out = read_time_averages(dir / file::moved, 1);
  const std::vector<Block> prof = production(prof_out, 0, per, nfine), moved = production(moved_out, 0, per, nfine);
  const double dk = dim * opt.state.boltzmann;
  std::vector<HeatBlock> blocks;
  double before = read_single_number(dir / file::moved0);
  for (std::size_t b = 0; b < prof.size(); ++b) {
    HeatBlock h(opt.slabs);
    for (std::size_t l = 0; l < prof[b].rows.size(); ++l) {
      const std::vector<double>& row = prof[b].rows[l];
      if (!(row[2] >= 0 && row[3] >= 0))
        fail_at(prof_out.path, prof[b].line + static_cast<long>(l) + 1, "a negative count or temperature in layer " + std::to_string(l + 1));
      h.count[l] = row[2], h.mv2[l] = row[3] * dk * row[2];
    }
    const double after = moved[b].rows[0][0];
    h.moved = after - before, before = after;
    blocks.push_back(h);
  }
  return blocks;
}

}  // namespace

HeatFlowResult lammps_heat_flow(const Potential& p, const HeatFlowOptions& opt, const LammpsOptions& lo) {
  validate("lammps_heat_flow", lo);
  validate_heat_flow(opt);
  refuse_target("lammps_heat_flow", opt.target);
  const MdState& s = opt.state;
  // Fix thermal/conductivity's value may be read only on multiples of its period: the transient and
  // the blocks are whole numbers of exchanges, the blocks covering the rest of the steps asked.
  const long transient = std::max(1L, s.steps / 5 / opt.swap_every) * opt.swap_every;
  const long swaps = detail::covering_block_length(s.steps - transient, opt.swap_every);
  const detail::FineBlocks fine = detail::covering_blocks(swaps, opt.blocks);
  const long nfine = fine.count, per = fine.per * opt.swap_every;
  WorkDir dir(lo.workdir, "heat");
  write_inputs(dir, p, s, lo, false, heat_deck(p, opt, lo, transient, per, nfine));
  run_lammps(dir, lo, {file::moved0, file::profile, file::moved});
  const std::vector<HeatBlock> blocks = heat_blocks(dir, opt, p.dim(), per, nfine);
  double L[3];
  box_sides(s, p.dim(), L);
  const double area = p.dim() == 2 ? L[1] : L[1] * L[2];
  HeatFlowResult r;
  summarise_heat_blocks(blocks, opt, p.dim(), L[0], area, static_cast<double>(per) * s.dt, r);
  r.swaps = (transient + per * nfine) / opt.swap_every;
  r.run.steps = s.equilibration + transient + per * nfine;  // the energy drift: not measured
  return r;
}

}  // namespace ktc
