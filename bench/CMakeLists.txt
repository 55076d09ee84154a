add_executable(ktc-bench-scattering bench_scattering.cpp)
target_link_libraries(ktc-bench-scattering PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-scattering)

add_executable(ktc-bench-viscosity bench_viscosity.cpp)
target_link_libraries(ktc-bench-viscosity PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-viscosity)

add_executable(ktc-bench-virial bench_virial.cpp)
target_link_libraries(ktc-bench-virial PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-virial)

add_executable(ktc-bench-sonine bench_sonine.cpp)
target_link_libraries(ktc-bench-sonine PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-sonine)

add_executable(ktc-bench-bird bench_bird.cpp)
target_link_libraries(ktc-bench-bird PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-bird)

add_executable(ktc-bench-md bench_md.cpp)
target_link_libraries(ktc-bench-md PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-md)

add_executable(ktc-bench-md-transport bench_md_transport.cpp)
target_link_libraries(ktc-bench-md-transport PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-md-transport)

add_executable(ktc-bench-mixture bench_mixture.cpp)
target_link_libraries(ktc-bench-mixture PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-mixture)

add_executable(ktc-bench-cache bench_cache.cpp)
target_link_libraries(ktc-bench-cache PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-cache)
