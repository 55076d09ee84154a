#pragma once
// The one parser behind every X_from_string: the value of E whose to_string is `name` (any case,
// where that is unambiguous: match_word), else InvalidArgument naming the valid spellings and the
// closest (private to the library).
#include <ktc/core/error.hpp>
#include <ktc/core/suggest.hpp>

#include <initializer_list>
#include <string>
#include <vector>

namespace ktc::detail {

template <class E>
E enum_from_string(const char* function, const std::string& name, const std::vector<E>& values,
                   const char* argument = "name") {
  std::vector<std::string> words;
  for (E v : values) words.emplace_back(to_string(v));
  if (const auto i = match_word(name, words)) return values[*i];
  throw InvalidArgument(function, argument, quote_input(name), unknown_word_reason(name, words));
}

template <class E>
E enum_from_string(const char* function, const std::string& name, std::initializer_list<E> values,
                   const char* argument = "name") {
  return enum_from_string(function, name, std::vector<E>(values), argument);
}

}  // namespace ktc::detail
