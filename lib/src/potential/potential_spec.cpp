#include "ktc/potential/potential_spec.hpp"
#include "ktc/core/suggest.hpp"

#include "core/enum_names.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <utility>

namespace ktc {
namespace {

constexpr const char* kFn = "parse_potential";

}  // namespace

const char* number_problem(const std::string& text, double& out) {
  if (text.empty()) return "empty";
  for (const char c : text)
    if (std::isspace(static_cast<unsigned char>(c))) return "contains blanks";
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return "not a number";
  if (end != text.c_str() + text.size()) return "trailing characters";
  if (errno == ERANGE && std::isinf(x)) return "overflows a double";
  if (!std::isfinite(x)) return "not finite";
  if (text.find_first_not_of("0123456789+-.eE") != std::string::npos) return "not in decimal notation";  // hex floats
  out = x;  // an underflow (ERANGE, |x| tiny) is a finite number, rounded as strtod rounds it
  return nullptr;
}

bool parse_finite_number(const std::string& text, double& out) { return number_problem(text, out) == nullptr; }

namespace {

using Items = std::vector<std::pair<std::string, std::string>>;


void check_characters(const std::string& spec) {
  for (const char c : spec) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) throw InvalidArgument(kFn, "spec", quote_input(spec), "contains a control character");
  }
}

/// With "; did you mean ...?" when one of `words` is close to `word`.
std::string with_hint(const std::string& why, const std::string& word, const std::vector<std::string>& words) {
  const std::string hint = did_you_mean(word, words);
  return hint.empty() ? why : why + "; " + hint;
}

[[noreturn]] void refuse_name(const std::string& name) {
  std::string known;
  std::vector<std::string> words;  // every name and alias, for the hint
  for (const auto& p : potential_catalogue()) {
    known += (known.empty() ? "" : ", ") + p.name;
    if (!p.aliases.empty()) known += " (" + word_list(p.aliases) + ")";
    words.push_back(p.name);
    words.insert(words.end(), p.aliases.begin(), p.aliases.end());
  }
  throw InvalidArgument(kFn, "name", quote_input(name), with_hint("unknown potential; known (aliases in parentheses): " + known, name, words));
}

const PotentialInfo& catalogue_entry(const std::string& name, const std::string& spec) {
  if (name.empty()) throw InvalidArgument(kFn, "spec", quote_input(spec), "empty potential name");
  if (const PotentialInfo* p = find_potential_info(name)) return *p;
  refuse_name(name);
}

/// One item "key=value" of `spec`, checked for everything but the key's meaning.
std::pair<std::string, std::string> split_item(const std::string& item, const std::string& spec) {
  if (item.empty()) throw InvalidArgument(kFn, "spec", quote_input(spec), "empty item (a stray or trailing comma)");
  const auto eq = item.find('=');
  if (eq == std::string::npos) throw InvalidArgument(kFn, "spec", quote_input(spec), "expected key=value, got " + quote_input(item));
  std::string key = item.substr(0, eq), val = item.substr(eq + 1);
  if (key.empty()) throw InvalidArgument(kFn, "spec", quote_input(spec), "empty key in " + quote_input(item));
  for (const char c : key)
    if (std::isspace(static_cast<unsigned char>(c))) throw InvalidArgument(kFn, "key", quote_input(key), "contains blanks");
  if (val.empty()) throw InvalidArgument(kFn, key, "\"\"", "empty value");
  return {std::move(key), std::move(val)};
}

/// The items after "name:", split at every comma (so that an empty item is seen, not skipped).
Items spec_items(const std::string& spec, std::size_t colon) {
  Items items;
  if (colon == std::string::npos) return items;
  const std::string body = spec.substr(colon + 1);
  if (body.empty()) throw InvalidArgument(kFn, "spec", quote_input(spec), "nothing after ':' (give key=value items or no ':')");
  for (std::size_t start = 0;;) {
    const std::size_t comma = body.find(',', start);
    auto kv = split_item(body.substr(start, comma == std::string::npos ? std::string::npos : comma - start), spec);
    for (const auto& seen : items)
      if (seen.first == kv.first) throw InvalidArgument(kFn, kv.first, quote_input(kv.second), "key given twice");
    items.push_back(std::move(kv));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

void check_keys(const PotentialInfo& info, const Items& items) {
  for (const auto& [key, val] : items) {
    if (info.takes(key)) continue;
    std::vector<std::string> keys;
    for (const auto& k : info.keys) keys.push_back(k.name);
    throw InvalidArgument(kFn, key, quote_input(val), with_hint("unknown key for " + info.name + "; keys: " + word_list(keys), key, keys));
  }
}

double number(const std::string& key, const std::string& val) {
  double x = 0;
  if (const char* why = number_problem(val, x)) throw InvalidArgument(kFn, key, quote_input(val), std::string("not a finite number: ") + why);
  if (key == "dim" && x != 2 && x != 3) throw InvalidArgument(kFn, key, quote_input(val), "must be 2 or 3");
  return x;
}

constexpr const char* kShiftKey = "shift";  // the truncation's word (TruncatedPotential), not a number

Shift shift_value(const std::string& val) {
  return detail::enum_from_string(kFn, val, shifts(), kShiftKey);  // shift_from_string's, named as the spec's key
}

bool is_text_key(const PotentialInfo& info, const std::string& key) {
  return std::any_of(info.keys.begin(), info.keys.end(), [&key](const PotentialKey& k) { return k.text && k.name == key; });
}

/// The items as numbers (in their order, so that the first bad one is reported) and texts, with the
/// dimension: the spec's, else the entry's default, else the caller's.
SpecValues spec_values(const PotentialInfo& info, const Items& items, int default_dim, const std::string& spec) {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  for (const auto& [key, val] : items) {
    if (key == kShiftKey) shift_value(val), texts[key] = val;
    else if (is_text_key(info, key)) texts[key] = val;
    else numbers[key] = number(key, val);
  }
  const double dd = numbers.count("dim") ? numbers["dim"] : (info.default_dim ? info.default_dim : default_dim);
  if (dd != 2 && dd != 3) throw InvalidArgument(kFn, "dim", format_value(dd), "must be 2 or 3");  // before the int cast
  return SpecValues(spec, static_cast<int>(dd), std::move(numbers), std::move(texts));
}

/// φ and φ′ finite at 33 radii: over [0, range] for a soft potential, over [d, 2d] (d the reference
/// diameter) for a hard or singular core. Parameters that each pass their constructor can still
/// overflow together (h = 1e-150: φ(0) ≈ 1e300 and φ′ = ∞); refused here, not as a NaN in a quadrature.
void check_representable(const PotentialInfo& info, const Potential& p, const std::string& spec) {
  const double lo = info.soft ? 0.0 : p.reference_diameter(), width = info.soft ? p.range() : lo;
  for (int k = 0; k <= 32; ++k) {
    const double r = lo + width * (k / 32.0), v = p.phi(r), d = p.dphi(r);
    if (std::isfinite(v) && std::isfinite(d)) continue;
    throw InvalidArgument(kFn, "spec", quote_input(spec),
                          "phi(" + format_value(r) + ") = " + format_value(v) + ", phi'(r) = " + format_value(d) +
                              ": the parameters are out of the range of a double");
  }
}

}  // namespace

Potential parse_potential(const std::string& spec, int default_dim) {
  check_characters(spec);
  const auto colon = spec.find(':');
  const PotentialInfo& info = catalogue_entry(spec.substr(0, colon), spec);
  const Items items = spec_items(spec, colon);
  check_keys(info, items);
  const SpecValues v = spec_values(info, items, default_dim, spec);
  if (v.has(kShiftKey) && !v.has("rc")) throw InvalidArgument(kFn, kShiftKey, quote_input(v.text(kShiftKey)), "needs rc= (the cut radius)");
  Potential p = info.make(v);
  check_representable(info, p, spec);
  if (!v.has("rc")) return p;
  const Shift shift = v.has(kShiftKey) ? shift_value(v.text(kShiftKey)) : default_shift();
  Potential t = TruncatedPotential(p, v.get("rc", 0), shift);
  check_representable(info, t, spec);
  return t;
}

}  // namespace ktc
