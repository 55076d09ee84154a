#pragma once
// The rows of a table computed in parallel (ktc-bird, ktc-eos): row k by its own function, with
// the progress line of docs/design.md, "App conventions". Rows are written by index, so the table
// does not depend on --threads.
#include "app_support.hpp"

#include <ktc/core/error.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ktc::app {

/// One computed row: its cells and the status of its result.
struct ComputedRow {
  std::vector<Cell> cells;
  Status status = Status::ok;
};

/// Fills t.rows with rows k = 0 … n−1 by `row(k)` on `threads` workers, counted on the progress
/// line of `prog` (drawn unless `quiet`, see progress.hpp); true when every row's status is ok.
bool parallel_rows(Table& t, const std::string& prog, std::size_t n, int threads, bool quiet,
                   const std::function<ComputedRow(std::size_t)>& row);

}  // namespace ktc::app
