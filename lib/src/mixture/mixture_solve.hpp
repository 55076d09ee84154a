#pragma once
// The multicomponent Sonine solve with species source weights, for the dense-gas theories that
// reuse it (Enskog's: md/enskog_mixture.cpp). Private to the library.
#include <ktc/mixture/mixture_transport.hpp>

#include <vector>

namespace ktc::detail {

struct EtaKappaSequences {
  SonineSequenceResult eta, kappa;  ///< κ at zero diffusion flux (p = 1 … N), η (p < N)
};

/// η and κ at orders 1 … `order` of the Sonine system of `om` (the pairs' Ω exactly as given:
/// Enskog multiplies each pair's by χ_ij) with species i's source multiplied by eta_weight[i]
/// (the p = 0 rows of the tensor problem) and kappa_weight[i] (the p = 1 rows of the vector one);
/// the flux is taken with the same weights: η = c (w∘x)ᵀ H⁻¹ (w∘x). All weights 1 is
/// mixture_transport's η and κ.
EtaKappaSequences weighted_eta_kappa(const MixtureOmega& om, const std::vector<double>& x, int order, double order_tol,
                                     double boltzmann, const std::vector<double>& eta_weight,
                                     const std::vector<double>& kappa_weight);

}  // namespace ktc::detail
