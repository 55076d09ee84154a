#include "app_support.hpp"
#include "columns.hpp"
#include "suggest_options.hpp"
#include "threads.hpp"

#include <cmath>
#include <cstdio>

#include <ktc/mixture/mixture.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/unit_scales.hpp>

#include <ktc/core/error.hpp>
#include <ktc/core/interrupt.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/core/suggest.hpp>
#include <ktc/version.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <signal.h>
#include <iostream>
#include <sstream>

namespace ktc::app {
namespace {

double parse_number(const std::string& s, const std::string& option) { return parse_real(s, option); }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

/// True when one of the spec's items (after "name:", split at commas) is `key`=...: not the same
/// text inside another key's value, such as a table path ".../dim=3/phi.txt".
bool names_key(const std::string& spec, const std::string& key) {
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos) return false;
  for (const std::string& item : split(spec.substr(colon + 1), ','))
    if (item.compare(0, key.size() + 1, key + "=") == 0) return true;
  return false;
}

std::string format_cell(const Cell& c, bool full) {
  if (const auto* d = std::get_if<double>(&c)) {
    if (std::isnan(*d)) return "nan";
    if (std::isinf(*d)) return *d > 0 ? "inf" : "-inf";
    return full ? fmt::format("{:.17g}", *d) : fmt::format("{:.10g}", *d);
  }
  if (const auto* l = std::get_if<long>(&c)) return std::to_string(*l);
  return std::get<std::string>(c);
}

std::string json_cell(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) {
    if (!std::isfinite(*d)) return "null";  // JSON has no NaN/Inf
    return fmt::format("{:.17g}", *d);
  }
  if (const auto* l = std::get_if<long>(&c)) return std::to_string(*l);
  return json_string(std::get<std::string>(c));
}

std::string& command_line() {
  static std::string c;
  return c;
}

std::string& tolerance() {  // the run's --rtol / --tol, for the JSON meta
  static std::string t;
  return t;
}

}  // namespace

int parse_sonine_order(const std::string& text, int highest) {
  const std::vector<std::string> words{"converged"};
  if (ktc::match_word(text, words) || text == "0") return 0;
  double x = 0;
  if (ktc::number_problem(text, x)) {
    const std::string hint = ktc::did_you_mean(text, words);
    throw BadInput("--order: " + ktc::quote_input(text) + " is neither a whole number 1 … " + std::to_string(highest) +
                   " nor converged" + (hint.empty() ? "" : "; " + hint));
  }
  return static_cast<int>(parse_integer(text, "--order", 1, highest));
}

double parse_real(const std::string& text, const std::string& option) {
  double x = 0;
  if (const char* why = ktc::number_problem(text, x))  // the library's one rule for a number in text
    throw BadInput(option + ": " + ktc::quote_input(text) + " is not a finite number (" + why + ")");
  return x;
}

long long parse_integer(const std::string& text, const std::string& option, long long min, long long max) {
  double x = 0;
  if (ktc::number_problem(text, x) || x != std::floor(x))
    throw BadInput(option + ": " + ktc::quote_input(text) + " is not a whole number");
  constexpr double exact = 9007199254740992.0;  // 2^53: beyond it a double is not every integer
  long long v = 0;
  if (text.find_first_of(".eE") == std::string::npos) {  // plain digits: exact, range-checked
    errno = 0;
    v = std::strtoll(text.c_str(), nullptr, 10);
    if (errno == ERANGE) throw BadInput(option + ": " + text + " is out of range");
  } else {
    if (std::abs(x) > exact) throw BadInput(option + ": " + text + " is out of range");
    v = static_cast<long long>(x);
  }
  if (v < min || v > max) throw BadInput(option + ": " + text + " is out of range");
  return v;
}

unsigned long long parse_unsigned(const std::string& text, const std::string& option) {
  if (text.find('-') != std::string::npos) throw BadInput(option + ": " + ktc::quote_input(text) + " must not be negative");
  if (text.find_first_of(".eE") != std::string::npos)
    return static_cast<unsigned long long>(parse_integer(text, option, 0, std::numeric_limits<long long>::max()));
  if (text.empty() || text.find_first_not_of("0123456789+") != std::string::npos)
    throw BadInput(option + ": " + ktc::quote_input(text) + " is not a whole number");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw BadInput(option + ": " + text + " is out of range");
  return v;
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  if (text.empty()) throw BadInput(option + ": empty list");
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    auto parts = split(text, ':');
    bool geometric = false;
    if (!parts.empty() && parts[0] == "log") {
      geometric = true;
      parts.erase(parts.begin());
    }
    if (parts.size() != 3)
      throw BadInput(option + ": range " + ktc::quote_input(text) + " must be start:stop:n or log:start:stop:n");
    const double a = parse_number(parts[0], option), b = parse_number(parts[1], option);
    const double nd = parse_number(parts[2], option);
    if (nd < 1 || nd != std::floor(nd) || nd > 1e7)
      throw BadInput(option + ": range " + ktc::quote_input(text) + " needs a whole number of points n >= 1");
    const long n = static_cast<long>(nd);
    if (geometric && !(a > 0 && b > 0)) throw BadInput(option + ": log range " + ktc::quote_input(text) + " needs start, stop > 0");
    for (long i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
      out.push_back(geometric ? a * std::pow(b / a, f) : a + (b - a) * f);
    }
    if (n > 1) out.back() = b;
    return out;
  }
  for (const auto& item : split(text, ',')) out.push_back(parse_number(item, option));
  return out;
}

Format parse_format(const std::string& text) {
  const std::vector<std::string> words{"table", "csv", "json"};  // in Format's order
  if (const auto i = ktc::match_word(text, words)) return static_cast<Format>(*i);
  throw BadInput("--format: " + ktc::quote_input(text) + " " + ktc::unknown_word_reason(text, words));
}

void print(const Table& all, Format f) {
  const Table t = chosen_columns(all);  // --columns (columns.cpp)
  clear_progress_line();
  std::string out;
  if (f == Format::csv) {
    for (std::size_t j = 0; j < t.columns.size(); ++j) out += (j ? "," : "") + t.columns[j];
    out += "\n";
    for (const auto& row : t.rows) {
      for (std::size_t j = 0; j < row.size(); ++j) out += (j ? "," : "") + format_cell(row[j], true);
      out += "\n";
    }
  } else if (f == Format::json) {
    auto meta = t.meta;
    auto has = [&meta](const char* k) {
      return std::any_of(meta.begin(), meta.end(), [k](const auto& kv) { return kv.first == k; });
    };
    if (!has("units")) meta.emplace_back("units", "reduced: m = k_B = 1, lengths in the range h (or sigma) of the potential");
    if (!has("tolerance") && !tolerance().empty()) meta.emplace_back("tolerance", tolerance());
    meta.emplace_back("ktc_version", ktc::version_string);
    meta.emplace_back("command", command_line());
    out += "{\"meta\": {";
    for (std::size_t i = 0; i < meta.size(); ++i)
      out += (i ? ", " : "") + json_string(meta[i].first) + ": " + json_string(meta[i].second);
    out += "},\n \"rows\": [\n";
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      out += "  {";
      for (std::size_t j = 0; j < t.rows[i].size(); ++j)
        out += (j ? ", " : "") + json_string(t.columns[j]) + ": " + json_cell(t.rows[i][j]);
      out += i + 1 < t.rows.size() ? "},\n" : "}\n";
    }
    out += " ]}\n";
  } else {
    std::vector<std::vector<std::string>> cells;
    std::vector<std::size_t> width(t.columns.size());
    for (std::size_t j = 0; j < t.columns.size(); ++j) width[j] = t.columns[j].size();
    for (const auto& row : t.rows) {
      cells.emplace_back();
      for (std::size_t j = 0; j < row.size(); ++j) {
        cells.back().push_back(format_cell(row[j], false));
        width[j] = std::max(width[j], cells.back().back().size());
      }
    }
    for (const auto& [k, v] : t.meta) out += "# " + k + ": " + v + "\n";
    for (std::size_t j = 0; j < t.columns.size(); ++j) out += fmt::format("{:>{}}  ", t.columns[j], width[j]);
    out += "\n";
    for (const auto& row : cells) {
      for (std::size_t j = 0; j < row.size(); ++j) out += fmt::format("{:>{}}  ", row[j], width[j]);
      out += "\n";
    }
  }
  std::cout << out << std::flush;
  if (!std::cout) fail_stdout();
}

void fail_write(const std::string& what) {
  const int e = errno;
  throw ktc::Error("cannot write " + what + (e ? std::string(" (") + std::strerror(e) + ")" : std::string()));
}

namespace {
/// Thrown when stdout's reader has gone (fail_stdout); run() ends the app quietly.
struct ReaderGone {};
}  // namespace

void fail_stdout() {
  if (errno == EPIPE) throw ReaderGone{};
  fail_write("stdout");
}

void Outcome::add(Status s, const std::string& why) {
  if (s == Status::ok) return;
  if (ok) reason = why.empty() ? std::string(ktc::to_string(s)) : why;
  ok = false;
}

std::string Outcome::warning(const std::string& what) const { return reason.empty() ? what : what + ": " + reason; }

namespace {
/// A message on one line, whatever text of the user's it quotes (the exit-status convention).
std::string one_line(std::string m) {
  std::replace(m.begin(), m.end(), '\n', ' ');
  std::replace(m.begin(), m.end(), '\r', ' ');
  return m;
}

/// SIGINT/SIGTERM ask the computation to stop (ktc/core/interrupt.hpp); a second one acts at once.
extern "C" void on_stop_signal(int sig) {
  ktc::request_interrupt(sig);
  std::signal(sig, SIG_DFL);
}

/// SIGPIPE is caught, not ignored: a write to a pipe without a reader then fails with EPIPE
/// (fail_stdout), and a program the app starts (LAMMPS) gets the default action back at exec.
extern "C" void on_broken_pipe(int) {}

void install_stop_handlers() {
  struct sigaction a {};
  a.sa_handler = on_stop_signal;
  sigemptyset(&a.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) sigaction(sig, &a, nullptr);
  a.sa_handler = on_broken_pipe;
  sigaction(SIGPIPE, &a, nullptr);
}
}  // namespace

int run(const std::string& prog, CLI::App& cli, int argc, char** argv, const std::function<int()>& body) {
  install_stop_handlers();
  command_line().clear();
  for (int i = 0; i < argc; ++i) command_line() += (i ? " " : "") + std::string(argv[i]);
  cli.set_version_flag("--version", std::string(prog) + " (ktc) " + ktc::version_string);
  add_columns_option(cli);  // every app's tables (columns.cpp)
  try {
    try {
      cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << cli.help();
      return exit_ok;
    } catch (const CLI::CallForVersion& v) {
      std::cout << v.what() << "\n";
      return exit_ok;
    } catch (const CLI::ParseError& e) {
      std::cerr << prog << ": error: " << one_line(parse_error_message(prog, cli, e, argc, argv)) << " (see --help)\n";
      return exit_bad_input;
    }
    return body();
  } catch (const ReaderGone&) {  // stdout's reader closed the pipe: nothing to say to anyone
    return exit_failed;
  } catch (const BadInput& e) {
    std::cerr << prog << ": error: " << one_line(e.what()) << "\n";
    return exit_bad_input;
  } catch (const ktc::InvalidArgument& e) {
    std::cerr << prog << ": error: " << one_line(e.what()) << "\n";
    return exit_bad_input;
  } catch (const ktc::Interrupted& e) {
    clear_progress_line();
    std::cerr << prog << ": " << (e.signal() == SIGINT ? "interrupted by SIGINT" : e.signal() == SIGTERM ? "interrupted by SIGTERM" : "interrupted")
              << " (no result)\n";
    return exit_failed;
  } catch (const std::exception& e) {  // ktc::Error and the rest: no result to print
    std::cerr << prog << ": failed: " << one_line(e.what()) << "\n";
    return exit_failed;
  }
}

std::string with_range(const std::string& spec, double h) {
  if (!(h > 0) || !std::isfinite(h)) throw BadInput("--h must be finite and > 0");
  char buf[64];
  std::snprintf(buf, sizeof buf, "h=%.17g", h);
  return spec + (spec.find(':') == std::string::npos ? ":" : ",") + buf;
}

void add_common_options(CLI::App& cli, CommonOptions& o, const std::string& rtol_help, const std::string& mass_help) {
  option(cli, "--potential", o.spec, "potential SPEC name[:key=value,...] (default lucy)");
  option(cli, "--dim", o.dim, "space dimension 2 or 3 (default: the potential's, 2 for lucy)");
  option(cli, "--h", o.h, "range of the kernel (same as the spec's h=; results in the units of that range)");
  option(cli, "--m", o.mass, mass_help);
  option(cli, "--rtol", o.rtol, rtol_help);
  add_threads_option(cli, o.threads);
  cli.add_flag("--quiet", o.quiet, "no progress line on stderr (drawn only when stderr is a terminal)");
}

void add_units_option(CLI::App& cli, CommonOptions& o) {
  // The library's names, in any case: o.units holds the canonical one ("SI" reads as "si").
  auto read = [&o](const std::string& s) {
    try {
      o.units = ktc::to_string(ktc::unit_system_from_string(s));
    } catch (const ktc::InvalidArgument& e) {
      throw BadInput(std::string("--units: ") + e.what());
    }
  };
  cli.add_option_function<std::string>("--units", read,
                 "reduced (default: m = k_B = 1) | si (k_B = 1.380649e-23 J/K; give the potential in m and J, --m in kg, "
                 "--T in K; eta in Pa s, kappa in W/(m K))")
      ->type_name("TEXT");
}

std::string units_description(const CommonOptions& o, int dim) {
  if (o.units != "si") return "reduced: m = k_B = 1, lengths in the range h (or sigma) of the potential";
  const std::string common = "SI: T in K, lengths in m, energies in J, mass in kg, k_B = 1.380649e-23 J/K; ";
  if (dim == 2) return common + "2D: eta in kg/s (Pa s m), kappa in W/K, D in m^2/s, nD in 1/s, B2 in m^2, B3 in m^4, rho in 1/m^2";
  return common + "eta in Pa s, kappa in W/(m K), D in m^2/s, nD in 1/(m s), B2 in m^3, B3 in m^6, rho in 1/m^3";
}

void add_budget_option(CLI::App& cli, CommonOptions& o) {
  option(cli, "--max-evaluations", o.max_evaluations,
                 "work budget in potential (B2, B3: Mayer-function) evaluations (default " +
                     ktc::format_value(static_cast<double>(ktc::default_max_evaluations)) + "; <= 0: unlimited). "
                 "When it is spent the best values are printed with their errors, status budget_exhausted, exit 3");
}

std::string help_value(double x) {
  std::string text = ktc::format_value(x);
  const std::size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::size_t digits = e + 1;
  const bool negative = digits < text.size() && text[digits] == '-';
  if (digits < text.size() && (text[digits] == '+' || negative)) ++digits;
  while (digits + 1 < text.size() && text[digits] == '0') ++digits;
  return text.substr(0, e + 1) + (negative ? "-" : "") + text.substr(digits);
}

void record_tolerance(const std::string& what, double value) { tolerance() = what + " " + ktc::format_value(value); }

Potential resolve_common_options(const CLI::App& cli, const CommonOptions& o) {
  record_tolerance("rtol", o.rtol);
  if (cli.count("--dim") && o.dim != 2 && o.dim != 3) throw BadInput("--dim must be 2 or 3");
  if (!(o.rtol > 0 && o.rtol < 1)) throw BadInput("--rtol must be in (0, 1)");
  ktc::validate_threads("--threads", o.threads);
  if (!(o.mass > 0) || !std::isfinite(o.mass)) throw BadInput("--m must be finite and > 0");
  const Potential pot = resolve_potential(cli, o.spec, o.dim, o.h);
  // SI-sized numbers in reduced units, Å/K in SI (the mass only when given: B2 does not use it)
  ktc::check_unit_scales(pot, ktc::unit_system_from_string(o.units), cli.count("--m") ? o.mass : 0.0);
  return pot;
}

void check_species_scales(const Mixture& mix, const CommonOptions& o) {
  const ktc::UnitSystem units = ktc::unit_system_from_string(o.units);
  std::string refused;  // every species' and pair's refusal, in one message
  auto check = [units, &refused](const std::string& what, const Potential& p, double mass) {
    try {
      ktc::check_unit_scales(p, units, mass);
    } catch (const ktc::InvalidArgument& e) {
      refused += (refused.empty() ? "" : "; ") + what + ": " + e.what();
    }
  };
  for (int i = 0; i < mix.size(); ++i) check("--species " + mix.species(i).name, mix.species(i).potential, mix.mass(i));
  for (int i = 0; i < mix.size(); ++i)
    for (int j = i + 1; j < mix.size(); ++j)
      if (!mix.by_rule(i, j)) check("--pair " + mix.species(i).name + "-" + mix.species(j).name, mix.pair(i, j), 0.0);
  if (!refused.empty()) throw BadInput(refused);
}

Potential resolve_potential(const CLI::App& cli, const std::string& spec_text, int dim, double h) {
  if (cli.count("--dim") && dim != 2 && dim != 3) throw BadInput("--dim must be 2 or 3");
  std::string spec = cli.count("--h") ? with_range(spec_text, h) : spec_text;
  // --dim is the spec's dim= when the spec has none (hard-sphere and lennard-jones would otherwise
  // keep their own default of 3 and then conflict).
  if (cli.count("--dim") && !names_key(spec, "dim"))
    spec += (spec.find(':') == std::string::npos ? ":dim=" : ",dim=") + std::to_string(dim);
  const Potential pot = parse_potential(spec, dim == 0 ? 2 : dim);
  if (cli.count("--dim") && pot.dim() != dim) throw BadInput("--dim conflicts with the potential's dim");
  return pot;
}

int finish(const std::string& prog, const Table& t, Format f, bool ok, const std::string& warning) {
  print(t, f);
  return conclude(prog, ok, warning);
}

int conclude(const std::string& prog, bool ok, const std::string& warning) {
  if (!ok) std::fprintf(stderr, "%s: warning: %s\n", prog.c_str(), one_line(warning).c_str());
  return ok ? exit_ok : exit_not_converged;
}

}  // namespace ktc::app
