// "Did you mean": the one close-match rule (ktc/core/suggest.hpp) and the refusals that use it — enum
// words, potential names and keys, mixture specs (issue 31, item 4).
#include <ktc/core/error.hpp>
#include <ktc/export/export.hpp>
#include <ktc/md/state.hpp>
#include <ktc/mixture/mixture.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/core/si_units.hpp>
#include <ktc/core/suggest.hpp>

#include <catch2/catch.hpp>

#include "spec_error.hpp"

#include <string>
#include <vector>

using namespace ktc;
using ktc_test::has;
using ktc_test::spec_error;

namespace {

using Words = std::vector<std::string>;

std::string mixture_error(const std::vector<std::string>& species, const std::string& rule = "none") {
  try {
    parse_mixture(species, {}, rule, 2);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace

TEST_CASE("closest_words: typos, case, abbreviations; nothing far", "[suggest]") {
  const Words orders{"converged"};
  CHECK(closest_words("conv", orders) == Words{"converged"});  // an abbreviation
  CHECK(closest_words("convreged", orders) == Words{"converged"});  // a swap of neighbours
  CHECK(closest_words("xyz", orders).empty());
  CHECK(closest_words("greenkubo", {"green-kubo", "shear", "heat", "binary"}) == Words{"green-kubo"});
  CHECK(closest_words("--temp", {"--help", "--T", "--dim", "--threads", "--rtol"}) == Words{"--T"});  // dashes ignored
  CHECK(closest_words("SI", {"reduced", "si"}) == Words{"si"});
  CHECK(closest_words("x", {"T", "h", "m"}).empty());  // one letter: only the same letter
  CHECK(closest_words("", {"a"}).empty());
  // The best first, at most three.
  CHECK(closest_words("oder", {"tol", "order", "orders"}).front() == "order");
  CHECK(closest_words("a", {"A", "A"}) == Words{"A"});  // each once
}

TEST_CASE("did_you_mean, match_word, unknown_word_reason", "[suggest]") {
  CHECK(did_you_mean("conv", {"converged"}) == "did you mean \"converged\"?");
  CHECK(did_you_mean("--temp", {"--T"}, false) == "did you mean --T?");
  CHECK(did_you_mean("lamps", {"native", "lammps"}) == "did you mean \"lammps\"?");
  CHECK(did_you_mean("xyz", {"converged"}).empty());
  CHECK(match_word("si", {"reduced", "si"}) == std::size_t{1});
  CHECK(match_word("SI", {"reduced", "si"}) == std::size_t{1});  // any case where unambiguous
  CHECK(match_word("t", {"T", "tt"}) == std::size_t{0});
  CHECK(match_word("t", {"T", "t"}) == std::size_t{1});  // the exact one wins
  CHECK(match_word("Ab", {"AB", "ab"}) == std::nullopt);  // ambiguous but for case
  CHECK(match_word("Y", {"x", "Z"}) == std::nullopt);
  CHECK(unknown_word_reason("csvv", {"table", "csv", "json"}) == "must be one of table, csv, json; did you mean \"csv\"?");
  CHECK(unknown_word_reason("xml", {"table", "csv", "json"}) == "must be one of table, csv, json");
}

TEST_CASE("enum words: any case, the accepted words and the closest", "[suggest][error]") {
  CHECK(status_from_string("OK") == Status::ok);
  CHECK(status_from_string("Budget_Exhausted") == Status::budget_exhausted);
  CHECK(thermostat_from_string("Gaussian") == Thermostat::gaussian);
  CHECK(integrator_from_string("Verlet") == Integrator::verlet);
  try {
    status_from_string("unstabel");
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(has(e.what(), "must be one of ok, max_intervals,"));
    CHECK(has(e.what(), "did you mean \"unstable\"?"));
  }
  try {
    mixing_rule_from_string("lorentz");
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(has(e.what(), "did you mean \"lorentz-berthelot\"?"));
  }
  CHECK(mixing_rule_from_string("Mean-Range") == MixingRule::mean_range);
  for (MixingRule r : mixing_rules()) CHECK(mixing_rule_from_string(to_string(r)) == r);
  CHECK(mixing_rule_choices() == "none (default) | lorentz-berthelot | mean-range | mean-kernel");
  for (Shift s : shifts()) CHECK(shift_from_string(to_string(s)) == s);
  CHECK(shift_from_string("Force") == Shift::force);
  CHECK_THROWS_WITH(shift_from_string("yes"), Catch::Contains("must be one of energy, force, none"));
  for (FitForm f : {FitForm::power_series, FitForm::sutherland, FitForm::power_law, FitForm::table})
    CHECK(fit_form_from_string(to_string(f)) == f);
  CHECK_THROWS_WITH(fit_form_from_string("sutherlnd"), Catch::Contains("did you mean \"sutherland\"?"));
  CHECK(unit_system_from_string("SI") == UnitSystem::si);
  CHECK(unit_system_from_string("Reduced") == UnitSystem::reduced);
  CHECK_THROWS_WITH(unit_system_from_string("cgs"), Catch::Contains("must be one of reduced, si"));
}

TEST_CASE("a format without a mixture form says what to do instead", "[suggest][export]") {
  CHECK_NOTHROW(require_mixture_form(find_export_format("cantera")));
  CHECK_THROWS_WITH(require_mixture_form(find_export_format("openfoam-polynomial")),
                    Catch::Contains("export each species on its own") && Catch::Contains("or use cantera"));
  CHECK_THROWS_WITH(find_export_format("openfoam-polynomal"), Catch::Contains("did you mean \"openfoam-polynomial\""));
}

TEST_CASE("potential names list the aliases and suggest the closest; keys too", "[suggest][spec]") {
  const std::string name = spec_error("lucyy");
  CHECK(has(name, "hoover-posch (hp)"));
  CHECK(has(name, "lennard-jones (lj)"));
  CHECK(has(name, "cubic-spline (m4)"));
  CHECK(has(name, "did you mean \"lucy\"?"));
  CHECK(has(spec_error("LJ"), "did you mean \"lj\"?"));
  CHECK(has(spec_error("lj:sigmaa=1"), "keys: dim, eps, sigma, rc, shift; did you mean \"sigma\"?"));
  CHECK(has(spec_error("lj:rc=2.5,shift=enrgy"), "did you mean \"energy\"?"));
}

TEST_CASE("mixture specs: a mass after a comma, a mixture without a rule", "[suggest][mixture]") {
  CHECK(has(mixture_error({"A=lucy:h=1,m=2"}), "lucy has no key m: the mass goes after a semicolon, \"A=lucy:h=1;m=2\""));
  CHECK(has(mixture_error({"A=lucy:m=2,h=1"}), "\"A=lucy:h=1;m=2\""));
  CHECK(has(mixture_error({"A=lucy:m=2"}), "\"A=lucy;m=2\""));
  CHECK_NOTHROW(parse_species("A=mie:n=12,m=6", 3));  // Mie's m is its key, not a mass
  const std::string no_rule = mixture_error({"A=lucy:h=1", "B=lucy:h=2"});
  CHECK(has(no_rule, "unlike potential = A-B (is not given and there is no mixing rule: give the pair (A-B=POTENTIAL)"));
  CHECK(has(no_rule, "rule= in Python, --rule in the apps): lorentz-berthelot, mean-range, mean-kernel"));
}
