#pragma once
/// \file collision.hpp
/// Chapman–Enskog collision integrals in D = 2 and D = 3:
///
///     Ω^(l,s)(T) = (kT / 2πμ)^{1/2} ∫₀^∞ e^{−γ²} γ^{2s+D} Q^(l)(γ² kT) dγ,
///
/// μ = m/2 the reduced mass, γ² = E/kT (γ the relative speed in units of 2(kT/m)^{1/2}), Q^(l) the
/// transport cross sections of ktc/dilute/cross_section.hpp. In 3D this is Hirschfelder, Curtiss & Bird
/// (1954) Eq. 7.4-34; in 2D the same form with the 2D cross section (a length) and the 2D speed
/// Jacobian γ^{D−1} = γ. The reduced Ω* = Ω / Ω_hard divides by the hard-sphere (3D) or hard-disk
/// (2D) value of a reference diameter σ:
///
///     Ω_hard^(l,s) = (kT / 2πμ)^{1/2} Γ(s + (D+1)/2)/2 · Q_hard^(l)(σ)   [Γ(s+2)/2 = (s+1)!/2 in 3D].
///
/// Method. Adaptive Gauss–Kronrod in γ over [0, γ_max] (e^{−γ²} γ^{2s+D} is below 1e-3 rel_tol of its
/// integral past γ_max), split where Q^(l)(E) is not smooth: at E = φ(0) of a soft core and at the
/// onset of orbiting (local maxima of φ + rφ'/2) of an attractive potential. One Q evaluation per
/// node serves all (l, s); the cross sections are computed to rel_tol/10 and their errors are
/// propagated into Ω's.
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/cross_section_source.hpp>
#include <ktc/dilute/cross_section_table.hpp>
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>

#include <vector>

namespace ktc {

/// Options of the collision integrals.
struct CollisionOptions {
  double rel_tol = 1e-10;   ///< relative error target on each Ω^(l,s)
  int max_intervals = 200;  ///< γ-quadrature subinterval budget
  double mass = 1;          ///< particle mass m (the reduced mass is m/2)
  double boltzmann = 1;     ///< k_B
  /// Work budget of one top-level call, in potential evaluations (ktc/core/budget.hpp; ≤ 0: unlimited).
  /// When it is spent, every adaptive stage stops and the result carries Status::budget_exhausted
  /// with its best values and their (then larger) error estimates.
  long max_evaluations = default_max_evaluations;
  /// A budget shared with other calls; when set it is used instead of max_evaluations.
  WorkBudget* budget = nullptr;
  /// Cross-section options; rel_tol ≤ 0 means "rel_tol / 10 of the collision integral".
  CrossSectionOptions cross_section{-1.0};
  /// Workers of the many-temperature calls (the table's nodes, then the temperatures; ktc's results
  /// do not depend on their number); a single temperature runs on the caller's thread.
  int threads = 1;
};

/// An (l, s) index pair.
struct OmegaIndex {
  int l = 1, s = 1;
};

/// Ω^(l,s)(T) for l = 1 … lmax, s = 1 … smax. All share one γ-quadrature; its refinement is driven
/// by the `controlled` pairs only (the others come from the same nodes, with their own error
/// estimates, which may then exceed rel_tol).
struct CollisionIntegralResult {
  double T = 0;
  int dim = 0, lmax = 0, smax = 0;
  std::vector<double> value, error;  ///< index (l − 1)·smax + (s − 1)
  long cross_sections = 0;           ///< Q^(·)(E) evaluations
  long chi_evaluations = 0;          ///< deflection angles
  long evaluations = 0;              ///< potential evaluations
  Status status = Status::ok;

  double omega(int l, int s) const { return value.at(index(l, s)); }
  double omega_error(int l, int s) const { return error.at(index(l, s)); }

 private:
  std::size_t index(int l, int s) const;
};

/// Ω^(l,s)(T) from a source of cross sections (ktc/dilute/cross_section_source.hpp: computed on demand
/// or tabulated) — the one implementation of the γ-quadrature. 1 ≤ l ≤ lmax ≤ q.lmax(),
/// 1 ≤ s ≤ smax ≤ 30; every pair controlled to opt.rel_tol (or only the pairs in `controlled`, when
/// it is not empty); the sources' errors are propagated. The work counters sum the cost of the
/// look-ups (zero for a table: its own counters hold its cost). Throws InvalidArgument for T ≤ 0,
/// NaN, indices out of range, bad options, or a source that does not cover the energies T needs
/// ([collision_energy_min(T), collision_energy_max(T)]).
CollisionIntegralResult collision_integrals(const CrossSectionSource& q, double T, int lmax, int smax,
                                       const CollisionOptions& opt = {},
                                       const std::vector<OmegaIndex>& controlled = {});

/// The same with the cross sections computed on demand (DirectCrossSections), under one work
/// budget of opt.max_evaluations (or opt.budget).
CollisionIntegralResult collision_integrals(const Potential& p, double T, int lmax, int smax,
                                       const CollisionOptions& opt = {},
                                       const std::vector<OmegaIndex>& controlled = {});

/// The cross-section table every temperature of T needs (the many-temperature path, built in this
/// one place): [collision_energy_min(min T), collision_energy_max(max T)], refined to rel_tol/10 on
/// the orders l of the `controlled` pairs (all l when empty), nodes evaluated by opt.threads
/// workers, charging `budget` (may be null). Throws InvalidArgument for an empty list or a bad T.
CrossSectionTable tabulate_cross_sections(const Potential& p, const std::vector<double>& T, int lmax, int smax,
                                          const CollisionOptions& opt, const std::vector<OmegaIndex>& controlled,
                                          WorkBudget* budget);

/// The same at many temperatures through one table (tabulate_cross_sections; a single temperature
/// takes the direct path instead, as the overload above): the cross sections
/// are paid for once, each temperature then costs a γ-quadrature over table look-ups; then the
/// temperatures are processed by opt.threads workers. The result does not depend on their number.
/// Every element reports the table's total work in its counters and the table's status folded
/// into its own.
std::vector<CollisionIntegralResult> collision_integrals(const Potential& p, const std::vector<double>& T, int lmax,
                                                         int smax, const CollisionOptions& opt = {},
                                                         const std::vector<OmegaIndex>& controlled = {});

/// Ω^(l,s) of hard disks (dim 2) or hard spheres (dim 3) of diameter σ in closed form, for any
/// l ≥ 1 and 1 ≤ s ≤ 30 (error zero), in the layout of the numerical results.
CollisionIntegralResult hard_sphere_collision_integrals(int dim, double T, int lmax, int smax, double sigma,
                                                   double mass = 1, double boltzmann = 1);

/// The energy range the γ-quadrature at temperature T samples: below E_min the Maxwell weight is
/// below 1e-3 rel_tol; above E_max the Gaussian tail of every moment up to smax is.
double collision_energy_min(double T, double rel_tol, double boltzmann = 1, int dim = 2);
double collision_energy_max(double T, int smax, int dim, double rel_tol, double boltzmann = 1);

/// Ω_hard^(l,s) for hard disks (dim 2) or hard spheres (dim 3) of diameter σ, in closed form.
double hard_sphere_omega(int dim, int l, int s, double T, double sigma, double mass = 1, double boltzmann = 1);

/// One Ω^(l,s)(T) and its reduced Ω* (ktc.omega's element; ktc::omega_method() describes it).
struct OmegaResult {
  int l = 1, s = 1;
  double T = 0;
  double omega = 0, omega_error = 0;
  double omega_star = 0;  ///< Ω / Ω_hard of the potential's reference diameter, at opt.mass, opt.boltzmann
  long evaluations = 0;   ///< potential evaluations
  Status status = Status::ok;
};

/// Ω^(l,s)(T) alone: collision_integrals(p, T, l, s, opt, {{l, s}}) (the refinement driven by this
/// pair only), reduced by hard_sphere_omega of reference_diameter(p). Throws as those do.
OmegaResult collision_integral(const Potential& p, double T, int l, int s, const CollisionOptions& opt = {});

/// The reference diameter used for reduced quantities: the range h of a kernel, σ of hard
/// spheres, inverse-power and Lennard-Jones potentials, the range of a finite-range user potential.
/// Throws InvalidArgument for an infinite-range user potential.
double reference_diameter(const Potential& p);

}  // namespace ktc
