#pragma once
// Plumbing shared by the ktc apps: number lists, output formats (docs/design.md, "App
// conventions"), and the exit-status convention (0 ok, 2 bad input, 3 not converged or budget
// exhausted).
#include <ktc/core/budget.hpp>
#include <ktc/core/json.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/core/si_units.hpp>

#include "progress.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ktc {
class Mixture;
}

namespace ktc::app {

inline constexpr int exit_ok = 0;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_not_converged = 3;
inline constexpr int exit_failed = 4;  ///< a computation failed with no result (e.g. LAMMPS did not run)

/// Thrown for bad command-line input; main() turns it into a one-line message and exit status 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parses "a,b,c", "start:stop:n" (n points, linear, inclusive) or "log:start:stop:n" (geometric).
/// `option` names the option in error messages.
std::vector<double> parse_list(const std::string& text, const std::string& option);

/// Registers an option whose text is converted by ktc's rules, not CLI11's (docs/apps.md, "Input
/// rules"): a real must be a finite number written whole, the library's ktc::number_problem
/// ("1.2abc", "nan", "1e400", "0x1p3", " 1" are refused); an integer a whole number in the target's range ("1.5", "0x10", "99999999999999999999"
/// refused; "2e6" is 2000000); a string must not be empty. A std::optional target stays empty
/// unless the option is given, so that a computed default is never taken from a sentinel value.
/// Bad text throws BadInput naming the option (exit 2).
template <class T>
CLI::Option* option(CLI::App& cli, const std::string& name, T& target, const std::string& help);

/// The parsers behind option(): `option` names the option in the message.
double parse_real(const std::string& text, const std::string& option);
long long parse_integer(const std::string& text, const std::string& option, long long min, long long max);
unsigned long long parse_unsigned(const std::string& text, const std::string& option);

/// --order: an integer 1 … highest, or 0 / "converged" (returned as 0); BadInput otherwise.
int parse_sonine_order(const std::string& text, int highest);

/// One cell of output: a number or a string.
using Cell = std::variant<double, long, std::string>;

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
  std::vector<std::pair<std::string, std::string>> meta;  ///< e.g. {"potential", spec} (json only)
  std::vector<std::string> keys;  ///< the columns that say which row it is, kept by --columns (empty: the first)
  bool whole = false;             ///< printed whole whatever --columns chose (a refusal's statuses)
};

enum class Format { table, csv, json };
Format parse_format(const std::string& text);

/// Writes the table to stdout: `table` aligned for people, `csv` with one header line and 17
/// significant digits, `json` as {"meta":..., "rows": [{column: value, ...}, ...]}. The JSON meta
/// always carries ktc_version, units and command (the command line), besides the app's own.
/// Only the columns --columns chose (columns.hpp).
void print(const Table& t, Format f);

/// The options every state-point app shares: --potential, --dim, --h, --m, --rtol, --threads.
struct CommonOptions {
  std::string spec = "lucy";
  int dim = 0;
  double h = 0, mass = 1, rtol = 1e-10;
  int threads = 1;  ///< --threads (threads.hpp: the one default, every core)
  long max_evaluations = default_max_evaluations;  ///< work budget of the run (--max-evaluations)
  bool quiet = false;                               ///< --quiet: no progress line
  std::string units = "reduced";                    ///< --units reduced|si (the apps that take it)
  double boltzmann() const { return units == "si" ? boltzmann_si : 1.0; }
};
/// `x` as a default in `--help`: the shortest text that reads back as x, with the exponent
/// unpadded (1e-8, 2e6, 0.02), so the help states the library's value without repeating it.
std::string help_value(double x);

/// `s` cut at every `sep` (a trailing `sep` gives a last empty item: "1,2," is three items).
std::vector<std::string> split_text(const std::string& s, char sep);

/// Registers them on `cli` (--threads by add_threads_option); `rtol_help` and `mass_help` describe
/// what the tolerance and the mass mean for this app (an empty `rtol_help`: no --rtol, for an app
/// whose computation takes no tolerance).
void add_common_options(CLI::App& cli, CommonOptions& o, const std::string& rtol_help, const std::string& mass_help);
/// Registers --units reduced|si: with si, k_B = 1.380649e-23 J/K, T in kelvin, and the potential
/// (σ in m, ε in J) and --m (kg) must be given in SI; the table's header and JSON say which.
void add_units_option(CLI::App& cli, CommonOptions& o);
/// The units line of the header and the JSON meta for the chosen units, in dimension `dim`
/// (2D transport coefficients carry one length less: η in kg/s, κ in W/K).
std::string units_description(const CommonOptions& o, int dim);
/// Registers --max-evaluations (the work budget of the Chapman–Enskog chain, ktc/core/budget.hpp).
void add_budget_option(CLI::App& cli, CommonOptions& o);
/// Records the run's tolerance ("rtol 1e-10") for the JSON meta (resolve_common_options does it).
void record_tolerance(const std::string& what, double value);
/// Validates them (BadInput) and returns the potential, with --h and --dim applied.
Potential resolve_common_options(const CLI::App& cli, const CommonOptions& o);
/// The unit check of resolve_common_options (ktc::check_unit_scales) for every species of a mixture,
/// with its mass, and every unlike pair given by --pair: one BadInput with every refusal, each naming
/// its species ("--species A: ...") or pair ("--pair A-B: ...").
void check_species_scales(const Mixture& mix, const CommonOptions& o);
/// The potential of --potential SPEC with --h and --dim applied (--dim becomes the spec's dim=
/// unless it has one); BadInput for a bad --dim or one that conflicts with the spec's. For the
/// apps without the common options (ktc-scatter).
Potential resolve_potential(const CLI::App& cli, const std::string& spec, int dim, double h);

/// Throws the error of a failed write (exit 4: "prog: failed: cannot write WHAT (reason)"),
/// errno giving the reason.
[[noreturn]] void fail_write(const std::string& what);
/// After a failed write to stdout: when its reader has closed the pipe (EPIPE, `app | head -1`)
/// the app ends as a Unix filter does, exit 4 with nothing on stderr (docs/faults.md); any other
/// failure is fail_write("stdout"). SIGPIPE is caught by run(), so the write returns EPIPE.
[[noreturn]] void fail_stdout();

/// The rows' outcome: ok until a row is not, and the first row's reason for it (a result's
/// `reason`, or its status name), for the one warning line.
struct Outcome {
  bool ok = true;
  std::string reason;
  void add(Status s, const std::string& why = "");
  /// "some runs failed (see the status column): <reason>".
  std::string warning(const std::string& what = "some runs failed (see the status column)") const;
};

/// Prints the table, and when `ok` is false a one-line "prog: warning: <warning>" on stderr;
/// returns exit_ok or exit_not_converged. The common ending of every app.
int finish(const std::string& prog, const Table& t, Format f, bool ok,
           const std::string& warning = "some rows did not reach the tolerance (see the status column)");
/// finish's second half, for an app that checks a side file after the table (print, check, then
/// this): the warning line when `ok` is false, so that a failed side file's "failed:" line is the
/// only line on stderr; exit_ok or exit_not_converged.
int conclude(const std::string& prog, bool ok, const std::string& warning);

/// `spec` with its range set to h (appends `h=...`, so the potential's parser validates it: a
/// potential without a range parameter rejects it as an unknown key).
std::string with_range(const std::string& spec, double h);

/// A JSON string literal: the library's one escaper (ktc/core/json.hpp; invalid UTF-8 becomes \ufffd).
using ktc::json_string;

/// Runs `body` with the ktc exit conventions: CLI11 parse errors and ktc::InvalidArgument and
/// BadInput become a one-line "prog: error: ..." on stderr and exit status 2.
int run(const std::string& prog, CLI::App& cli, int argc, char** argv, const std::function<int()>& body);

namespace detail {
template <class T>
struct OptionText;  // how option() reads a T: text → value, and the type's name in --help
template <>
struct OptionText<double> {
  static double read(const std::string& s, const std::string& o) { return parse_real(s, o); }
  static constexpr const char* name = "FLOAT";
};
template <>
struct OptionText<std::string> {
  static std::string read(const std::string& s, const std::string& o) {
    if (s.empty()) throw BadInput(o + ": empty value");
    return s;
  }
  static constexpr const char* name = "TEXT";
};
template <>
struct OptionText<std::uint64_t> {
  static std::uint64_t read(const std::string& s, const std::string& o) { return parse_unsigned(s, o); }
  static constexpr const char* name = "UINT";
};
template <class T>
struct IntegerText {
  static T read(const std::string& s, const std::string& o) {
    return static_cast<T>(parse_integer(s, o, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()));
  }
  static constexpr const char* name = "INT";
};
template <>
struct OptionText<int> : IntegerText<int> {};
template <>
struct OptionText<long> : IntegerText<long> {};
template <class T>
struct OptionText<std::optional<T>> {
  static std::optional<T> read(const std::string& s, const std::string& o) { return OptionText<T>::read(s, o); }
  static constexpr const char* name = OptionText<T>::name;
};
}  // namespace detail

template <class T>
CLI::Option* option(CLI::App& cli, const std::string& name, T& target, const std::string& help) {
  return cli
      .add_option_function<std::string>(
          name, [&target, name](const std::string& s) { target = detail::OptionText<T>::read(s, name); }, help)
      ->type_name(detail::OptionText<T>::name);
}

}  // namespace ktc::app
