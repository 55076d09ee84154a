// ktc-md-transport binary: a two-species mixture by Green–Kubo (docs/md_transport.md).
#include "md_options.hpp"
#include "method_options.hpp"
#include "threads.hpp"

#include <ktc/core/parallel.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/mixture/mixture_spec.hpp>

#include <memory>

namespace mdt {

namespace {

/// A two-species mixture (ktc/mixture/mixture_spec.hpp) and the Green–Kubo options of `binary`.
struct BinaryCli {
  std::vector<std::string> species, pairs;
  std::string rule = "none", x = "0.5,0.5";
  int dim = ktc::default_mixture_dim;
  ktc::GreenKuboOptions gk;  ///< the method options (green_kubo_binary takes the Green-Kubo options)
};

/// The state options a mixture takes (no --potential, --h, --m: the species carry them).
void add_binary_options(CLI::App& sub, StateOptions& o, BinaryCli& b) {
  sub.add_option("--species", b.species, "a species NAME=POTENTIAL[;m=MASS] (exactly two; see ktc-mixture)")->required()->type_name("SPEC");
  sub.add_option("--pair", b.pairs, "the unlike potential NAME-NAME=POTENTIAL (else --rule)")->type_name("SPEC");
  ktc::app::option(sub, "--rule", b.rule, ktc::mixing_rule_choices());
  ktc::app::option(sub, "--x", b.x, "mole fractions x1,x2 (default 0.5,0.5; the counts are round(x N), each >= 1)");
  ktc::app::option(sub, "--dim", b.dim, "dimension of species specs without dim= (default 2)");
  add_run_options(sub, o);
  ktc::app::add_threads_option(sub, o.co.threads);
  ktc::app::option(sub, "--format", o.format, "table | csv | json");
  sub.add_flag("--quiet", o.co.quiet, "no progress line");
  ktc::app::add_method_options(sub, ktc::green_kubo_method().description, b.gk);
}

int binary_main(const StateOptions& o, const BinaryCli& b, const CLI::App& sub) {
  const ktc::Mixture mix = ktc::parse_mixture(b.species, b.pairs, b.rule, b.dim);
  if (mix.size() != 2) throw BadInput("--species: binary takes exactly two species, not " + std::to_string(mix.size()));
  ktc::app::check_species_scales(mix, o.co);  // reduced units: SI-sized species are refused
  const std::vector<double> x = ktc::app::parse_list(b.x, "--x");
  ktc::check_mole_fractions("ktc-md-transport binary", x, mix.size());
  ktc::validate_threads("--threads", o.co.threads);
  const auto fmt = ktc::app::parse_format(o.format);
  const std::vector<StatePoint> points = state_points(o, sub, ktc::app::DefaultUnits{});  // reduced units only
  const ktc::PairTable table = ktc::pair_table(mix);
  const ktc::MdMixture counts = ktc::md_mixture(mix, x, o.particles);
  const std::string A = mix.species(0).name, B = mix.species(1).name;
  ktc::app::Table t;
  t.meta = {{"species " + A, mix.species(0).potential.spec() + "; m=" + ktc::format_value(mix.mass(0))},
            {"species " + B, mix.species(1).potential.spec() + "; m=" + ktc::format_value(mix.mass(1))},
            {"pair " + A + "-" + B, mix.pair(0, 1).spec()}, {"method", "green-kubo binary"}, {"dt", ktc::format_value(o.dt)},
            {"steps", std::to_string(o.steps)}, {"seed", std::to_string(o.seed)}, {"units", ktc::app::units_description(o.co, mix.dim())}};
  t.columns = {"rho", "T", "N"};
  t.keys = t.columns;
  for (const ktc::NamedValue& n : ktc::binary_columns(ktc::BinaryGreenKuboResult{}, A, B)) t.columns.push_back(n.name);
  t.columns.emplace_back("status");
  ktc::app::Outcome outcome;
  ktc::app::Progress progress("ktc-md-transport", static_cast<long>(points.size()), ktc::app::progress_wanted(o.co.quiet));
  StepCounter counter(progress, static_cast<double>(points.size()) * b.gk.runs, md_state(o, points.front(), 0));
  for (std::size_t k = 0; k < points.size(); ++k) {
    const StatePoint& sp = points[k];
    ktc::GreenKuboOptions opt = b.gk;
    opt.state = md_state(o, sp, k, static_cast<std::uint64_t>(b.gk.runs));
    opt.threads = o.co.threads;
    opt.state.progress = counter.hook();
    const ktc::BinaryGreenKuboResult r = ktc::green_kubo_binary(table, counts, opt);
    outcome.add(r.run.status, r.run.reason);
    std::vector<ktc::app::Cell> row{sp.rho, sp.T, r.particles};
    for (const ktc::NamedValue& n : ktc::binary_columns(r, A, B))
      n.count ? row.emplace_back(static_cast<long>(n.value)) : row.emplace_back(n.value);
    row.emplace_back(std::string(ktc::to_string(r.run.status)));
    t.rows.push_back(std::move(row));
  }
  return ktc::app::finish("ktc-md-transport", t, fmt, outcome.ok, outcome.warning());
}

struct BinaryCommand {
  StateOptions state{ktc::GreenKuboOptions{}.state};
  BinaryCli cli;
};

}  // namespace

Subcommand add_binary(CLI::App& cli) {
  auto c = std::make_shared<BinaryCommand>();
  CLI::App* bi = cli.add_subcommand("binary", "a two-species mixture by Green-Kubo: Maxwell-Stefan D12 (interdiffusion), eta, kappa (at zero diffusion flux), D of each species");
  add_binary_options(*bi, c->state, c->cli);
  return {bi, [c, bi] { return binary_main(c->state, c->cli, *bi); }};
}

}  // namespace mdt
