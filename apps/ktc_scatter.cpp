// ktc-scatter: the deflection angle χ(E, b) with its error estimate, one row per (E, b).
// Columns: E,b, then those of ktc::deflection_method() (r0,chi,chi_error,status,evaluations), and
// with --fig2 or --small-angle the extra columns E2_sin2_chi and chi_small_angle.
#include "app_support.hpp"
#include "method_options.hpp"

#include <ktc/dilute/dilute_methods.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/scattering.hpp>

#include <cmath>
#include <cstdio>

namespace {

struct ScatterOptions {
  std::string spec = "lucy", e_list = "0.5,1,1.5,2.5,5", b_list = "0:0.9:10", format = "table";
  double tol = ktc::ScatteringOptions{}.abs_tol, h = 0, mass = 1;
  int dim = 0;
  bool fig2 = false, small_angle = false, quiet = false;
};

void add_options(CLI::App& cli, ScatterOptions& o) {
  ktc::app::option(cli, "--potential", o.spec, "potential SPEC name[:key=value,...] (default " + o.spec + ")");
  ktc::app::option(cli, "--dim", o.dim, "space dimension 2 or 3 (default: the potential's, 2 for lucy)");
  ktc::app::option(cli, "--h", o.h, "range of the kernel (same as the spec's h=; E and b are then in the units of that system)");
  ktc::app::option(cli, "--m", o.mass, "particle mass (accepted for uniformity: chi(E, b) does not depend on it)");
  ktc::app::option(cli, "--E", o.e_list, "energies: a,b,c | start:stop:n | log:start:stop:n");
  ktc::app::option(cli, "--b", o.b_list, "impact parameters, same forms as --E");
  ktc::app::option(cli, "--format", o.format, "table | csv | json");
  ktc::app::add_described_option(cli, ktc::deflection_method(), "abs_tol", o.tol);  // --tol
  cli.add_flag("--fig2", o.fig2,
               "data of Hoover & Hess Fig. 2: E = 2.5,5,10,20, b = 0:1:51, with column E2_sin2_chi");
  cli.add_flag("--small-angle", o.small_angle, "add the small-angle limit chi_small_angle");
  cli.add_flag("--quiet", o.quiet, "accepted as by every app (ktc-scatter draws no progress line)");
  cli.footer(ktc::potential_help() +
             "\nExit status: 0 ok, 2 bad input, 3 some chi did not reach the tolerance (see status), 4 a computation failed with no result (reason on stderr).");
}

/// One row per (E, b): χ with its error, status and work, and the optional columns.
ktc::app::Table deflection_table(const ktc::Potential& pot, const ScatterOptions& o, bool& all_ok) {
  const auto Es = ktc::app::parse_list(o.e_list, "--E");
  const auto bs = ktc::app::parse_list(o.b_list, "--b");
  ktc::ScatteringOptions opt;
  opt.abs_tol = o.tol;
  ktc::app::record_tolerance("chi abs_tol", o.tol);
  ktc::app::Table t;
  t.keys = {"E", "b"};
  const auto& method = ktc::deflection_method();
  t.columns = {"E", "b"};
  for (const std::string& c : method.column_names()) t.columns.push_back(c);
  if (o.fig2) t.columns.push_back("E2_sin2_chi");
  if (o.small_angle) t.columns.push_back("chi_small_angle");
  t.meta = {{"potential", pot.spec()}};
  all_ok = true;
  for (double E : Es)
    for (double b : bs) {
      const ktc::DeflectionResult d = ktc::deflection(pot, E, b, opt);
      all_ok = all_ok && d.status == ktc::Status::ok;
      std::vector<ktc::app::Cell> row{E, b};
      for (ktc::app::Cell& c : ktc::app::method_cells(method, d)) row.push_back(std::move(c));
      if (o.fig2) row.emplace_back(E * E * std::sin(d.chi) * std::sin(d.chi));
      if (o.small_angle) row.emplace_back(ktc::small_angle_deflection(pot, E, b, opt).chi);
      t.rows.push_back(std::move(row));
    }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-scatter: classical deflection angle chi(E,b) for a pair potential.\n"
               "E is the centre-of-mass energy, b the impact parameter (reduced units, range h = 1)."};
  ScatterOptions o;
  add_options(cli, o);
  return ktc::app::run("ktc-scatter", cli, argc, argv, [&]() {
    if (cli.count("--dim") && o.dim != 2 && o.dim != 3) throw ktc::app::BadInput("--dim must be 2 or 3");
    if (!(o.mass > 0) || !std::isfinite(o.mass)) throw ktc::app::BadInput("--m must be finite and > 0");
    const ktc::Potential pot = ktc::app::resolve_potential(cli, o.spec, o.dim, o.h);
    const auto fmt = ktc::app::parse_format(o.format);
    if (o.fig2) {
      if (cli.count("--E") || cli.count("--b")) throw ktc::app::BadInput("--fig2 sets --E and --b itself");
      o.e_list = "2.5,5,10,20";
      o.b_list = "0:1:51";
    }
    bool all_ok = true;
    const ktc::app::Table t = deflection_table(pot, o, all_ok);
    return ktc::app::finish("ktc-scatter", t, fmt, all_ok);
  });
}
