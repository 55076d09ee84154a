// Templated columns expanded for a mixture's species: see ktc/core/method_columns.hpp.
#include <ktc/core/method_columns.hpp>

namespace ktc {

std::vector<std::pair<int, int>> span_indices(ColumnSpan span, int species) {
  std::vector<std::pair<int, int>> out;
  const int S = species;
  switch (span) {
    case ColumnSpan::one: out.emplace_back(0, 0); break;
    case ColumnSpan::species:
      for (int i = 0; i < S; ++i) out.emplace_back(i, 0);
      break;
    case ColumnSpan::pairs:
      for (int i = 0; i < S; ++i)
        for (int j = i + 1; j < S; ++j) out.emplace_back(i, j);
      break;
    case ColumnSpan::ordered_pairs:
      for (int i = 0; i < S; ++i)
        for (int j = 0; j < S; ++j)
          if (i != j) out.emplace_back(i, j);
      break;
    case ColumnSpan::all_pairs:
      for (int i = 0; i < S; ++i)
        for (int j = i; j < S; ++j) out.emplace_back(i, j);
      break;
    case ColumnSpan::binary:
      if (S == 2) out.emplace_back(0, 1);
      break;
  }
  return out;
}

std::string column_name(const std::string& name, ColumnSpan span, const std::vector<std::string>& names, int i, int j) {
  if (span == ColumnSpan::one) return name;
  const bool species = span == ColumnSpan::species;
  const std::string token = species ? "NAME" : "A_B";
  const std::size_t at = name.find(token);
  if (at == std::string::npos) return name;
  const auto& a = names.at(static_cast<std::size_t>(i));
  const std::string with = species ? a : a + "_" + names.at(static_cast<std::size_t>(j));
  return name.substr(0, at) + with + name.substr(at + token.size());
}

}  // namespace ktc
