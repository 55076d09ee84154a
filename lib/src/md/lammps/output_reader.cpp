// The reader of LAMMPS' output files: see md/lammps/output_reader.hpp.
#include "md/lammps/output_reader.hpp"

#include <ktc/core/error.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ktc::detail::lammps {

std::string printable(const std::string& s, std::size_t max) {
  std::string out;
  for (char c : s.substr(0, max)) out += static_cast<unsigned char>(c) < 32 || c == 127 ? '?' : c;
  return s.size() > max ? out + "..." : out;
}

[[noreturn]] void fail_at(const fs::path& f, long line, const std::string& what) {
  throw Error("lammps: " + f.string() + ": " + what + " (line " + std::to_string(line) + ")");
}

namespace {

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

}  // namespace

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

double read_single_number(const fs::path& f) {
  OutputFile in(f);
  std::vector<double> v;
  if (!in.next(v)) in.fail("no number");
  if (v.size() != 1) in.fail(std::to_string(v.size()) + " numbers, expected one");
  const double x = v[0];
  if (in.next(v)) in.fail("more than the one number expected");
  return x;
}

}  // namespace ktc::detail::lammps
