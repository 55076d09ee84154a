#pragma once
/// \file sph/sph_transport.hpp
/// The SPH user's question in their terms, first for the dilute particle fluid: η, κ, D of an SPH
/// fluid (ktc/sph/sph_fluid.hpp) by Chapman–Enskog of its binary-encounter pair potential, with
/// ν = η/ρ beside a physical ν the user gives and the artificial viscosity's ν = α h c/(2(D + 2))
/// (Monaghan's, h the code's smoothing length, c the sound speed at ρ), and the mapping ktc made.
/// Described once (sph_dilute_method): Python's ktc.sph_dilute reads its options and columns.
#include <ktc/core/method.hpp>
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/sph/sph_fluid.hpp>

#include <string>

namespace ktc {

struct SphTransportOptions {
  SphFluid fluid;
  std::string convention = "pysph";  ///< SmoothingConvention's spelling
  std::string eos = "quadratic";     ///< EosForm's spelling
  double alpha = 0;        ///< the artificial viscosity's α (0: none)
  double nu_physical = 0;  ///< a physical kinematic viscosity to compare with (0: none)
  CollisionOptions collision;  ///< its mass and k_B are set from the fluid (k_B = 1: kT is an energy)
};

struct SphTransportResult {
  double support = 0, n_star = 0, T_star = 0, phi0 = 0, pressure = 0, sound_speed = 0;
  bool many_body = false;
  TransportResult dilute;  ///< η, κ, nD of the dilute particle fluid
  double D = 0, D_error = 0;        ///< nD/n
  double nu = 0, nu_error = 0;      ///< η/ρ
  double nu_artificial = 0;         ///< α h c/(2(D + 2)) (0 without α)
  double nu_over_physical = 0;      ///< ν/ν_physical (NaN without it)
  double nu_over_artificial = 0;    ///< ν/ν_artificial (NaN without α)
};

/// InvalidArgument for a bad fluid (map_sph_fluid), an unknown convention or EOS (did you mean),
/// α < 0 or ν_physical < 0.
SphTransportResult sph_dilute_transport(const SphTransportOptions& o);

const Method<SphTransportOptions, SphTransportResult>& sph_dilute_method();

}  // namespace ktc
