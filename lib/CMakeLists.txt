add_library(ktc
  src/error.cpp
  src/suggest.cpp
  src/si_units.cpp
  src/json.cpp
  src/potential.cpp
  src/potential_spec.cpp
  src/potential_registry.cpp
  src/scattering.cpp
  src/cross_section.cpp
  src/cross_section_table.cpp
  src/cross_section_cache.cpp
  src/unit_scales.cpp
  src/collision.cpp
  src/chapman_enskog.cpp
  src/sonine.cpp
  src/sonine_transport.cpp
  src/mixture_brackets.cpp
  src/mixture.cpp
  src/mixture_spec.cpp
  src/mixture_transport.cpp
  src/chi_table.cpp
  src/bird.cpp
  src/md/eos.cpp
  src/md/engine.cpp
  src/md/engine_species.cpp
  src/md/pair_table.cpp
  src/md/mixture.cpp
  src/md/state.cpp
  src/md/simulation.cpp
  src/md/correlator.cpp
  src/md/green_kubo.cpp
  src/md/green_kubo_binary.cpp
  src/md/sllod.cpp
  src/md/enskog.cpp
  src/md/enskog_mixture.cpp
  src/md/enskog_mixture_transport.cpp
  src/md/enskog_mixture_columns.cpp
  src/md/heat_flow.cpp
  src/md/lammps.cpp
  src/md/subprocess.cpp
  src/tabulated_potential.cpp
  src/viscosity_fit.cpp
  src/transport_fit.cpp
  src/export/export.cpp
  src/export/common.cpp
  src/export/openfoam.cpp
  src/export/cantera.cpp
  src/export/sparta.cpp
  src/export/mutationpp.cpp
  src/export/plain_tables.cpp
  src/export/mixture_data.cpp
  src/virial.cpp
  src/scaling.cpp
  src/md/gk_plateau.cpp
  src/md/target_error.cpp
  src/md/finite_size.cpp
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
