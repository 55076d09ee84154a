#pragma once
/// \file mixture/mixture_method.hpp
/// The dilute mixture's transport described once (ktc/core/method.hpp): the options ktc-mixture
/// and ktc.mixture_transport take beyond the mixture, T, x and the pressure, and the columns of
/// one row as templates per species and pair (x_NAME, nD_A_B, …; ktc/core/method_columns.hpp),
/// which mixture_columns expands for a mixture's names.
///
/// The Sonine `order` (1 … max_mixture_order, or 0 / "converged") is not among the options: the
/// apps read it as a number or a word (app::parse_sonine_order), Python's converter as an integer
/// or "converged", which no OptionKind says; both take its default from SonineOrderOptions{}.
#include <ktc/core/method.hpp>
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/mixture/mixture_transport.hpp>

namespace ktc {

/// The options of a mixture's transport: the Sonine order's and the collision integrals'.
struct MixtureTransportOptions {
  SonineOrderOptions sonine;
  CollisionOptions collision;
};

/// What a column's getter reads: one result at species i (and j), with 1/n at the pressure.
struct MixtureColumnCell {
  const MixtureCoefficientsResult* v = nullptr;
  int i = 0, j = 0, species = 0;
  double per_n = 0;  ///< 1/n = k_B T/p at MixtureColumnOptions::pressure (0: no pressure, no D_A_B)

  /// The S × S table `t` at (i, j).
  const SonineValue& pair(const std::vector<SonineValue>& t) const { return t.at(static_cast<std::size_t>(i * species + j)); }
};

const Method<MixtureTransportOptions, MixtureColumnCell>& mixture_transport_method();

}  // namespace ktc
