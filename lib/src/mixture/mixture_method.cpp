// The dilute mixture's description (ktc/mixture/mixture_method.hpp) and its expansion for a
// mixture's names (mixture_columns, ktc/mixture/mixture_transport.hpp).
#include <ktc/mixture/mixture_method.hpp>

#include <ktc/core/method_columns.hpp>

namespace ktc {
namespace {

using C = MixtureColumnCell;
using Column = MethodColumn<C>;

/// A value and its error, beside it.
std::vector<Column> with_error(Column value, double (*error)(const C&), ColumnSpan span = ColumnSpan::one) {
  Column e(value.name + "_error", "its error estimate", error);
  e.per(span).beside_previous();
  if (value.when) e.only_if(value.when);
  value.per(span);
  return {value, e};
}

bool with_pressure(const C& c) { return c.per_n > 0; }

std::vector<Column> value_columns() {
  std::vector<std::vector<Column>> parts{
      {Column("x_NAME", "mole fraction of species NAME", +[](const C& c) { return c.v->x.at(static_cast<std::size_t>(c.i)); })
           .per(ColumnSpan::species)},
      with_error({"eta", "shear viscosity", +[](const C& c) { return c.v->eta.value; }}, +[](const C& c) { return c.v->eta.error; }),
      with_error({"kappa", "heat conductivity without diffusion fluxes", +[](const C& c) { return c.v->kappa.value; }},
                 +[](const C& c) { return c.v->kappa.error; }),
      with_error({"kappa_prime", "heat conductivity without diffusion forces", +[](const C& c) { return c.v->kappa_prime.value; }},
                 +[](const C& c) { return c.v->kappa_prime.error; }),
      with_error({"nD_A_B", "n x the Maxwell-Stefan diffusion coefficient of A and B",
                  +[](const C& c) { return c.pair(c.v->binary_diffusion).value; }},
                 +[](const C& c) { return c.pair(c.v->binary_diffusion).error; }, ColumnSpan::pairs),
  };
  std::vector<Column> out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  Column D("D_A_B", "with a pressure p: D_AB = nD_A_B/n at n = p/(k_B T)",
           +[](const C& c) { return c.pair(c.v->binary_diffusion).value * c.per_n; });
  D.per(ColumnSpan::pairs).beside_previous().only_if(&with_pressure);
  Column D_error("D_A_B_error", "its error estimate", +[](const C& c) { return c.pair(c.v->binary_diffusion).error * c.per_n; });
  D_error.per(ColumnSpan::pairs).beside_previous().only_if(&with_pressure);
  out.push_back(D), out.push_back(D_error);
  return out;
}

std::vector<Column> thermal_columns() {
  std::vector<std::vector<Column>> parts{
      with_error({"fick_A_B", "n x Fick's diffusion coefficient D_AB (Hirschfelder-Curtiss-Bird, mass-average frame)",
                  +[](const C& c) { return c.pair(c.v->fick_diffusion).value; }},
                 +[](const C& c) { return c.pair(c.v->fick_diffusion).error; }, ColumnSpan::ordered_pairs),
      with_error({"DT_NAME", "thermal diffusion coefficient of species NAME",
                  +[](const C& c) { return c.v->thermal_diffusion.at(static_cast<std::size_t>(c.i)).value; }},
                 +[](const C& c) { return c.v->thermal_diffusion.at(static_cast<std::size_t>(c.i)).error; }, ColumnSpan::species),
      with_error({"kT_NAME", "thermal diffusion ratio of species NAME",
                  +[](const C& c) { return c.v->thermal_diffusion_ratio.at(static_cast<std::size_t>(c.i)).value; }},
                 +[](const C& c) { return c.v->thermal_diffusion_ratio.at(static_cast<std::size_t>(c.i)).error; }, ColumnSpan::species),
      with_error({"alphaT_A_B", "two species: the thermal diffusion factor of A (the first) relative to B, kT_A/(x_A x_B)",
                  +[](const C& c) { return c.v->thermal_diffusion_ratio[0].value / (c.v->x[0] * c.v->x[1]); }},
                 +[](const C& c) { return c.v->thermal_diffusion_ratio[0].error / (c.v->x[0] * c.v->x[1]); }, ColumnSpan::binary),
  };
  std::vector<Column> out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<Column> count_columns() {
  return {
      {"status", "the row's status: the worst of its values'", +[](const C& c) { return c.v->status; }},
      {"eta_order", "the Sonine order eta was taken at", +[](const C& c) { return static_cast<long>(c.v->eta.order); }},
      {"kappa_order", "the order of kappa", +[](const C& c) { return static_cast<long>(c.v->kappa.order); }},
      {"nD_order", "the order of the first pair's nD", +[](const C& c) {
         return c.species > 1 ? static_cast<long>(c.v->binary_diffusion.at(1).order) : 0L;  // (0, 1): 0·S + 1
       }},
      {"kT_order", "the order of the first species' kT", +[](const C& c) { return static_cast<long>(c.v->thermal_diffusion_ratio[0].order); }},
      {"cross_sections", "cross sections computed", +[](const C& c) { return c.v->cross_sections; }},
      {"evaluations", "potential evaluations", +[](const C& c) { return c.v->evaluations; }},
  };
}

std::vector<Column> mixture_transport_columns() {
  std::vector<Column> out = value_columns();
  for (auto* part : {thermal_columns, count_columns}) {
    const std::vector<Column> p = part();
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

std::vector<MethodOption<MixtureTransportOptions>> mixture_transport_options() {
  using O = MixtureTransportOptions;
  using S = SonineOrderOptions;
  using Co = CollisionOptions;
  return {
      {"max_order", "highest Sonine order of converged (order 0) and of --sequence", OptionKind::count, field(&O::sonine, &S::max_order)},
      MethodOption<O>("tol", "relative agreement of successive orders for converged", OptionKind::positive, field(&O::sonine, &S::order_tol))
          .app_name("--order-tol"),
      {"rtol", "relative error target on every collision integral", OptionKind::positive, field(&O::collision, &Co::rel_tol)},
      MethodOption<O>("k_B", "Boltzmann's constant (the apps: --units)", OptionKind::positive, field(&O::collision, &Co::boltzmann))
          .common_option("--units"),
      MethodOption<O>("max_evaluations", "work budget in potential evaluations (0: unlimited)", OptionKind::whole,
                      field(&O::collision, &Co::max_evaluations))
          .common_option("--max-evaluations"),
  };
}

}  // namespace

const Method<MixtureTransportOptions, MixtureColumnCell>& mixture_transport_method() {
  static const Method<MixtureTransportOptions, MixtureColumnCell> m{
      "mixture_transport",
      "Chapman-Enskog transport of a dilute gas mixture at Sonine order N (ktc-mixture; order: 1 ... 11, or converged; rows begin with T)",
      mixture_transport_options(), mixture_transport_columns(), "ktc-mixture"};
  return m;
}

std::vector<NamedValue> mixture_columns(const Mixture& mix, const MixtureCoefficientsResult& v, const MixtureColumnOptions& o) {
  std::vector<std::string> names;
  for (int i = 0; i < mix.size(); ++i) names.push_back(mix.species(i).name);
  const double per_n = o.pressure > 0 && mix.size() > 1 ? diffusion_at_pressure(1, v.T, o.pressure, o.boltzmann) : 0;
  return named_values(mixture_transport_method().columns, names,
                      [&](int i, int j) { return MixtureColumnCell{&v, i, j, mix.size(), per_n}; });
}

}  // namespace ktc
