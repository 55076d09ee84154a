#pragma once
/// \file cross_section_source.hpp
/// The cross-section stage: the supply of Q^(l)(E), l = 1 … lmax, to the collision integrals
/// (docs/design.md, "Stages and data flow"). Two implementations:
///   - `DirectCrossSections`: each Q computed on demand by the b-quadrature (ktc/dilute/cross_section.hpp);
///   - `CrossSectionTable`: an error-controlled interpolant built once over an energy range
///     (ktc/dilute/cross_section_table.hpp), for many temperatures.
/// Both own their potential and its break energies (`cross_section_breaks`), so a consumer cannot
/// pair a table with the wrong potential's breaks.
#include <ktc/dilute/cross_section.hpp>
#include <ktc/potential/potential.hpp>

#include <vector>

namespace ktc {

class CrossSectionSource {
 public:
  virtual ~CrossSectionSource() = default;
  /// Q^(l)(E) for l = 1 … lmax() with errors; its counters say what this call cost.
  virtual CrossSectionResult at(double E) const = 0;
  /// The space dimension of the potential (2 or 3).
  virtual int dim() const = 0;
  /// The highest order l available.
  virtual int lmax() const = 0;
  /// Energies where Q^(l)(E) is not smooth (ascending): see `cross_section_breaks`.
  virtual const std::vector<double>& breaks() const = 0;
  /// The energies `at` covers: [E_min, E_max] (a direct source covers (0, ∞)).
  virtual double E_min() const = 0;
  virtual double E_max() const = 0;
};

/// Q computed on demand: `at(E)` is `cross_sections(potential, E, lmax, options)`.
class DirectCrossSections final : public CrossSectionSource {
 public:
  /// Throws InvalidArgument for lmax outside [1, max_cross_section_order].
  DirectCrossSections(Potential p, int lmax, const CrossSectionOptions& opt);
  CrossSectionResult at(double E) const override { return cross_sections(p_, E, lmax_, opt_); }
  int dim() const override { return p_.dim(); }
  int lmax() const override { return lmax_; }
  const std::vector<double>& breaks() const override { return breaks_; }
  double E_min() const override { return 0; }
  double E_max() const override { return infinity; }

 private:
  Potential p_;
  int lmax_;
  CrossSectionOptions opt_;
  std::vector<double> breaks_;
};

}  // namespace ktc
