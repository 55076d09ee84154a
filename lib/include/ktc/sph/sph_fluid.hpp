#pragma once
/// \file sph/sph_fluid.hpp
/// An SPH particle fluid described as SPH codes describe it — dimension, kernel by name with a
/// code's smoothing-length convention, smoothing length, particle mass, number density, equation
/// of state, the particles' kinetic temperature as an energy — and the mapping ktc makes of it:
/// ktc's kernel W (its `h` the support radius R), the binary-encounter pair potential of the
/// equation of state (ktc/sph/binary_encounter.hpp: the dilute fluid's), and the reduced state
/// n* = nR^D, T* = kT/φ(0) (docs/sph.md). Any consistent units: SI in, SI out (k_B does not enter:
/// the temperature is an energy).
#include <ktc/potential/potential.hpp>
#include <ktc/sph/equation_of_state.hpp>

#include <string>

namespace ktc {

/// What a code's smoothing length h is: PySPH's (the support is 2h for the cubic spline and the
/// Wendland kernels, 3h for the quintic spline: each kernel's `pysph_support`), or the support
/// radius itself (ktc's own `h`).
enum class SmoothingConvention { pysph, support };
const char* to_string(SmoothingConvention c) noexcept;
SmoothingConvention smoothing_convention_from_string(const std::string& name);

struct SphFluid {
  int dim = 2;
  std::string kernel = "cubic-spline";  ///< a kernel of ktc's catalogue, by name or alias
  SmoothingConvention convention = SmoothingConvention::pysph;
  double h = 1;               ///< the smoothing length in `convention`
  double mass = 1;            ///< the particle mass m
  double number_density = 1;  ///< n, particles per area (2D) or volume (3D): ρ = nm
  EquationOfState eos;
  double kT = 1;  ///< the particles' kinetic temperature, an energy: m⟨v_x²⟩ about the flow
};

/// What ktc makes of an SphFluid.
struct SphMapping {
  Potential kernel;          ///< ktc's kernel W(r), support radius `support`, unit integral
  Potential pair;            ///< φ(r) = 2m[u(mW(0) + mW(r)) − u(mW(0))]
  double support = 0;        ///< R
  double mass_density = 0;   ///< ρ = nm
  double n_star = 0;         ///< nR^D
  double T_star = 0;         ///< kT/|φ(0)|
  double pressure = 0;       ///< P(ρ)
  double sound_speed = 0;    ///< (dP/dρ)^½ at ρ
  /// The dense fluid is many-body (every form but P = Kρ²): MD needs its many-body energy, and
  /// the pair potential is its dilute limit only.
  bool many_body = false;
};

/// The support radius R of `kernel` with smoothing length h in convention c: h·pysph_support, or
/// h. InvalidArgument for a name that is not a kernel (did you mean), or one PySPH does not have.
double support_radius(const std::string& kernel, SmoothingConvention c, double h);

/// InvalidArgument for bad parameters (dim, h, mass, n, kT ≤ 0, the kernel, the equation of state).
SphMapping map_sph_fluid(const SphFluid& f);

}  // namespace ktc
