#include "app_support.hpp"
#include "run_state.hpp"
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

}  // namespace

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
    if (!has("tolerance") && !detail::recorded_tolerance().empty()) meta.emplace_back("tolerance", detail::recorded_tolerance());
    meta.emplace_back("ktc_version", ktc::version_string);
    meta.emplace_back("command", detail::command_line());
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

void fail_stdout() {
  if (errno == EPIPE) throw detail::ReaderGone{};
  fail_write("stdout");
}

void record_tolerance(const std::string& what, double value) { detail::recorded_tolerance() = what + " " + ktc::format_value(value); }

}  // namespace ktc::app
