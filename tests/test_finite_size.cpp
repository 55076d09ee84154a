// The Yeh–Hummer correction of D (ktc/md/finite_size.hpp) against hand values.
#include <ktc/core/error.hpp>
#include <ktc/md/finite_size.hpp>

#include <catch2/catch.hpp>

#include <limits>

using namespace ktc;

TEST_CASE("yeh_hummer: D∞ = D_L + ξ kT/(6π η L) with its error", "[finite_size]") {
  // Hand values (Python 3, double precision): ξ kT/(6π η L) with ξ = 2.837297, kT = 1.5, η = 2, L = 10;
  // its error × η_error/η = 0.05; D_error = hypot(0.002, that).
  const YehHummerResult r = yeh_hummer(0.05, 0.002, 2.0, 0.1, 1.5, 10, 3, 1);
  const double eps = std::numeric_limits<double>::epsilon();
  CHECK(r.correction == Approx(0.011289246064245136).epsilon(8 * eps));
  CHECK(r.correction_error == Approx(0.0005644623032122568).epsilon(8 * eps));
  CHECK(r.D == Approx(0.06128924606424514).epsilon(8 * eps));
  CHECK(r.D_error == Approx(0.002078128410793637).epsilon(8 * eps));
  // The correction falls like 1/L and 1/η and grows like kT.
  CHECK(yeh_hummer(0.05, 0, 2.0, 0, 1.5, 20, 3, 1).correction == Approx(r.correction / 2).epsilon(8 * eps));
  CHECK(yeh_hummer(0.05, 0, 4.0, 0, 3.0, 10, 3, 1).correction == Approx(r.correction).epsilon(8 * eps));
  // Exact η and D_L: no error.
  CHECK(yeh_hummer(0.05, 0, 2.0, 0, 1.5, 10, 3, 1).D_error == 0);
}

TEST_CASE("yeh_hummer refuses 2D, a non-cubic box and bad values", "[finite_size]") {
  try {
    yeh_hummer(0.05, 0.002, 2.0, 0.1, 1.5, 10, 2, 1);
    FAIL("2D accepted");
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "dim");
    CHECK(std::string(e.what()).find("ln L") != std::string::npos);
  }
  CHECK_THROWS_AS(yeh_hummer(0.05, 0.002, 2.0, 0.1, 1.5, 10, 3, 4), InvalidArgument);
  CHECK_THROWS_AS(yeh_hummer(0.05, 0.002, 0.0, 0.1, 1.5, 10, 3, 1), InvalidArgument);
  CHECK_THROWS_AS(yeh_hummer(0.05, -1, 2.0, 0.1, 1.5, 10, 3, 1), InvalidArgument);
  CHECK_THROWS_AS(yeh_hummer(0.05, 0.002, 2.0, 0.1, 1.5, 0, 3, 1), InvalidArgument);
  CHECK_THROWS_AS(yeh_hummer(std::numeric_limits<double>::quiet_NaN(), 0, 2.0, 0.1, 1.5, 10, 3, 1), InvalidArgument);
}
