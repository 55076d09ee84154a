#pragma once
/// \file user_potential.hpp
/// A caller's own potential, given as callables φ and φ′ (UserPotentialSpec, UserPotential).
#include <ktc/core/constants.hpp>
#include <ktc/potential/potential_common.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ktc {

/// A caller's own potential. `phi` and `dphi` must be thread-safe to call concurrently.
/// Set `monotone = false` for a potential with attraction (the turning-point search then scans
/// for the outermost root); `range` may be `ktc::infinity`.
struct UserPotentialSpec {
  std::function<double(double)> phi;
  std::function<double(double)> dphi;
  double range = infinity;
  int dim = 2;
  bool monotone = true;
  std::vector<double> knots;  ///< at most 4 interior break points
  std::string name = "user";
  /// The spec's parameters (empty: dim and range); a named user potential lists its own, so that
  /// Potential::spec() parses back (e.g. a table's spline "table:file=...").
  std::vector<Parameter> parameters;
  /// The whole spec string when it is not name:key=number,... (e.g. "table:file=PATH,dim=2").
  std::string spec;
  /// φ(r0 + dr) − φ(r0) without cancellation, counting its evaluations into *evals (optional;
  /// empty: the generic increment of ktc::phi_increment). The mean of two kernels supplies theirs.
  std::function<double(double r0, double dr, long* evals)> increment;
};

class UserPotential {
 public:
  explicit UserPotential(UserPotentialSpec spec);
  double phi(double r) const { return r < range_ ? spec_.phi(r) : 0.0; }
  double dphi(double r) const { return r < range_ ? spec_.dphi(r) : 0.0; }
  /// The spec's increment, else the generic one (detail::difference_increment).
  double phi_increment(double r0, double dr, long* evals = nullptr) const;
  double range() const { return range_; }
  double core() const { return 0; }
  double phi0() const { return phi0_; }
  int dim() const { return spec_.dim; }
  bool monotone() const { return spec_.monotone; }
  /// Found once, at construction, by a scan over [10⁻² L, range] (L the range, or 1 and 10³ for an
  /// infinite range); empty for a monotone potential.
  OrbitMaxima orbit_maxima() const { return orbit_maxima_; }
  double reference_diameter() const { return range_; }
  Knots knots() const { return knots_; }
  std::string name() const { return spec_.name; }
  std::vector<Parameter> parameters() const;
  const std::string& spec_text() const { return spec_.spec; }
  /// Empty: a caller's callables cannot be told apart, so nothing computed from them is cached.
  std::string identity() const { return {}; }
  static std::vector<PotentialInfo> registry();  ///< none: a caller's callables have no spec

 private:
  UserPotentialSpec spec_;
  double range_, phi0_;
  Knots knots_;
  OrbitMaxima orbit_maxima_;
};

}  // namespace ktc
