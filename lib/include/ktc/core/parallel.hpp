#pragma once
/// \file parallel.hpp
/// `parallel_for(n, threads, body)`: body(i) for i = 0 … n−1 on up to `threads` workers (the
/// calling thread is one of them). Each index is run exactly once; results written by index do
/// not depend on the thread count. The first exception thrown by any body is rethrown after all
/// workers have finished; once a body has thrown, no new index is started (an interrupt or a bad
/// element ends the loop promptly).
///
/// A body may also take the loop's stop flag, body(i, stop): `stop` is set once any body has thrown
/// (after its exception was kept), so a long body — a LAMMPS run (LammpsOptions::cancel) — can end
/// early when a sibling failed; whatever it throws then is dropped, and the first failure is the
/// one rethrown.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace ktc {

/// The most worker threads a call takes (`threads` beyond it is bad input: validate_threads).
inline constexpr int max_threads = 1024;

/// Throws InvalidArgument unless 1 ≤ threads ≤ max_threads (the apps' --threads, Python's threads=).
void validate_threads(const char* function, int threads);

/// The one default thread count: every app's --threads and Python's threads=None. Every core the
/// machine reports (std::thread::hardware_concurrency(), at least 1, at most max_threads); results
/// do not depend on it (docs/design.md, "Threading and determinism").
int default_threads();

template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::mutex m;
  auto work = [&]() {
    for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next++) < n;) {
      try {
        if constexpr (std::is_invocable_v<Body&, std::size_t, const std::atomic<bool>&>)
          body(i, std::as_const(failed));
        else
          body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  };
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(std::clamp(threads, 1, max_threads)));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ktc
