#include <ktc/export/export.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace ktc;

namespace {

/// Hard spheres of diameter d in SI (first Chapman–Enskog approximation): η = 5/(16 d²)(mkT/π)^{1/2},
/// n D = 3/(8 d²)(kT/(πm))^{1/2}, κ = (15/4)(k/m) η — data made by hand, no computation.
TransportData hard_spheres(double d, double m, double k) {
  TransportData data;
  data.potential = "hard-sphere", data.dim = 3, data.mass = m, data.boltzmann = k, data.si = true, data.order = 1;
  for (int i = 0; i < 21; ++i) {
    SonineOrderResult r;
    r.T = 100 * std::pow(10.0, i / 20.0);
    r.eta.value = 5 / (16 * d * d) * std::sqrt(m * k * r.T / M_PI);
    r.kappa.value = 15.0 / 4 * k / m * r.eta.value;
    r.nD.value = 3 / (8 * d * d) * std::sqrt(k * r.T / (M_PI * m));
    data.transport.push_back(r);
  }
  return data;
}

std::string words_after(const std::string& text, const std::string& marker) {
  const auto at = text.rfind("\n" + marker);
  REQUIRE(at != std::string::npos);
  return text.substr(at + 1 + marker.size(), text.find('\n', at + 1) - at - 1 - marker.size());
}

}  // namespace

TEST_CASE("the export registry: unique names, a clear refusal of unknown ones", "[export]") {
  std::set<std::string> names;
  for (const auto& f : export_formats()) CHECK(names.insert(f.name).second);
  CHECK(names.count("openfoam-polynomial") == 1);
  CHECK_THROWS_WITH(find_export_format("nosuch"), Catch::Contains("openfoam-polynomial"));
}

TEST_CASE("SPARTA: hard spheres are VSS with omega 1/2, alpha 1 and d_ref their diameter", "[export][sparta]") {
  const double d = 3.6e-10, m = 6.63e-26, k = 1.380649e-23;
  const Export e = export_transport("sparta", hard_spheres(d, m, k), ExportOptions{});
  REQUIRE(e.files.size() == 2);
  CHECK(e.files[0].suffix == ".species");
  std::istringstream vss(words_after(e.files[1].text, "ktc "));
  double d_ref, omega, T_ref, alpha;
  vss >> d_ref >> omega >> T_ref >> alpha;
  CHECK(omega == Approx(0.5).epsilon(1e-12));
  CHECK(alpha == Approx(1.0).epsilon(1e-12));  // Sc = 5/6
  CHECK(d_ref == Approx(d).epsilon(1e-12));
  CHECK(T_ref == Approx(std::sqrt(100.0 * 1000.0)).epsilon(1e-14));  // the range's geometric mean
  for (const auto& f : e.fits) CHECK(f.fit.max_rel_error < 1e-12);
}

TEST_CASE("OpenFOAM sutherland: hard spheres have T_s = 0 and OpenFOAM's Eucken kappa is 15/4 k/m eta", "[export][openfoam]") {
  const Export e = export_transport("openfoam-sutherland", hard_spheres(3e-10, 6.6e-26, 1.380649e-23), ExportOptions{});
  REQUIRE(e.fits.size() == 2);
  CHECK(std::abs(e.fits[0].fit.coefficients[1]) < 1e-9);
  CHECK(e.fits[1].fit.max_rel_error < 1e-12);  // 1.32 × 3/2 + 1.77 = 15/4: the first-order Eucken ratio
}

TEST_CASE("the midpoints: a fit is checked between its points, where an interpolating fit misses", "[export]") {
  const std::vector<double> T{1, 4, 9};
  const std::vector<double> mid = with_midpoints({9, 1, 4});
  REQUIRE(mid.size() == 5);
  CHECK(mid[1] == 2.0);
  CHECK(mid[3] == 6.0);
  CHECK_THROWS_AS(with_midpoints({1, 2, 1}), InvalidArgument);
  // Three points and three coefficients: the quadratic goes through all three (error 1e-16 there)
  // but not through √T between them; the stated error is the midpoints'.
  TransportData d = hard_spheres(3e-10, 6.6e-26, 1.380649e-23);
  std::vector<SonineOrderResult> kept;
  for (std::size_t i = 0; i < d.transport.size(); i += 5) kept.push_back(d.transport[i]);  // 100, 178, 316, 562, 1000
  d.transport = kept;
  d.fitted = {true, false, true, false, true};
  ExportOptions o;
  o.coefficients = 3, o.rel_tol = 0.5;
  const Export e = export_transport("openfoam-polynomial", d, o);
  CHECK(e.fits[0].fit.points == 3);
  CHECK(e.fits[0].fit.checked_points == 5);
  CHECK(e.fits[0].fit.max_rel_error > 1e-3);
  CHECK((e.fits[0].fit.T_at_max_error == d.transport[1].T || e.fits[0].fit.T_at_max_error == d.transport[3].T));
}

TEST_CASE("exports refuse what they cannot carry", "[export][errors]") {
  const TransportData hs = hard_spheres(3e-10, 6.6e-26, 1.380649e-23);
  ExportOptions tight;
  tight.rel_tol = 1e-14;
  CHECK_THROWS_AS(export_transport("openfoam-polynomial", hs, tight), FitRefused);  // √T is no polynomial
  TransportData flat = hs;
  flat.dim = 2;
  CHECK_THROWS_WITH(export_transport("sparta", flat), Catch::Contains("three-dimensional"));
  TransportData reduced = hs;
  reduced.si = false;
  CHECK_THROWS_AS(export_transport("sparta", reduced), InvalidArgument);
  // Each value carries its own status, and a format judges only the values its file carries: a
  // doubtful nD refuses Cantera's file (it carries D) but not OpenFOAM's (mu and kappa).
  TransportData doubtful = hs;
  doubtful.transport[3].nD.status = doubtful.transport[3].status = Status::max_intervals;
  CHECK(unconverged_values(doubtful, find_export_format("cantera")) == "nD at T = " + format_value(doubtful.transport[3].T) + " (max_intervals)");
  CHECK(unconverged_values(doubtful, find_export_format("openfoam-polynomial")).empty());
  CHECK_THROWS_WITH(export_transport("cantera", doubtful), Catch::Contains("nD at T"));
  CHECK_NOTHROW(export_transport("openfoam-sutherland", doubtful));
  doubtful.transport[3].kappa.status = Status::budget_exhausted;
  CHECK_THROWS_WITH(export_transport("openfoam-sutherland", doubtful), Catch::Contains("kappa at T"));
  TransportData one = hs;
  one.transport.resize(1);
  CHECK_THROWS_AS(export_transport("cantera", one), InvalidArgument);
  ExportOptions many;
  many.coefficients = 9;
  CHECK_THROWS_AS(export_transport("openfoam-polynomial", hs, many), InvalidArgument);
  many.coefficients = 6;  // Cantera's setters read five
  CHECK_THROWS_WITH(export_transport("cantera", hs, many), Catch::Contains("1 … 5"));
  many.coefficients = 3;  // SPARTA's form is fixed
  CHECK_THROWS_WITH(export_transport("sparta", hs, many), Catch::Contains("does not apply"));
  ExportOptions reference;
  reference.T_ref = 300;  // only SPARTA reads it
  CHECK_THROWS_WITH(export_transport("cantera", hs, reference), Catch::Contains("does not apply"));
  CHECK_THROWS_AS(export_transport("mutationpp", hs), InvalidArgument);  // needs collision integrals
}

TEST_CASE("write_export writes every file whole, or none", "[export][io]") {
  ExportOptions loose;
  loose.rel_tol = 0.5;
  const Export e = export_transport("sparta", hard_spheres(3e-10, 6.6e-26, 1.380649e-23), loose);
  const std::string base = (std::filesystem::temp_directory_path() / ("ktc_test_export_" + std::to_string(std::random_device{}()))).string();
  write_export(e, base);
  for (const auto& f : e.files) {
    std::ifstream in(base + f.suffix);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str() == f.text);
    std::remove((base + f.suffix).c_str());
  }
  CHECK(!std::filesystem::exists(base + ".species.ktc-partial"));
  CHECK_THROWS_AS(write_export(e, "/nonexistent-ktc-dir/x"), Error);
  // The second temporary cannot be written (a directory is in its way): the first is removed and
  // neither target appears.
  std::filesystem::create_directory(base + ".vss.ktc-partial");
  CHECK_THROWS_AS(write_export(e, base), Error);
  CHECK(!std::filesystem::exists(base + ".species"));
  CHECK(!std::filesystem::exists(base + ".species.ktc-partial"));
  CHECK(!std::filesystem::exists(base + ".vss"));
  std::filesystem::remove(base + ".vss.ktc-partial");
}
