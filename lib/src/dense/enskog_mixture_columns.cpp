// Enskog's hard-body mixture as named values (its description's columns, enskog_mixture_method.cpp):
// see ktc/dense/enskog_mixture_columns.hpp.
#include <ktc/dense/enskog_mixture_columns.hpp>

#include <ktc/core/method_columns.hpp>
#include <ktc/dense/enskog_mixture_method.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <cmath>
#include <map>
#include <utility>

namespace ktc {

std::vector<double> hard_body_diameters(const std::vector<MixtureSpecies>& species) {
  std::vector<double> sigma;
  for (const MixtureSpecies& s : species) {
    const Potential& p = s.potential;
    if (!(p.core() > 0 && p.core() == p.range()))
      throw InvalidArgument("hard_body_diameters", "species " + s.name, p.spec(),
                            "must be a hard body (hard-disk or hard-sphere: Enskog's theory is for hard cores)");
    sigma.push_back(p.core());
  }
  // The species' own checks (at least one, distinct names, one dimension) are a Mixture's; its
  // unlike pairs are the theory's additive hard bodies, σ_ij = (σ_i + σ_j)/2.
  std::map<std::pair<int, int>, Potential> unlike;
  for (std::size_t i = 0; i < species.size(); ++i)
    for (std::size_t j = i + 1; j < species.size(); ++j)
      unlike.emplace(std::pair<int, int>(static_cast<int>(i), static_cast<int>(j)),
                     HardSphere(species[i].potential.dim(), 0.5 * (sigma[i] + sigma[j])));
  (void)Mixture(species, MixingRule::none, unlike);
  return sigma;
}

EnskogMixtureColumns enskog_mixture_columns(const HardMixtureTransportResult& r, const std::vector<std::string>& names,
                                            int order) {
  const std::size_t S = r.K_eta.size();
  if (names.size() != S)
    throw InvalidArgument("enskog_mixture_columns", "names", std::to_string(names.size()) + " names",
                          "must be one per species (" + std::to_string(S) + ")");
  const SonineValue eta = sonine_value(r.eta, order), kappa = sonine_value(r.kappa, order);
  EnskogMixtureColumns row;
  row.status = worst(r.status, worst(eta.status, kappa.status));
  const int species = static_cast<int>(S);
  row.values = named_values(enskog_mixture_method().columns, names, [&](int i, int j) {
    return EnskogMixtureCell{&r, eta, kappa, row.status, i, j, species};
  });
  return row;
}

}  // namespace ktc
