// Methods described once (ktc/core/method.hpp): a description's references reach the fields of its
// options struct, its defaults are the struct's, its keys and column names are unique.
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/target_error.hpp>

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace ktc;

TEST_CASE("method description: Green-Kubo's options reach their fields and default to the struct's", "[method]") {
  const auto& m = green_kubo_method().description;
  GreenKuboOptions o;
  const GreenKuboOptions defaults;
  CHECK(option_value(*m.option("runs"), o) == defaults.runs);
  CHECK(option_value(*m.option("t_max"), o) == defaults.t_max);
  CHECK(m.option("no_such") == nullptr);
  // Writing through each reference changes exactly its field.
  std::get<std::function<int&(GreenKuboOptions&)>>(m.option("blocks")->ref)(o) = 3;
  std::get<std::function<double&(GreenKuboOptions&)>>(m.option("t_cut")->ref)(o) = 0.7;
  CHECK(o.blocks == 3);
  CHECK(o.t_cut == 0.7);
  CHECK(o.runs == defaults.runs);
  std::set<std::string> keys;
  for (const auto& opt : m.options) CHECK(keys.insert(opt.key).second);
  std::set<std::string> names;
  for (const auto& c : m.columns) CHECK(names.insert(c.name).second);
  CHECK(m.columns.back().words == stop_names());
}

TEST_CASE("method description: Green-Kubo's columns read the result's fields", "[method]") {
  GreenKuboResult r;
  r.particles = 7, r.eta.value = 1.5, r.run.status = Status::inaccurate;
  const auto& m = green_kubo_method().description;
  for (const auto& c : m.columns) {
    if (c.name == "N") CHECK(std::get<long (*)(const GreenKuboResult&)>(c.get)(r) == 7);
    if (c.name == "eta") CHECK(std::get<double (*)(const GreenKuboResult&)>(c.get)(r) == 1.5);
    if (c.name == "status") CHECK(std::get<Status (*)(const GreenKuboResult&)>(c.get)(r) == Status::inaccurate);
    if (c.name == "stop") CHECK(std::string(std::get<const char* (*)(const GreenKuboResult&)>(c.get)(r)) == "steps");
  }
}
