#pragma once
/// \file potential.hpp
/// Radial pair potentials φ(r), shared by every stage of ktc.
///
/// Every concrete potential is a small value type with the same members:
///   - `phi(r)`, `dphi(r)`   φ(r) and dφ/dr, energy and energy/length (reduced units, docs/design.md);
///   - `range()`             r beyond which φ ≡ 0 (`ktc::infinity` for an infinite-range potential);
///   - `core()`              hard-core radius (φ = +∞ for r < core), 0 for soft potentials;
///   - `phi0()`              φ(0) where finite, +∞ otherwise;
///   - `dim()`               the space dimension D ∈ {2, 3} the potential is normalised for;
///   - `knots()`             radii in (0, range) where φ is only piecewise smooth;
///   - `monotone()`          true if φ is non-increasing (repulsive): then the turning point of a
///                           collision is unique;
///   - `orbit_maxima()`      the barrier tops of the effective potential (empty when monotone);
///   - `reference_diameter()` the length of reduced quantities (Ω*) and the scale of scans: the
///                           range h of a kernel, σ of hard cores, inverse powers and Lennard-Jones,
///                           the range of a user potential (∞ when it has none);
///   - `name()`, `parameters()`;
///   - `static registry()`   its entries in the potential registry (ktc/potential/potential_registry.hpp):
///                           spec name, aliases, keys, description, default dimension, soft core,
///                           and the constructor from parsed key=values — defined next to the
///                           type's constructor in potential.cpp. The parser, `--help`, Python's
///                           `ktc.potentials()` and the docs' catalogue all read the registry.
/// `Potential` holds any of them (a closed `std::variant`, so the numerical kernels are compiled
/// for each type and inlined); `UserPotential` wraps a caller's callables; `TruncatedPotential`
/// cuts any of them at a radius rc (the spec keys `rc=` and `shift=` of every potential).
/// Adding a potential: docs/extending.md, "A new potential".
///
/// The smooth-particle kernels are written with their support radius h as the range (the
/// convention of Hoover & Hess 1996: "we set the range of the weighting function equal to unity"),
/// and normalised to unit integral over D-dimensional space: ∫ φ(|x|) d^D x = 1.
///
/// The parts, one header each: potential_common.hpp (knots, orbit maxima, parameters, the
/// increment), kernel_shapes.hpp and kernels.hpp, closed_forms.hpp, user_potential.hpp,
/// chebyshev_potential.hpp, truncation.hpp; this file holds `Potential`, the variant of them all.
#include <ktc/core/chebyshev.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/core/error.hpp>
#include <ktc/detail/gauss_legendre.hpp>
#include <ktc/detail/potential_traits.hpp>
#include <ktc/potential/chebyshev_potential.hpp>
#include <ktc/potential/closed_forms.hpp>
#include <ktc/potential/kernels.hpp>
#include <ktc/potential/potential_common.hpp>
#include <ktc/potential/truncation.hpp>
#include <ktc/potential/user_potential.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace ktc {

/// Any ktc potential. Cheap to copy (except UserPotential, which holds std::functions).
class Potential {
 public:
  using Variant = std::variant<Lucy, HooverPosch, CubicSpline, QuinticSpline, WendlandC2, WendlandC4,
                               WendlandC6, TruncatedGaussian, HardSphere, InversePower, LennardJones, Mie,
                               ChebyshevPotential, UserPotential, TruncatedPotential>;
  template <class P, class = std::enable_if_t<std::is_constructible_v<Variant, P>>>
  Potential(P p) : v_(std::move(p)) {}  // NOLINT: implicit by design

  double phi(double r) const {
    return std::visit([r](const auto& p) { return p.phi(r); }, v_);
  }
  double dphi(double r) const {
    return std::visit([r](const auto& p) { return p.dphi(r); }, v_);
  }
  /// φ(r0 + dr) − φ(r0) by the type's own method (ktc::phi_increment).
  double phi_increment(double r0, double dr, long* evals = nullptr) const {
    return std::visit([=](const auto& p) { return ktc::phi_increment(p, r0, dr, evals); }, v_);
  }
  double range() const {
    return std::visit([](const auto& p) { return p.range(); }, v_);
  }
  double core() const {
    return std::visit([](const auto& p) { return p.core(); }, v_);
  }
  double phi0() const {
    return std::visit([](const auto& p) { return p.phi0(); }, v_);
  }
  int dim() const {
    return std::visit([](const auto& p) { return p.dim(); }, v_);
  }
  bool monotone() const {
    return std::visit([](const auto& p) { return p.monotone(); }, v_);
  }
  OrbitMaxima orbit_maxima() const {
    return std::visit([](const auto& p) { return p.orbit_maxima(); }, v_);
  }
  /// The type's reference diameter (∞ for an infinite-range user potential); see the file comment.
  double reference_diameter() const {
    return std::visit([](const auto& p) { return p.reference_diameter(); }, v_);
  }
  Knots knots() const {
    return std::visit([](const auto& p) { return p.knots(); }, v_);
  }
  std::string name() const {
    return std::visit([](const auto& p) { return p.name(); }, v_);
  }
  std::vector<Parameter> parameters() const {
    return std::visit([](const auto& p) { return p.parameters(); }, v_);
  }
  /// "name:key=value,..." — parseable by `parse_potential` (a truncated potential: its base's
  /// spec with ",rc=...,shift=..." appended).
  std::string spec() const;
  /// What results computed from this potential may be cached under (ktc/dilute/cross_section_cache.hpp):
  /// equal identities mean the same φ. The spec for the closed forms, a hash of the series for a
  /// table, "" (never cached) for a caller's own callables.
  std::string identity() const;

  const Variant& variant() const { return v_; }

 private:
  Variant v_;
};

/// TruncatedPotential's inline members (ktc/potential/truncation.hpp): they need the complete Potential.
double TruncatedPotential::phi(double r) const { return r < rc_ ? base_->phi(r) - c0_ - (r - rc_) * c1_ : 0.0; }
double TruncatedPotential::dphi(double r) const { return r < rc_ ? base_->dphi(r) - c1_ : 0.0; }
double TruncatedPotential::phi_increment(double r0, double dr, long* evals) const {
  if (r0 < rc_ && r0 + dr < rc_) return base_->phi_increment(r0, dr, evals) - dr * c1_;
  if (evals) *evals += 2;
  return phi(r0 + dr) - phi(r0);
}

}  // namespace ktc
