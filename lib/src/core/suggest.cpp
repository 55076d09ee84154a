// Close matches for "did you mean": see ktc/core/suggest.hpp.
#include "ktc/core/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <utility>

namespace ktc {
namespace {

std::string folded(const std::string& s) {  // lowercase, leading dashes dropped
  std::string out = s.substr(std::min(s.find_first_not_of('-'), s.size()));
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// Optimal string alignment distance (Levenshtein with swaps of neighbours).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

bool begins(const std::string& text, const std::string& prefix) { return text.compare(0, prefix.size(), prefix) == 0; }

/// How close `c` is to `w` (both folded): a rank (0 equal, 1 + distance within the bound, then
/// abbreviations), or none.
std::optional<std::size_t> closeness(const std::string& w, const std::string& c) {
  if (w.empty() || c.empty()) return std::nullopt;
  const std::size_t bound = w.size() < 2 ? 0 : std::max<std::size_t>(1, w.size() / 3);
  const std::size_t d = edit_distance(w, c);
  if (d <= bound) return d;
  // An abbreviation: the word begins the candidate, or the candidate the word, not much shorter
  // ("temp" → "T", but not "thermostat" → "T").
  if ((w.size() >= 2 && begins(c, w)) || (begins(w, c) && 4 * c.size() >= w.size())) return bound + 1;
  return std::nullopt;
}

}  // namespace

std::vector<std::string> closest_words(const std::string& word, const std::vector<std::string>& candidates) {
  constexpr std::size_t max_shown = 3;
  const std::string w = folded(word);
  std::vector<std::pair<std::size_t, std::size_t>> ranked;  // (rank, index): stable in the candidates' order
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (const auto r = closeness(w, folded(candidates[i]))) ranked.emplace_back(*r, i);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& [rank, i] : ranked)
    if (out.size() < max_shown && std::find(out.begin(), out.end(), candidates[i]) == out.end()) out.push_back(candidates[i]);
  return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates, bool quoted) {
  const std::vector<std::string> close = closest_words(word, candidates);
  if (close.empty()) return "";
  std::string out = "did you mean ";
  for (std::size_t i = 0; i < close.size(); ++i) {
    out += i == 0 ? "" : i + 1 == close.size() ? " or " : ", ";
    out += quoted ? "\"" + close[i] + "\"" : close[i];
  }
  return out + "?";
}

std::optional<std::size_t> match_word(const std::string& word, const std::vector<std::string>& candidates) {
  const auto exact = std::find(candidates.begin(), candidates.end(), word);
  if (exact != candidates.end()) return static_cast<std::size_t>(exact - candidates.begin());
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (lower(candidates[i]) != lower(word)) continue;
    if (found) return std::nullopt;  // ambiguous but for case
    found = i;
  }
  return found;
}

std::string word_list(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

std::string unknown_word_reason(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string hint = did_you_mean(word, candidates);
  return "must be one of " + word_list(candidates) + (hint.empty() ? "" : "; " + hint);
}

std::string quote_input(const std::string& text) {
  constexpr std::size_t max_shown = 120;
  std::size_t shown = std::min(text.size(), max_shown);
  while (shown < text.size() && shown > 0 && (static_cast<unsigned char>(text[shown]) & 0xC0) == 0x80) --shown;  // whole UTF-8 characters
  std::string out = "\"";
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + (shown < text.size() ? "...\"" : "\"");
}

}  // namespace ktc
