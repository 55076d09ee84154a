#pragma once
/// \file interrupt.hpp
/// A request to stop, polled by every long computation between its units of work
/// (docs/design.md, "Bounded work").
///
/// The apps set it from their SIGINT/SIGTERM handlers, the Python package when Ctrl-C arrives; a
/// caller of the library may set it from any thread. Work polls `interrupt_requested()` between
/// units (an MD step block, a deflection angle, a Bird collision batch, a LAMMPS wait tick) and
/// then throws `Interrupted`, which unwinds through RAII: temporary directories are removed and
/// child processes (LAMMPS) are killed. The flag is process-wide and async-signal-safe to set.
#include <ktc/core/error.hpp>

#include <atomic>

namespace ktc {

/// Thrown by work that saw an interrupt request; no result. `signal()` is the signal number that
/// asked (0 for a request from code).
class Interrupted : public Error {
 public:
  explicit Interrupted(int signal);
  int signal() const noexcept { return signal_; }

 private:
  int signal_;
};

namespace detail {
inline std::atomic<int>& interrupt_flag() noexcept {
  static std::atomic<int> flag{-1};  // -1: none; otherwise the signal number (0: from code)
  return flag;
}
}  // namespace detail

/// Asks every running computation to stop; async-signal-safe (a lock-free atomic store).
inline void request_interrupt(int signal = 0) noexcept { detail::interrupt_flag().store(signal, std::memory_order_relaxed); }
/// True once an interrupt was requested (until clear_interrupt()).
inline bool interrupt_requested() noexcept { return detail::interrupt_flag().load(std::memory_order_relaxed) >= 0; }
/// Withdraws the request (before the next computation).
inline void clear_interrupt() noexcept { detail::interrupt_flag().store(-1, std::memory_order_relaxed); }
/// Throws Interrupted if an interrupt was requested.
void throw_if_interrupted();

}  // namespace ktc
