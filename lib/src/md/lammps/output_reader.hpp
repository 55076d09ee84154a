#pragma once
// The reader of LAMMPS' output files, untrusted text (docs/md_transport.md, "LAMMPS as an
// untrusted program"): every row, every column and every block checked, every error naming the
// file and the line. Private to the library.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace ktc::detail::lammps {

namespace fs = std::filesystem;

/// Text from another program made safe for a one-line message: control bytes as '?', at most `max`.
std::string printable(const std::string& s, std::size_t max = 160);

/// Throws Error naming the file and the line.
[[noreturn]] void fail_at(const fs::path& f, long line, const std::string& what);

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
Output read_time_averages(const fs::path& f, std::size_t values);

/// The shape of a windowed output: `fix ave/correlate` (header "timestep rows") or `fix
/// ave/chunk` (header "timestep chunks total-count"), each header followed by exactly `rows` rows.
struct WindowLayout {
  std::size_t header_fields;  ///< 2 (ave/correlate) or 3 (ave/chunk)
  long rows;                  ///< the lags (ave/correlate: Nrepeat) or the layers (ave/chunk)
  std::size_t columns;        ///< numbers per row, the first the row's index 1 … rows
  bool lag_column;            ///< the second is the lag in steps, index − 1 (ave/correlate, Nevery 1)
};

/// `fix ave/correlate` or `fix ave/chunk` output of the layout `w`.
Output read_windows(const fs::path& f, const WindowLayout& w);

/// The `count` production blocks of an output: timesteps first + k·period for k = 1 … count, in
/// order. A block at `first` itself is passed over (LAMMPS writes one when a run starts on a
/// multiple of the output period); any other timestep, a missing block or one too many is an error.
std::vector<Block> production(const Output& o, long first, long period, long count);

/// A file of exactly one number on one line (`print ... file`).
double read_single_number(const fs::path& f);

}  // namespace ktc::detail::lammps
