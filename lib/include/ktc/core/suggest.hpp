#pragma once
/// \file suggest.hpp
/// Words the user may have meant: the one close-match rule behind every "did you mean" of ktc —
/// the apps' options and subcommands, potential names and keys, enum words, Python keywords
/// (docs/faults.md, "Errors that say what to do").
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ktc {

/// `text` in double quotes for an error message: control bytes as backslash-x and two hex
/// digits, double quotes and backslashes preceded by a backslash, cut to its first 120 bytes with
/// "..." (so that a message stays one readable line).
std::string quote_input(const std::string& text);


/// The candidates close to `word`, best first (at most three): equal but for case, within an edit
/// distance of max(1, |word|/3) (optimal string alignment: insertions, deletions, substitutions
/// and swaps of neighbours, ignoring case; none for a one-letter word), or an abbreviation —
/// `word` (two letters or more) begins the candidate ("conv" → "converged") or the candidate, at
/// least a quarter as long, begins `word` ("temp" → "T", not "thermostat" → "T"). Leading dashes are ignored on both sides, so option names compare
/// by their words ("--temp" → "--T"). Empty when nothing is close.
std::vector<std::string> closest_words(const std::string& word, const std::vector<std::string>& candidates);

/// "did you mean X?" or "did you mean X or Y?" for the closest words (each shown as given, in
/// double quotes when `quoted`); empty when none is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates, bool quoted = true);

/// The index of `word` in `candidates`: the exact match, else the one candidate equal to it but
/// for case ("SI" → "si"); none when there is no such candidate or several are ("t" among "T", "t").
std::optional<std::size_t> match_word(const std::string& word, const std::vector<std::string>& candidates);

/// "a, b, c" — the candidates in their order, for "must be one of ...".
std::string word_list(const std::vector<std::string>& words);

/// The one reason for a word that is not one of `candidates`: "must be one of a, b, c" followed by "; did you mean \"b\"?" when one is close.
std::string unknown_word_reason(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ktc
