// ktc-mixture --enskog: see ktc_mixture_enskog.hpp.
#include "ktc_mixture_enskog.hpp"

#include <ktc/dense/enskog_mixture_columns.hpp>

#include <variant>

namespace ktc::app {

namespace {

std::vector<std::string> names_of(const EnskogMixtureRequest& r) {
  std::vector<std::string> n;
  for (const MixtureSpecies& s : r.species) n.push_back(s.name);
  return n;
}

/// The key columns: T, n, x per species and, in --sequence, the order.
std::vector<std::string> key_columns(const EnskogMixtureRequest& r) {
  std::vector<std::string> k{"T", "n"};
  for (const MixtureSpecies& s : r.species) k.push_back("x_" + s.name);
  if (r.sequence) k.emplace_back("order");
  return k;
}

/// The keys, then the library's values with the status before the first count (as ktc-mixture's).
std::vector<std::string> columns(const EnskogMixtureRequest& r, const std::vector<NamedValue>& named) {
  std::vector<std::string> c = key_columns(r);
  for (std::size_t i = 0; i < named.size(); ++i) {
    if (named[i].count && (i == 0 || !named[i - 1].count)) c.emplace_back("status");
    c.push_back(named[i].name);
  }
  return c;
}

std::vector<Cell> row(double T, double n, const std::vector<double>& x, int order, const EnskogMixtureColumns& v) {
  std::vector<Cell> cells;
  cells.reserve(x.size() + v.values.size() + 4);
  cells.emplace_back(std::in_place_type<double>, T);
  cells.emplace_back(std::in_place_type<double>, n);
  for (double xi : x) cells.emplace_back(std::in_place_type<double>, xi);
  if (order > 0) cells.emplace_back(std::in_place_type<long>, order);
  for (std::size_t i = 0; i < v.values.size(); ++i) {
    const NamedValue& nv = v.values[i];
    if (nv.count && (i == 0 || !v.values[i - 1].count)) cells.emplace_back(std::in_place_type<std::string>, to_string(v.status));
    if (nv.count) cells.emplace_back(std::in_place_type<long>, static_cast<long>(nv.value));
    else cells.emplace_back(std::in_place_type<double>, nv.value);
  }
  return cells;
}

/// One state: the diameters, masses and densities n x_k of the species.
HardMixtureTransportResult transport(const EnskogMixtureRequest& r, const std::vector<double>& sigma, double T,
                                     double density, const std::vector<double>& x, int top) {
  std::vector<double> mass, n;
  for (std::size_t k = 0; k < r.species.size(); ++k) mass.push_back(r.species[k].mass), n.push_back(density * x[k]);
  return enskog_mixture_transport(r.dim, sigma, mass, n, T, top, r.boltzmann, {}, r.order_tol);
}

}  // namespace

std::vector<std::string> enskog_mixture_column_names(const EnskogMixtureRequest& r) {
  const std::size_t S = r.species.size();
  HardMixtureTransportResult zero;
  zero.eta.value = zero.kappa.value = {1}, zero.eta.error = zero.kappa.error = {0};
  zero.eta.converged_order = zero.kappa.converged_order = 1;
  zero.K_eta.assign(S, 1), zero.K_kappa = zero.K_eta, zero.chi.assign(S * S, 1), zero.diffusion_ratio = zero.chi;
  return columns(r, enskog_mixture_columns(zero, names_of(r), 1).values);
}

bool enskog_mixture_rows(const EnskogMixtureRequest& r, Table& t) {
  const std::vector<double> sigma = hard_body_diameters(r.species);
  const std::vector<std::string> names = names_of(r);
  const int top = r.sequence || r.order == 0 ? r.max_order : r.order;
  t.keys = key_columns(r);
  t.columns = enskog_mixture_column_names(r);
  bool ok = true;
  for (double T : r.T)
    for (double density : r.density)
      for (const std::vector<double>& x : r.compositions) {
        const HardMixtureTransportResult h = transport(r, sigma, T, density, x, top);
        for (int N = r.sequence ? 1 : top; N <= top; ++N) {
          const EnskogMixtureColumns v = enskog_mixture_columns(h, names, r.sequence ? N : r.order);
          ok = ok && v.status == Status::ok;
          t.rows.push_back(row(T, density, x, r.sequence ? N : 0, v));
        }
      }
  return ok;
}

}  // namespace ktc::app
