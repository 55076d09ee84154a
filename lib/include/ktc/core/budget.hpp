#pragma once
/// \file budget.hpp
/// A work budget shared by every stage of one computation (docs/design.md, "Bounded work").
///
/// Work is counted in potential evaluations (φ and φ′ each count one), the unit every result
/// reports in its `evaluations` counter. A stage charges what it spent after each unit of work
/// (one deflection angle, one cross section) and checks `exhausted()` before refining further;
/// once the budget is spent every adaptive loop stops, returns its best value with its error
/// estimate, and reports `Status::budget_exhausted`. A stage may overshoot by the cost of the
/// unit of work in flight in each thread (a deflection angle is itself bounded by its
/// subinterval budget, ~3·10⁴ evaluations; a B2 or B3 by its first pass) — and by no more: a
/// call that finds a shared budget already spent does no work at all (second_virial and
/// third_virial return NaN with status budget_exhausted), so a run of many temperatures stops at
/// its budget instead of making every remaining temperature's first pass (1000 temperatures on
/// 2·10⁷ once did 8.9·10⁷; tests/test_budget.cpp checks the cap).
///
/// Thread-safe: the table builders charge one budget from several workers. When the budget is
/// exhausted in a multithreaded run, which nodes were computed depends on timing, so such a
/// result (status budget_exhausted) is not reproducible bit for bit; a run that stays within its
/// budget is.
#include <atomic>
#include <functional>
#include <utility>

namespace ktc {

/// The default budget of one top-level call (a collision-integral table, a transport or virial
/// computation): 10¹⁰ potential evaluations, about 1–2 min on one core of a 2020s machine for
/// the costliest potentials (Lennard-Jones). Sized so that every catalogue potential ends ok on the
/// library's defaults with room to spare (docs/design.md lists the measured counts): Lennard-Jones
/// at the converged Sonine order, T* = 0.5 … 100, costs 3.2·10⁹; a Lennard-Jones binary, one
/// table per pair potential, about three times its one-potential cost. (It was 2·10⁹, which
/// Lennard-Jones at first order just fitted and at the converged order did not.)
inline constexpr long default_max_evaluations = 10'000'000'000L;

class WorkBudget {
 public:
  /// limit ≤ 0 means unlimited.
  explicit WorkBudget(long limit = default_max_evaluations) noexcept : limit_(limit) {}
  WorkBudget(const WorkBudget&) = delete;
  WorkBudget& operator=(const WorkBudget&) = delete;

  void charge(long evaluations) {
    const long before = used_.fetch_add(evaluations, std::memory_order_relaxed);
    if (observer_ && before / every_ != (before + evaluations) / every_) observer_(before + evaluations);
  }
  /// Calls f(used) whenever the evaluations used cross a multiple of `every` (from whichever
  /// thread charged them: f must be thread-safe). For progress reports; set before the work starts.
  void observe(std::function<void(long)> f, long every) {
    observer_ = std::move(f);
    every_ = every > 0 ? every : 1;
  }
  bool exhausted() const noexcept { return limit_ > 0 && used_.load(std::memory_order_relaxed) >= limit_; }
  long used() const noexcept { return used_.load(std::memory_order_relaxed); }
  long limit() const noexcept { return limit_; }

 private:
  long limit_;
  std::atomic<long> used_{0};
  std::function<void(long)> observer_;
  long every_ = 1;
};

/// True when `b` is set and spent (a null budget never is).
inline bool exhausted(const WorkBudget* b) noexcept { return b != nullptr && b->exhausted(); }

}  // namespace ktc
