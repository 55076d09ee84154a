// Enskog's hard-body mixture described once: see ktc/dense/enskog_mixture_method.hpp.
#include <ktc/dense/enskog_mixture_method.hpp>

namespace ktc {
namespace {

using C = EnskogMixtureCell;
using Column = MethodColumn<C>;

std::vector<Column> enskog_columns() {
  std::vector<Column> c{
      {"eta", "shear viscosity (kinetic, collisional transfer and the Maxwellian's)", +[](const C& x) { return x.eta.value; }},
      {"eta_error", "its error estimate", +[](const C& x) { return x.eta.error; }},
      {"kappa", "heat conductivity at zero diffusion flux", +[](const C& x) { return x.kappa.value; }},
      {"kappa_error", "its error estimate", +[](const C& x) { return x.kappa.error; }},
      {"eta_maxwellian", "the collisional transfer of the local Maxwellian, in eta", +[](const C& x) { return x.r->eta_maxwellian; }},
      {"kappa_maxwellian", "the same in kappa", +[](const C& x) { return x.r->kappa_maxwellian; }},
      Column("K_eta_NAME", "species NAME's factor K^eta of its source and flux",
             +[](const C& x) { return x.r->K_eta.at(static_cast<std::size_t>(x.i)); }).per(ColumnSpan::species),
      Column("K_kappa_NAME", "species NAME's factor K^kappa", +[](const C& x) { return x.r->K_kappa.at(static_cast<std::size_t>(x.i)); })
          .per(ColumnSpan::species),
      Column("chi_A_B", "the contact value chi_AB of the pair distribution (A_A: the like pairs)", +[](const C& x) { return x.pair(x.r->chi); })
          .per(ColumnSpan::all_pairs),
      Column("Dratio_A_B", "D_AB/D_AB^0 = 1/chi_AB, Enskog's first approximation of the Maxwell-Stefan coefficient",
             +[](const C& x) { return x.pair(x.r->diffusion_ratio); }).per(ColumnSpan::all_pairs),
      {"status", "the row's status: the worst of the computation's and the two values'", +[](const C& x) { return x.status; }},
      {"eta_order", "the Sonine order eta was taken at", +[](const C& x) { return static_cast<long>(x.eta.order); }},
      {"kappa_order", "the order of kappa", +[](const C& x) { return static_cast<long>(x.kappa.order); }},
  };
  return c;
}

}  // namespace

const Method<EnskogMixtureOptions, EnskogMixtureCell>& enskog_mixture_method() {
  using O = EnskogMixtureOptions;
  static const Method<O, EnskogMixtureCell> m{
      "enskog_mixture_transport",
      "Enskog's (revised) eta and kappa of a mixture of hard disks or spheres (ktc-mixture --enskog: rows begin with T, n, x_NAME)",
      {MethodOption<O>("order", "the Sonine orders 1 ... order (ktc-mixture --enskog: also converged)", OptionKind::count, field(&O::order)),
       MethodOption<O>("tol", "relative agreement of successive orders, which marks the converged order", OptionKind::positive,
                       field(&O::order_tol))
           .app_name("--order-tol"),
       MethodOption<O>("k_B", "Boltzmann's constant (the apps: --units)", OptionKind::positive, field(&O::boltzmann))
           .common_option("--units")},
      enskog_columns(), "ktc-mixture --enskog"};
  return m;
}

}  // namespace ktc
