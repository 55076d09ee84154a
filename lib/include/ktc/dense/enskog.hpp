#pragma once
/// \file md/enskog.hpp
/// Enskog's dense-gas theory for hard disks (2D) and hard spheres (3D), and the recipe Hoover &
/// Hess (1996) discuss for a soft potential: the hard body whose thermal pressure matches.
///
/// With b = πσ²/2 (2D), 2πσ³/3 (3D), packing φ = πρσ²/4 (2D), πρσ³/6 (3D), so bρ = 2φ (2D), 4φ
/// (3D), and χ the contact value of the pair distribution,
///   - Henderson (Mol. Phys. 30, 971 (1975)), disks:    χ = (1 − 7φ/16)/(1 − φ)²;
///   - Carnahan & Starling (J. Chem. Phys. 51, 635 (1969)), spheres: χ = (1 − φ/2)/(1 − φ)³;
/// the hard-body equation of state is PV/NkT = 1 + bρχ, and Enskog's transport coefficients,
/// relative to the dilute ones, are (first Sonine approximation of the dense corrections)
///   - 2D (Gass, J. Chem. Phys. 54, 1898 (1971)):
///       η/η0 = 1/χ + bρ + 0.8729 (bρ)²χ,   κ/κ0 = 1/χ + 1.5 bρ + 0.8718 (bρ)²χ,   D/D0 = 1/χ;
///   - 3D (Chapman & Cowling, 3rd ed., §16.5):
///       η/η0 = 1/χ + 0.8 bρ + 0.7614 (bρ)²χ,  κ/κ0 = 1/χ + 1.2 bρ + 0.7574 (bρ)²χ,   D/D0 = 1/χ.
///
/// The equivalent hard body of a soft fluid (modified Enskog theory, Hanley, McCarty & Cohen,
/// Physica 60, 322 (1972)): bρχ is set equal to (1/ρk)(∂P/∂T)_V − 1, which fixes σ; η0, κ0, D0 are
/// the soft potential's own dilute (Chapman–Enskog) values. Where that thermal-pressure excess
/// is zero or negative there is no equivalent hard body: σ = 0, the ratios are 1, and the
/// status says degenerate.
#include <ktc/core/error.hpp>

namespace ktc {

double henderson_contact_value(double packing);           ///< disks, 0 ≤ φ < 1
double carnahan_starling_contact_value(double packing);   ///< spheres, 0 ≤ φ < 1
double contact_value(int dim, double packing);            ///< Henderson (2D) or Carnahan–Starling (3D)

struct EnskogResult {
  double eta = 1, kappa = 1, D = 1;
};

/// Enskog's ratios to the dilute values from bρ and χ.
EnskogResult enskog_ratios(int dim, double b_rho, double chi);

struct EquivalentHardBodyResult {
  double sigma = 0, packing = 0, chi = 1, b_rho = 0;
  EnskogResult ratios;
  Status status = Status::ok;
};

/// The hard body with 1 + bρχ = thermal_pressure_ratio ≡ (1/ρk)(∂P/∂T)_V at number density ρ
/// (bisection on the packing fraction to rounding). Throws InvalidArgument for a bad dim, density
/// or a non-finite ratio.
EquivalentHardBodyResult equivalent_hard_body(int dim, double density, double thermal_pressure_ratio);

}  // namespace ktc
