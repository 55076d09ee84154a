# The library, a folder per stage (docs/design.md, "Stages"); lib/include/ktc/<stage>/ mirrors lib/src/<stage>/.
add_library(ktc)
# core/: errors, budgets, quadrature, JSON, units, suggestions
target_sources(ktc PRIVATE
  src/core/error.cpp
  src/core/json.cpp
  src/core/method.cpp
  src/core/method_columns.cpp
  src/core/si_units.cpp
  src/core/suggest.cpp
)
# potential/: the potentials, their specs and registry
target_sources(ktc PRIVATE
  src/potential/potential.cpp
  src/potential/potential_registry.cpp
  src/potential/potential_spec.cpp
  src/potential/tabulated_potential.cpp
  src/potential/unit_scales.cpp
)
# dilute/: scattering, cross sections, collision integrals, Sonine transport, virial coefficients
target_sources(ktc PRIVATE
  src/dilute/b_line.cpp
  src/dilute/chapman_enskog.cpp
  src/dilute/collision.cpp
  src/dilute/cross_section.cpp
  src/dilute/cross_section_cache.cpp
  src/dilute/cross_section_table.cpp
  src/dilute/dilute_methods.cpp
  src/dilute/mixture_brackets.cpp
  src/dilute/scattering.cpp
  src/dilute/sonine.cpp
  src/dilute/sonine_transport.cpp
  src/dilute/virial.cpp
)
# mixture/: mixtures: brackets, specs, transport
target_sources(ktc PRIVATE
  src/mixture/mixture.cpp
  src/mixture/mixture_method.cpp
  src/mixture/mixture_spec.cpp
  src/mixture/mixture_sonine_solves.cpp
  src/mixture/mixture_transport.cpp
  src/mixture/mixture_values.cpp
)
# bird/: Bird's chain and shear
target_sources(ktc PRIVATE
  src/bird/bird.cpp
  src/bird/bird_method.cpp
  src/bird/bird_shear.cpp
  src/bird/chi_table.cpp
)
# dense/: Enskog's dense-gas theory
target_sources(ktc PRIVATE
  src/dense/enskog.cpp
  src/dense/enskog_md.cpp
  src/dense/enskog_mixture.cpp
  src/dense/enskog_mixture_columns.cpp
  src/dense/enskog_mixture_method.cpp
  src/dense/enskog_mixture_transport.cpp
)
# md/: molecular dynamics
target_sources(ktc PRIVATE
  src/md/correlator.cpp
  src/md/engine.cpp
  src/md/engine_species.cpp
  src/md/eos.cpp
  src/md/eos_method.cpp
  src/md/finite_size.cpp
  src/md/gk_plateau.cpp
  src/md/green_kubo.cpp
  src/md/green_kubo_analysis.cpp
  src/md/green_kubo_binary.cpp
  src/md/green_kubo_binary_method.cpp
  src/md/green_kubo_method.cpp
  src/md/heat_flow.cpp
  src/md/heat_flow_method.cpp
  src/md/mixture.cpp
  src/md/pair_table.cpp
  src/md/simulation.cpp
  src/md/sllod.cpp
  src/md/sllod_method.cpp
  src/md/state.cpp
  src/md/target_error.cpp
  src/md/transverse_current.cpp
)
# md/lammps/: LAMMPS as the engine
target_sources(ktc PRIVATE
  src/md/lammps/decks.cpp
  src/md/lammps/lammps.cpp
  src/md/lammps/lammps_green_kubo.cpp
  src/md/lammps/lammps_heat_flow.cpp
  src/md/lammps/lammps_shear.cpp
  src/md/lammps/output_reader.cpp
  src/md/lammps/run_lammps.cpp
  src/md/lammps/subprocess.cpp
  src/md/lammps/work_dir.cpp
)
# export/: exports and their fits
target_sources(ktc PRIVATE
  src/export/cantera.cpp
  src/export/common.cpp
  src/export/export.cpp
  src/export/export_method.cpp
  src/export/mixture_data.cpp
  src/export/mutationpp.cpp
  src/export/openfoam.cpp
  src/export/plain_tables.cpp
  src/export/sparta.cpp
  src/export/transport_fit.cpp
)
# sph/: the paper's scaling and viscosity fit
target_sources(ktc PRIVATE
  src/sph/binary_encounter.cpp
  src/sph/equation_of_state.cpp
  src/sph/scaling.cpp
  src/sph/sph_fluid.cpp
  src/sph/sph_transport.cpp
  src/sph/viscosity_fit.cpp
)
add_library(ktc::ktc ALIAS ktc)
target_compile_features(ktc PUBLIC cxx_std_17)
set_target_properties(ktc PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/ktc/version.hpp @ONLY)
target_include_directories(ktc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Boost.Math appears in public headers (quadrature.hpp); Eigen only in sources. GSL is not linked
# by the library (docs/design.md, "Dependencies"): the tests use it as an independent second method.
target_link_libraries(ktc PUBLIC Boost::boost Threads::Threads PRIVATE Eigen3::Eigen)
ktc_set_warnings(ktc)
