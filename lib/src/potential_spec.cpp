#include "ktc/potential_spec.hpp"

#include <ktc/tabulated_potential.hpp>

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

const std::vector<std::string> kKernelKeys{"dim", "h"};

}  // namespace

const std::vector<PotentialInfo>& potential_catalogue() {
  static const std::vector<PotentialInfo> cat{
      {"lucy", {}, kKernelKeys, "Lucy (1+3r/h)(1-r/h)^3, unit integral (5/pi h^2 in 2D) [default]", true},
      {"hoover-posch", {"hp"}, {"dim", "h", "sigma", "eps"}, "eps[1-(r/sigma)^2]^4; eps defaults to unit integral (5/pi sigma^2 in 2D)", true},
      {"cubic-spline", {"m4"}, kKernelKeys, "cubic B-spline M4, support radius h, unit integral", true},
      {"quintic-spline", {"m6"}, kKernelKeys, "quintic spline M6, support radius h, unit integral", true},
      {"wendland-c2", {}, kKernelKeys, "Wendland C2 (1-q)^4(1+4q), unit integral", true},
      {"wendland-c4", {}, kKernelKeys, "Wendland C4 (1-q)^6(1+6q+35q^2/3), unit integral", true},
      {"wendland-c6", {}, kKernelKeys, "Wendland C6 (1-q)^8(1+8q+25q^2+32q^3), unit integral", true},
      {"gaussian", {"truncated-gaussian"}, {"dim", "h", "qc"}, "exp(-(qc r/h)^2)-exp(-qc^2) for r<h (qc=3), unit integral", true},
      {"hard-disk", {}, {"dim", "sigma"}, "hard disks of diameter sigma (dim=2)"},
      {"hard-sphere", {}, {"dim", "sigma"}, "hard spheres of diameter sigma (dim=3)"},
      {"table", {}, {"dim", "file"}, "phi(r) from a two-column file r phi, from r = 0 to the range (phi = 0 there); cubic spline", true},
      {"inverse-power", {"ipl"}, {"dim", "n", "eps", "sigma", "rc"},
       "eps (sigma/r)^n (n=12 unless given); with rc: eps[(sigma/r)^n - (sigma/rc)^n] for r < rc"},
      {"lennard-jones", {"lj"}, {"dim", "eps", "sigma"}, "4 eps[(sigma/r)^12-(sigma/r)^6] (dim=3)"},
  };
  return cat;
}

std::string potential_help() {
  std::ostringstream os;
  os << "Potentials (SPEC = name[:key=value,...]):\n";
  for (const auto& p : potential_catalogue()) {
    os << "  " << p.name;
    for (const auto& a : p.aliases) os << " | " << a;
    os << "  keys:";
    for (std::size_t i = 0; i < p.keys.size(); ++i) os << (i ? "," : " ") << p.keys[i];
    os << "\n      " << p.description << "\n";
  }
  return os.str();
}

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

namespace {

using Items = std::vector<std::pair<std::string, std::string>>;

constexpr const char* kPathKey = "file";  // the one key whose value is text (table:file=PATH), not a number

void check_characters(const std::string& spec) {
  for (const char c : spec) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) throw InvalidArgument(kFn, "spec", quote_input(spec), "contains a control character");
  }
}

const PotentialInfo& catalogue_entry(const std::string& name, const std::string& spec) {
  if (name.empty()) throw InvalidArgument(kFn, "spec", quote_input(spec), "empty potential name");
  for (const auto& p : potential_catalogue())
    if (p.name == name || std::find(p.aliases.begin(), p.aliases.end(), name) != p.aliases.end()) return p;
  std::string known;
  for (const auto& p : potential_catalogue()) known += (known.empty() ? "" : ", ") + p.name;
  throw InvalidArgument(kFn, "name", quote_input(name), "unknown potential; known: " + known);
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
    if (std::find(info.keys.begin(), info.keys.end(), key) != info.keys.end()) continue;
    std::string keys;
    for (const auto& k : info.keys) keys += (keys.empty() ? "" : ", ") + k;
    throw InvalidArgument(kFn, key, quote_input(val), "unknown key for " + info.name + "; keys: " + keys);
  }
}

double number(const std::string& key, const std::string& val) {
  double x = 0;
  if (const char* why = number_problem(val, x)) throw InvalidArgument(kFn, key, quote_input(val), std::string("not a finite number: ") + why);
  if (key == "dim" && x != 2 && x != 3) throw InvalidArgument(kFn, key, quote_input(val), "must be 2 or 3");
  return x;
}

std::map<std::string, double> numbers(const Items& items) {
  std::map<std::string, double> kv;
  for (const auto& [key, val] : items)
    if (key != kPathKey) kv[key] = number(key, val);
  return kv;
}

Potential table(const Items& items, int default_dim) {
  std::string file;
  int dim = default_dim;
  for (const auto& [key, val] : items) {
    if (key == kPathKey) file = val;
    else dim = static_cast<int>(number(key, val));  // check_keys: dim, the only other key
  }
  if (file.empty()) throw InvalidArgument(kFn, kPathKey, "\"\"", "table needs file=PATH");
  return load_tabulated_potential(file, dim);
}

Potential build(const PotentialInfo& info, std::map<std::string, double> kv, int default_dim, const std::string& spec) {
  const std::string& n = info.name;
  auto get = [&](const char* key, double def) { return kv.count(key) ? kv[key] : def; };
  int dim_default = default_dim;
  if (n == "hard-disk") dim_default = 2;
  if (n == "hard-sphere" || n == "lennard-jones") dim_default = 3;
  const double dd = get("dim", dim_default);
  if (dd != 2 && dd != 3) throw InvalidArgument(kFn, "dim", format_value(dd), "must be 2 or 3");  // before the int cast
  const int dim = static_cast<int>(dd);
  const double nan = std::nan("");
  if (n == "lucy") return Lucy(dim, get("h", 1));
  if (n == "hoover-posch") {
    if (kv.count("h") && kv.count("sigma")) throw InvalidArgument(kFn, "sigma", quote_input(spec), "give h or sigma, not both");
    return HooverPosch(dim, get("sigma", get("h", 1)), get("eps", nan));
  }
  if (n == "cubic-spline") return CubicSpline(dim, get("h", 1));
  if (n == "quintic-spline") return QuinticSpline(dim, get("h", 1));
  if (n == "wendland-c2") return WendlandC2(dim, get("h", 1));
  if (n == "wendland-c4") return WendlandC4(dim, get("h", 1));
  if (n == "wendland-c6") return WendlandC6(dim, get("h", 1));
  if (n == "gaussian") {
    const double qc = get("qc", 3);
    require_positive(kFn, "qc", qc);
    return TruncatedGaussian(dim, get("h", 1), nan, shapes::TruncatedGaussian{qc});
  }
  if (n == "hard-disk" || n == "hard-sphere") return HardSphere(dim, get("sigma", 1));
  if (n == "inverse-power") {
    const InversePower full(dim, get("n", 12), get("eps", 1), get("sigma", 1));
    if (!kv.count("rc")) return full;
    return truncated_inverse_power(full, get("rc", nan));
  }
  return LennardJones(dim, get("eps", 1), get("sigma", 1));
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
  if (info.name == "table") return table(items, default_dim);  // its file= is a path, not a number
  Potential p = build(info, numbers(items), default_dim, spec);
  check_representable(info, p, spec);
  return p;
}

Potential truncated_inverse_power(const InversePower& p, double rc) {
  require_positive("truncated_inverse_power", "rc", rc);
  const auto ps = p.parameters();  // dim, n, eps, sigma
  const double n = ps[1].second, eps = ps[2].second, sigma = ps[3].second, shift = eps * std::pow(sigma / rc, n);
  UserPotentialSpec u;
  u.phi = [=](double r) { return eps * std::pow(sigma / r, n) - shift; };
  u.dphi = [=](double r) { return -n * eps * std::pow(sigma / r, n) / r; };
  u.range = rc;
  u.dim = p.dim();
  u.name = "inverse-power";
  u.parameters = {ps[0], ps[1], ps[2], ps[3], {"rc", rc}};
  return UserPotential(std::move(u));
}

}  // namespace ktc
