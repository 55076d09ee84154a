#pragma once
/// \file cross_section_table.hpp
/// An error-controlled interpolant of the cross sections Q^(l)(E) over an energy range, built once
/// and shared by every temperature, every Ω^(l,s) and every Sonine order: the tabulated
/// implementation of the cross-section stage (ktc/dilute/cross_section_source.hpp, docs/design.md).
///
/// Representation. [E_min, E_max] is cut at the break energies of ktc/dilute/collision.hpp
/// (`cross_section_breaks`: φ(0) of a soft core, orbiting onsets). Next to a break E_b the variable
/// is x = |E − E_b|^{1/2} (Q^(l) behaves like a + b|E − E_b| + c|E − E_b|^{3/2} + … there, smooth
/// in x); elsewhere x = ln E. On each panel ln Q^(l) is interpolated by a Chebyshev series at
/// Chebyshev–Lobatto points (17, then 33 and 65, each reusing the previous points); a panel whose
/// last coefficients are still not below the target is bisected in x. The error estimate of a panel is twice the largest of its last
/// three coefficients (in ln Q, i.e. relative) plus the relative error of the Q values at the two
/// nearest nodes; next to an orbiting onset, where the coefficients fall off algebraically
/// (|c_k| ~ k^{−p}), that tail times N/(p − 1), p read off the series (lib/src/dilute/table_truncation.hpp);
/// for an order that does not drive refinement, the sum of the upper half of its coefficients.
/// A panel is not refined below the noise its own Q values put into its coefficients; a panel next
/// to an orbiting onset that stopped at that floor is still bisected while its error times its
/// share ΔE/E_b of the energy scale exceeds the target (grading toward the onset, where the Q
/// values' own error estimates grow steeply).
///
/// Only the `controlled` orders drive the refinement (default: all); the others are interpolated on
/// the same panels and carry their own error estimates, which may then exceed the target. (Q^(1)
/// has a |E − φ(0)| ln|E − φ(0)| term at a soft core, which no polynomial in x resolves quickly.)
///
/// Panels are built in parallel over their nodes with `threads` workers; the result does not
/// depend on the thread count.
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/cross_section_source.hpp>
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>

#include <vector>

namespace ktc {

/// Where a table panel's variable x lives: ln E, or |E − E_b|^{1/2} next to a break E_b.
enum class PanelVariable {
  log_energy,   ///< x = ln E
  above_break,  ///< x = √(E − E_b), the break at the panel's low end
  below_break,  ///< x = −√(E_b − E), the break at the panel's high end (x runs upward with E)
};

namespace detail {
/// One Chebyshev panel of a cross-section table (implementation detail of CrossSectionTable).
struct TablePanel {
  double e_lo = 0, e_hi = 0;  ///< energy range
  double x_lo = 0, x_hi = 0;  ///< variable range
  PanelVariable variable = PanelVariable::log_energy;
  double e_break = 0;
  int n = 0;                     ///< Chebyshev coefficients per order
  std::vector<double> coef;      ///< [l − 1][k], ln Q
  std::vector<double> err;       ///< [l − 1], relative interpolation error estimate
  std::vector<double> node_error;  ///< [l − 1][j], relative error of the Q value at node j
};
}  // namespace detail

struct CrossSectionTableOptions {
  double rel_tol = 1e-11;        ///< relative interpolation target on each controlled Q^(l)
  int max_panels = 400;          ///< budget
  int threads = 1;               ///< workers evaluating Q at the nodes
  std::vector<int> controlled;   ///< orders l that drive refinement (empty: all 1 … lmax)
  /// Options of each Q evaluation; rel_tol ≤ 0 means rel_tol / 10 of the table.
  CrossSectionOptions cross_section{-1.0};
};

class CrossSectionTable final : public CrossSectionSource {
 public:
  /// Builds the interpolant of Q^(1 … lmax) on [E_min, E_max]. Throws InvalidArgument for
  /// 0 < E_min < E_max violated, lmax out of range or bad options.
  CrossSectionTable(const Potential& p, double E_min, double E_max, int lmax,
                    const CrossSectionTableOptions& opt = {});

  /// Q^(l)(E) and its error estimate for E in [E_min, E_max] (InvalidArgument outside, or for l
  /// out of range).
  double Q(int l, double E) const;
  double error(int l, double E) const;
  /// All l at once: Q[l], err[l] for l = 1 … lmax (index 0 unused).
  void evaluate(double E, double* Q, double* err) const;
  /// The cross-section stage's look-up: E above E_max throws InvalidArgument; below E_min (where
  /// the collision integrals' weight is below 1e-3 of their tolerance) the value at E_min with
  /// 100 % error. Its work counters are zero: the table's own are below.
  CrossSectionResult at(double E) const override;

  double E_min() const override { return e_min_; }
  double E_max() const override { return e_max_; }
  int lmax() const override { return lmax_; }
  int dim() const override { return dim_; }
  const std::vector<double>& breaks() const override { return breaks_; }
  std::size_t panels() const { return panels_.size(); }
  std::size_t bytes() const;  ///< the memory it holds (what ktc/dilute/cross_section_cache.hpp bounds)
  long cross_sections() const { return cross_sections_; }  ///< Q evaluations used to build it
  long chi_evaluations() const { return chi_evaluations_; }
  long evaluations() const { return evaluations_; }
  Status status() const { return status_; }

 private:
  using Panel = detail::TablePanel;
  const Panel& find(double E) const;

  int dim_ = 0, lmax_ = 0;
  double e_min_ = 0, e_max_ = 0;
  std::vector<double> breaks_;
  std::vector<Panel> panels_;
  long cross_sections_ = 0, chi_evaluations_ = 0, evaluations_ = 0;
  Status status_ = Status::ok;
};

}  // namespace ktc
