#include <ktc/error.hpp>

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
