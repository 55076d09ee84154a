#pragma once
/// \file mixture.hpp
/// A gas mixture: species with a name, a mass and a like potential, and the unlike potential of
/// every pair — given explicitly, or made by a stated mixing rule:
///
///   - `lorentz-berthelot`: σ_ij = (σ_i + σ_j)/2, ε_ij = (ε_i ε_j)^{1/2} for Lennard-Jones, Mie and
///     inverse-power potentials of equal exponents; σ_ij = (σ_i + σ_j)/2 for hard disks/spheres;
///   - `mean-range`: the kernel of the mean range, φ_ij = (s_i s_j)^{1/2} W(r; (h_i + h_j)/2);
///   - `mean-kernel`: the mean of the two kernels, φ_ij = (s_i s_j)^{1/2} [W(r; h_i) + W(r; h_j)]/2,
///
/// for SPH kernels of one shape, W the unit-integral kernel and s_i = ∫φ_ii the like potential's
/// strength (1 for the catalogue's normalised kernels). These are the two conventions SPH codes
/// use for particles of different smoothing lengths: an SPH fluid of pressure P = Kρ² has the
/// pair potentials φ_ij = 2K m_i m_j W_ij, so that s_i = 2K m_i² and φ_ij = (s_i s_j)^{1/2} W_ij.
///
/// The mole fractions are not part of the mixture (transport is computed against composition):
/// see check_mole_fractions.
#include <ktc/potential/potential.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ktc {

/// One species.
struct MixtureSpecies {
  std::string name;
  double mass = 1;
  Potential potential;
};

/// How the unlike potentials are made when not given (see the file comment).
enum class MixingRule { none, lorentz_berthelot, mean_range, mean_kernel };

/// The spelling of a rule ("none", "lorentz-berthelot", "mean-range", "mean-kernel") and back
/// (any case, where unambiguous); mixing_rule_from_string throws InvalidArgument for an unknown
/// name, naming the rules and the closest.
const char* to_string(MixingRule rule) noexcept;
MixingRule mixing_rule_from_string(const std::string& name);
const std::vector<MixingRule>& mixing_rules();
/// The names of mixing_rules(), in their order (the words of mixing_rule_from_string and its messages).
std::vector<std::string> mixing_rule_names();
/// The rules as the apps' help says them: "none (default) | lorentz-berthelot | …".
std::string mixing_rule_choices();

/// Species, masses and the symmetric table of pair potentials.
class Mixture {
 public:
  /// `unlike` gives pair potentials by species index (i, j), i ≠ j (either order, not both); the
  /// other unlike pairs are made by `rule`. Throws InvalidArgument for no species, an empty or
  /// repeated name, a mass that is not positive and finite, potentials of different dimensions,
  /// a pair without a potential (rule none) or one the rule cannot make (different types or
  /// exponents, a truncated potential), and an index out of range.
  Mixture(std::vector<MixtureSpecies> species, MixingRule rule = MixingRule::none,
          const std::map<std::pair<int, int>, Potential>& unlike = {});

  int size() const { return static_cast<int>(species_.size()); }
  int dim() const { return dim_; }
  MixingRule rule() const { return rule_; }
  const MixtureSpecies& species(int i) const { return species_.at(static_cast<std::size_t>(i)); }
  double mass(int i) const { return species(i).mass; }
  /// The pair potential of (i, j), either order; (i, i) is the like potential.
  const Potential& pair(int i, int j) const;
  /// Whether (i, j)'s potential was made by the rule (false: given).
  bool by_rule(int i, int j) const;
  /// m_i m_j/(m_i + m_j).
  double reduced_mass(int i, int j) const { return mass(i) * mass(j) / (mass(i) + mass(j)); }
  /// The species index of `name`, or −1.
  int find(const std::string& name) const;

 private:
  std::size_t index(int i, int j) const;
  std::vector<MixtureSpecies> species_;
  MixingRule rule_;
  int dim_ = 0;
  std::vector<Potential> pairs_;  ///< upper triangle, row by row
  std::vector<bool> by_rule_;
};

/// The unlike potential of species potentials a and b by `rule` (see the file comment). Throws
/// InvalidArgument when the rule does not apply to them.
Potential mix_potentials(const Potential& a, const Potential& b, MixingRule rule);

/// Mole fractions for `species` species: that many, each finite and > 0, summing to 1 within
/// 1e-12 (they are not renormalised: a composition that does not add up is a mistake). Throws
/// InvalidArgument naming the fault.
void check_mole_fractions(const char* function, const std::vector<double>& x, int species);

}  // namespace ktc
