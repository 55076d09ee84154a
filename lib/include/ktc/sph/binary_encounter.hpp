#pragma once
/// \file sph/binary_encounter.hpp
/// The dilute limit of an SPH fluid with any equation of state. Its energy E = Σ_a m u(ρ_a),
/// ρ_a = Σ_b m W(r_ab) (self included), is many-body; but in a binary encounter — all a dilute gas
/// has — only two particles overlap, each with ρ = m[W(0) + W(r)], so their energy relative to
/// apart is an exact pair potential
///
///     φ(r) = 2m [u(mW(0) + mW(r)) − u(mW(0))],   φ′(r) = 2m² (P(ρ)/ρ²) W′(r),
///
/// whose Chapman–Enskog coefficients are the dilute SPH fluid's. For P = Kρ² (u = Kρ) it is the
/// paper's 2Km²W(r). φ is monotone (repulsive) where P > 0 on [mW(0), 2mW(0)]; a negative pressure
/// there (Tait without background pressure at ρ < ρ₀) makes it attractive — the tensile instability
/// seen by two particles.
#include <ktc/potential/potential.hpp>
#include <ktc/sph/equation_of_state.hpp>

namespace ktc {

/// The binary-encounter pair potential of particles of mass `mass` whose kernel is `kernel` (one of
/// ktc's kernels, its `h` the support radius) under `eos`. InvalidArgument for a kernel that is not
/// soft (φ(0) infinite), mass ≤ 0 or a bad equation of state.
Potential binary_encounter_potential(const Potential& kernel, double mass, const EquationOfState& eos);

}  // namespace ktc
