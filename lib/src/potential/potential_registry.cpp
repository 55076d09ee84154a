// The potential registry: see ktc/potential/potential_registry.hpp.
#include "ktc/potential/potential_registry.hpp"

#include <algorithm>
#include <sstream>
#include <utility>
#include <variant>

namespace ktc {
namespace {

/// Every alternative's entries, in the variant's order, each with the truncation keys appended.
template <class... Ts>
std::vector<PotentialInfo> collect(const std::variant<Ts...>*) {
  std::vector<PotentialInfo> all;
  for (const std::vector<PotentialInfo>& entries : {Ts::registry()...})
    for (PotentialInfo e : entries) {
      e.keys.insert(e.keys.end(), truncation_keys().begin(), truncation_keys().end());
      all.push_back(std::move(e));
    }
  return all;
}

}  // namespace

SpecValues::SpecValues(std::string spec, int dim, std::map<std::string, double> numbers, std::map<std::string, std::string> texts)
    : spec_(std::move(spec)), dim_(dim), numbers_(std::move(numbers)), texts_(std::move(texts)) {}

double SpecValues::get(const std::string& key, double fallback) const {
  const auto it = numbers_.find(key);
  return it == numbers_.end() ? fallback : it->second;
}

std::string SpecValues::text(const std::string& key) const {
  const auto it = texts_.find(key);
  return it == texts_.end() ? std::string() : it->second;
}

bool PotentialInfo::takes(const std::string& key) const {
  return std::any_of(keys.begin(), keys.end(), [&key](const PotentialKey& k) { return k.name == key; });
}

const std::vector<PotentialKey>& truncation_keys() {
  static const std::vector<PotentialKey> keys{
      {"rc", "cut radius: phi_t = 0 beyond it (TruncatedPotential)"},
      {"shift", std::string("energy|force|none, with rc; default ") + to_string(default_shift())}};
  return keys;
}

const std::vector<PotentialInfo>& potential_catalogue() {
  static const std::vector<PotentialInfo> cat = collect(static_cast<const Potential::Variant*>(nullptr));
  return cat;
}

const PotentialInfo* find_potential_info(const std::string& name) {
  for (const PotentialInfo& e : potential_catalogue()) {
    if (e.name == name) return &e;
    for (const std::string& a : e.aliases)
      if (a == name) return &e;
  }
  return nullptr;
}

std::string potential_help() {
  std::ostringstream os;
  os << "Potentials (SPEC = name[:key=value,...]):\n";
  for (const auto& p : potential_catalogue()) {
    os << "  " << p.name;
    for (const auto& a : p.aliases) os << " | " << a;
    os << "  keys:";
    bool first = true;
    for (const auto& k : p.keys) {
      if (std::any_of(truncation_keys().begin(), truncation_keys().end(), [&k](const PotentialKey& t) { return t.name == k.name; })) continue;
      os << (first ? " " : ",") << k.name;
      first = false;
    }
    os << "\n      " << p.description << "\n";
  }
  os << "  Every potential also takes rc=R,shift=energy|force|none: phi cut at R (0 beyond), minus phi(R)\n"
     << "      (energy, the default), minus phi(R) + (r-R)phi'(R) (force) or nothing (none).\n";
  return os.str();
}

}  // namespace ktc
