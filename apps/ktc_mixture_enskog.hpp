#pragma once
// ktc-mixture --enskog: Enskog's η and κ of a hard-body mixture (ktc/dense/enskog_mixture.hpp) at
// every temperature, total number density and composition; the columns are the library's
// (ktc::enskog_mixture_columns), after T, n and the mole fractions.
#include "app_support.hpp"

#include <ktc/mixture/mixture.hpp>

#include <string>
#include <vector>

namespace ktc::app {

/// What --enskog computes: hard-body species (their diameters from the potentials), temperatures,
/// total number densities, compositions, and the Sonine order (0: converged, per value, up to
/// max_order with the test `order_tol`; sequence: every order 1 … max_order).
struct EnskogMixtureRequest {
  std::vector<MixtureSpecies> species;
  int dim = 2;
  std::vector<double> T, density;
  std::vector<std::vector<double>> compositions;
  int order = 1, max_order = 1;
  double order_tol = 1e-6, boltzmann = 1;
  bool sequence = false;
};

/// The column names before anything is computed (for --columns).
std::vector<std::string> enskog_mixture_column_names(const EnskogMixtureRequest& r);

/// Fills t (columns, keys, rows) with one row per T × density × composition (× order in
/// --sequence); true when every row's status is ok.
bool enskog_mixture_rows(const EnskogMixtureRequest& r, Table& t);

}  // namespace ktc::app
