// The cache of cross-section tables (ktc/dilute/cross_section_cache.hpp, issue 31): an equal request is
// served from it with the same digits and no work; any difference in the potential, tolerance,
// range or orders is a miss; a caller's callables, a budget-cut table and capacity 0 are never kept.
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dilute/cross_section_cache.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/potential/tabulated_potential.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <thread>
#include <vector>

using namespace ktc;

namespace {

const std::vector<double> temperatures{0.1, 0.3, 1, 3};

std::vector<TransportResult> eta(const Potential& p, double rtol = 1e-8, std::vector<double> T = temperatures) {
  CollisionOptions o;
  o.rel_tol = rtol, o.threads = 2;
  return first_order_transport(p, T, o);
}

}  // namespace

TEST_CASE("cross-section cache: a repeated call is a hit with the same digits and no work", "[cache]") {
  clear_cross_section_cache();
  const Potential lucy = parse_potential("lucy");
  const auto first = eta(lucy);
  CHECK(cross_section_cache_stats().misses == 1);
  CHECK(cross_section_cache_stats().tables == 1);
  const auto again = eta(parse_potential("lucy:h=1"));  // another object, the same potential
  CHECK(cross_section_cache_stats().hits == 1);
  for (std::size_t i = 0; i < first.size(); ++i) {
    CHECK(again[i].eta == first[i].eta);  // bit for bit: the very table
    CHECK(again[i].eta_error == first[i].eta_error);
    CHECK(again[i].status == first[i].status);
    CHECK(first[i].evaluations > 0);
    CHECK(again[i].evaluations == 0);  // this call's work: none for the table
  }
  // Whatever differs is a miss: the potential, the tolerance, the range, the orders.
  eta(parse_potential("lucy:h=1.0000000001"));
  eta(lucy, 1e-9);
  eta(lucy, 1e-8, {0.1, 0.3, 1, 3.0001});
  sonine_transport(lucy, temperatures, 2, 1e-6, CollisionOptions{1e-8});
  CHECK(cross_section_cache_stats().hits == 1);
  CHECK(cross_section_cache_stats().misses == 5);
  // The same lowest and highest temperature ask for the same table.
  eta(lucy, 1e-8, {0.1, 2, 3});
  CHECK(cross_section_cache_stats().hits == 2);
}

TEST_CASE("cross-section cache: never a caller's callables, a budget-cut table, or beyond capacity", "[cache]") {
  clear_cross_section_cache();
  const Potential lucy = parse_potential("lucy");
  UserPotentialSpec s;
  s.phi = [&lucy](double r) { return lucy.phi(r); };
  s.dphi = [&lucy](double r) { return lucy.dphi(r); };
  s.range = 1;
  eta(Potential(UserPotential(s)));
  CHECK(cross_section_cache_stats().tables == 0);
  CollisionOptions tiny;
  tiny.rel_tol = 1e-8, tiny.max_evaluations = 20000, tiny.threads = 2;
  const auto cut = first_order_transport(lucy, temperatures, tiny);
  REQUIRE(cut[0].status == Status::budget_exhausted);
  CHECK(cross_section_cache_stats().tables == 0);
  CollisionOptions again;
  again.rel_tol = 1e-8, again.threads = 2;
  CHECK(first_order_transport(lucy, temperatures, again)[0].status == Status::ok);  // built anew
  CHECK(cross_section_cache_stats().tables == 1);
  set_cross_section_cache_capacity(0);
  CHECK(cross_section_cache_stats().tables == 0);
  eta(lucy);
  CHECK(cross_section_cache_stats().tables == 0);
  set_cross_section_cache_capacity(default_cross_section_cache_bytes);
}

TEST_CASE("cross-section cache: bounded memory, least recently used evicted first", "[cache]") {
  clear_cross_section_cache();
  eta(parse_potential("lucy:h=1"));
  const std::size_t one = cross_section_cache_stats().bytes;
  REQUIRE(one > 0);
  set_cross_section_cache_capacity(2 * one + one / 2);  // room for two tables of this size
  eta(parse_potential("lucy:h=2"));
  eta(parse_potential("lucy:h=1"));  // a hit: h=1 is now the most recent
  eta(parse_potential("lucy:h=3"));  // evicts h=2
  CHECK(cross_section_cache_stats().tables == 2);
  CHECK(cross_section_cache_stats().bytes <= cross_section_cache_stats().capacity);
  const long hits = cross_section_cache_stats().hits;
  eta(parse_potential("lucy:h=1"));
  CHECK(cross_section_cache_stats().hits == hits + 1);
  eta(parse_potential("lucy:h=2"));
  CHECK(cross_section_cache_stats().hits == hits + 1);  // evicted: a miss
  set_cross_section_cache_capacity(default_cross_section_cache_bytes);
}

TEST_CASE("cross-section cache: two tables of phi are told apart by their series, not their text", "[cache][table]") {
  clear_cross_section_cache();
  const Potential lucy = parse_potential("lucy");
  std::vector<double> r, phi1, phi2;
  for (int i = 0; i <= 400; ++i) {
    const double x = i / 400.0;
    r.push_back(x), phi1.push_back(lucy.phi(x)), phi2.push_back(1.01 * lucy.phi(x));
  }
  TabulatedPotentialInfo info;
  const Potential a = tabulated_potential(r, phi1, 2, &info), b = tabulated_potential(r, phi2, 2);
  REQUIRE(info.chebyshev_degree > 0);  // the smooth representation, not a spline of callables
  REQUIRE(!a.identity().empty());
  REQUIRE(a.identity() != b.identity());
  CHECK(a.identity() == tabulated_potential(r, phi1, 2).identity());
  const double eta_a = eta(a)[2].eta, eta_b = eta(b)[2].eta;
  CHECK(cross_section_cache_stats().misses == 2);
  CHECK(eta_b != eta_a);
}

TEST_CASE("cross-section cache: concurrent callers get the same digits", "[cache][threads]") {
  clear_cross_section_cache();
  const Potential lucy = parse_potential("lucy");
  const auto reference = eta(lucy);
  clear_cross_section_cache();
  std::vector<std::vector<TransportResult>> got(4);
  std::vector<std::thread> workers;
  for (std::size_t k = 0; k < got.size(); ++k) workers.emplace_back([&, k] { got[k] = eta(lucy); });
  for (auto& w : workers) w.join();
  for (const auto& g : got)
    for (std::size_t i = 0; i < g.size(); ++i) CHECK(g[i].eta == reference[i].eta);
  CHECK(cross_section_cache_stats().tables == 1);
}
