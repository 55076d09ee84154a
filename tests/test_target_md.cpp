// Precision on demand in the MD methods (ktc/md/target_error.hpp's TargetRequest): rounds of
// blocks added to the stated run until the errors reach the target or the budget ends.
#include <ktc/core/error.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace ktc;

namespace {

GreenKuboOptions small_gk() {
  GreenKuboOptions g;
  g.state.particles = 64, g.state.steps = 1600, g.state.equilibration = 200;
  g.runs = 2, g.blocks = 4, g.t_max = 0.5, g.t_cut = 0.4, g.threads = 2, g.diffusion = false;
  return g;
}

}  // namespace

TEST_CASE("green-kubo under a target error: blocks are added until the errors reach it", "[green_kubo][target]") {
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g = small_gk();
  const GreenKuboResult fixed = green_kubo(p, g);
  REQUIRE(fixed.eta.error > 0.1 * fixed.eta.value);  // the stated run alone is far from the target
  g.target.error = 0.1, g.target.max_steps = 200'000;
  int lines = 0;
  g.target.progress = [&lines](const std::string& line) { lines += line.find("(target 10 %)") != std::string::npos; };
  const GreenKuboResult r = green_kubo(p, g);
  CHECK(r.target.requested);
  CHECK(r.target.reason == StopReason::target_reached);
  CHECK(std::string(stop_name(r.target)) == "target_reached");
  CHECK(r.run.status == Status::ok);
  CHECK(r.eta.error <= 0.1 * r.eta.value);
  CHECK(r.kappa.error <= 0.1 * r.kappa.value);
  CHECK(r.target.rounds > g.blocks);
  CHECK(lines == r.target.rounds);
  // The run is the stated run continued: a fixed run of the same rounds is the same numbers.
  GreenKuboOptions same = small_gk();
  same.blocks = r.target.rounds, same.state.steps = r.target.rounds * (g.state.steps / g.blocks);
  const GreenKuboResult f = green_kubo(p, same);
  CHECK(f.eta.value == r.eta.value);
  CHECK(f.kappa.error == r.kappa.error);
  CHECK(f.run.steps == r.run.steps);
  CHECK(std::string(stop_name(f.target)) == "steps");
  // Only the coefficients asked for: eta alone stops no later than eta and kappa.
  g.target.coefficients = {"eta"};
  const GreenKuboResult e = green_kubo(p, g);
  CHECK(e.target.reason == StopReason::target_reached);
  CHECK(e.eta.error <= 0.1 * e.eta.value);
  CHECK(e.target.rounds <= r.target.rounds);
}

TEST_CASE("green-kubo under a target error: the budget ends it, status inaccurate with the reason", "[green_kubo][target]") {
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g = small_gk();
  g.target.error = 0.001, g.target.max_steps = 6 * (g.state.steps / g.blocks) * g.runs;
  const GreenKuboResult r = green_kubo(p, g);
  CHECK(r.target.reason == StopReason::max_steps);
  CHECK(r.target.rounds == 6);
  CHECK(r.run.status == Status::inaccurate);
  CHECK(r.run.reason.find("target error not reached") != std::string::npos);
  CHECK(r.run.steps <= g.target.max_steps + g.runs * g.state.equilibration);
}

TEST_CASE("green-kubo under a target error: bad requests are refused", "[green_kubo][target]") {
  const Potential p = parse_potential("lucy:dim=2");
  for (double e : {-0.1, 1.0, 1.5, std::nan("")}) {
    GreenKuboOptions g = small_gk();
    g.target.error = e;
    CHECK_THROWS_AS(green_kubo(p, g), InvalidArgument);
  }
  GreenKuboOptions g = small_gk();
  g.target.error = 0.1, g.target.max_steps = 100;  // fewer than the stated blocks
  CHECK_THROWS_WITH(green_kubo(p, g), Catch::Contains("opt.target.max_steps"));
  g.target.max_steps = 100'000, g.target.coefficients = {"D"};  // Green–Kubo's targets are eta and kappa
  CHECK_THROWS_WITH(green_kubo(p, g), Catch::Contains("opt.target.coefficients"));
}

TEST_CASE("sllod and heat flow under a target error: reached, or the budget says so", "[sllod][heat_flow][target]") {
  const Potential p = parse_potential("lucy:dim=2");
  SllodOptions s;
  s.state.particles = 64, s.state.steps = 1600, s.state.equilibration = 200, s.rate = 0.5, s.blocks = 4;
  const SllodResult fixed = sllod_shear(p, s);
  s.target.error = 0.05, s.target.max_steps = 400'000;
  const SllodResult r = sllod_shear(p, s);
  CHECK(r.target.reason == StopReason::target_reached);
  CHECK(r.eta_error <= 0.05 * r.eta);
  CHECK(r.run.status == Status::ok);
  SllodOptions same = s;  // the stated run continued: the same numbers as a fixed run of that length
  same.target = {}, same.blocks = r.target.rounds, same.state.steps = r.target.rounds * (s.state.steps / s.blocks);
  CHECK(sllod_shear(p, same).P_xy == r.P_xy);
  CHECK(std::string(stop_name(fixed.target)) == "steps");
  s.rate = 0;  // eta is not measured at rate 0
  CHECK_THROWS_WITH(sllod_shear(p, s), Catch::Contains("opt.target.error"));

  HeatFlowOptions h;
  h.state.particles = 256, h.state.steps = 2000, h.state.equilibration = 200, h.slabs = 12, h.swap_every = 10, h.blocks = 4;
  h.target.error = 0.1, h.target.max_steps = 200'000;
  const HeatFlowResult q = heat_flow(p, h);
  CHECK(q.target.reason == StopReason::target_reached);
  CHECK(q.kappa_error <= 0.1 * q.kappa);
  h.target.error = 1e-4, h.target.max_steps = 6 * (1600 / 4);
  const HeatFlowResult b = heat_flow(p, h);
  CHECK(b.target.reason == StopReason::max_steps);
  CHECK(b.run.status == Status::inaccurate);
  h.target.coefficients = {"eta"};  // heat flow measures kappa
  CHECK_THROWS_WITH(heat_flow(p, h), Catch::Contains("opt.target.coefficients"));
}
