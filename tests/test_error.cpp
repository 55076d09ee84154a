#include <ktc/core/error.hpp>
#include <ktc/core/method.hpp>
#include <ktc/methods.hpp>

#include <map>
#include <optional>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

TEST_CASE("InvalidArgument names function, argument and value", "[error]") {
  try {
    ktc::require_positive("f", "T", -1.5);
    FAIL("no exception");
  } catch (const ktc::InvalidArgument& e) {
    const std::string m = e.what();
    CHECK(m.find("f:") != std::string::npos);
    CHECK(m.find("T = -1.5") != std::string::npos);
    CHECK(e.function() == "f");
    CHECK(e.argument() == "T");
  }
  CHECK_THROWS_AS(ktc::require_positive("f", "x", 0.0), ktc::InvalidArgument);
  CHECK_THROWS_AS(ktc::require_positive("f", "x", std::nan("")), ktc::InvalidArgument);
  CHECK_THROWS_AS(ktc::require_nonnegative("f", "x", -0.0 - 1e-300), ktc::InvalidArgument);
  CHECK_NOTHROW(ktc::require_nonnegative("f", "x", 0.0));
  CHECK_THROWS_AS(ktc::require_finite("f", "x", std::numeric_limits<double>::infinity()), ktc::InvalidArgument);
}

TEST_CASE("format_value round-trips", "[error]") {
  CHECK(ktc::format_value(0.1) == "0.1");
  CHECK(ktc::format_value(1.0 / 3) == "0.3333333333333333");
  CHECK(ktc::format_value(std::nan("")) == "nan");
  CHECK(ktc::format_value(-std::numeric_limits<double>::infinity()) == "-inf");
}

TEST_CASE("status names and ordering", "[error]") {
  CHECK(std::string(ktc::to_string(ktc::Status::ok)) == "ok");
  CHECK(std::string(ktc::to_string(ktc::Status::orbiting)) == "orbiting");
  CHECK(ktc::worst(ktc::Status::ok, ktc::Status::max_intervals) == ktc::Status::max_intervals);
  CHECK(ktc::worst(ktc::Status::degenerate, ktc::Status::ok) == ktc::Status::degenerate);
}

TEST_CASE("value_status: a stage's limit judged by the value's own error", "[error][status]") {
  using ktc::Status, ktc::value_status;
  // A limit that kept its error estimate does not matter when the value's error meets the tolerance.
  CHECK(value_status(Status::max_intervals, 2.0, 1e-9, 1e-8) == Status::ok);
  CHECK(value_status(Status::budget_exhausted, 2.0, 1e-9, 1e-8) == Status::ok);
  CHECK(value_status(Status::max_intervals, 2.0, 3e-8, 1e-8) == Status::max_intervals);
  CHECK(value_status(Status::budget_exhausted, -2.0, 3e-8, 1e-8) == Status::budget_exhausted);
  // Without a known error the stage's status stays, however small the stated error.
  for (Status s : {Status::max_iterations, Status::orbiting, Status::degenerate, Status::missed_root, Status::unstable,
                   Status::interrupted, Status::inaccurate})
    CHECK(value_status(s, 2.0, 0.0, 1e-8) == s);
  CHECK(value_status(Status::max_intervals, 2.0, std::nan(""), 1e-8) == Status::max_intervals);
  CHECK(value_status(Status::max_intervals, 2.0, 1e-9, 0.0) == Status::max_intervals);  // no tolerance: nothing to meet
  // A stage that ended ok: check_error's rule.
  CHECK(value_status(Status::ok, 2.0, 1e-3, 1e-8) == Status::ok);
  CHECK(value_status(Status::ok, 2.0, 1e4, 1e-8) == Status::inaccurate);
}

TEST_CASE("check_angle_error: an error beyond the angle, or beyond pi, is not ok", "[error][faults]") {
  using ktc::Status;
  const double tol = 1e-13;
  // issue 31 (e): chi = 2.09 +- 5.5 at E = 1e-30 passed check_error (5.5 < 1e3 * 2.09).
  CHECK(ktc::check_error(Status::ok, 2.0943951, 5.489, tol) == Status::ok);
  CHECK(ktc::check_angle_error(Status::ok, 2.0943951, 5.489, tol) == Status::inaccurate);
  CHECK(ktc::check_angle_error(Status::ok, 2.0943951, 0.0174, tol) == Status::ok);
  // a spiral's chi = -50: an error of 4 rad says nothing about the direction
  CHECK(ktc::check_angle_error(Status::ok, -50, 4, tol) == Status::inaccurate);
  CHECK(ktc::check_angle_error(Status::ok, -50, 3, tol) == Status::ok);
  // a grazing angle below the tolerance: the tolerance sets the scale
  CHECK(ktc::check_angle_error(Status::ok, 1e-15, 5e-11, tol) == Status::ok);
  CHECK(ktc::check_angle_error(Status::ok, 1e-15, 2e-10, tol) == Status::inaccurate);
  CHECK(ktc::check_angle_error(Status::max_intervals, 1, 10, tol) == Status::max_intervals);
  CHECK(ktc::check_angle_error(Status::ok, std::nan(""), 0, tol) == Status::inaccurate);
}

TEST_CASE("check_all: every refusal of a request in one message, the first's function once", "[error]") {
  auto bad = [](const char* fn, const char* arg) { return [fn, arg] { ktc::require_positive(fn, arg, -1.0); }; };
  CHECK_NOTHROW(ktc::check_all({[] {}, [] {}}));
  try {  // one refusal: as it is
    ktc::check_all({[] {}, bad("f", "dt")});
    FAIL("no exception");
  } catch (const ktc::InvalidArgument& e) {
    CHECK(std::string(e.what()) == "f: invalid argument dt = -1 (must be finite and > 0)");
  }
  try {  // two, and a third repeating the first: both once, in order, the function named once
    ktc::check_all({bad("f", "dt"), [] {}, bad("f", "t_max"), bad("f", "dt"), bad("g", "x")});
    FAIL("no exception");
  } catch (const ktc::InvalidArgument& e) {
    CHECK(std::string(e.what()) ==
          "f: invalid argument dt = -1 (must be finite and > 0); invalid argument t_max = -1 (must be finite and > 0); "
          "g: invalid argument x = -1 (must be finite and > 0)");
    CHECK(e.function() == "f");
    CHECK(e.argument() == "dt");
  }
}

TEST_CASE("spelled: a front end names the options fields of every refusal its own way", "[error]") {
  auto bad = [](const char* arg) { return [arg] { ktc::require_positive("g", arg, -1.0); }; };
  try {
    ktc::check_all({bad("opt.t_max"), bad("opt.state.steps"), bad("opt.rel_tol"), bad("T")});
    FAIL("no exception");
  } catch (const ktc::InvalidArgument& e) {
    const ktc::InvalidArgument python = e.spelled(ktc::option_key);
    CHECK(std::string(python.what()) ==
          "g: invalid argument t_max = -1 (must be finite and > 0); invalid argument steps = -1 (must be finite and > 0); "
          "invalid argument rtol = -1 (must be finite and > 0); invalid argument T = -1 (must be finite and > 0)");
    CHECK(python.refusals().size() == 4);
    CHECK(python.argument() == "t_max");
    CHECK(e.argument() == "opt.t_max");  // the original is unchanged
  }
}

TEST_CASE("option_key: an options field's front-end key; other arguments as they are", "[error]") {
  CHECK(ktc::option_key("opt.t_max") == "t_max");
  CHECK(ktc::option_key("state.dt") == "dt");
  CHECK(ktc::option_key("opt.state.particles") == "N");
  CHECK(ktc::option_key("opt.target.error") == "target_error");
  CHECK(ktc::option_key("opt.order_tol") == "tol");
  CHECK(ktc::option_key("state.temperature") == "T");
  CHECK(ktc::option_key("T") == "T");
  CHECK(ktc::option_key("order_tol") == "tol");  // a function's own argument, named as its key
  CHECK(ktc::option_key("opt.particles") == "particles");  // Bird's, not an MdState's
  CHECK(ktc::option_key("fit.rel_tol") == "fit_tol");
  CHECK(ktc::option_key("chi_table.abs_tol") == "rtol");
  CHECK(ktc::option_key("opt.abs_tol") == "abs_tol");
}

TEST_CASE("app_option_for_key: one spelling per key across every description", "[error][method]") {
  std::map<std::string, std::string> seen;
  auto check = [&](const auto& m) {
    for (const auto& o : m.options) {
      const auto it = seen.emplace(o.key, o.app_option).first;
      CHECK(it->second == o.app_option);  // else the apps could not name a refused key
    }
  };
  ktc::for_each_state_point_method([&](const auto& e) { check(e.description); });
  ktc::for_each_described_method(check);
  CHECK(ktc::app_option_for_key("tol") == std::optional<std::string>("--order-tol"));
  CHECK(ktc::app_option_for_key("abs_tol") == std::optional<std::string>("--tol"));
  CHECK(ktc::app_option_for_key("particles") == std::optional<std::string>("--N"));
  CHECK_FALSE(ktc::app_option_for_key("no_such_key"));
}
