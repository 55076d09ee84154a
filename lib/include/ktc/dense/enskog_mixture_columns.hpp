#pragma once
/// \file md/enskog_mixture_columns.hpp
/// Enskog's hard-body mixture (ktc/dense/enskog_mixture.hpp) as the apps print it and Python returns
/// it: the diameters of hard-body species and one result's named values (ktc-mixture --enskog;
/// docs/mixtures.md, "Enskog for hard-body mixtures").
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/mixture/mixture.hpp>
#include <ktc/core/named_value.hpp>

#include <string>
#include <vector>

namespace ktc {

/// The diameter of each species, whose potential must be a hard body (hard-disk, hard-sphere: a
/// hard core that is its whole range); throws InvalidArgument naming the first species that is not,
/// and as ktc::Mixture does for no species, a name given twice or species of different dimensions.
std::vector<double> hard_body_diameters(const std::vector<MixtureSpecies>& species);

/// The values of `r` at `order` (1 … the orders computed, or 0: each coefficient's converged order,
/// its error then with the tail's, as ktc::sonine_value), named for species `names`: eta, kappa
/// (each followed by `_error`), eta_maxwellian, kappa_maxwellian (the collisional transfer of the
/// local Maxwellian, in eta and kappa), K_eta_A and K_kappa_A per species, chi_A_B and Dratio_A_B
/// (𝒟_AB/𝒟_AB^0 = 1/χ_AB) for every pair A ≤ B (A_A: the like pairs), then eta_order and kappa_order;
/// and the row's status, the worst of r.status and the two values' own (max_iterations when order
/// 0 found no converged order). Throws InvalidArgument for an order outside 0 … orders or names of
/// the wrong count.
struct EnskogMixtureColumns {
  std::vector<NamedValue> values;
  Status status = Status::ok;
};
EnskogMixtureColumns enskog_mixture_columns(const HardMixtureTransportResult& r, const std::vector<std::string>& names,
                                            int order);

}  // namespace ktc
