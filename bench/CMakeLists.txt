add_executable(ktc-bench-scattering bench_scattering.cpp)
target_link_libraries(ktc-bench-scattering PRIVATE ktc::ktc benchmark::benchmark)
ktc_set_warnings(ktc-bench-scattering)
