#pragma once
// --columns a,b,c: the columns a table prints, chosen by name — one rule for every app's table
// (docs/apps.md, "Choosing columns"), applied by print() to whatever table the app prints.
#include "app_support.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ktc::app {

/// Registers --columns on `cli` and on each of its subcommands (ktc::app::run does it for every app).
void add_columns_option(CLI::App& cli);

/// The table with only the columns --columns names (all of them when it was not given): first
/// the table's key columns (Table::keys: what says which row it is), then the named ones in the
/// order given, then `status` unless named — a value is never printed without its row's key and
/// status. A name that is not a column is BadInput listing the table's columns and the closest.
/// A table marked `whole` (the statuses of a refusal) is printed as it is.
Table chosen_columns(const Table& t);

/// BadInput unless every name of --columns is one of `columns`: an app that knows its columns
/// before it computes calls this first, so that a misspelt name costs no computation.
void check_columns(const std::vector<std::string>& columns);

}  // namespace ktc::app
