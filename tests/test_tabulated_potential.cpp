// Tabulated potentials: a table of Lucy's φ reproduces Lucy's φ, φ′ and η(T) within the stated
// interpolation error; the file form parses; bad tables are refused.
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/tabulated_potential.hpp>

#include <catch2/catch.hpp>

#include "spec_error.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace ktc;

namespace {

void lucy_table(int n, std::vector<double>& r, std::vector<double>& phi, bool uniform = true) {
  const Lucy lucy(2, 1);
  r.clear(), phi.clear();
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / (n - 1);
    r.push_back(uniform ? u : u * u * (3 - 2 * u));  // smoothstep spacing: non-uniform
    phi.push_back(lucy.phi(r.back()));
  }
  phi.back() = 0;
}

}  // namespace

TEST_CASE("tabulated potential: Lucy's table reproduces phi, phi' and eta(T) within its stated error", "[tabulated]") {
  const Lucy lucy(2, 1);
  for (bool uniform : {true, false}) {
    std::vector<double> r, phi;
    lucy_table(401, r, phi, uniform);
    TabulatedPotentialInfo info;
    const Potential t = tabulated_potential(r, phi, 2, &info);
    INFO("uniform " << uniform << ", stated error " << info.interpolation_error);
    CHECK(info.uniform == uniform);
    CHECK(info.interpolation_error > 0);
    CHECK(info.interpolation_error < 1e-7);
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) worst = std::max(worst, std::abs(t.phi(k / 1000.0) - lucy.phi(k / 1000.0)));
    CHECK(worst <= info.interpolation_error);  // a bound (Lucy, a quartic, is fitted exactly by the series)
    CHECK(info.chebyshev_degree >= 4);
    CHECK(t.dphi(0.5) == Approx(lucy.dphi(0.5)).epsilon(1e-5));
    CHECK(t.range() == 1);
    // η(T): relative error of the order of the relative interpolation error of φ.
    for (double T : {0.3, 1.0, 3.0}) {
      const TransportResult a = first_order_transport(t, T), b = first_order_transport(Potential(lucy), T);
      CHECK(std::abs(a.eta / b.eta - 1) < 20 * info.interpolation_error / info.max_phi + 1e-9);
    }
  }
}

TEST_CASE("tabulated potential: a non-polynomial kernel within its stated error, without the knots' cost", "[tabulated]") {
  const Potential g = parse_potential("gaussian");
  std::vector<double> r, phi;
  for (int i = 0; i <= 400; ++i) r.push_back(i / 400.0), phi.push_back(g.phi(i / 400.0));
  phi.back() = 0;
  TabulatedPotentialInfo info;
  const Potential t = tabulated_potential(r, phi, 2, &info);
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) worst = std::max(worst, std::abs(t.phi(k / 1000.0) - g.phi(k / 1000.0)));
  INFO("stated " << info.interpolation_error << ", actual " << worst << ", degree " << info.chebyshev_degree);
  CHECK(worst <= info.interpolation_error);
  CHECK(info.chebyshev_degree > 0);
  const TransportResult a = first_order_transport(t, 1.0), b = first_order_transport(g, 1.0);
  CHECK(std::abs(a.eta / b.eta - 1) < 20 * info.interpolation_error / info.max_phi + 1e-9);
  CHECK(static_cast<double>(a.evaluations) < 1.5 * static_cast<double>(b.evaluations));  // smooth (no knots to chase) and a cancellation-free increment
}

TEST_CASE("tabulated potential: from a file, through the spec parser", "[tabulated]") {
  std::vector<double> r, phi;
  lucy_table(201, r, phi);
  const std::string path = "ktc_test_lucy_table.txt";
  {
    std::ofstream out(path);
    out.precision(17);
    out << "# Lucy 2D, h = 1\n\n";
    for (std::size_t i = 0; i < r.size(); ++i) out << r[i] << ' ' << phi[i] << '\n';
  }
  const Potential p = parse_potential("table:file=" + path + ",dim=2");
  CHECK(p.spec() == "table:file=" + path + ",dim=2");
  CHECK(p.phi(0.3) == Approx(Lucy(2, 1).phi(0.3)).epsilon(1e-6));
  CHECK(parse_potential(p.spec()).phi(0.3) == p.phi(0.3));
  std::remove(path.c_str());
  CHECK_THROWS_AS(parse_potential("table:file=/nonexistent/x"), InvalidArgument);
  CHECK_THROWS_AS(parse_potential("table:dim=2"), InvalidArgument);
}

TEST_CASE("tabulated potential: bad tables are refused", "[tabulated]") {
  std::vector<double> r, phi;
  lucy_table(20, r, phi);
  std::vector<double> bad = phi;
  bad.back() = 0.1;
  CHECK_THROWS_AS(tabulated_potential(r, bad), InvalidArgument);  // not 0 at the range
  std::vector<double> rb = r;
  rb[0] = 0.01;
  CHECK_THROWS_AS(tabulated_potential(rb, phi), InvalidArgument);  // not from r = 0
  rb = r;
  std::swap(rb[3], rb[4]);
  CHECK_THROWS_AS(tabulated_potential(rb, phi), InvalidArgument);  // not increasing
  CHECK_THROWS_AS(tabulated_potential({0, 1}, {1, 0}), InvalidArgument);  // too few
}

namespace {

/// A folder in memory where there is one (/dev/shm: the fuzz test rewrites its file 1500 times,
/// which a busy disk makes seconds), else the temporary folder.
std::filesystem::path scratch_folder() {
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0) return "/dev/shm";
  return std::filesystem::temp_directory_path();
}

/// A scratch file of its own, removed at the end of the scope.
struct ScratchFile {
  std::string path;
  explicit ScratchFile(const std::string& name)
      : path((scratch_folder() / ("ktc_test_" + std::to_string(::getpid()) + "_" + name)).string()) {}
  ~ScratchFile() { std::remove(path.c_str()); }
  const ScratchFile& write(const std::string& bytes) const {
    std::ofstream(path, std::ios::binary) << bytes;
    return *this;
  }
};

/// Lucy's 2D φ as the text of a table file of n rows (17 digits), one row per line.
std::vector<std::string> lucy_rows(int n) {
  std::vector<double> r, phi;
  lucy_table(n, r, phi);
  std::vector<std::string> rows;
  char buf[64];
  for (std::size_t i = 0; i < r.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g", r[i], phi[i]);
    rows.emplace_back(buf);
  }
  return rows;
}

std::string joined(const std::vector<std::string>& rows, const std::string& end = "\n") {
  std::string text;
  for (const auto& row : rows) text += row + end;
  return text;
}

using ktc_test::has;
std::string load_error(const std::string& spec) { return ktc_test::spec_error(spec); }

}  // namespace

TEST_CASE("tabulated potential: a bad row is refused with its line number", "[tabulated]") {
  const ScratchFile f("rows.txt");
  const std::string spec = "table:file=" + f.path;
  auto with_line = [&](int line, const std::string& row) {  // line 1 is a comment, line 2 the first row
    std::vector<std::string> rows = lucy_rows(20);
    rows[static_cast<std::size_t>(line - 2)] = row;
    f.write("# r phi\n" + joined(rows));
    return load_error(spec);
  };
  CHECK(has(with_line(3, "0.05 1.2abc"), "line 3 (phi \"1.2abc\" is not a finite number: trailing characters)"));
  CHECK(has(with_line(4, "0.1x 1.2"), "line 4 (r \"0.1x\" is not a finite number"));
  CHECK(has(with_line(5, "0.2 nan"), "line 5 (phi \"nan\" is not a finite number: not finite)"));
  CHECK(has(with_line(5, "0.2 -inf"), "not finite"));
  CHECK(has(with_line(5, "0.2 1e400"), "overflows a double"));
  CHECK(has(with_line(6, "0.25 1 2"), "line 6 (expected two numbers r phi, got 3 fields: \"0.25 1 2\")"));
  CHECK(has(with_line(6, "0.25"), "got 1 field:"));
  CHECK(has(with_line(6, "0.25,1"), "got 1 field:"));
  CHECK(has(with_line(7, "0.1 1"), "line 7 (r = 0.1 after r = 0.2105263157894736"));
  CHECK(has(with_line(7, "0.1 1"), "(r must increase strictly))"));
  CHECK(has(with_line(7, lucy_rows(20)[4]), "must increase strictly"));  // a repeated r
  CHECK(has(with_line(7, "0.3 1 # a comment after the row"), "fields"));  // comments are whole lines only
  CHECK(has(with_line(2, "0.01 1"), "must start at r = 0"));
  CHECK(has(with_line(21, "1 0.5"), "must vanish at the last r"));
}

TEST_CASE("tabulated potential: what a table file may hold besides its rows", "[tabulated]") {
  const ScratchFile clean("clean.txt"), messy("messy.txt");
  const std::vector<std::string> rows = lucy_rows(30);
  clean.write(joined(rows));
  std::string text = "# Lucy 2D, h = 1 — φ(r)\n\n   \t\n  # an indented comment\r\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string row = rows[i];
    row[row.find(' ')] = '\t';  // a tab between the columns
    text += (i % 3 ? "" : "  ") + row + (i % 2 ? "\r\n" : "   \n") + (i == 10 ? "\n#\n" : "");
  }
  text.pop_back();  // no newline at the end
  messy.write(text);
  const Potential a = parse_potential("table:file=" + clean.path), b = parse_potential("table:file=" + messy.path);
  for (double r : {0.0, 0.1, 0.37, 0.9}) CHECK(a.phi(r) == b.phi(r));
}

TEST_CASE("tabulated potential: files that are not a table are refused quickly", "[tabulated]") {
  const ScratchFile f("odd.txt");
  const std::string spec = "table:file=" + f.path;
  CHECK(has(load_error("table:file=/dev/zero"), "line 1 (byte 0x00: a binary file"));
  CHECK(has(load_error("table:file=/dev/urandom"), "a binary file"));
  CHECK(has(load_error("table:file=/dev/null"), "has 0 data rows"));
  CHECK(has(load_error("table:file=" + std::filesystem::temp_directory_path().string()), "is a directory"));
  CHECK(has(load_error("table:file=/nonexistent/t.txt"), "cannot be opened"));
  f.write(joined(lucy_rows(12)) + std::string("0.5\0 1\n", 7));
  CHECK(has(load_error(spec), "line 13 (byte 0x00"));
  f.write("0 1\n\x7f" "ELF\n");
  CHECK(has(load_error(spec), "line 2 (byte 0x7f"));
  f.write("0 1\n0.5 0\n");
  CHECK(has(load_error(spec), "has 2 data rows; a table needs at least 8"));
  f.write("# only a comment\n");
  CHECK(has(load_error(spec), "has 0 data rows"));
  f.write(joined(lucy_rows(7)));
  CHECK(has(load_error(spec), "has 7 data rows"));
  f.write(joined(lucy_rows(8)));
  CHECK(parse_potential(spec).range() == 1);  // the fewest rows
  std::string many;
  for (std::size_t i = 0; i <= max_table_rows; ++i) many += std::to_string(i) + " 1\n";
  f.write(many);
  CHECK(has(load_error(spec), "line 100001 (more than 100000 rows"));
  f.write(std::string(max_table_bytes + 1, '#'));
  CHECK(has(load_error(spec), "is larger than 16 MiB"));
}

TEST_CASE("tabulated potential: the limits of an in-memory table", "[tabulated]") {
  std::vector<double> r(max_table_rows + 1), phi(max_table_rows + 1, 0.0);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = static_cast<double>(i);
  phi[0] = 1;
  CHECK_THROWS_AS(tabulated_potential(r, phi), InvalidArgument);  // one point too many
  lucy_table(20, r, phi);
  std::vector<double> tiny = r;
  for (double& x : tiny) x *= 1e-300;  // φ′ ~ 1e300, φ″ ~ 1e600: the spline overflows
  CHECK_THROWS_AS(tabulated_potential(tiny, phi), InvalidArgument);
  std::vector<double> zero(r.size(), 0.0);
  CHECK_THROWS_AS(tabulated_potential(r, zero), InvalidArgument);  // no interaction
  std::vector<double> huge = phi;
  for (double& p : huge) p *= 1e300;
  const Potential h = tabulated_potential(r, huge), t = tabulated_potential(r, phi);  // large but representable: kept
  CHECK(h.phi(0.3) == Approx(1e300 * t.phi(0.3)).epsilon(1e-12));
}

TEST_CASE("tabulated potential: a long table's fit uses a bounded subset, checked against every point", "[tabulated]") {
  // 20001 points: the least squares sees 4096 of them (memory bounded whatever the length); the
  // series must still be within the stated error of Lucy's φ everywhere.
  const Lucy lucy(2, 1);
  std::vector<double> r, phi;
  lucy_table(20001, r, phi, false);
  TabulatedPotentialInfo info;
  const Potential t = tabulated_potential(r, phi, 2, &info);
  CHECK(info.chebyshev_degree == 4);
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) worst = std::max(worst, std::abs(t.phi(k / 1000.0) - lucy.phi(k / 1000.0)));
  INFO("stated " << info.interpolation_error << ", actual " << worst);
  CHECK(worst <= info.interpolation_error);
}

namespace {

/// A loaded table as the rest of ktc expects it: finite range > 0, φ and φ′ finite on [0, range].
std::string table_defect(const Potential& p) {
  if (!(p.range() > 0) || !std::isfinite(p.range())) return "range " + format_value(p.range());
  for (int k = 0; k <= 64; ++k) {
    const double r = p.range() * (k / 64.0);
    if (!std::isfinite(p.phi(r)) || !std::isfinite(p.dphi(r))) return "phi or phi' not finite at r = " + format_value(r);
  }
  return "";
}

/// One way of spoiling or dressing a table.
using Mutation = std::function<void(std::vector<std::string>&, std::mt19937&)>;

bool is_data(const std::string& row) {
  const std::size_t a = row.find_first_not_of(" \t\r");
  return a != std::string::npos && row[a] != '#';
}

/// The index of a random data row (rows holds at least one).
std::size_t data_row(const std::vector<std::string>& rows, std::mt19937& rng) {
  std::vector<std::size_t> data;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (is_data(rows[i])) data.push_back(i);
  return data[std::uniform_int_distribution<std::size_t>(0, data.size() - 1)(rng)];
}

std::size_t any_row(const std::vector<std::string>& rows, std::mt19937& rng) {
  return std::uniform_int_distribution<std::size_t>(0, rows.size() - 1)(rng);
}

/// The first field of a row (k = 0) or the rest after the first blank (k = 1; the row if none).
std::string field(const std::string& row, int k) {
  const std::size_t blank = row.find_first_of(" \t");
  if (blank == std::string::npos) return row;
  return k == 0 ? row.substr(0, blank) : row.substr(blank + 1);
}

template <class T>
const T& pick(const std::vector<T>& v, std::mt19937& rng) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

/// Harmless dressings: comments, blank lines, CR, tabs, indentation.
std::vector<Mutation> dressings() {
  return {
      [](auto& rows, auto& rng) { rows.insert(rows.begin() + static_cast<long>(any_row(rows, rng)), "# a comment, 1 2 3"); },
      [](auto& rows, auto& rng) { rows.insert(rows.begin() + static_cast<long>(any_row(rows, rng)), " \t "); },
      [](auto& rows, auto& rng) { rows[any_row(rows, rng)] += "\r"; },
      [](auto& rows, auto& rng) {
        auto& row = rows[any_row(rows, rng)];
        if (row.find(' ') != std::string::npos) row[row.find(' ')] = '\t';
      },
      [](auto& rows, auto& rng) { rows[any_row(rows, rng)].insert(0, "   "); },
  };
}

/// Extreme but finite values: the table may be kept or refused.
std::vector<Mutation> extremes() {
  const std::vector<std::string> extreme{"1e-320", "4.9e-324", "1e300", "-1e300", "1e308", "1.7976931348623157e308", "-0", "1e-300"};
  return {
      [=](auto& rows, auto& rng) {  // an extreme φ (not at the range)
        std::size_t i = data_row(rows, rng);
        if (i + 1 < rows.size()) rows[i] = field(rows[i], 0) + " " + pick(extreme, rng);
      },
      [](auto& rows, auto& rng) {  // r scaled by an extreme factor
        const double s = std::pow(10.0, std::uniform_int_distribution<int>(-320, 300)(rng));
        for (auto& row : rows) {
          double r = 0;
          if (!is_data(row) || !parse_finite_number(field(row, 0), r)) continue;
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.17g", r * s);
          row = buf + (" " + field(row, 1));
        }
      },
  };
}

/// Faults: each must be refused.
std::vector<Mutation> faults() {
  const std::vector<std::string> junk{"1.2abc", "nan", "inf", "-inf", "1e400", "abc", "0x", "1e", "1,5", "\xc3\xa9", "--1", "1..2", "0x1p-3"};
  auto last_data = [](const std::vector<std::string>& rows) {
    std::size_t i = rows.size() - 1;
    while (!is_data(rows[i])) --i;
    return i;
  };
  return {
      [=](auto& rows, auto& rng) { const auto i = data_row(rows, rng); rows[i] = field(rows[i], 0) + " " + pick(junk, rng); },
      [=](auto& rows, auto& rng) { const auto i = data_row(rows, rng); rows[i] = pick(junk, rng) + " " + field(rows[i], 1); },
      [](auto& rows, auto& rng) { rows[data_row(rows, rng)] += " 7"; },  // a third column
      [](auto& rows, auto& rng) { const auto i = data_row(rows, rng); rows[i] = field(rows[i], 0); },
      [=](auto& rows, auto& rng) {  // a row swapped with the last: r decreases
        const std::size_t j = last_data(rows);
        std::size_t i = data_row(rows, rng);
        if (i == j) i = static_cast<std::size_t>(std::find_if(rows.begin(), rows.end(), is_data) - rows.begin());
        std::swap(rows[i], rows[j]);
      },
      [](auto& rows, auto& rng) { const auto i = data_row(rows, rng); rows.insert(rows.begin() + static_cast<long>(i), rows[i]); },  // r repeated
      [](auto& rows, auto&) { rows.erase(std::find_if(rows.begin(), rows.end(), is_data)); },  // no r = 0
      [=](auto& rows, auto&) { const auto i = last_data(rows); rows[i] = field(rows[i], 0) + " 0.25"; },  // φ(range) ≠ 0
      [](auto& rows, auto& rng) {  // too few rows
        const auto keep = std::uniform_int_distribution<std::size_t>(0, 7)(rng);
        std::size_t data = 0;
        rows.erase(std::remove_if(rows.begin(), rows.end(), [&](const std::string& row) { return is_data(row) && ++data > keep; }), rows.end());
      },
      [](auto& rows, auto& rng) { rows[any_row(rows, rng)] += std::string(1, '\0'); },
      [](auto& rows, auto& rng) { rows[any_row(rows, rng)] += "\x01"; },
  };
}

}  // namespace

TEST_CASE("tabulated potential: generated malformed table files load into a valid potential or throw InvalidArgument", "[tabulated][fuzz]") {
  // Tables of Lucy's φ, 8 … 40 rows, dressed (comments, blanks, CR, tabs), given extreme values
  // and spoilt by a fault (fixed seed), behind well- and ill-formed specs: each either loads into
  // a potential that `table_defect` passes or throws ktc::InvalidArgument (never another
  // exception or a crash); one with a fault or a malformed spec always throws, a merely dressed
  // one never.
  const ScratchFile f("fuzz.txt");
  const std::vector<Mutation> dress = dressings(), extreme = extremes(), fault = faults();
  const std::vector<std::pair<std::string, bool>> specs{
      {"table:file=P", true}, {"table:file=P,dim=3", true}, {"table:dim=2,file=P", true}, {"table:file=P,dim=2.5", false},
      {"table:file=P,file=P", false}, {"table:file=P,", false}, {"table:file=P,dim=", false}, {"table:file=P,h=1", false},
      {"table:file=P,dim=3,dim=3", false}, {"table:", false}, {"table:file=P;dim=3", false}, {"table:file=P,dim=3", true}};
  std::mt19937 rng(2020);
  std::vector<std::string> failures;
  int loaded = 0, refused = 0;
  for (int n = 0; n < 1500; ++n) {
    std::vector<std::string> rows = lucy_rows(std::uniform_int_distribution<int>(8, 40)(rng));
    std::string applied;
    for (int m = std::uniform_int_distribution<int>(0, 3)(rng); m > 0; --m) pick(dress, rng)(rows, rng), applied += "dress ";
    const bool either = std::uniform_int_distribution<int>(0, 3)(rng) == 0;
    if (either) pick(extreme, rng)(rows, rng), applied += "extreme ";
    const bool fatal = std::uniform_int_distribution<int>(0, 1)(rng) == 0;
    if (fatal) pick(fault, rng)(rows, rng), applied += "fault ";
    f.write(joined(rows));
    const auto& [pattern, well_formed] = specs[std::uniform_int_distribution<std::size_t>(0, specs.size() - 1)(rng)];
    std::string spec = pattern;
    for (std::size_t at = spec.find('P'); at != std::string::npos; at = spec.find('P', at + f.path.size())) spec.replace(at, 1, f.path);
    const std::string label = applied + "spec " + pattern + ", rows:\n" + joined(rows);
    try {
      const Potential p = parse_potential(spec);
      ++loaded;
      const std::string d = table_defect(p);
      if (!d.empty()) failures.push_back(label + ": a potential with " + d);
      if (fatal || !well_formed) failures.push_back(label + ": loaded, yet must be refused");
    } catch (const InvalidArgument& e) {
      ++refused;
      if (!fatal && !either && well_formed) failures.push_back(label + ": refused a good table: " + e.what());
    } catch (const std::exception& e) {
      failures.push_back(label + ": " + e.what());
    }
  }
  std::string first;
  for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 10); ++i) first += failures[i] + "\n";
  INFO("loaded " << loaded << ", refused " << refused << "; " << failures.size() << " failures, the first:\n" << first);
  CHECK(failures.empty());
  CHECK(loaded > 200);
  CHECK(refused > 500);
}

TEST_CASE("tabulated potential: generated extreme in-memory tables give a valid potential or InvalidArgument", "[tabulated][fuzz]") {
  // r steps and φ values of random magnitude, 10^±300 and beyond (fixed seed): the spline and the
  // series must not overflow into a potential with ∞ or NaN; such tables are refused instead.
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::string> failures;
  int built = 0, refused = 0;
  for (int n = 0; n < 600; ++n) {
    const auto size = static_cast<std::size_t>(std::uniform_int_distribution<int>(8, 30)(rng));
    const double r_scale = std::pow(10.0, std::uniform_int_distribution<int>(-320, 300)(rng));
    const double phi_scale = std::pow(10.0, std::uniform_int_distribution<int>(-320, 308)(rng));
    std::vector<double> r{0.0}, phi;
    for (std::size_t i = 1; i < size; ++i) r.push_back(r.back() + r_scale * std::pow(10.0, 6 * unit(rng) - 3));
    for (std::size_t i = 0; i < size; ++i) phi.push_back(phi_scale * (2 * unit(rng) - 0.5));
    phi.back() = 0;
    try {
      const Potential p = tabulated_potential(r, phi, 2);
      ++built;
      const std::string d = table_defect(p);
      if (!d.empty()) failures.push_back("r scale " + format_value(r_scale) + ", phi scale " + format_value(phi_scale) + ": " + d);
    } catch (const InvalidArgument&) {
      ++refused;
    } catch (const std::exception& e) {
      failures.push_back(e.what());
    }
  }
  std::string first;
  for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 10); ++i) first += failures[i] + "\n";
  INFO("built " << built << ", refused " << refused << "; " << failures.size() << " failures, the first:\n" << first);
  CHECK(failures.empty());
  CHECK(built > 100);
}
