#pragma once
// What the compiled Python layer's functions share: numpy arrays in and out, columns of results
// filled element by element (interruptible, on the library's threads), status and stop codes.
#include "interruptible.hpp"

#include <ktc/core/error.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/md/target_error.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ktcpy {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Columns = std::map<std::string, std::vector<double>>;

inline std::vector<double> to_vector(const Array& a) { return std::vector<double>(a.data(), a.data() + a.size()); }

/// Columns as a dict of numpy arrays.
inline py::dict to_dict(const Columns& c) {
  py::dict d;
  for (const auto& [k, v] : c) d[k.c_str()] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
  return d;
}


/// The columns `names`, each n zeros.
inline Columns columns(std::size_t n, const std::vector<std::string>& names) {
  Columns c;
  for (const auto& k : names) c[k].assign(n, 0.0);
  return c;
}

/// body(i, row) for every element, interruptible, on `threads` workers; every column sized n.
/// Bodies write through c.at(name)[i]: map::at is safe to call concurrently, map::operator[] is not.
inline Columns for_each_element(std::size_t n, int threads, const std::vector<std::string>& names,
                         const std::function<void(std::size_t, Columns&)>& body) {
  Columns c = columns(n, names);
  interruptible([&] { ktc::parallel_for(n, threads, [&](std::size_t i) { body(i, c); }); });
  return c;
}

/// for_each_element whose body also takes the loop's stop flag (set once an element failed): the
/// LAMMPS runs of a set pass it on (LammpsOptions::cancel), so one failure stops the others.
inline Columns for_each_run(std::size_t n, int threads, const std::vector<std::string>& names,
                     const std::function<void(std::size_t, Columns&, const std::atomic<bool>&)>& body) {
  Columns c = columns(n, names);
  interruptible([&] {
    ktc::parallel_for(n, threads, [&](std::size_t i, const std::atomic<bool>& stop) { body(i, c, stop); });
  });
  return c;
}

inline double status_code(ktc::Status s) { return static_cast<double>(static_cast<int>(s)); }

/// What ended an MD run as an index into `stop_names`: 0 its stated length, 1 + the StopReason.
inline double stop_code(const ktc::TargetOutcome& t) { return t.requested ? 1.0 + static_cast<int>(t.reason) : 0.0; }

}  // namespace ktcpy
