// Interrupt requests (ktc/core/interrupt.hpp) and MD that knows when it has failed (ktc/md/state.hpp).
#include <catch2/catch.hpp>

#include <ktc/core/interrupt.hpp>

TEST_CASE("an interrupt request is seen, thrown once asked, and cleared", "[interrupt]") {
  ktc::clear_interrupt();
  CHECK_FALSE(ktc::interrupt_requested());
  CHECK_NOTHROW(ktc::throw_if_interrupted());
  ktc::request_interrupt(15);
  CHECK(ktc::interrupt_requested());
  try {
    ktc::throw_if_interrupted();
    FAIL("no exception");
  } catch (const ktc::Interrupted& e) {
    CHECK(e.signal() == 15);
  }
  ktc::clear_interrupt();
  CHECK_FALSE(ktc::interrupt_requested());
}

#include <ktc/bird/bird.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/dilute/virial.hpp>

#include <chrono>
#include <cmath>
#include <thread>

namespace {
ktc::MdState small_state() {
  ktc::MdState s;
  s.particles = 64, s.density = 4, s.temperature = 1, s.steps = 400, s.equilibration = 40;
  return s;
}
}  // namespace

TEST_CASE("a shear run that leaves its sane range reports unstable with the step, never ok", "[md][faults]") {
  // issue 20: rate 1e10 made a position non-finite, which became a cell index (SIGSEGV).
  ktc::SllodOptions o;
  o.state = small_state();
  o.rate = 1e10;
  const ktc::SllodResult r = ktc::sllod_shear(ktc::parse_potential("lucy"), o);
  CHECK(r.run.status == ktc::Status::unstable);
  CHECK(r.run.steps >= 1);
  CHECK(r.run.steps < o.state.steps + o.state.equilibration);
  CHECK(std::isnan(r.eta));
  CHECK(r.run.reason.find("unstable") != std::string::npos);
  CHECK(r.run.reason.find("at step") != std::string::npos);
}

TEST_CASE("a time step too large for the potential is refused before the run", "[md][faults]") {
  const ktc::Potential lucy = ktc::parse_potential("lucy");
  ktc::GreenKuboOptions g;
  g.state = small_state();
  g.t_max = 0.5;
  g.state.dt = 1;  // issue 20: T_measured 15731 and status ok
  CHECK_THROWS_AS(ktc::green_kubo(lucy, g), ktc::InvalidArgument);
  // Lucy 2D: max|phi''| = |phi''(0)| = 60/pi, so the bound is 0.5 (pi/60)^1/2 = 0.1144 at kT = 1.
  ktc::MdState s = small_state();
  s.dt = 0.114;
  CHECK_NOTHROW(ktc::validate_time_step("t", s, lucy));
  s.dt = 0.115;
  CHECK_THROWS_AS(ktc::validate_time_step("t", s, lucy), ktc::InvalidArgument);
  s.dt = 0.01, s.temperature = 1e4;  // the thermal crossing time 1/100 is now the shorter: bound 0.005
  CHECK_THROWS_AS(ktc::validate_time_step("t", s, lucy), ktc::InvalidArgument);
}

TEST_CASE("resources are checked before they are spent", "[md][faults]") {
  const ktc::Potential lucy = ktc::parse_potential("lucy");
  ktc::MdState s = small_state();
  s.particles = 200'000'000;
  CHECK_THROWS_AS(ktc::validate_run("t", s, lucy), ktc::InvalidArgument);
  s.particles = 64, s.steps = 9223372036854775807L;  // issue 20: ktc-eos printed a negative step count
  CHECK_THROWS_AS(ktc::validate_run("t", s, lucy), ktc::InvalidArgument);
  ktc::EosOptions m;
  m.state.particles = 20'000'000, m.state.density = 1;  // issue 20: 6.4 GB with no estimate (then at 1e7; 6.2 GB now)
  CHECK_THROWS_AS(ktc::md_eos(lucy, m), ktc::InvalidArgument);
  m.state.particles = 64, m.state.steps = 9223372036854775807L;
  CHECK_THROWS_AS(ktc::md_eos(lucy, m), ktc::InvalidArgument);
  ktc::HeatFlowOptions h;
  h.state = small_state(), h.state.particles = 256, h.slabs = 100000;  // issue 20: kappa = 0
  CHECK_THROWS_AS(ktc::heat_flow(lucy, h), ktc::InvalidArgument);
  ktc::BirdOptions b;
  b.equilibration = -5;  // issue 20: taken as "automatic"
  CHECK_THROWS_AS(ktc::bird_equilibrium(ktc::bird_chi_table(lucy, 1, 1), 1.0, b), ktc::InvalidArgument);
}

TEST_CASE("an interrupt stops a long MD run promptly", "[interrupt][md]") {
  ktc::clear_interrupt();
  ktc::GreenKuboOptions g;
  g.state = small_state();
  g.state.particles = 1024, g.state.steps = 100'000'000, g.t_max = 0.5, g.threads = 2;
  std::thread asker([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ktc::request_interrupt(2);
  });
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(ktc::green_kubo(ktc::parse_potential("lucy"), g), ktc::Interrupted);
  asker.join();
  ktc::clear_interrupt();
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30));  // not the 1e8 steps
}

TEST_CASE("an interrupt stops Bird's shear at a very high rate within a second", "[interrupt][bird]") {
  // At 2ε̇/Γ₁ = 10⁶ one step has ~10⁹ candidate pairs (the majorant grows with 1 + ε̇Δt): the
  // interrupt, polled once per step, went unseen for tens of seconds.
  const ktc::ChiTable table = ktc::bird_chi_table(ktc::parse_potential("lucy"), 1, 1);
  ktc::BirdShearOptions o;
  o.bird.particles = 2000;
  ktc::clear_interrupt();
  std::thread asker([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ktc::request_interrupt(2);
  });
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(ktc::bird_shear(table, 1.0, 1e6, o), ktc::Interrupted);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  asker.join();
  ktc::clear_interrupt();
  CHECK(took < 1.3);  // the 0.3 s before the request and at most a second after it
}

TEST_CASE("an interrupt stops the Chapman-Enskog and virial chains", "[interrupt]") {
  ktc::request_interrupt(0);
  ktc::VirialOptions v;
  CHECK_THROWS_AS(ktc::second_virial(ktc::parse_potential("lj"), 1.0, v), ktc::Interrupted);
  CHECK_THROWS_AS(ktc::sonine_transport(ktc::parse_potential("lucy"), 1.0, 2, 1e-6, {}), ktc::Interrupted);
  ktc::clear_interrupt();
  CHECK_NOTHROW(ktc::second_virial(ktc::parse_potential("lj"), 1.0, v));
}

TEST_CASE("an error orders of magnitude beyond the value and the tolerance is not ok", "[error][faults]") {
  CHECK(ktc::check_error(ktc::Status::ok, 1.0, 1e-3) == ktc::Status::ok);
  CHECK(ktc::check_error(ktc::Status::ok, 1.0, 2e3) == ktc::Status::inaccurate);
  CHECK(ktc::check_error(ktc::Status::ok, 1e-20, 1e-16, 1e-13) == ktc::Status::ok);  // within 1e3 of the tolerance
  CHECK(ktc::check_error(ktc::Status::ok, NAN, 0) == ktc::Status::inaccurate);
  CHECK(ktc::check_error(ktc::Status::orbiting, -INFINITY, 0) == ktc::Status::orbiting);
  for (int k = 0; k <= static_cast<int>(ktc::Status::last); ++k) {
    const auto s = static_cast<ktc::Status>(k);
    CHECK(ktc::status_from_string(ktc::to_string(s)) == s);
  }
  CHECK_THROWS_AS(ktc::status_from_string("fine"), ktc::InvalidArgument);
}
