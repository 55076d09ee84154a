#include "parallel_rows.hpp"

#include <ktc/core/parallel.hpp>

#include <algorithm>

namespace ktc::app {

bool parallel_rows(Table& t, const std::string& prog, std::size_t n, int threads, bool quiet,
                   const std::function<ComputedRow(std::size_t)>& row) {
  t.rows.assign(n, {});
  std::vector<char> ok(n, 1);
  Progress progress(prog, static_cast<long>(n), progress_wanted(quiet));
  parallel_for(n, threads, [&](std::size_t k) {
    ComputedRow r = row(k);
    ok[k] = r.status == Status::ok;
    t.rows[k] = std::move(r.cells);
    progress.row_done();
  });
  return std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
}

}  // namespace ktc::app
