#pragma once
/// \file chebyshev_potential.hpp
/// A potential given as a Chebyshev series (ChebyshevPotential): what a smooth table becomes.
#include <ktc/core/chebyshev.hpp>
#include <ktc/potential/potential_common.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ktc {

/// A potential given as a Chebyshev series on [0, range] (φ ≡ 0 beyond): what
/// `ktc::tabulated_potential` makes of a smooth table. Inlined like the closed-form kernels (no
/// std::function), with a cancellation-free `phi_increment` (ChebyshevSeries::increment).
class ChebyshevPotential {
 public:
  /// `phi` on [0, range]; `monotone` false for a potential with attraction (orbit maxima are then
  /// found by a scan at construction, as for UserPotential). `spec` is the text Potential::spec()
  /// returns (empty: name and parameters).
  ChebyshevPotential(ChebyshevSeries phi, int dim, bool monotone, std::vector<Parameter> parameters,
                     std::string spec = {});
  double phi(double r) const { return r < range_ ? s_->phi.value(r) : 0.0; }
  double dphi(double r) const { return r < range_ ? s_->phi.derivative(r) : 0.0; }
  double phi_increment(double r0, double dr, long* evals = nullptr) const {
    if (evals) *evals += 2;
    if (r0 + dr < range_ && r0 < range_) return s_->phi.increment(r0, dr);
    return phi(r0 + dr) - phi(r0);
  }
  double range() const { return range_; }
  double core() const { return 0; }
  double phi0() const { return s_->phi.value(0.0); }
  int dim() const { return dim_; }
  bool monotone() const { return monotone_; }
  OrbitMaxima orbit_maxima() const { return s_->orbit_maxima; }
  double reference_diameter() const { return range_; }
  Knots knots() const { return {}; }
  std::string name() const { return "table"; }
  std::vector<Parameter> parameters() const { return s_->parameters; }
  const std::string& spec_text() const { return s_->spec; }
  /// The series itself (a hash of its coefficients, range, dimension and monotonicity), not the
  /// file it was read from, which may change between two calls.
  std::string identity() const;
  const ChebyshevSeries& series() const { return s_->phi; }
  /// The `table` entry (defined with the table reader, tabulated_potential.cpp).
  static std::vector<PotentialInfo> registry();

 private:
  struct Shared {
    ChebyshevSeries phi;
    std::vector<Parameter> parameters;
    std::string spec;
    OrbitMaxima orbit_maxima;
  };
  std::shared_ptr<const Shared> s_;
  double range_;
  int dim_;
  bool monotone_;
};

}  // namespace ktc
