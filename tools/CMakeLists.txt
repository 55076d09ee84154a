# Reference-data generators. Built (to keep them compiling) but not run by the test suite; their
# output is committed in data/ with its provenance.
add_executable(ktc-chi-reference chi_reference.cpp)
target_link_libraries(ktc-chi-reference PRIVATE ktc::ktc Boost::boost)
target_compile_features(ktc-chi-reference PRIVATE cxx_std_17)
