#pragma once
// A method's description (ktc/core/method.hpp) in the compiled Python layer: its options read from
// the keywords the package passed, its defaults as a dict (ktc._ktc.defaults()), its result's
// columns as arrays (statuses as their enum value, words as their index in the column's words:
// the codes ktc/__init__.py turns back into strings).
#include <ktc/core/method.hpp>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ktcpy {

namespace py = pybind11;

/// Every option of `m` that `kwargs` holds (and is not None), cast to its field's type, into `opts`.
template <class O, class R>
void apply_method_options(const ktc::Method<O, R>& m, const py::dict& kwargs, O& opts) {
  for (const ktc::MethodOption<O>& o : m.options) {
    if (!kwargs.contains(o.key.c_str()) || kwargs[o.key.c_str()].is_none()) continue;
    std::visit([&](const auto& ref) {
      auto& target = ref(opts);
      target = kwargs[o.key.c_str()].template cast<std::decay_t<decltype(target)>>();
    }, o.ref);
  }
}

/// The defaults of `m`'s options (O{}'s values) into `d`, by key.
template <class O, class R>
void add_method_defaults(const ktc::Method<O, R>& m, py::dict& d) {
  O defaults;
  for (const ktc::MethodOption<O>& o : m.options)
    std::visit([&](const auto& ref) { d[o.key.c_str()] = ref(defaults); }, o.ref);
}

/// `m` as data: {"summary", "options": [{"key", "kind", "type", "default", "app_option", "common", "help", "time"}],
/// "columns": [{"name", "help", "kind", "words", "span", "beside"}]} (app_option: the apps' spelling;
/// span, beside: a templated column's, ktc/core/method_columns.hpp).
template <class O, class R>
py::dict method_description(const ktc::Method<O, R>& m) {
  O defaults;
  py::list options, columns;
  for (const ktc::MethodOption<O>& o : m.options) {
    py::dict e;
    e["key"] = o.key, e["kind"] = ktc::to_string(o.kind), e["help"] = o.help, e["time"] = o.time;
    e["common"] = o.common;
    std::visit([&](const auto& ref) {
      using T = std::decay_t<decltype(ref(defaults))>;
      e["default"] = ref(defaults);
      e["app_option"] = o.app_option;
      e["type"] = std::is_same_v<T, bool> ? "bool" : std::is_same_v<T, int> ? "int" : std::is_same_v<T, long> ? "long"
                  : std::is_same_v<T, double> ? "double" : std::is_same_v<T, std::string> ? "text" : "uint64";
    }, o.ref);
    options.append(e);
  }
  for (const ktc::MethodColumn<R>& c : m.columns) {
    py::dict e;
    e["name"] = c.name, e["help"] = c.help, e["words"] = c.words, e["span"] = ktc::to_string(c.span);
    e["beside"] = c.beside;
    e["kind"] = std::visit([](auto get) -> const char* {
      using V = decltype(get(std::declval<const R&>()));
      if constexpr (std::is_same_v<V, ktc::Status>) return "status";
      else if constexpr (std::is_same_v<V, const char*>) return "word";
      else if constexpr (std::is_same_v<V, long>) return "count";
      else return "number";
    }, c.get);
    columns.append(e);
  }
  py::dict d;
  d["summary"] = m.summary, d["options"] = options, d["columns"] = columns, d["app"] = m.app;
  return d;
}

/// The value of column `c` of `r` as the number Python's arrays hold.
template <class R>
double column_code(const ktc::MethodColumn<R>& c, const R& r) {
  return std::visit([&](auto get) -> double {
    const auto v = get(r);
    if constexpr (std::is_same_v<decltype(v), const ktc::Status>) {
      return static_cast<double>(static_cast<int>(v));
    } else if constexpr (std::is_same_v<decltype(v), const char* const>) {
      const auto it = std::find(c.words.begin(), c.words.end(), std::string(v));
      return static_cast<double>(it - c.words.begin());
    } else {
      return static_cast<double>(v);
    }
  }, c.get);
}

}  // namespace ktcpy
