// ktc-viscosity: Chapman–Enskog viscosity η(T) and heat conductivity κ(T) of a dilute gas at Sonine
// order N (default 1, the paper's), with error estimates, by quadrature over the collision cross
// sections; one row per temperature. Columns: those of ktc::transport_method() (T,eta,eta_error,kappa,
// kappa_error,nD,nD_error,status,evaluations,eta_order,kappa_order,nD_order,eta_status,kappa_status,
// nD_status) with the paper's eta_fit,eta_over_fit after kappa_error (Lucy 2D) and the table's work
// cross_sections,chi_evaluations before evaluations. Several temperatures share one cross-section
// table (its work is reported in every row); one temperature uses the direct path. --order
// converged picks, per coefficient, the order from which successive values agree to --order-tol.
// --sequence prints every order with the Boltzmann, BGK and Fokker–Planck ratios (m/k)κ/η;
// --limits prints the cold and hot limit coefficients; --refit fits the two-term formula.
#include "app_support.hpp"
#include "method_options.hpp"
#include "temperatures.hpp"

#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dilute/dilute_methods.hpp>
#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/sph/viscosity_fit.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace {

/// Hoover & Hess (1996) Table 4's temperatures (the kernels').
const std::vector<double> kTable4T{0.01, 0.03, 0.1, 0.3, 1, 3, 10};

/// --T's default: the potential's typical temperatures from its registry entry, else Table 4's.
std::vector<double> default_temperatures(const ktc::Potential& pot) {
  const ktc::PotentialInfo* info = ktc::find_potential_info(pot.name());
  return !info || info->temperatures.empty() ? kTable4T : info->temperatures;
}

/// The paper's η_fit applies to Lucy's potential in 2D (range h); NaN otherwise.
/// The paper's fit exists for Lucy's 2D fluid in reduced units only: elsewhere its columns are left
/// out (a nan beside status ok would be a number that is not one).
bool has_paper_fit(const ktc::Potential& p, const ktc::app::CommonOptions& co) {
  return p.dim() == 2 && std::holds_alternative<ktc::Lucy>(p.variant()) && co.units != "si";
}

double paper_fit(const ktc::Potential& p, double T, double m) {
  return ktc::eta_interpolation(T, p.range(), ktc::paper_fit_a, ktc::paper_fit_c, m);
}

/// The options of a run besides the common ones; the Sonine defaults are the library's.
struct ViscosityOptions {
  ktc::app::TemperatureOptions temps;
  std::string format = "table", order_text = "1";
  bool limits = false, refit = false, omega = false, sequence = false;
  ktc::SonineOrderOptions sonine;
};

/// The common options, --rtol and --m with the defaults and help of transport's rtol and m.
void add_described_common_options(CLI::App& cli, ktc::app::CommonOptions& co) {
  const auto& method = ktc::transport_method();
  const ktc::TransportOptions defaults;
  co.rtol = ktc::option_value(*method.option("rtol"), defaults);
  co.mass = ktc::option_value(*method.option("m"), defaults);
  ktc::app::add_common_options(cli, co, method.option("rtol")->help + " (default " + ktc::app::help_value(co.rtol) + ")",
                               method.option("m")->help + " (default " + ktc::app::help_value(co.mass) + "; k = 1)");
}

void add_options(CLI::App& cli, ktc::app::CommonOptions& co, ViscosityOptions& o) {
  add_described_common_options(cli, co);
  ktc::app::add_budget_option(cli, co);
  ktc::app::add_units_option(cli, co);
  ktc::app::add_temperature_options(
      cli, o.temps,
      "temperatures: a,b,c | start:stop:n | log:start:stop:n (default: Table 4's 0.01,0.03,0.1,0.3,1,3,10; "
      "for lennard-jones and mie their registry's kT/eps = 0.5,1,2,5,10)");
  ktc::app::option(cli, "--format", o.format, "table | csv | json");
  ktc::app::option(cli, "--order", o.order_text,
                 "Sonine order N of eta and kappa: 1 (default, the paper's first approximation) … " +
                     std::to_string(ktc::max_sonine_order) +
                     ", or 0 / converged: per coefficient, the order from which successive values agree to "
                     "--order-tol (searched up to --max-order; eta_error then includes the last step)");
  ktc::app::option(cli, "--max-order", o.sonine.max_order, "highest order for --order converged and --sequence (default " + std::to_string(ktc::max_sonine_order) + ")");
  ktc::app::add_described_option(cli, ktc::transport_method(), "tol", o.sonine.order_tol);  // --order-tol
  cli.add_flag("--sequence", o.sequence,
               "print eta and kappa at every order 1 … --max-order, their ratios to first order, the condition "
               "numbers of the bracket matrices, and (m/k) kappa/eta next to the BGK and Fokker-Planck values");
  cli.add_flag("--limits", o.limits, "print the cold and hot limit coefficients of eta instead");
  cli.add_flag("--omega", o.omega,
               "print the collision integrals Omega(1,1), Omega(2,2) and their reduced forms Omega* "
               "(relative to hard spheres/disks of the reference diameter) instead");
  cli.add_flag("--refit", o.refit,
               "fit eta = a (mkT)^1/2/h + c (mkT)^1/2 (kTh^2)^2/h to the computed eta(T) (least squares "
               "in log eta) and print a, c instead");
  cli.footer(ktc::potential_help() +
             "\nColumns: T,eta,eta_error,kappa,kappa_error,eta_fit,eta_over_fit,nD,nD_error,status,cross_sections,"
             "chi_evaluations,evaluations,eta_order,kappa_order,nD_order (eta, kappa and nD at that Sonine order),\n"
             "eta_status,kappa_status,nD_status (each value's own; status is the worst of them).\neta_fit is the paper's 0.24 sqrt(T)/h + 0.94 sqrt(T)(T h^2)^2/h "
             "(Lucy 2D in reduced units only; the two columns are left out for other potentials). nD = number density x self-diffusion coefficient.\n"
             "Exit status: 0 ok, 2 bad input, 3 a value did not reach the tolerance (see status), 4 a computation failed with no result (reason on stderr).");
}

/// --limits: the cold and hot limit coefficients.
int limits_mode(const ktc::Potential& pot, ktc::app::Table& t, ktc::app::Format fmt) {
  const ktc::ViscosityLimits L = ktc::viscosity_limits(pot);
  t.columns = {"limit", "coefficient", "error", "paper"};
  t.rows.push_back({std::string("cold eta/(mkT)^1/2"), L.cold, 0.0, ktc::paper_fit_a});
  t.rows.push_back({std::string("hot eta/(m^1/2 (kT)^5/2)"), L.hot, L.hot_error, ktc::paper_fit_c});
  ktc::app::print(t, fmt);
  return ktc::app::exit_ok;
}

/// --omega: Ω^(1,1), Ω^(2,2) and their reduced forms, one temperature at a time.
int omega_mode(const ktc::Potential& pot, const std::vector<double>& Ts, const ktc::CollisionOptions& opt,
               const ktc::app::CommonOptions& co, ktc::app::Table& t, ktc::app::Format fmt) {
  const double sigma = ktc::reference_diameter(pot);
  t.columns = {"T", "omega11", "omega11_error", "omega22", "omega22_error", "omega11_star", "omega22_star", "status"};
  t.meta.emplace_back("sigma", ktc::format_value(sigma));
  bool ok = true;
  for (double T : Ts) {
    const ktc::CollisionIntegralResult c = ktc::collision_integrals(pot, T, 2, 2, opt, {{1, 1}, {2, 2}});
    const double h11 = ktc::hard_sphere_omega(pot.dim(), 1, 1, T, sigma, co.mass, co.boltzmann());
    const double h22 = ktc::hard_sphere_omega(pot.dim(), 2, 2, T, sigma, co.mass, co.boltzmann());
    ok = ok && c.status == ktc::Status::ok;
    t.rows.push_back({T, c.omega(1, 1), c.omega_error(1, 1), c.omega(2, 2), c.omega_error(2, 2), c.omega(1, 1) / h11,
                      c.omega(2, 2) / h22, std::string(ktc::to_string(c.status))});
  }
  return ktc::app::finish("ktc-viscosity", t, fmt, ok);
}

/// --sequence: every order 1 … --max-order with ratios, condition numbers and Eucken ratios.
int sequence_mode(const ktc::Potential& pot, const std::vector<double>& Ts, const ViscosityOptions& o,
                  const ktc::CollisionOptions& opt, const ktc::app::CommonOptions& co, ktc::app::Table& t,
                  ktc::app::Format fmt) {
  const int n_max = o.sonine.max_order;
  const auto res = ktc::sonine_transport(pot, Ts, n_max, o.sonine.order_tol, opt);  // one T: direct path
  t.keys = {"T", "order"};
  t.columns = {"T", "order", "eta", "eta_error", "eta_over_first", "eta_condition", "kappa", "kappa_error",
               "kappa_over_first", "kappa_condition", "nD", "nD_error", "nD_over_first", "nD_condition",
               "mk_kappa_over_eta", "bgk", "fokker_planck", "status"};
  t.meta[1].second = "1 … " + std::to_string(n_max);
  bool ok = true;
  for (const auto& r : res) {
    ok = ok && r.status == ktc::Status::ok;
    for (int N = 1; N <= n_max; ++N) {
      const auto i = static_cast<std::size_t>(N - 1);
      t.rows.push_back({r.T, static_cast<long>(N), r.eta.at(N), r.eta.error[i], r.eta.ratio(N), r.eta.condition[i],
                        r.kappa.at(N), r.kappa.error[i], r.kappa.ratio(N), r.kappa.condition[i], r.nD.at(N),
                        r.nD.error[i], r.nD.ratio(N), r.nD.condition[i], r.eucken_ratio(N, co.mass, co.boltzmann()),
                        ktc::bgk_eucken_ratio(pot.dim()), ktc::fokker_planck_eucken_ratio(pot.dim()),
                        std::string(ktc::to_string(r.status))});
    }
  }
  return ktc::app::finish("ktc-viscosity", t, fmt, ok,
                          "some rows did not reach the tolerance or did not converge in order (see the status column)");
}

/// --refit: the two-term formula fitted to first-order η(T).
int refit_mode(const ktc::Potential& pot, const std::vector<double>& Ts, const std::vector<ktc::SonineOrderResult>& res,
               ktc::app::Table& t, ktc::app::Format fmt) {
  bool all_ok = true;
  std::vector<double> eta;
  for (const auto& r : res) all_ok = all_ok && r.status == ktc::Status::ok, eta.push_back(r.eta.value);
  const ktc::ViscosityRefitResult f = ktc::refit_eta_interpolation(Ts, eta, pot.range());
  t.columns = {"a", "c", "T_min", "T_max", "points", "rms_log_residual", "max_rel_residual", "paper_a", "paper_c"};
  t.rows.push_back({f.a, f.c, f.T_min, f.T_max, static_cast<long>(f.points), f.rms_log_residual, f.max_rel_residual,
                    ktc::paper_fit_a, ktc::paper_fit_c});
  return ktc::app::finish("ktc-viscosity", t, fmt, all_ok && f.status == ktc::Status::ok,
                          "the fit or some eta did not reach the tolerance");
}

/// Where the description's column `name` is among its columns.
std::ptrdiff_t transport_column(const char* name) {
  const std::vector<std::string> names = ktc::transport_method().column_names();
  return std::find(names.begin(), names.end(), name) - names.begin();
}

/// The default table's columns: the description's, with the app's own inserted — the work of the
/// cross-section table before evaluations (Python's result has never carried it), the paper's fit
/// after kappa_error when it applies.
std::vector<std::string> order_columns(bool with_fit) {
  std::vector<std::string> names = ktc::transport_method().column_names();
  names.insert(names.begin() + transport_column("evaluations"), {"cross_sections", "chi_evaluations"});
  if (with_fit) names.insert(names.begin() + transport_column("nD"), {"eta_fit", "eta_over_fit"});
  return names;
}

/// The row of `r` under order_columns (`fit`: the paper's eta_fit, when it applies).
std::vector<ktc::app::Cell> order_row(const ktc::SonineOrderResult& r, std::optional<double> fit) {
  std::vector<ktc::app::Cell> row = ktc::app::method_cells(ktc::transport_method(), r);
  row.insert(row.begin() + transport_column("evaluations"), {r.cross_sections, r.chi_evaluations});
  if (fit) row.insert(row.begin() + transport_column("nD"), {*fit, r.eta.value / *fit});
  return row;
}

/// The default table: η, κ, nD at the requested order (1, N or converged), one row per T.
int order_table(const ktc::Potential& pot, const std::vector<ktc::SonineOrderResult>& res, const ViscosityOptions& o,
                const ktc::app::CommonOptions& co, ktc::app::Table& t, ktc::app::Format fmt) {
  const bool with_fit = has_paper_fit(pot, co);
  t.columns = order_columns(with_fit);
  bool ok = true;
  for (const auto& r : res) {
    ok = ok && r.status == ktc::Status::ok;
    t.rows.push_back(order_row(r, with_fit ? std::optional<double>(paper_fit(pot, r.T, co.mass)) : std::nullopt));
  }
  if (o.sonine.order == 1) return ktc::app::finish("ktc-viscosity", t, fmt, ok);
  return ktc::app::finish("ktc-viscosity", t, fmt, ok,
                          "some rows did not reach the tolerance or did not converge in order (see the status column)");
}

/// The checks of the Sonine options (the app's own messages), and the order line of the header.
void resolve_order(ViscosityOptions& o, ktc::app::Table& t) {
  o.sonine.order = ktc::app::parse_sonine_order(o.order_text, ktc::max_sonine_order);
  const int max_order = o.sonine.max_order;
  if (max_order < 1 || max_order > ktc::max_sonine_order)
    throw ktc::app::BadInput("--max-order: " + std::to_string(max_order) + " is outside 1 … " +
                             std::to_string(ktc::max_sonine_order));
  if (!(o.sonine.order_tol > 0) || !std::isfinite(o.sonine.order_tol))
    throw ktc::app::BadInput("--order-tol: " + ktc::format_value(o.sonine.order_tol) + " must be a positive number");
  t.meta[1].second = o.sonine.order == 0 ? "converged (tolerance " + ktc::format_value(o.sonine.order_tol) +
                                               ", up to " + std::to_string(max_order) + ")"
                                         : std::to_string(o.sonine.order);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-viscosity: Chapman-Enskog shear viscosity eta(T) and heat conductivity kappa(T) at Sonine order N\n"
               "of a dilute gas (reduced units m = k = 1, range h = 1), by quadrature, with error estimates.\n"
               "Default: Lucy's 2D potential at the temperatures of Hoover & Hess (1996) Table 4."};
  ktc::app::CommonOptions co;
  ViscosityOptions o;
  add_options(cli, co, o);
  return ktc::app::run("ktc-viscosity", cli, argc, argv, [&]() {
    const ktc::Potential pot = ktc::app::resolve_common_options(cli, co);
    const auto fmt = ktc::app::parse_format(o.format);
    ktc::app::Table t;
    t.meta = {{"potential", pot.spec()}, {"order", "1"}};
    if (o.limits) return limits_mode(pot, t, fmt);
    resolve_order(o, t);
    const auto Ts = ktc::app::resolve_temperatures(cli, o.temps, co.boltzmann(), default_temperatures(pot));
    ktc::CollisionOptions opt;
    opt.rel_tol = co.rtol, opt.mass = co.mass, opt.boltzmann = co.boltzmann(), opt.max_evaluations = co.max_evaluations;
    opt.threads = co.threads;
    ktc::WorkBudget budget(co.max_evaluations);  // one budget for the whole run, reporting its progress
    ktc::app::Progress progress("ktc-viscosity", 0, ktc::app::progress_wanted(co.quiet));
    budget.observe([&](long used) { progress.work(used, budget.limit()); }, 2'000'000);
    opt.budget = &budget;
    t.meta.emplace_back("mass", ktc::format_value(co.mass));
    t.meta.emplace_back("units", ktc::app::units_description(co, pot.dim()));
    if (o.omega) return omega_mode(pot, Ts, opt, co, t, fmt);
    if (o.sequence) return sequence_mode(pot, Ts, o, opt, co, t, fmt);
    const auto res = ktc::transport_at_order(pot, Ts, o.sonine, opt);  // one T: direct path
    if (o.refit && o.sonine.order == 1) return refit_mode(pot, Ts, res, t, fmt);
    return order_table(pot, res, o, co, t, fmt);
  });
}
