// Tabulated potentials: a table of Lucy's φ reproduces Lucy's φ, φ′ and η(T) within the stated
// interpolation error; the file form parses; bad tables are refused.
#include <ktc/chapman_enskog.hpp>
#include <ktc/potential_spec.hpp>
#include <ktc/tabulated_potential.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace ktc;

namespace {

void lucy_table(int n, std::vector<double>& r, std::vector<double>& phi, bool uniform = true) {
  const Lucy lucy(2, 1);
  r.clear(), phi.clear();
  for (int i = 0; i < n; ++i) {
    const double u = static_cast<double>(i) / (n - 1);
    r.push_back(uniform ? u : u * u * (3 - 2 * u));  // smoothstep spacing: non-uniform
    phi.push_back(lucy.phi(r.back()));
  }
  phi.back() = 0;
}

}  // namespace

TEST_CASE("tabulated potential: Lucy's table reproduces phi, phi' and eta(T) within its stated error", "[tabulated]") {
  const Lucy lucy(2, 1);
  for (bool uniform : {true, false}) {
    std::vector<double> r, phi;
    lucy_table(401, r, phi, uniform);
    TabulatedPotentialInfo info;
    const Potential t = tabulated_potential(r, phi, 2, &info);
    INFO("uniform " << uniform << ", stated error " << info.interpolation_error);
    CHECK(info.uniform == uniform);
    CHECK(info.interpolation_error > 0);
    CHECK(info.interpolation_error < 1e-7);
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) worst = std::max(worst, std::abs(t.phi(k / 1000.0) - lucy.phi(k / 1000.0)));
    CHECK(worst <= info.interpolation_error);  // a bound (Lucy, a quartic, is fitted exactly by the series)
    CHECK(info.chebyshev_degree >= 4);
    CHECK(t.dphi(0.5) == Approx(lucy.dphi(0.5)).epsilon(1e-5));
    CHECK(t.range() == 1);
    // η(T): relative error of the order of the relative interpolation error of φ.
    for (double T : {0.3, 1.0, 3.0}) {
      const Transport a = first_order_transport(t, T), b = first_order_transport(Potential(lucy), T);
      CHECK(std::abs(a.eta / b.eta - 1) < 20 * info.interpolation_error / info.max_phi + 1e-9);
    }
  }
}

TEST_CASE("tabulated potential: a non-polynomial kernel within its stated error, without the knots' cost", "[tabulated]") {
  const Potential g = parse_potential("gaussian");
  std::vector<double> r, phi;
  for (int i = 0; i <= 400; ++i) r.push_back(i / 400.0), phi.push_back(g.phi(i / 400.0));
  phi.back() = 0;
  TabulatedPotentialInfo info;
  const Potential t = tabulated_potential(r, phi, 2, &info);
  double worst = 0;
  for (int k = 0; k <= 1000; ++k) worst = std::max(worst, std::abs(t.phi(k / 1000.0) - g.phi(k / 1000.0)));
  INFO("stated " << info.interpolation_error << ", actual " << worst << ", degree " << info.chebyshev_degree);
  CHECK(worst <= info.interpolation_error);
  CHECK(info.chebyshev_degree > 0);
  const Transport a = first_order_transport(t, 1.0), b = first_order_transport(g, 1.0);
  CHECK(std::abs(a.eta / b.eta - 1) < 20 * info.interpolation_error / info.max_phi + 1e-9);
  CHECK(static_cast<double>(a.evaluations) < 1.5 * static_cast<double>(b.evaluations));  // smooth (no knots to chase) and a cancellation-free increment
}

TEST_CASE("tabulated potential: from a file, through the spec parser", "[tabulated]") {
  std::vector<double> r, phi;
  lucy_table(201, r, phi);
  const std::string path = "ktc_test_lucy_table.txt";
  {
    std::ofstream out(path);
    out.precision(17);
    out << "# Lucy 2D, h = 1\n\n";
    for (std::size_t i = 0; i < r.size(); ++i) out << r[i] << ' ' << phi[i] << '\n';
  }
  const Potential p = parse_potential("table:file=" + path + ",dim=2");
  CHECK(p.spec() == "table:file=" + path + ",dim=2");
  CHECK(p.phi(0.3) == Approx(Lucy(2, 1).phi(0.3)).epsilon(1e-6));
  CHECK(parse_potential(p.spec()).phi(0.3) == p.phi(0.3));
  std::remove(path.c_str());
  CHECK_THROWS_AS(parse_potential("table:file=/nonexistent/x"), InvalidArgument);
  CHECK_THROWS_AS(parse_potential("table:dim=2"), InvalidArgument);
}

TEST_CASE("tabulated potential: bad tables are refused", "[tabulated]") {
  std::vector<double> r, phi;
  lucy_table(20, r, phi);
  std::vector<double> bad = phi;
  bad.back() = 0.1;
  CHECK_THROWS_AS(tabulated_potential(r, bad), InvalidArgument);  // not 0 at the range
  std::vector<double> rb = r;
  rb[0] = 0.01;
  CHECK_THROWS_AS(tabulated_potential(rb, phi), InvalidArgument);  // not from r = 0
  rb = r;
  std::swap(rb[3], rb[4]);
  CHECK_THROWS_AS(tabulated_potential(rb, phi), InvalidArgument);  // not increasing
  CHECK_THROWS_AS(tabulated_potential({0, 1}, {1, 0}), InvalidArgument);  // too few
}
