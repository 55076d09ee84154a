// ktc-mixture: Chapman–Enskog transport of a dilute gas mixture at Sonine order N, in 2D and 3D,
// with error estimates: viscosity, heat conductivity (κ without diffusion fluxes, κ' without
// diffusion forces), Maxwell–Stefan and Fick diffusion coefficients (times n), thermal diffusion
// coefficients D_T and ratios k_T (α_T for two species); one row per temperature and composition
// (docs/mixtures.md). --sequence prints every order; --p adds 𝒟_AB at that pressure. --enskog:
// Enskog's η and κ of a hard-body mixture at --density (ktc_mixture_enskog.hpp).
#include "app_support.hpp"
#include "columns.hpp"
#include "ktc_mixture_enskog.hpp"
#include "method_options.hpp"
#include "temperatures.hpp"
#include "threads.hpp"

#include <ktc/dense/enskog_mixture_method.hpp>
#include <ktc/mixture/mixture_method.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_transport.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/potential/potential_registry.hpp>

#include <cmath>
#include <limits>
#include <optional>

namespace {

/// --T's default.
const std::vector<double> kDefaultTemperatures{0.1, 0.3, 1, 3, 10};

std::string default_temperature_text() {
  std::string text;
  for (double T : kDefaultTemperatures) text += (text.empty() ? "" : ",") + ktc::format_value(T);
  return text;
}

/// A description's column names (templates: x_NAME, nD_A_B, ...), for --help.
template <class M>
std::string column_list(const M& m) {
  std::string text;
  for (const std::string& name : m.column_names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

struct MixtureAppOptions {
  std::vector<std::string> species, pairs, compositions;
  std::string rule = "none", format = "table", order_text = "1";
  ktc::app::TemperatureOptions temps;
  int dim = ktc::default_mixture_dim, threads = 1;
  std::optional<double> pressure;  ///< --p: D_A_B beside nD_A_B
  bool sequence = false;
  bool enskog = false;      ///< --enskog: the hard-body mixture at --density
  std::string density_list;  ///< --density: total number densities (with --enskog)
  ktc::MixtureTransportOptions method;  ///< the description's options (ktc::mixture_transport_method())
};

void add_options(CLI::App& cli, ktc::app::CommonOptions& co, MixtureAppOptions& o) {
  cli.add_option("--species", o.species, "a species: NAME=POTENTIAL[;m=MASS], e.g. 'A=lucy:h=1' 'B=lucy:h=1.5;m=2' (one per species, at least one)")
      ->required()
      ->type_name("SPEC");
  cli.add_option("--pair", o.pairs, "an unlike potential: NAME-NAME=POTENTIAL, e.g. 'A-B=lucy:h=1.25' (overrides --rule)")->type_name("SPEC");
  ktc::app::option(cli, "--rule", o.rule, "unlike potentials not given by --pair: " + ktc::mixing_rule_choices());
  cli.add_option("--x", o.compositions, "mole fractions x1,x2,... summing to 1 (repeat for several compositions; default equimolar)")
      ->type_name("LIST");
  ktc::app::add_temperature_options(cli, o.temps, "temperatures: a,b,c | start:stop:n | log:start:stop:n (default " + default_temperature_text() + ")");
  ktc::app::option(cli, "--dim", o.dim, "dimension of species specs without dim= (default 2; lennard-jones, mie, hard-sphere default to 3)");
  ktc::app::option(cli, "--order", o.order_text,
                   "Sonine order N: 1 (default) … " + std::to_string(ktc::max_mixture_order) +
                       ", or 0 / converged (per value, searched up to --max-order; the error then includes the last step)");
  // --max-order, --order-tol, --rtol: the description's (--enskog takes the same; its Python
  // function's tol and order are ktc::enskog_mixture_method()'s, of the same defaults).
  ktc::app::add_method_options(cli, ktc::mixture_transport_method(), o.method);
  ktc::app::option(cli, "--p", o.pressure,
                   "pressure: adds D_A_B = nD_A_B/n beside each nD_A_B, n = p/(k_B T) (SI: p in Pa, N/m in 2D; D in m^2/s)")
      ->type_name("PRESSURE");
  ktc::app::add_threads_option(cli, o.threads);
  ktc::app::option(cli, "--format", o.format, "table | csv | json");
  co.max_evaluations = o.method.collision.max_evaluations;  // the description's default (a common option)
  ktc::app::add_budget_option(cli, co);
  ktc::app::add_units_option(cli, co);
  cli.add_flag("--sequence", o.sequence, "print every order 1 … --max-order (not with --order)");
  cli.add_flag("--enskog", o.enskog,
               "Enskog's dense eta and kappa of hard disks/spheres (species hard-disk:sigma=... or hard-sphere:sigma=...) "
               "at --density; columns T, n, x_NAME, " + column_list(ktc::enskog_mixture_method()));
  ktc::app::option(cli, "--density", o.density_list, "with --enskog: total number densities n = N/V (list)")->type_name("LIST");
  cli.add_flag("--quiet", co.quiet, "no progress line");
  cli.footer(ktc::potential_help() +
             "\nColumns: T, " + column_list(ktc::mixture_transport_method()) +
             " (NAME a species, A_B a pair; D_A_B with --p; alphaT_A_B for two species). --columns a,b,c prints only "
             "those (T, x_ and status always).\n" +
             "Sign convention: " + std::string(ktc::thermal_diffusion_convention) + ".\n"
             "Order N: eta and diffusion use Sonine polynomials p = 0..N-1, kappa p = 1..N, kappa_prime, DT, kT p = 0..N.\n"
             "Exit status: 0 ok, 2 bad input, 3 a value did not reach the tolerance or did not converge in order (see status).");
}

std::vector<std::vector<double>> compositions(const MixtureAppOptions& o, int S) {
  std::vector<std::vector<double>> out;
  for (const std::string& text : o.compositions) {
    std::vector<double> x = ktc::app::parse_list(text, "--x");
    try {
      ktc::check_mole_fractions("ktc-mixture", x, S);
    } catch (const ktc::InvalidArgument& e) {
      throw ktc::app::BadInput("--x " + text + ": " + e.what());
    }
    out.push_back(std::move(x));
  }
  if (out.empty()) out.emplace_back(static_cast<std::size_t>(S), 1.0 / S);
  return out;
}

/// Whether the status goes before entry i: after the values, before the first count.
bool status_before(const std::vector<ktc::NamedValue>& named, std::size_t i) {
  return named[i].count && (i == 0 || !named[i - 1].count);
}

/// The library's named values (ktc::mixture_columns) as a row: T first, the order after the mole
/// fractions in --sequence, the status after the values, integers (counts) as integers.
std::vector<std::string> columns(const std::vector<ktc::NamedValue>& named, int S, bool sequence) {
  std::vector<std::string> c{"T"};
  for (std::size_t i = 0; i < named.size(); ++i) {
    if (status_before(named, i)) c.emplace_back("status");
    c.push_back(named[i].name);
    if (sequence && static_cast<int>(i) == S - 1) c.emplace_back("order");
  }
  return c;
}

std::vector<ktc::app::Cell> row(const std::vector<ktc::NamedValue>& named, const ktc::MixtureCoefficientsResult& v,
                                int S, int order) {
  std::vector<ktc::app::Cell> r;
  r.reserve(named.size() + 3);  // (and GCC 12's -Wmaybe-uninitialized on a reallocation of variants stays quiet)
  r.emplace_back(std::in_place_type<double>, v.T);
  for (std::size_t i = 0; i < named.size(); ++i) {
    if (status_before(named, i)) r.emplace_back(std::in_place_type<std::string>, ktc::to_string(v.status));
    if (named[i].count) r.emplace_back(std::in_place_type<long>, static_cast<long>(named[i].value));
    else r.emplace_back(std::in_place_type<double>, named[i].value);
    if (order > 0 && static_cast<int>(i) == S - 1) r.emplace_back(std::in_place_type<long>, order);
  }
  return r;
}

/// What the library names beside the values: D_A_B at --p.
ktc::MixtureColumnOptions column_options(const MixtureAppOptions& o, double boltzmann) {
  ktc::MixtureColumnOptions c;
  c.pressure = o.pressure.value_or(0), c.boltzmann = boltzmann;
  return c;
}

/// The columns before anything is computed (for --columns): the library's names of a row of zeros.
std::vector<std::string> column_names(const ktc::Mixture& mix, const ktc::MixtureColumnOptions& c, bool sequence) {
  const auto S = static_cast<std::size_t>(mix.size());
  ktc::MixtureCoefficientsResult zero;
  zero.T = 1, zero.x.assign(S, 1.0 / static_cast<double>(S));
  zero.binary_diffusion.resize(S * S), zero.fick_diffusion.resize(S * S);
  zero.thermal_diffusion.resize(S), zero.thermal_diffusion_ratio.resize(S);
  return columns(ktc::mixture_columns(mix, zero, c), mix.size(), sequence);
}

/// The columns that say which row it is: T, the mole fractions and, in --sequence, the order.
std::vector<std::string> key_columns(const ktc::Mixture& mix, bool sequence) {
  std::vector<std::string> k{"T"};
  for (int i = 0; i < mix.size(); ++i) k.push_back("x_" + mix.species(i).name);
  if (sequence) k.emplace_back("order");
  return k;
}

/// Every (T, composition), at the requested order or (--sequence) at every order.
int table(const ktc::Mixture& mix, const std::vector<double>& Ts, const std::vector<std::vector<double>>& xs,
          const MixtureAppOptions& o, const ktc::CollisionOptions& opt, ktc::app::Table& t, ktc::app::Format fmt) {
  const int top = o.sequence || o.method.sonine.order == 0 ? o.method.sonine.max_order : o.method.sonine.order;
  const std::vector<ktc::MixtureOmega> om = ktc::mixture_collision_integrals(mix, Ts, top, opt);
  bool ok = true;
  for (const ktc::MixtureOmega& w : om)
    for (const auto& x : xs) {
      const ktc::MixtureTransportResult r = ktc::mixture_transport(w, x, top, o.method.sonine.order_tol, opt.boltzmann);
      for (int N = o.sequence ? 1 : top; N <= top; ++N) {
        const ktc::MixtureCoefficientsResult v = ktc::mixture_values(r, o.sequence ? N : o.method.sonine.order, opt.rel_tol);
        ok = ok && v.status == ktc::Status::ok;
        const std::vector<ktc::NamedValue> named = ktc::mixture_columns(mix, v, column_options(o, opt.boltzmann));
        if (t.columns.empty()) t.columns = columns(named, mix.size(), o.sequence);
        t.rows.push_back(row(named, v, mix.size(), o.sequence ? N : 0));
      }
    }
  return ktc::app::finish("ktc-mixture", t, fmt, ok,
                          "some rows did not reach the tolerance or did not converge in order (see the status column)");
}

void resolve(MixtureAppOptions& o) {
  o.method.sonine.order = ktc::app::parse_sonine_order(o.order_text, ktc::max_mixture_order);
  if (o.method.sonine.max_order < 1 || o.method.sonine.max_order > ktc::max_mixture_order)
    throw ktc::app::BadInput("--max-order: " + std::to_string(o.method.sonine.max_order) + " is outside 1 … " +
                             std::to_string(ktc::max_mixture_order));
  if (!(o.method.sonine.order_tol > 0))
    throw ktc::app::BadInput("--order-tol: " + ktc::format_value(o.method.sonine.order_tol) + " must be positive");
  const double rtol = o.method.collision.rel_tol;
  if (!(rtol > 0) || rtol >= 1) throw ktc::app::BadInput("--rtol: " + ktc::format_value(rtol) + " must be in (0, 1)");
  ktc::validate_threads("--threads", o.threads);
  if (o.dim != 2 && o.dim != 3) throw ktc::app::BadInput("--dim: " + std::to_string(o.dim) + " must be 2 or 3");
  if (o.pressure) ktc::validate_pressure("--p", *o.pressure);
}

/// The header: species, pairs, order, units, the pressure and the sign convention of k_T and α_T.
void header(ktc::app::Table& t, const ktc::Mixture& mix, const MixtureAppOptions& o, const ktc::app::CommonOptions& co) {
  for (int i = 0; i < mix.size(); ++i)
    t.meta.emplace_back("species " + mix.species(i).name,
                        mix.species(i).potential.spec() + "; m=" + ktc::format_value(mix.mass(i)));
  for (int i = 0; i < mix.size(); ++i)
    for (int j = i + 1; j < mix.size(); ++j)
      t.meta.emplace_back("pair " + mix.species(i).name + "-" + mix.species(j).name,
                          mix.pair(i, j).spec() + (mix.by_rule(i, j) ? std::string(" (") + ktc::to_string(mix.rule()) + ")" : ""));
  t.meta.emplace_back("order", o.method.sonine.order == 0 ? "converged (tolerance " + ktc::format_value(o.method.sonine.order_tol) +
                                                         ", up to " + std::to_string(o.method.sonine.max_order) + ")"
                                                   : std::to_string(o.method.sonine.order));
  t.meta.emplace_back("units", ktc::app::units_description(co, mix.dim()) + "; DT in kg/(m s) (3D), kg/s (2D)");
  if (o.pressure) t.meta.emplace_back("pressure", ktc::format_value(*o.pressure) + " (D_A_B = nD_A_B/n, n = p/(k_B T))");
  t.meta.emplace_back("convention", ktc::thermal_diffusion_convention);
}

/// --enskog: the hard-body mixture's Enskog values (no unlike potentials, pressure or budget).
int enskog(const MixtureAppOptions& o, const ktc::app::CommonOptions& co, const CLI::App& cli) {
  for (const char* opt : {"--pair", "--rule", "--p", "--rtol", "--max-evaluations"})
    if (cli.count(opt)) throw ktc::app::BadInput(std::string(opt) + " does not apply to --enskog (hard bodies: sigma_AB = (sigma_A + sigma_B)/2, closed forms)");
  if (o.density_list.empty()) throw ktc::app::BadInput("--enskog needs --density (total number densities)");
  ktc::app::EnskogMixtureRequest r;
  for (const std::string& text : o.species) r.species.push_back(ktc::parse_species(text, o.dim));
  r.dim = r.species.front().potential.dim();
  r.T = ktc::app::resolve_temperatures(cli, o.temps, co.boltzmann(), kDefaultTemperatures);
  r.density = ktc::app::parse_list(o.density_list, "--density");
  r.compositions = compositions(o, static_cast<int>(r.species.size()));
  r.order = o.method.sonine.order, r.max_order = o.method.sonine.max_order, r.order_tol = o.method.sonine.order_tol, r.sequence = o.sequence;
  r.boltzmann = co.boltzmann();
  const auto fmt = ktc::app::parse_format(o.format);
  ktc::app::check_columns(ktc::app::enskog_mixture_column_names(r));
  ktc::app::Table t;
  for (const ktc::MixtureSpecies& s : r.species)
    t.meta.emplace_back("species " + s.name, s.potential.spec() + "; m=" + ktc::format_value(s.mass));
  t.meta.emplace_back("method", "Enskog (revised), hard-body mixture");
  t.meta.emplace_back("order", o.method.sonine.order == 0 ? "converged (tolerance " + ktc::format_value(o.method.sonine.order_tol) +
                                                         ", up to " + std::to_string(o.method.sonine.max_order) + ")"
                                                   : std::to_string(o.method.sonine.order));
  t.meta.emplace_back("units", ktc::app::units_description(co, r.dim) + (co.units == "si" ? "; n in 1/m^3 (3D), 1/m^2 (2D)" : ""));
  const bool ok = ktc::app::enskog_mixture_rows(r, t);
  return ktc::app::finish("ktc-mixture", t, fmt, ok, "some rows did not converge in order or are degenerate (see the status column)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"ktc-mixture: Chapman-Enskog transport of a dilute gas mixture (viscosity, heat conductivity,\n"
               "Maxwell-Stefan and Fick diffusion, thermal diffusion) at Sonine order N, in 2D and 3D, with error\n"
               "estimates (reduced units k = 1, or --units si; n x D for the diffusion coefficients)."};
  ktc::app::CommonOptions co;
  MixtureAppOptions o;
  add_options(cli, co, o);
  return ktc::app::run("ktc-mixture", cli, argc, argv, [&]() {
    resolve(o);
    if (o.sequence && cli.count("--order"))
      throw ktc::app::BadInput("--order: --sequence prints every order 1 … --max-order; give --max-order instead");
    if (o.enskog) return enskog(o, co, cli);
    if (cli.count("--density")) throw ktc::app::BadInput("--density applies to --enskog");
    const ktc::Mixture mix = ktc::parse_mixture(o.species, o.pairs, o.rule, o.dim);
    ktc::app::check_species_scales(mix, co);  // SI-sized species in reduced units, Å/K in SI
    const auto fmt = ktc::app::parse_format(o.format);
    const auto Ts = ktc::app::resolve_temperatures(cli, o.temps, co.boltzmann(), kDefaultTemperatures);
    const auto xs = compositions(o, mix.size());
    ktc::app::check_columns(column_names(mix, column_options(o, co.boltzmann()), o.sequence));
    ktc::app::Table t;
    t.keys = key_columns(mix, o.sequence);
    header(t, mix, o, co);
    ktc::CollisionOptions opt;
    opt.rel_tol = o.method.collision.rel_tol, opt.max_evaluations = co.max_evaluations, opt.boltzmann = co.boltzmann();
    opt.threads = o.threads;
    ktc::WorkBudget budget(co.max_evaluations);
    ktc::app::Progress progress("ktc-mixture", 0, ktc::app::progress_wanted(co.quiet));
    budget.observe([&](long used) { progress.work(used, budget.limit()); }, 2'000'000);
    opt.budget = &budget;
    return table(mix, Ts, xs, o, opt, t, fmt);
  });
}
