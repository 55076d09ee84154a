add_library(ktc
  src/error.cpp
  src/potential.cpp
  src/potential_spec.cpp
  src/scattering.cpp
  src/cross_section.cpp
  src/cross_section_table.cpp
  src/collision.cpp
  src/chapman_enskog.cpp
  src/sonine.cpp
  src/sonine_transport.cpp
  src/chi_table.cpp
  src/bird.cpp
  src/md.cpp
  src/viscosity_fit.cpp
  src/virial.cpp
  src/scaling.cpp
)
add_library(ktc::ktc ALIAS ktc)
target_compile_features(ktc PUBLIC cxx_std_17)
set_target_properties(ktc PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(ktc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Boost.Math and Eigen appear in public headers; GSL is an implementation detail.
target_link_libraries(ktc PUBLIC Boost::boost Eigen3::Eigen Threads::Threads PRIVATE GSL::gsl)
ktc_set_warnings(ktc)
