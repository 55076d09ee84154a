#include <ktc/mixture/mixture.hpp>
#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/core/suggest.hpp>

#include "core/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <type_traits>

namespace ktc {

namespace {

template <class T>
struct is_kernel : std::false_type {};
template <class Shape>
struct is_kernel<Kernel<Shape>> : std::true_type {};

std::string pair_text(const Potential& a, const Potential& b) { return quote_input(a.spec()) + " and " + quote_input(b.spec()); }

[[noreturn]] void refuse(const Potential& a, const Potential& b, MixingRule rule, const std::string& why) {
  throw InvalidArgument("mix_potentials", "rule", to_string(rule), "cannot mix " + pair_text(a, b) + ": " + why);
}

/// ∫ φ d^D r of a kernel: its amplitude times the shape's unit-ball integral times h^D.
template <class Shape>
double strength(const Kernel<Shape>& k) {
  return k.amplitude() * k.shape().norm()[k.dim() == 2 ? 0 : 1] * std::pow(k.range(), k.dim());
}

template <class Shape>
Potential mean_range(const Kernel<Shape>& a, const Kernel<Shape>& b) {
  const double h = 0.5 * (a.range() + b.range());
  const double s = std::sqrt(strength(a) * strength(b));
  return Kernel<Shape>(a.dim(), h, s / (a.shape().norm()[a.dim() == 2 ? 0 : 1] * std::pow(h, a.dim())), a.shape());
}

template <class Shape>
Potential mean_kernel(const Kernel<Shape>& a, const Kernel<Shape>& b, const std::string& spec) {
  const double sa = strength(a), sb = strength(b);
  const double ca = 0.5 * std::sqrt(sb / sa), cb = 0.5 * std::sqrt(sa / sb);
  UserPotentialSpec u;
  u.phi = [a, b, ca, cb](double r) { return ca * a.phi(r) + cb * b.phi(r); };
  u.dphi = [a, b, ca, cb](double r) { return ca * a.dphi(r) + cb * b.dphi(r); };
  u.increment = [a, b, ca, cb](double r0, double dr, long* evals) {
    return ca * a.phi_increment(r0, dr, evals) + cb * b.phi_increment(r0, dr, evals);  // cancellation-free, as each kernel's
  };
  u.range = std::max(a.range(), b.range());
  u.dim = a.dim();
  // Break points: where the shorter kernel ends, then the kernels' own knots, at most the four a
  // user potential takes (beyond four, the knots of the wider kernel are left to the adaptive rules).
  std::vector<double> knots;
  if (std::min(a.range(), b.range()) < u.range) knots.push_back(std::min(a.range(), b.range()));
  for (const Kernel<Shape>* k : {a.range() <= b.range() ? &a : &b, a.range() <= b.range() ? &b : &a}) {
    const Knots kk = k->knots();
    for (int i = 0; i < kk.size; ++i)
      if (kk.r[i] > 0 && kk.r[i] < u.range && knots.size() < 4 &&
          std::find(knots.begin(), knots.end(), kk.r[i]) == knots.end())
        knots.push_back(kk.r[i]);
  }
  std::sort(knots.begin(), knots.end());
  u.knots = knots;
  u.name = "mean-kernel";
  u.spec = spec;
  return UserPotential(std::move(u));
}

double parameter(const std::vector<Parameter>& ps, const std::string& key) {
  for (const Parameter& p : ps)
    if (p.first == key) return p.second;
  return std::nan("");
}

/// σ arithmetic, ε geometric, every other parameter equal, the potential rebuilt by its registry
/// entry: the rule applies to every catalogue potential with a σ key (hard disks and spheres,
/// inverse-power, Lennard-Jones, Mie).
Potential lorentz_berthelot(const Potential& pa, const Potential& pb) {
  const PotentialInfo* info = find_potential_info(pa.name());
  const std::vector<Parameter> a = pa.parameters(), b = pb.parameters();
  if (!info || pa.name() != pb.name() || std::isnan(parameter(a, "sigma")))
    refuse(pa, pb, MixingRule::lorentz_berthelot,
           "it applies to two potentials of one type with a sigma (kernels: mean-range or mean-kernel)");
  std::map<std::string, double> mixed;
  for (const Parameter& p : a) {
    const double q = parameter(b, p.first);
    if (p.first == "sigma") mixed[p.first] = 0.5 * (p.second + q);
    else if (p.first == "eps") mixed[p.first] = std::sqrt(p.second * q);
    else if (p.second == q) mixed[p.first] = p.second;
    else refuse(pa, pb, MixingRule::lorentz_berthelot, "their " + p.first + " differ");
  }
  return info->make(SpecValues(pa.name(), pa.dim(), mixed, {}));
}

Potential kernel_rule(const Potential& pa, const Potential& pb, MixingRule rule) {
  const std::string spec = std::string(to_string(rule)) + "(" + pa.spec() + ";" + pb.spec() + ")";
  return std::visit(
      [&](const auto& a, const auto& b) -> Potential {
        using A = std::decay_t<decltype(a)>;
        using B = std::decay_t<decltype(b)>;
        if constexpr (is_kernel<A>::value && std::is_same_v<A, B>) {
          return rule == MixingRule::mean_range ? mean_range(a, b) : mean_kernel(a, b, spec);
        } else {
          refuse(pa, pb, rule, "it applies to two kernels of one shape (other potentials: lorentz-berthelot)");
        }
      },
      pa.variant(), pb.variant());
}

}  // namespace

const std::vector<MixingRule>& mixing_rules() {
  static const std::vector<MixingRule> all{MixingRule::none, MixingRule::lorentz_berthelot, MixingRule::mean_range,
                                           MixingRule::mean_kernel};
  return all;
}

const char* to_string(MixingRule rule) noexcept {
  switch (rule) {
    case MixingRule::none: return "none";
    case MixingRule::lorentz_berthelot: return "lorentz-berthelot";
    case MixingRule::mean_range: return "mean-range";
    case MixingRule::mean_kernel: return "mean-kernel";
  }
  return "?";
}

std::vector<std::string> mixing_rule_names() {
  std::vector<std::string> names;
  for (MixingRule r : mixing_rules()) names.emplace_back(to_string(r));
  return names;
}

std::string mixing_rule_choices() {
  std::string s;
  for (MixingRule r : mixing_rules())
    s += std::string(s.empty() ? "" : " | ") + to_string(r) + (r == MixingRule::none ? " (default)" : "");
  return s;
}

MixingRule mixing_rule_from_string(const std::string& name) {
  return detail::enum_from_string("mixing_rule_from_string", name, mixing_rules(), "rule");
}

Potential mix_potentials(const Potential& a, const Potential& b, MixingRule rule) {
  if (a.dim() != b.dim()) refuse(a, b, rule, "their dimensions differ");
  if (std::get_if<TruncatedPotential>(&a.variant()) || std::get_if<TruncatedPotential>(&b.variant()))
    refuse(a, b, rule, "a truncated potential's cut radius has no rule: give the unlike potential");
  switch (rule) {
    case MixingRule::none: refuse(a, b, rule, "no rule: give the unlike potential");
    case MixingRule::lorentz_berthelot: return lorentz_berthelot(a, b);
    case MixingRule::mean_range:
    case MixingRule::mean_kernel: return kernel_rule(a, b, rule);
  }
  refuse(a, b, rule, "unknown rule");
}

}  // namespace ktc

namespace ktc {

namespace {

void check_species(const std::vector<MixtureSpecies>& species) {
  static const char* fn = "Mixture";
  if (species.empty()) throw InvalidArgument(fn, "species", "none", "a mixture needs at least one species");
  std::set<std::string> names;
  for (const MixtureSpecies& s : species) {
    if (s.name.empty()) throw InvalidArgument(fn, "species name", "\"\"", "must not be empty");
    if (!names.insert(s.name).second) throw InvalidArgument(fn, "species name", quote_input(s.name), "is given twice");
    if (!(s.mass > 0) || !std::isfinite(s.mass))
      throw InvalidArgument(fn, "mass of " + s.name, format_value(s.mass), "must be positive and finite");
    if (s.potential.dim() != species.front().potential.dim())
      throw InvalidArgument(fn, "potential of " + s.name, quote_input(s.potential.spec()),
                            "has dim " + std::to_string(s.potential.dim()) + ", " + species.front().name + "'s has " +
                                std::to_string(species.front().potential.dim()));
  }
}

/// An unlike pair neither given nor mixed: what to give instead (the pair, or a rule and its words).
[[noreturn]] void refuse_missing_pair(const std::string& pair) {
  std::vector<std::string> rules = mixing_rule_names();
  rules.erase(std::remove(rules.begin(), rules.end(), to_string(MixingRule::none)), rules.end());
  throw InvalidArgument("Mixture", "unlike potential", pair,
                        "is not given and there is no mixing rule: give the pair (" + pair +
                            "=POTENTIAL) or a rule (rule= in Python, --rule in the apps): " + word_list(rules));
}

}  // namespace

Mixture::Mixture(std::vector<MixtureSpecies> species, MixingRule rule, const std::map<std::pair<int, int>, Potential>& unlike)
    : species_(std::move(species)), rule_(rule) {
  check_species(species_);
  dim_ = species_.front().potential.dim();
  const int S = size();
  std::map<std::pair<int, int>, const Potential*> given;
  for (const auto& [ij, p] : unlike) {
    const auto [i, j] = ij;
    if (i < 0 || j < 0 || i >= S || j >= S || i == j)
      throw InvalidArgument("Mixture", "unlike pair", "(" + std::to_string(i) + ", " + std::to_string(j) + ")",
                            "must be two different species indices in 0 … " + std::to_string(S - 1));
    if (!given.emplace(std::minmax(i, j), &p).second)
      throw InvalidArgument("Mixture", "unlike pair", species_[static_cast<std::size_t>(i)].name + "-" +
                                                          species_[static_cast<std::size_t>(j)].name, "is given twice");
    if (p.dim() != dim_) throw InvalidArgument("Mixture", "unlike potential", quote_input(p.spec()), "has another dim");
  }
  for (int i = 0; i < S; ++i)
    for (int j = i; j < S; ++j) {
      const auto it = given.find({i, j});
      const Potential& like = species_[static_cast<std::size_t>(i)].potential;
      if (i == j) pairs_.push_back(like), by_rule_.push_back(false);
      else if (it != given.end()) pairs_.push_back(*it->second), by_rule_.push_back(false);
      else if (rule == MixingRule::none)
        refuse_missing_pair(species_[static_cast<std::size_t>(i)].name + "-" + species_[static_cast<std::size_t>(j)].name);
      else pairs_.push_back(mix_potentials(like, species_[static_cast<std::size_t>(j)].potential, rule)), by_rule_.push_back(true);
    }
}

std::size_t Mixture::index(int i, int j) const {
  const int S = size();
  if (i < 0 || j < 0 || i >= S || j >= S)
    throw InvalidArgument("Mixture::pair", "(i, j)", "(" + std::to_string(i) + ", " + std::to_string(j) + ")",
                          "outside 0 … " + std::to_string(S - 1));
  if (i > j) std::swap(i, j);
  return static_cast<std::size_t>(i * S - i * (i - 1) / 2 + (j - i));
}

const Potential& Mixture::pair(int i, int j) const { return pairs_[index(i, j)]; }
bool Mixture::by_rule(int i, int j) const { return by_rule_[index(i, j)]; }

int Mixture::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (species_[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

void check_mole_fractions(const char* fn, const std::vector<double>& x, int species) {
  if (static_cast<int>(x.size()) != species)
    throw InvalidArgument(fn, "mole fractions", std::to_string(x.size()) + " values",
                          "must be one per species (" + std::to_string(species) + ")");
  double sum = 0;
  for (double v : x) {
    if (!(v > 0) || !std::isfinite(v))
      throw InvalidArgument(fn, "mole fraction", format_value(v), "must be positive and finite (a tracer: give it a small x)");
    sum += v;
  }
  if (!(std::fabs(sum - 1) <= 1e-12))
    throw InvalidArgument(fn, "mole fractions", "sum " + format_value(sum), "must sum to 1 (they are not renormalised)");
}

}  // namespace ktc
