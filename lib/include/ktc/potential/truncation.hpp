#pragma once
/// \file truncation.hpp
/// Any potential cut at a radius rc (TruncatedPotential) and what the cut subtracts (Shift): the
/// spec keys `rc=` and `shift=` of every potential. The inline members need the complete
/// `Potential`: they are defined in ktc/potential/potential.hpp, included at the end of this file so
/// that it stands alone.
#include <ktc/potential/potential_common.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ktc {

class Potential;

/// What a truncation subtracts at the cut radius rc (the spec key `shift=`; LAMMPS' `lj/cut` is
/// `none`, with `pair_modify shift yes` it is `energy`):
///   - energy: φ(r) − φ(rc) — continuous, the force jumps by φ′(rc) at rc (the default: ktc's
///             choice for transport, where the energy must be conserved);
///   - force:  φ(r) − φ(rc) − (r − rc) φ′(rc) — φ and the force both continuous;
///   - none:   φ(r) — φ jumps by −φ(rc) at rc (an impulse the MD does not see).
enum class Shift { energy, force, none };
const char* to_string(Shift s) noexcept;  ///< "energy", "force", "none": the spec's words
/// The shifts in to_string's order, and the shift spelled `name` (any case, where unambiguous);
/// InvalidArgument naming the words and the closest otherwise.
const std::vector<Shift>& shifts();
Shift shift_from_string(const std::string& name);
Shift default_shift() noexcept;           ///< Shift::energy

/// Any potential cut at rc: φ_t(r) = φ(r) − φ(rc) − (r − rc) φ′(rc) (the terms per `Shift`) for
/// r < rc, 0 beyond; range() = rc. A different potential from the uncut one, with its own χ, Ω and
/// η (docs/apps.md, "Truncated potentials"). The base is reached through `Potential` (one
/// dispatch per evaluation); its reference diameter, core, dimension and knots below rc are kept.
/// rc must lie beyond the core (and the reference diameter's first hundredth) and, for a
/// finite-range base, below its range.
class TruncatedPotential {
 public:
  TruncatedPotential(const Potential& base, double rc, Shift shift = Shift::energy);
  inline double phi(double r) const;
  inline double dphi(double r) const;
  /// φ_t(r0 + dr) − φ_t(r0): the base's own cancellation-free increment minus dr φ′(rc).
  inline double phi_increment(double r0, double dr, long* evals = nullptr) const;
  double range() const { return rc_; }
  double core() const { return core_; }
  double phi0() const { return phi0_; }
  int dim() const { return dim_; }
  bool monotone() const { return monotone_; }
  /// Found once, at construction, by a scan of F_t = φ_t + rφ_t′/2 over [10⁻² d, rc] (d the
  /// reference diameter); the last branch ends at rc, where F_t drops to 0.
  OrbitMaxima orbit_maxima() const { return orbit_maxima_; }
  double reference_diameter() const { return reference_diameter_; }
  Knots knots() const { return knots_; }
  std::string name() const;
  std::vector<Parameter> parameters() const;  ///< the base's, then rc (the shift is a word: spec())
  std::string identity() const;  ///< the base's identity, rc and the shift ("" when the base has none)
  const Potential& base() const { return *base_; }
  double cut() const { return rc_; }
  Shift shift() const { return shift_; }
  /// φ_t = φ − energy_offset − (r − rc)·force_offset below rc (both 0 for shift=none).
  double energy_offset() const { return c0_; }
  double force_offset() const { return c1_; }
  static std::vector<PotentialInfo> registry();  ///< none: `rc=`, `shift=` belong to every entry

 private:
  std::shared_ptr<const Potential> base_;
  double rc_;
  Shift shift_;
  double c0_ = 0, c1_ = 0;  ///< φ_t = φ − c0 − (r − rc) c1 below rc
  double core_, phi0_, reference_diameter_;
  int dim_;
  bool monotone_;
  Knots knots_;
  OrbitMaxima orbit_maxima_;
};

}  // namespace ktc

#include <ktc/potential/potential.hpp>  // IWYU pragma: export (TruncatedPotential's inline members)
