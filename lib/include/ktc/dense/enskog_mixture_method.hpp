#pragma once
/// \file dense/enskog_mixture_method.hpp
/// Enskog's hard-body mixture described once (ktc/core/method.hpp): the options of
/// ktc.enskog_mixture_transport (ktc-mixture --enskog takes them as ktc-mixture's own --order and
/// --order-tol, with the same defaults) and the columns of one row of
/// ktc-mixture --enskog as templates per species and pair (K_eta_NAME, chi_A_B, …), which
/// enskog_mixture_columns expands for the species' names. (Python's function returns the
/// sequences over the orders and the per-species arrays instead: its docstring.)
#include <ktc/core/method.hpp>
#include <ktc/dense/enskog_mixture.hpp>

namespace ktc {

/// The options of ktc.enskog_mixture_transport beyond the species, T and χ.
struct EnskogMixtureOptions {
  int order = SonineOrderOptions{}.order;  ///< orders 1 … order (a count here: no converged)
  double order_tol = SonineOrderOptions{}.order_tol;
  double boltzmann = 1;
};

/// What a column's getter reads: one result at one order, at species i (and j).
struct EnskogMixtureCell {
  const HardMixtureTransportResult* r = nullptr;
  SonineValue eta, kappa;  ///< at the order asked for
  Status status = Status::ok;  ///< the row's
  int i = 0, j = 0, species = 0;

  /// The S × S table `t` at (i, j).
  double pair(const std::vector<double>& t) const { return t.at(static_cast<std::size_t>(i * species + j)); }
};

const Method<EnskogMixtureOptions, EnskogMixtureCell>& enskog_mixture_method();

}  // namespace ktc
