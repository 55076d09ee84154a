#pragma once
// Ctrl-C for the compiled module: every binding that computes runs its work through here.
#include <ktc/core/interrupt.hpp>

#include <pybind11/pybind11.h>

#include <chrono>
#include <csignal>
#include <future>

namespace ktcpy {

namespace py = pybind11;

/// How often a waiting call looks for Ctrl-C: the latency of KeyboardInterrupt beyond the
/// library's own polling, and the cost of the wait (a GIL round trip per slice).
inline constexpr std::chrono::milliseconds signal_poll{25};

/// True when a Python signal handler raised (Ctrl-C: KeyboardInterrupt); the error stays set.
/// Called with the GIL released. Python runs handlers in the main thread only: elsewhere false.
inline bool python_signal_raised() {
  py::gil_scoped_acquire acquire;
  return PyErr_CheckSignals() != 0;
}

/// work() with the GIL released, on a worker thread, while the calling thread runs Python's signal
/// handlers every `signal_poll`. When one raises (Ctrl-C), the library is asked to stop
/// (ktc::request_interrupt: its loops throw ktc::Interrupted), the worker is joined, the request
/// withdrawn, and the Python error raised; the unfinished result is discarded. Every binding that
/// computes goes through here. work must not touch Python objects.
template <class Work>
auto interruptible(Work&& work) -> decltype(work()) {
  std::future<decltype(work())> done;
  bool raised = false;
  {
    py::gil_scoped_release release;
    done = std::async(std::launch::async, std::forward<Work>(work));
    while (!raised && done.wait_for(signal_poll) != std::future_status::ready) raised = python_signal_raised();
    if (raised) {
      ktc::request_interrupt(SIGINT);
      done.wait();
      ktc::clear_interrupt();
    }
  }
  if (raised) throw py::error_already_set();
  return done.get();
}

}  // namespace ktcpy
