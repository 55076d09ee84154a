#pragma once
/// \file dilute/dilute_methods.hpp
/// The dilute single-species methods described once (ktc/core/method.hpp): the options of
/// ktc.deflection, ktc.cross_section, ktc.omega, ktc.transport and ktc.virial (keys = their
/// keywords, defaults from the options structs) and the columns of one element's result (names =
/// the apps' header words = Python's result keys).
///
/// What stays with the front ends, and why:
///   - the arguments that say which element is computed (E, b, l, s, T) and are not options;
///   - transport's Sonine `order` (1 … max_sonine_order, or "converged" / 0: not a plain number),
///     and ktc-viscosity's --max-order (Python's transport takes the library's);
///   - the apps' run-wide --max-evaluations budget (the descriptions give the apps' spellings that
///     differ from --key: ktc-scatter --tol for abs_tol, ktc-viscosity --order-tol for tol, --units
///     for k_B);
///   - the apps' own columns: the inputs of a row (ktc-scatter's E, b; ktc-virial's T), the work
///     counters Python never returned (ktc-viscosity's cross_sections, chi_evaluations; ktc-virial's
///     evaluations), the paper's fit, the virial series, and ktc-viscosity --omega's table of
///     Ω^(1,1) and Ω^(2,2) from one γ-quadrature (not two calls of collision_integral).
#include <ktc/core/method.hpp>
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/dilute/virial.hpp>

namespace ktc {

/// χ(E, b): ktc.deflection, the rows of ktc-scatter.
const Method<ScatteringOptions, DeflectionResult>& deflection_method();
/// Q^(l)(E): ktc.cross_section.
const Method<CrossSectionOptions, CrossSectionValueResult>& cross_section_method();
/// Ω^(l,s)(T) and Ω*: ktc.omega.
const Method<CollisionOptions, OmegaResult>& omega_method();
/// η, κ, nD at a Sonine order: ktc.transport, the default table of ktc-viscosity.
const Method<TransportOptions, SonineOrderResult>& transport_method();
/// B2(T), B3(T): ktc.virial, the rows of ktc-virial.
const Method<VirialOptions, VirialResult>& virial_method();

}  // namespace ktc
