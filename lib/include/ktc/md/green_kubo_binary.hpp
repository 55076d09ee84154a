#pragma once
/// \file md/green_kubo_binary.hpp
/// Mutual diffusion of a binary mixture by equilibrium MD and Green–Kubo (docs/md_transport.md,
/// "Mixtures"), with the mixture's shear viscosity, heat conductivity and each species'
/// self-diffusion from the same runs. With x_a = N_a/N and V_a = Σ_{i∈a} v_i, the interdiffusion current
///
///   J = x_2 V_1 − x_1 V_2        (frame invariant: a uniform velocity u adds x_2 N_1 u − x_1 N_2 u = 0)
///
/// gives the Maxwell–Stefan diffusivity
///
///   Đ_12 = 1/(D N x_1 x_2) ∫_0^∞ ⟨J(t)·J(0)⟩ dt
///
/// (Hansen & McDonald, Theory of Simple Liquids, Sec. 8.2; Zhou & Miller, J. Phys. Chem. 100, 5516
/// (1996)). Fick's D_12 = Đ_12 Γ with the thermodynamic factor Γ = 1 + ∂ln γ_1/∂ln x_1, which is 1
/// in an ideal gas: in the dilute limit the two are one, and both tend to the Chapman–Enskog 𝒟_12
/// (ktc's check, tests/test_md_binary.cpp). For two species that differ only in name Đ_12 =
/// N/(N − 1) D exactly (D the self-diffusion; total momentum is conserved).
///
///   η = 1/((D−1)(D+2) V kT) ∫ ⟨Π̄(0) : Π̄(t)⟩ dt  (the pressure tensor's kinetic part with each particle's mass);
///   D_a = 1/(D N_a) ∫ Σ_{i∈a} ⟨v_i(0)·v_i(t)⟩ dt;
///   κ = 1/(D V k T²) [L_QQ − L_QJ²/L_JJ],   L_AB = ∫ ⟨A(t)·B(0)⟩ dt,
///
/// the heat conductivity at zero diffusion flux (the one a steady experiment measures, and
/// Chapman–Enskog's κ of ktc/mixture/mixture_transport.hpp), with Q = Σ_i [e_i v_i + W_i·v_i] the energy
/// current times V (e_i with each particle's mass). The combination is unchanged when Q gains any
/// multiple of J — the partial enthalpies times the species' diffusion currents (in a binary with
/// zero momentum both are multiples of J), or a shift of either species' energy zero — so it needs
/// neither (Sarman & Evans, Phys. Rev. A 45, 2370 (1992); the "convective invariance" of Bertossa,
/// Grasselli, Ercole & Baroni, Phys. Rev. Lett. 122, 255901 (2019)). It is taken
/// as the autocorrelation of Q − cJ, c = L_QJ/L_JJ (`energy_per_current`) from all blocks at Đ_12's
/// cut-off: stationary in c, so c's error enters κ at second order only.
///
/// The runs, blocks, correlators and cut-off are Green–Kubo's (ktc/md/green_kubo.hpp): `runs`
/// independent runs (seed + run) equilibrated under the Gaussian thermostat, then Newton through
/// `blocks` blocks; the value at t_cut > 0, or with t_cut = 0 the plateau of the blocks' running
/// integrals (gk_plateau; in 3D no plateau is status inaccurate, in 2D a ln t rise is the tail's
/// physics), each coefficient with its standard error over the blocks. The native engine only (the
/// LAMMPS engine refuses mixtures).
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/mixture.hpp>
#include <ktc/md/pair_table.hpp>
#include <ktc/core/named_value.hpp>

#include <string>
#include <vector>

namespace ktc {

struct BinaryGreenKuboResult {
  double density = 0;
  long particles = 0;
  double x1 = not_measured, x2 = not_measured;  ///< the mole fractions N_a/N
  double PV_pot = not_measured, PV_pot_error = not_measured;  ///< potential part of PV/N
  TransportEstimate D12;             ///< Maxwell–Stefan Đ_12 (length²/time)
  TransportEstimate eta;             ///< the mixture's shear viscosity
  TransportEstimate kappa;           ///< the mixture's heat conductivity at zero diffusion flux
  double energy_per_current = not_measured;  ///< c = L_QJ/L_JJ (energy): what J carries besides heat
  TransportEstimate D1, D2;          ///< each species' self-diffusion (opt.diffusion; NaN without)
  RunningIntegral D12_t, eta_t, kappa_t, D1_t, D2_t;  ///< kappa_t: of Q − cJ
  RunInfo run;                       ///< the runs together (combine); status the worst of the coefficients'
};

/// Throws InvalidArgument for a table of other than two species, a bad mixture or state
/// (validate_run for mixtures), the options green_kubo refuses, and a target error (not offered
/// for mixtures). `opt.state.mass` is not used (the mixture's masses are).
BinaryGreenKuboResult green_kubo_binary(const PairTable& table, const MdMixture& mixture, const GreenKuboOptions& opt);

/// The result as named numbers, in the order and with the names `ktc-md-transport binary` prints
/// and Python's ktc.green_kubo_binary returns (species names A, B): x_A, x_B, D12, D12_error,
/// t_cut_D12, D_A, D_A_error, D_B, D_B_error, eta, eta_error, t_cut_eta, kappa, kappa_error,
/// t_cut_kappa, energy_per_current, T_measured, PV_pot, PV_pot_error, energy_drift, steps: the
/// expansion of green_kubo_binary_method()'s columns (ktc/md/green_kubo_binary_method.hpp, where
/// each name and help is written once). (The status is not a number: r.run.status.)
std::vector<NamedValue> binary_columns(const BinaryGreenKuboResult& r, const std::string& A, const std::string& B);

}  // namespace ktc
