// Bird's two estimators described once (ktc/bird/bird_method.hpp): each description's defaults are
// its own options struct's (the shear's N and collisions differ from the chain's), its references
// reach the fields they name, its keys are ktc.bird_equilibrium's / ktc.bird_shear's keywords
// (tests/python/test_bird_methods.py checks them against the signatures) and the options ktc-bird
// takes once for both subcommands (--rtol, --m, --units) agree between the two.
#include <ktc/bird/bird_method.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <vector>

using namespace ktc;

namespace {

/// The option keys of m, in order.
template <class O, class R>
std::vector<std::string> keys(const Method<O, R>& m) {
  std::vector<std::string> out;
  for (const auto& o : m.options) out.push_back(o.key);
  return out;
}

/// The default of m's option `key` (O{}'s value).
template <class O, class R>
double default_of(const Method<O, R>& m, const std::string& key) {
  const MethodOption<O>* o = m.option(key);
  REQUIRE(o != nullptr);
  return option_value(*o, O{});
}

/// Sets m's option `key` in `opts` to `value` through its reference.
template <class O, class R>
void set_option(const Method<O, R>& m, const std::string& key, O& opts, double value) {
  const MethodOption<O>* o = m.option(key);
  REQUIRE(o != nullptr);
  std::visit([&](const auto& ref) {
    auto& target = ref(opts);
    using T = std::decay_t<decltype(target)>;
    if constexpr (std::is_arithmetic_v<T>) target = static_cast<T>(value);
    else FAIL(key << " is not a number");
  }, o->ref);
}

}  // namespace

TEST_CASE("Bird's descriptions: the keys are the Python keywords, the app spellings ktc-bird's", "[bird][method]") {
  CHECK(keys(bird_equilibrium_method()) ==
        std::vector<std::string>{"particles", "collisions", "seed", "m", "k_B", "rtol"});
  CHECK(keys(bird_shear_method()) ==
        std::vector<std::string>{"particles", "collisions", "step", "seed", "m", "k_B", "rtol"});
  const auto& shear = bird_shear_method();
  CHECK(shear.option("particles")->app_option == "--N");
  CHECK(shear.option("collisions")->app_option == "--collisions");
  CHECK(shear.option("step")->app_option == "--step");
  CHECK(shear.option("seed")->app_option == "--seed");
  for (const char* key : {"m", "k_B", "rtol"}) {
    INFO(key);
    CHECK(shear.option(key)->common);  // ktc-bird adds them once, for both subcommands
    CHECK(bird_equilibrium_method().option(key)->common);
    CHECK(shear.option(key)->app_option == bird_equilibrium_method().option(key)->app_option);
  }
  CHECK(shear.option("k_B")->app_option == "--units");
  CHECK_FALSE(shear.option("particles")->common);
}

TEST_CASE("Bird's descriptions: each estimator's defaults are its own options struct's", "[bird][method]") {
  const auto& eq = bird_equilibrium_method();
  const BirdOptions chain;
  CHECK(default_of(eq, "particles") == static_cast<double>(chain.particles));
  CHECK(default_of(eq, "collisions") == static_cast<double>(chain.collisions));
  CHECK(default_of(eq, "seed") == static_cast<double>(chain.seed));
  CHECK(default_of(eq, "m") == chain.mass);
  CHECK(default_of(eq, "k_B") == chain.boltzmann);
  CHECK(default_of(eq, "rtol") == ChiTableOptions{}.abs_tol);

  const auto& sh = bird_shear_method();
  const BirdShearOptions shear;
  CHECK(default_of(sh, "particles") == static_cast<double>(shear.bird.particles));
  CHECK(default_of(sh, "collisions") == static_cast<double>(shear.bird.collisions));
  CHECK(default_of(sh, "step") == shear.step);
  CHECK(default_of(sh, "seed") == static_cast<double>(shear.bird.seed));
  CHECK(default_of(sh, "m") == shear.bird.mass);
  CHECK(default_of(sh, "k_B") == shear.bird.boltzmann);
  CHECK(default_of(sh, "rtol") == ChiTableOptions{}.abs_tol);

  // Each reads its own struct: the shear runs fewer particles for more collisions.
  CHECK(default_of(sh, "particles") != default_of(eq, "particles"));
  CHECK(default_of(sh, "collisions") != default_of(eq, "collisions"));
  // What ktc-bird takes once for both subcommands has one default.
  for (const char* key : {"seed", "m", "k_B", "rtol"}) {
    INFO(key);
    CHECK(default_of(sh, key) == default_of(eq, key));
  }
}

TEST_CASE("Bird's descriptions: each reference reaches the field it names", "[bird][method]") {
  BirdEquilibriumMethodOptions eq;
  const auto& em = bird_equilibrium_method();
  set_option(em, "particles", eq, 123), set_option(em, "collisions", eq, 4567), set_option(em, "seed", eq, 89);
  set_option(em, "m", eq, 2.5), set_option(em, "k_B", eq, 0.5), set_option(em, "rtol", eq, 1e-3);
  CHECK(eq.estimator.particles == 123);
  CHECK(eq.estimator.collisions == 4567);
  CHECK(eq.estimator.seed == 89);
  CHECK(eq.estimator.mass == 2.5);
  CHECK(eq.estimator.boltzmann == 0.5);
  CHECK(eq.chi_table.abs_tol == 1e-3);

  BirdShearMethodOptions sh;
  const auto& sm = bird_shear_method();
  set_option(sm, "particles", sh, 321), set_option(sm, "collisions", sh, 7654), set_option(sm, "step", sh, 0.25);
  set_option(sm, "seed", sh, 98), set_option(sm, "m", sh, 3), set_option(sm, "k_B", sh, 2), set_option(sm, "rtol", sh, 1e-4);
  CHECK(sh.estimator.bird.particles == 321);
  CHECK(sh.estimator.bird.collisions == 7654);
  CHECK(sh.estimator.step == 0.25);
  CHECK(sh.estimator.bird.seed == 98);
  CHECK(sh.estimator.bird.mass == 3);
  CHECK(sh.estimator.bird.boltzmann == 2);
  CHECK(sh.chi_table.abs_tol == 1e-4);
  // Untouched: what neither describes.
  CHECK(sh.estimator.bird.blocks == BirdOptions{}.blocks);
  CHECK(sh.estimator.bird.equilibration == automatic_equilibration);
}
