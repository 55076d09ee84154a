#include <ktc/mixture/mixture_spec.hpp>

#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <cctype>

namespace ktc {

namespace {

constexpr const char* fn = "parse_mixture";

void check_name(const std::string& name, const std::string& text) {
  bool ok = !name.empty() && std::isalpha(static_cast<unsigned char>(name[0]));
  for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!ok)
    throw InvalidArgument(fn, "species name", quote_input(name),
                          "in " + quote_input(text) + " must be a letter followed by letters, digits or '_'");
}

/// NAME=REST at the first '='.
std::pair<std::string, std::string> split_name(const std::string& text, const char* what) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InvalidArgument(fn, what, quote_input(text), std::string("must be ") +
                                                          (std::string(what) == "pair" ? "NAME-NAME=POTENTIAL" : "NAME=POTENTIAL[;m=MASS]"));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

/// "A=lucy:h=1,m=2": a mass written as a key of a potential that has no key m. Refused with the
/// spec as it should be written ("A=lucy:h=1;m=2"), before the potential's parser calls m an unknown key.
void check_mass_key(const std::string& name, const std::string& spec, const std::string& text) {
  const std::size_t colon = spec.find(':');
  const PotentialInfo* info = colon == std::string::npos ? nullptr : find_potential_info(spec.substr(0, colon));
  if (!info || info->takes("m")) return;
  std::string items = "," + spec.substr(colon + 1) + ",";
  const std::size_t at = items.find(",m=");
  if (at == std::string::npos) return;
  const std::size_t end = items.find(',', at + 1);
  const std::string mass = items.substr(at + 1, end - at - 1);
  items.erase(at, end - at);
  const std::string rest = items.size() > 1 ? ":" + items.substr(1, items.size() - 2) : "";
  throw InvalidArgument(fn, "species", quote_input(text),
                        info->name + " has no key m: the mass goes after a semicolon, " +
                            quote_input(name + "=" + spec.substr(0, colon) + rest + ";" + mass));
}

}  // namespace

MixtureSpecies parse_species(const std::string& text, int default_dim) {
  const auto [name, rest] = split_name(text, "species");
  check_name(name, text);
  std::string spec = rest;
  double mass = 1;
  const std::size_t semi = rest.find(';');
  if (semi != std::string::npos) {
    spec = rest.substr(0, semi);
    const std::string m = rest.substr(semi + 1);
    if (m.rfind("m=", 0) != 0)
      throw InvalidArgument(fn, "species", quote_input(text), "takes only ';m=MASS' after its potential");
    const char* why = number_problem(m.substr(2), mass);
    if (why) throw InvalidArgument(fn, "mass", quote_input(m.substr(2)), std::string("in ") + quote_input(text) + ": " + why);
    if (!(mass > 0)) throw InvalidArgument(fn, "mass", quote_input(m.substr(2)), "in " + quote_input(text) + " must be positive");
  }
  check_mass_key(name, spec, text);
  return {name, mass, parse_potential(spec, default_dim)};
}

PairSpec parse_pair(const std::string& text, int default_dim) {
  const auto [names, spec] = split_name(text, "pair");
  const std::size_t dash = names.find('-');
  if (dash == std::string::npos) throw InvalidArgument(fn, "pair", quote_input(text), "must be NAME-NAME=POTENTIAL");
  return {names.substr(0, dash), names.substr(dash + 1), parse_potential(spec, default_dim)};
}

Mixture parse_mixture(const std::vector<std::string>& species, const std::vector<std::string>& pairs, const std::string& rule,
                      int default_dim) {
  std::vector<MixtureSpecies> list;
  for (const std::string& s : species) list.push_back(parse_species(s, default_dim));
  const MixingRule r = mixing_rule_from_string(rule);
  auto index = [&](const std::string& name, const std::string& text) {
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name) return static_cast<int>(i);
    throw InvalidArgument(fn, "pair", quote_input(text), "names " + quote_input(name) + ", which is not a species");
  };
  std::map<std::pair<int, int>, Potential> unlike;
  const int dim = list.empty() ? default_dim : list.front().potential.dim();
  for (const std::string& p : pairs) {
    PairSpec pair = parse_pair(p, dim);
    const int i = index(pair.first, p), j = index(pair.second, p);
    if (!unlike.emplace(std::make_pair(i, j), std::move(pair.potential)).second || unlike.count({j, i}))
      throw InvalidArgument(fn, "pair", quote_input(p), "is given twice");
  }
  return Mixture(std::move(list), r, unlike);
}

std::string species_text(const MixtureSpecies& s) { return s.name + "=" + s.potential.spec() + ";m=" + format_value(s.mass); }

std::string pair_text(const Mixture& mix, int i, int j) {
  return mix.species(i).name + "-" + mix.species(j).name + "=" + mix.pair(i, j).spec();
}

MixtureText mixture_text(const Mixture& mix) {
  MixtureText t;
  t.rule = to_string(mix.rule());
  for (int i = 0; i < mix.size(); ++i) t.species.push_back(species_text(mix.species(i)));
  for (int i = 0; i < mix.size(); ++i)
    for (int j = i + 1; j < mix.size(); ++j)
      if (!mix.by_rule(i, j)) t.pairs.push_back(pair_text(mix, i, j));
  return t;
}

}  // namespace ktc
