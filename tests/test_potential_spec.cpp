#include <ktc/potential/potential_spec.hpp>

#include <catch2/catch.hpp>

#include "spec_error.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace ktc;

TEST_CASE("potential specs parse to the right potential", "[potential][spec]") {
  const Potential l = parse_potential("lucy");
  CHECK(std::holds_alternative<Lucy>(l.variant()));
  CHECK(l.dim() == 2);
  CHECK(l.range() == 1);
  const Potential l3 = parse_potential("lucy:dim=3,h=2");
  CHECK(l3.dim() == 3);
  CHECK(l3.range() == 2);
  CHECK(l3.phi0() == Approx(105 / (16 * pi * 8)).epsilon(1e-15));
  CHECK(parse_potential("lucy", 3).dim() == 3);
  CHECK(std::holds_alternative<WendlandC2>(parse_potential("wendland-c2:dim=2").variant()));
  CHECK(std::holds_alternative<CubicSpline>(parse_potential("m4").variant()));
  CHECK(std::holds_alternative<QuinticSpline>(parse_potential("m6:h=3").variant()));
  CHECK(parse_potential("hard-disk").dim() == 2);
  CHECK(parse_potential("hard-sphere").dim() == 3);
  CHECK(parse_potential("lj").dim() == 3);
  const Potential hp = parse_potential("hoover-posch:sigma=2,eps=0.5");
  CHECK(hp.range() == 2);
  CHECK(hp.phi0() == 0.5);
  const Potential ip = parse_potential("inverse-power:n=2,eps=0.25");
  CHECK(ip.phi(1.0) == 0.25);
  CHECK(ip.phi(2.0) == Approx(0.0625));
  const Potential g = parse_potential("gaussian:qc=2.5");
  CHECK(g.range() == 1);
}

TEST_CASE("spec() round-trips through the parser", "[potential][spec]") {
  for (const char* s : {"lucy:dim=3,h=2", "wendland-c6:dim=2,h=0.5", "gaussian:dim=3,h=1,qc=2.5",
                        "lennard-jones:dim=3,eps=2,sigma=1.5", "inverse-power:dim=2,n=2,eps=1,sigma=1",
                        "hard-disk:dim=2,sigma=1"}) {
    const Potential p = parse_potential(s);
    CHECK(p.spec() == s);
    const Potential q = parse_potential(p.spec());
    CHECK(q.phi(0.7) == p.phi(0.7));
  }
}

TEST_CASE("bad specs give clear errors", "[potential][spec][errors]") {
  auto message = [](const std::string& spec) {
    try {
      parse_potential(spec);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CHECK(message("nosuch").find("unknown potential") != std::string::npos);
  CHECK(message("nosuch").find("lucy") != std::string::npos);  // lists the known names
  CHECK(message("lucy:foo=1").find("unknown key") != std::string::npos);
  CHECK(message("lucy:h=abc").find("not a finite number") != std::string::npos);
  CHECK(message("lucy:h=-1").find("h = -1") != std::string::npos);
  CHECK(message("lucy:h=nan").find("not a finite number") != std::string::npos);
  CHECK(message("lucy:dim=4").find("dim") != std::string::npos);
  CHECK(message("lucy:dim=2.5").find("dim") != std::string::npos);
  CHECK(message("lucy:h").find("key=value") != std::string::npos);
  CHECK(message("lucy:h=1,h=2").find("twice") != std::string::npos);
  CHECK(message("").find("empty") != std::string::npos);
  CHECK(message("hoover-posch:h=1,sigma=1").find("not both") != std::string::npos);
  CHECK(message("gaussian:qc=0").find("qc") != std::string::npos);
  CHECK_FALSE(potential_help().empty());
  CHECK(potential_help().find("wendland-c4") != std::string::npos);
}

TEST_CASE("potential spec: the truncated inverse power is continuous, finite-range and parses back (energy-shifted by default)", "[potential_spec]") {
  const Potential p = parse_potential("ipl:n=48,rc=1.2");
  CHECK(p.range() == 1.2);
  CHECK(p.phi(1.2 - 1e-12) == Approx(0).margin(1e-9));
  CHECK(p.phi(1.3) == 0);
  CHECK(p.phi(1.0) == Approx(1 - std::pow(1 / 1.2, 48)).epsilon(1e-14));
  CHECK(p.dphi(1.0) == Approx(-48).epsilon(1e-14));
  CHECK(p.spec() == "inverse-power:dim=2,n=48,eps=1,sigma=1,rc=1.2,shift=energy");  // the default shift
  CHECK(parse_potential(p.spec()).spec() == p.spec());
  CHECK_THROWS_AS(parse_potential("ipl:rc=-1"), InvalidArgument);
}

namespace {

using ktc_test::has;
using ktc_test::spec_error;

}  // namespace

TEST_CASE("potential spec: numbers are parsed whole and finite", "[potential_spec]") {
  double x = -7;
  for (const char* bad : {"", " 1", "1 ", "1x", "1.2abc", "abc", "nan", "inf", "-inf", "1e400", "-1e400", "1e", "+", ".", "1,2", "0x", "0x10", "0x1p-3", "infinity"}) {
    INFO(bad);
    CHECK_FALSE(parse_finite_number(bad, x));
    CHECK(number_problem(bad, x) != nullptr);
    CHECK(x == -7);  // untouched
  }
  CHECK(std::string(number_problem("1e400", x)) == "overflows a double");
  CHECK(std::string(number_problem("1.2abc", x)) == "trailing characters");
  CHECK(std::string(number_problem(" 1", x)) == "contains blanks");
  CHECK(std::string(number_problem("nan", x)) == "not finite");
  CHECK(std::string(number_problem("", x)) == "empty");
  CHECK(std::string(number_problem("0x10", x)) == "not in decimal notation");
  CHECK(std::string(number_problem(std::string("1\0" "2", 3), x)) == "trailing characters");  // an embedded NUL
  CHECK((parse_finite_number("2.5", x) && x == 2.5));
  CHECK((parse_finite_number("-0", x) && x == 0));
  CHECK((parse_finite_number("1e-400", x) && x == 0));  // an underflow is a finite number
  CHECK((parse_finite_number("4.9e-324", x) && x > 0));  // the least subnormal
  CHECK((parse_finite_number("1.7976931348623157e308", x) && std::isfinite(x)));
}

TEST_CASE("potential spec: every malformed item is refused, naming the key and the value", "[potential_spec]") {
  CHECK(has(spec_error("lucy:h="), "h = \"\" (empty value)"));
  CHECK(has(spec_error("lucy:=1"), "empty key"));
  CHECK(has(spec_error("lucy:h=1,"), "trailing comma"));
  CHECK(has(spec_error("lucy:,h=1"), "stray"));
  CHECK(has(spec_error("lucy:h=1,,dim=2"), "stray"));
  CHECK(has(spec_error("lucy:"), "nothing after ':'"));
  CHECK(has(spec_error("lucy:h"), "expected key=value"));
  CHECK(has(spec_error("lucy:h=1x"), "h = \"1x\" (not a finite number: trailing characters)"));
  CHECK(has(spec_error("lucy:h=1e400"), "h = \"1e400\" (not a finite number: overflows a double)"));
  CHECK(has(spec_error("lucy:h=NaN"), "not finite"));
  CHECK(has(spec_error("lucy:h=0x10"), "h = \"0x10\" (not a finite number: not in decimal notation)"));
  CHECK(has(spec_error("lucy:h= 1"), "blanks"));
  CHECK(has(spec_error("lucy: h=1"), "key = \" h\" (contains blanks)"));
  CHECK(has(spec_error("lucy:h=1 "), "blanks"));
  CHECK(has(spec_error("lucy:dim=2.5"), "dim = \"2.5\" (must be 2 or 3)"));
  CHECK(has(spec_error("lucy:dim=4"), "dim = \"4\" (must be 2 or 3)"));
  CHECK(has(spec_error("lucy:h=1,h=2"), "h = \"2\" (key given twice)"));
  CHECK(has(spec_error("lucy:h=1=2"), "h = \"1=2\""));
  CHECK(has(spec_error(":h=1"), "empty potential name"));
  CHECK(has(spec_error(" lucy"), "unknown potential"));
  CHECK(has(spec_error("lucy\n"), "control character"));
  CHECK(has(spec_error("lucy:h=1\n"), "\\x0a"));  // escaped: the message stays one line
  CHECK(has(spec_error(std::string("lucy:h=1\0", 9)), "control character"));
  CHECK(has(spec_error("table:file=a,file=b"), "file = \"b\" (key given twice)"));
  CHECK(has(spec_error("table:file=a,dim=2,dim=2"), "dim = \"2\" (key given twice)"));
  CHECK(has(spec_error("table:file=a,h=1"), "unknown key for table"));
  CHECK(has(spec_error("table:dim=3.5,file=a"), "must be 2 or 3"));
  CHECK(has(spec_error("table:file="), "empty value"));
  CHECK(has(spec_error("table"), "table needs file=PATH"));
  CHECK(has(spec_error(std::string(500, 'x')), "...\""));  // a long value is cut in the message
  CHECK(has(spec_error(std::string(500, 'x')), "unknown potential"));
}

TEST_CASE("potential spec: parameters whose phi or phi' overflow a double are refused", "[potential_spec]") {
  CHECK(has(spec_error("lucy:h=1e-150"), "out of the range of a double"));  // φ(0) ≈ 1e300, φ′ = ∞
  CHECK(has(spec_error("lucy:h=1e-300"), "amplitude"));                     // φ(0) = ∞: the constructor
  CHECK(has(spec_error("lucy:h=1e300"), "amplitude"));                      // φ(0) = 0
  CHECK(has(spec_error("hoover-posch:sigma=1e-200,eps=1e200"), "out of the range of a double"));
  CHECK(has(spec_error("lj:eps=1e308,sigma=1"), "out of the range of a double"));
  CHECK(has(spec_error("lucy:h=1e-320"), "invalid argument"));  // an underflowed h: a number, then refused
  // Extreme but representable parameters still parse.
  CHECK(parse_potential("lucy:h=1e-100").phi(0.5e-100) > 0);
  CHECK(parse_potential("lucy:h=1e100").range() == 1e100);
  CHECK(parse_potential("ipl:n=1e300").phi(2) == 0);
}

namespace {

/// A parsed potential as the rest of ktc expects it: dimension 2 or 3, range > 0, φ and φ′ never
/// NaN, finite beyond the reference diameter, and on [0, range] where φ(0) is finite.
std::string defect(const Potential& p) {
  if (p.dim() != 2 && p.dim() != 3) return "dim";
  if (!(p.range() > 0)) return "range " + format_value(p.range());
  if (std::isnan(p.phi0())) return "phi0 nan";
  const double d = p.reference_diameter(), finite_from = std::isfinite(p.phi0()) ? 0.0 : std::max(p.core(), d);
  const double top = std::isfinite(p.range()) ? p.range() : 3 * d;
  for (int k = 0; k <= 48; ++k) {
    const double r = top * (k / 48.0), v = p.phi(r), dv = p.dphi(r);
    if (std::isnan(v) || std::isnan(dv)) return "nan at r = " + format_value(r);
    if (r >= finite_from && (!std::isfinite(v) || !std::isfinite(dv))) return "phi or phi' not finite at r = " + format_value(r);
  }
  return "";
}

/// A piece of a generated spec and whether it is well formed where it stands.
struct Piece {
  std::string text;
  bool ok;
};

template <class Rng>
const Piece& pick(Rng& rng, const std::vector<Piece>& v) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

std::vector<Piece> pieces(const std::vector<std::string>& good, const std::vector<std::string>& bad) {
  std::vector<Piece> out;
  for (const auto& g : good) out.push_back({g, true});
  for (const auto& b : bad) out.push_back({b, false});
  return out;
}

}  // namespace

TEST_CASE("potential spec: generated malformed specs parse to a valid potential or throw InvalidArgument", "[potential_spec][fuzz]") {
  // Specs built from pieces, each known to be well formed or not where it stands (fixed seed).
  // Every spec either parses into a potential that `defect` passes or throws ktc::InvalidArgument
  // — never another exception, never a crash (the sanitizer build runs this too); one with a
  // malformed piece always throws; one that parses parses back from its spec().
  std::vector<std::string> names{"lucy", "lucy", "hp", "m4", "m6", "wendland-c2", "gaussian", "hard-disk", "hard-sphere",
                                 "inverse-power", "ipl", "lennard-jones", "lj", "cubic-spline", "wendland-c6"};
  const std::vector<Piece> bad_names = pieces({}, {"", " ", "LUCY", "luc", "lucy ", "nosuch", "lucy:lucy", "\xc3\xa9"});
  const std::vector<Piece> keys = pieces({"dim", "h", "h", "sigma", "eps", "n", "rc", "qc", "dim"},
                                         {"", " ", "h ", " h", "H", "x", "file", "=", "h=h", "k", "\t"});
  const std::vector<Piece> values = pieces(
      {"1", "2", "3", "0.5", "12", "-1", "0", "-0", "2.5", "4", "1e-400", "1e-320", "4.9e-324", "1e-300", "1e-200",
       "1e-150", "1e-100", "1e100", "1e150", "1e300", "1e308", "1.7976931348623157e308", "1e-5",
       "2e0", "3.0", "0.999999999999", std::string(300, '9'), "1", "2", "0.5", "3"},
      {"", "1x", "1e400", "-1e400", "nan", "NaN", "inf", "-inf", " 1", "1 ", "abc", "1e", ".", "+", "1.0.0", "=1", "1=2", "0x10", "0x1p-3",
       "\x01", "\t", "\xc3\xa9", "1" + std::string(400, '0')});
  const std::vector<Piece> seps = pieces({":", ":", ":", ":"}, {"", "::", ": ", ";"});
  const std::vector<Piece> joins = pieces({",", ",", ",", ",", ",", ","}, {",,", ", ", ";", ""});
  const std::vector<Piece> eqs = pieces({"=", "=", "=", "=", "=", "="}, {"", "==", " ="});
  std::mt19937 rng(20);  // issue 20
  std::vector<std::string> failures;
  int parsed = 0, refused = 0;
  for (int n = 0; n < 4000; ++n) {
    const bool known = std::uniform_int_distribution<int>(0, 9)(rng) > 0;
    const PotentialInfo* info = nullptr;
    const std::string name = known ? names[std::uniform_int_distribution<std::size_t>(0, names.size() - 1)(rng)] : pick(rng, bad_names).text;
    for (const auto& e : potential_catalogue())
      if (e.name == name || std::find(e.aliases.begin(), e.aliases.end(), name) != e.aliases.end()) info = &e;
    std::string spec = name;
    bool malformed = info == nullptr;
    const int items = std::uniform_int_distribution<int>(-1, 4)(rng);  // -1: no ':' at all
    if (items >= 0) {
      const Piece& s = pick(rng, seps);
      spec += s.text, malformed = malformed || !s.ok || items == 0;
    }
    std::vector<std::string> used;
    for (int i = 0; i < items; ++i) {
      const Piece& j = pick(rng, joins);
      const Piece& k = pick(rng, keys);
      const Piece& e = pick(rng, eqs);
      const Piece& v = pick(rng, values);
      if (i) spec += j.text, malformed = malformed || !j.ok;
      spec += k.text + e.text + v.text;
      const bool key_ok = k.ok && info && info->takes(k.text);
      malformed = malformed || !key_ok || !e.ok || !v.ok || std::find(used.begin(), used.end(), k.text) != used.end();
      used.push_back(k.text);
    }
    if (std::uniform_int_distribution<int>(0, 20)(rng) == 0) spec += pick(rng, joins).text, malformed = malformed || items >= 0;
    if (info && spec == name) malformed = false;  // a bare name (the empty separators and joins add nothing)
    try {
      const Potential p = parse_potential(spec, std::uniform_int_distribution<int>(2, 3)(rng));
      ++parsed;
      const std::string d = defect(p);
      if (!d.empty()) failures.push_back(spec + ": a potential with " + d);
      if (malformed) failures.push_back(spec + ": malformed, yet parsed");
      const double r = 0.5 * (std::isfinite(p.range()) ? p.range() : p.reference_diameter());
      const Potential q = parse_potential(p.spec());
      if (!(q.phi(r) == p.phi(r))) failures.push_back(spec + ": its spec() " + p.spec() + " parses to another potential");
    } catch (const InvalidArgument&) {
      ++refused;
    } catch (const std::exception& e) {
      failures.push_back(spec + ": " + e.what());
    }
  }
  INFO("parsed " << parsed << ", refused " << refused);
  std::string first;
  for (std::size_t i = 0; i < std::min<std::size_t>(failures.size(), 10); ++i) first += failures[i] + "\n";
  INFO(failures.size() << " failures, the first:\n" << first);
  CHECK(failures.empty());
  CHECK(parsed > 200);   // the generator makes valid specs too,
  CHECK(refused > 2000);  // and mostly malformed ones
}
