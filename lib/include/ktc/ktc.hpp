#pragma once
/// \file ktc.hpp
/// The whole public library in one include: every stage's headers, in the order the stages build
/// on each other (docs/design.md, "Stages"). Include a stage's own headers to compile less.
#include <ktc/version.hpp>

// core/
#include <ktc/core/budget.hpp>
#include <ktc/core/chebyshev.hpp>
#include <ktc/core/constants.hpp>
#include <ktc/core/error.hpp>
#include <ktc/core/interrupt.hpp>
#include <ktc/core/json.hpp>
#include <ktc/core/method.hpp>
#include <ktc/core/method_columns.hpp>
#include <ktc/core/named_value.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/core/quadrature.hpp>
#include <ktc/core/seeds.hpp>
#include <ktc/core/si_units.hpp>
#include <ktc/core/suggest.hpp>

// potential/
#include <ktc/potential/chebyshev_potential.hpp>
#include <ktc/potential/closed_forms.hpp>
#include <ktc/potential/kernel_shapes.hpp>
#include <ktc/potential/kernels.hpp>
#include <ktc/potential/potential.hpp>
#include <ktc/potential/potential_common.hpp>
#include <ktc/potential/potential_registry.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/tabulated_potential.hpp>
#include <ktc/potential/truncation.hpp>
#include <ktc/potential/unit_scales.hpp>
#include <ktc/potential/user_potential.hpp>

// dilute/
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/cross_section_cache.hpp>
#include <ktc/dilute/cross_section_source.hpp>
#include <ktc/dilute/cross_section_table.hpp>
#include <ktc/dilute/mixture_brackets.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/dilute/sonine.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/dilute/virial.hpp>

// mixture/
#include <ktc/mixture/mixture.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_method.hpp>
#include <ktc/mixture/mixture_transport.hpp>

// bird/
#include <ktc/bird/bird.hpp>
#include <ktc/bird/bird_method.hpp>
#include <ktc/bird/chi_table.hpp>

// dense/
#include <ktc/dense/enskog.hpp>
#include <ktc/dense/enskog_md.hpp>
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/dense/enskog_mixture_columns.hpp>
#include <ktc/dense/enskog_mixture_method.hpp>

// md/
#include <ktc/md/correlator.hpp>
#include <ktc/md/engine.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/md/eos_method.hpp>
#include <ktc/md/finite_size.hpp>
#include <ktc/md/gk_plateau.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/state_point_method.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/heat_flow_method.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/mixture.hpp>
#include <ktc/md/pair_table.hpp>
#include <ktc/md/simulation.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/md/sllod_method.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>

// export/
#include <ktc/export/export.hpp>
#include <ktc/export/export_method.hpp>
#include <ktc/export/transport_fit.hpp>

// sph/
#include <ktc/sph/binary_encounter.hpp>
#include <ktc/sph/equation_of_state.hpp>
#include <ktc/sph/scaling.hpp>
#include <ktc/sph/sph_fluid.hpp>
#include <ktc/sph/sph_transport.hpp>
#include <ktc/sph/viscosity_fit.hpp>

// every method described once
#include <ktc/methods.hpp>
