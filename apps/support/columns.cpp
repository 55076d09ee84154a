// --columns: see columns.hpp.
#include "columns.hpp"

#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/suggest.hpp>

#include <algorithm>
#include <sstream>

namespace ktc::app {
namespace {

/// The names of --columns, in the order given (empty: every column).
std::vector<std::string>& wanted() {
  static std::vector<std::string> w;
  return w;
}

std::vector<std::string> names_of(const std::string& text) {
  if (text.empty()) throw BadInput("--columns: empty list");
  std::vector<std::string> out;
  std::stringstream ss(text + ",");
  std::string name;
  while (std::getline(ss, name, ','))
    if (name.empty()) throw BadInput("--columns: " + ktc::quote_input(text) + " has an empty name");
    else if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  return out;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// The columns that say which row it is: the table's keys, or its first column.
std::vector<std::string> key_columns(const Table& t) {
  if (!t.keys.empty() || t.columns.empty()) return t.keys;
  return {t.columns.front()};
}

/// The chosen columns' names in printing order: keys, the named ones, status.
std::vector<std::string> printed(const Table& t) {
  std::vector<std::string> out;
  for (const std::string& k : key_columns(t))
    if (!has(wanted(), k)) out.push_back(k);
  out.insert(out.end(), wanted().begin(), wanted().end());
  if (has(t.columns, "status") && !has(out, "status")) out.emplace_back("status");
  return out;
}

}  // namespace

void add_columns_option(CLI::App& cli) {
  const std::string help =
      "print only these columns, in this order (names as in the header; the row's key columns and status are always "
      "printed)";
  auto read = [](const std::string& s) { wanted() = names_of(s); };
  cli.add_option_function<std::string>("--columns", read, help)->type_name("LIST");
  for (CLI::App* sub : cli.get_subcommands([](CLI::App*) { return true; }))
    sub->add_option_function<std::string>("--columns", read, help)->type_name("LIST");
}

void check_columns(const std::vector<std::string>& columns) {
  std::vector<std::string> unknown;  // each with the closest, "\"nD_AB\" (did you mean \"nD_A_B\"?)"
  for (const std::string& name : wanted())
    if (!has(columns, name)) {
      const std::string hint = ktc::did_you_mean(name, columns);
      unknown.push_back(ktc::quote_input(name) + (hint.empty() ? "" : " (" + hint + ")"));
    }
  if (unknown.empty()) return;
  throw BadInput("--columns: " + ktc::word_list(unknown) + (unknown.size() == 1 ? " is not a column" : " are not columns") +
                 " of this table; its columns: " + ktc::word_list(columns));
}

Table chosen_columns(const Table& t) {
  if (wanted().empty() || t.whole) return t;
  check_columns(t.columns);
  Table out;
  out.meta = t.meta, out.keys = t.keys;
  std::vector<std::size_t> from;
  for (const std::string& name : printed(t)) {
    from.push_back(static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), name) - t.columns.begin()));
    out.columns.push_back(name);
  }
  for (const std::vector<Cell>& row : t.rows) {
    out.rows.emplace_back();
    for (std::size_t j : from) out.rows.back().push_back(row.at(j));
  }
  return out;
}

}  // namespace ktc::app
