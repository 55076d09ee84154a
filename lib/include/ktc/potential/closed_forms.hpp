#pragma once
/// \file closed_forms.hpp
/// The molecular potentials in closed form: hard spheres (disks), inverse powers, Lennard-Jones 12-6
/// and Mie n-m.
#include <ktc/core/constants.hpp>
#include <ktc/potential/potential_common.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace ktc {

/// Hard disks (D = 2) or hard spheres (D = 3) of diameter σ: φ = +∞ for r < σ, 0 beyond.
class HardSphere {
 public:
  explicit HardSphere(int dim = 3, double sigma = 1.0);
  double phi(double r) const { return r < sigma_ ? infinity : 0.0; }
  double dphi(double) const { return 0.0; }  // zero wherever it is defined (r ≠ σ)
  double range() const { return sigma_; }
  double core() const { return sigma_; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return true; }
  OrbitMaxima orbit_maxima() const { return {}; }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double sigma() const { return sigma_; }
  std::string name() const { return dim_ == 2 ? "hard-disk" : "hard-sphere"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();  ///< hard-disk (dim 2) and hard-sphere (dim 3)

 private:
  int dim_;
  double sigma_;
};

/// Inverse power φ = ε (σ/r)^n, n > 0 (n = 2 in 2D has a closed-form χ).
class InversePower {
 public:
  InversePower(int dim = 2, double n = 12, double eps = 1.0, double sigma = 1.0);
  double phi(double r) const { return eps_ * std::pow(sigma_ / r, n_); }
  double dphi(double r) const { return -n_ * phi(r) / r; }
  double range() const { return infinity; }
  double core() const { return 0; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return true; }
  OrbitMaxima orbit_maxima() const { return {}; }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double exponent() const { return n_; }
  double sigma() const { return sigma_; }
  std::string name() const { return "inverse-power"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  int dim_;
  double n_, eps_, sigma_;
};

/// Lennard-Jones 12-6: φ = 4ε [(σ/r)¹² − (σ/r)⁶]. Attractive: collisions can orbit.
class LennardJones {
 public:
  explicit LennardJones(int dim = 3, double eps = 1.0, double sigma = 1.0);
  double phi(double r) const {
    const double s2 = (sigma_ / r) * (sigma_ / r), s6 = s2 * s2 * s2;
    return 4 * eps_ * s6 * (s6 - 1);
  }
  double dphi(double r) const {
    const double s2 = (sigma_ / r) * (sigma_ / r), s6 = s2 * s2 * s2;
    return -24 * eps_ * s6 * (2 * s6 - 1) / r;
  }
  /// φ′(r)/r with one division (the MD force kernel).
  double dphi_over_r(double r) const {
    const double ir2 = 1 / (r * r), s2 = sigma_ * sigma_ * ir2, s6 = s2 * s2 * s2;
    return -24 * eps_ * s6 * (2 * s6 - 1) * ir2;
  }
  double range() const { return infinity; }
  double core() const { return 0; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return false; }
  /// F = 4ε[2(σ/r)⁶ − 5(σ/r)¹²] has one maximum, F = 0.8ε at r = 5^{1/6}σ, and falls to 0⁺ beyond.
  OrbitMaxima orbit_maxima() const {
    OrbitMaxima m;
    m.branch[0] = {std::pow(5.0, 1.0 / 6) * sigma_, 0.8 * eps_, infinity, 0.0};
    m.size = 1;
    return m;
  }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double sigma() const { return sigma_; }
  std::string name() const { return "lennard-jones"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  int dim_;
  double eps_, sigma_;
};

/// Mie n–m (Mie 1903): φ = C ε [(σ/r)ⁿ − (σ/r)ᵐ], C = (n/(n−m)) (n/m)^{m/(n−m)}, n > m > 0, so that
/// the well is −ε deep at r = σ (n/m)^{1/(n−m)} whatever n and m; 12-6 is Lennard-Jones.
class Mie {
 public:
  explicit Mie(int dim = 3, double n = 12, double m = 6, double eps = 1.0, double sigma = 1.0);
  double phi(double r) const {
    const double s = sigma_ / r;
    return c_eps_ * (std::pow(s, n_) - std::pow(s, m_));
  }
  double dphi(double r) const {
    const double s = sigma_ / r;
    return -c_eps_ * (n_ * std::pow(s, n_) - m_ * std::pow(s, m_)) / r;
  }
  double range() const { return infinity; }
  double core() const { return 0; }
  double phi0() const { return infinity; }
  int dim() const { return dim_; }
  bool monotone() const { return false; }
  /// F = Cε[(1 − n/2)(σ/r)ⁿ − (1 − m/2)(σ/r)ᵐ]: for m > 2 one maximum, where
  /// (σ/r)^{n−m} = m(m − 2)/(n(n − 2)), and F falls to 0⁺ beyond it; for m ≤ 2 none (F < 0 wherever
  /// F' = 0 could vanish, so no collision at E > 0 orbits).
  OrbitMaxima orbit_maxima() const { return orbit_maxima_; }
  double reference_diameter() const { return sigma_; }
  Knots knots() const { return {}; }
  double sigma() const { return sigma_; }
  double prefactor() const { return c_eps_ / eps_; }  ///< C
  std::string name() const { return "mie"; }
  std::vector<Parameter> parameters() const;
  static std::vector<PotentialInfo> registry();

 private:
  int dim_;
  double n_, m_, eps_, sigma_, c_eps_;
  OrbitMaxima orbit_maxima_;
};

}  // namespace ktc
