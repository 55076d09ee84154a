#pragma once
/// \file method_columns.hpp
/// A method's columns per species or pair (MethodColumn::span, ktc/core/method.hpp) as the named
/// values of one result: each templated name with the species' names in it (NAME → A; A_B → A_B
/// of the pair), in the description's order. A mixture's library functions that name their values
/// (mixture_columns, enskog_mixture_columns) are this expansion of their descriptions, so that a
/// column's name and help are written once.
#include <ktc/core/method.hpp>
#include <ktc/core/named_value.hpp>

#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ktc {

/// The (i, j) a span stands for among `species` species, in the order of their columns: (0, 0)
/// for one; (i, 0) per species; the pairs row by row. binary: (0, 1) for two species, else none.
std::vector<std::pair<int, int>> span_indices(ColumnSpan span, int species);

/// The name of the column `name` (a template of `span`) at (i, j): NAME replaced by names[i], A_B
/// by names[i] + "_" + names[j]; `name` itself for ColumnSpan::one.
std::string column_name(const std::string& name, ColumnSpan span, const std::vector<std::string>& names, int i, int j);

/// The number column `c` adds for the view `r` at (i, j) to `out`, if present there: doubles as
/// they are, counts (long) marked as counts; statuses and words are not numbers (the caller
/// places the row's status).
template <class R>
void add_named_value(const MethodColumn<R>& c, const std::vector<std::string>& names, int i, int j, const R& r,
                     std::vector<NamedValue>& out) {
  if (c.when && !c.when(r)) return;
  std::visit([&](auto get) {
    using V = decltype(get(r));
    if constexpr (std::is_same_v<V, double>) out.push_back({column_name(c.name, c.span, names, i, j), get(r), false});
    else if constexpr (std::is_same_v<V, long>)
      out.push_back({column_name(c.name, c.span, names, i, j), static_cast<double>(get(r)), true});
  }, c.get);
}

/// Every number column of `columns` for species `names`: each column with those beside it
/// (MethodColumn::beside_previous, of its span) at every index of its span, `cell(i, j)` the view
/// of the result their getters read there.
template <class R, class Cell>
std::vector<NamedValue> named_values(const std::vector<MethodColumn<R>>& columns, const std::vector<std::string>& names,
                                     Cell&& cell) {
  std::vector<NamedValue> out;
  for (std::size_t first = 0; first < columns.size();) {
    std::size_t end = first + 1;
    while (end < columns.size() && columns[end].beside) ++end;
    for (const auto& [i, j] : span_indices(columns[first].span, static_cast<int>(names.size()))) {
      const R r = cell(i, j);
      for (std::size_t k = first; k < end; ++k) add_named_value(columns[k], names, i, j, r, out);
    }
    first = end;
  }
  return out;
}

}  // namespace ktc
