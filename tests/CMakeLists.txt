include(Catch)

# Every tests/test_*.cpp is a part of ktc_tests (a new test file needs no line here).
file(GLOB KTC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(ktc_tests main.cpp ${KTC_TEST_SOURCES})
target_link_libraries(ktc_tests PRIVATE ktc::ktc Catch2::Catch2 GSL::gsl Eigen3::Eigen)
# White-box tests of private headers (lib/src/dilute/table_truncation.hpp).
target_include_directories(ktc_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(ktc_tests PRIVATE KTC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                            KTC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
ktc_set_warnings(ktc_tests)
# Catch2 v2's single header, precompiled once (main.cpp defines CATCH_CONFIG_MAIN before it, so
# it compiles the header itself).
target_precompile_headers(ktc_tests PRIVATE <catch2/catch.hpp> <cmath> <string> <vector>)
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# Catch2's runner (main.cpp compiles the framework itself, nothing of ktc): the largest translation
# unit of both builds — 22 s at -O3, 46 s under the sanitizers at -O1 — at -O1 in Release (15 s)
# and -O0 under the sanitizers (21 s, still instrumented). The tests' own code keeps the build's flags.
if(KTC_SANITIZE)
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -O0)
else()
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
# The [long] tests are the statistical agreements of independent MD methods (Green–Kubo against
# SLLOD, against heat flow, native against LAMMPS): seconds each in Release, a minute each under
# the sanitizers, whose job (memory and UB) the shorter MD tests already exercise on the same code.
# The same holds for the DSMC shear of hard disks against the converged Boltzmann viscosity (40
# million collisions: 5 s in Release, 15 s under the sanitizers): bird_shear runs under the
# sanitizers in "homogeneous shear: shear thinning ..." (4 million) and app_bird_shear. And the
# Lennard-Jones table in SI-sized against reduced units (2 x 6.7e8 evaluations, 10 s in Release).
if(KTC_SANITIZE)
  catch_discover_tests(ktc_tests TEST_SPEC "~[long]")
else()
  catch_discover_tests(ktc_tests)
endif()

# Each public header compiles on its own: one translation unit per header (in the Release build;
# the sanitizer build would only repeat it).
if(NOT KTC_SANITIZE)
  # Each public header compiles on its own: one translation unit per header.
  # Every public header (lib/include/ktc/<stage>/*.hpp and the umbrella ktc.hpp), none left out.
  file(GLOB_RECURSE KTC_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/lib/include/ktc
       ${PROJECT_SOURCE_DIR}/lib/include/ktc/*.hpp)
  list(FILTER KTC_PUBLIC_HEADERS EXCLUDE REGEX "^detail/")
  list(TRANSFORM KTC_PUBLIC_HEADERS REPLACE "\\.hpp$" "")
  set(_header_tus)
  foreach(h IN LISTS KTC_PUBLIC_HEADERS)
    string(REPLACE "/" "_" _name ${h})
    set(_tu ${CMAKE_CURRENT_BINARY_DIR}/header_${_name}.cpp)
    file(WRITE ${_tu}.in "#include <ktc/${h}.hpp>\n#include <ktc/${h}.hpp>\n")
    configure_file(${_tu}.in ${_tu} COPYONLY)
    list(APPEND _header_tus ${_tu})
  endforeach()
  add_library(ktc_header_check OBJECT ${_header_tus})
  target_link_libraries(ktc_header_check PRIVATE ktc::ktc)
  ktc_set_warnings(ktc_header_check)
  add_test(NAME headers_compile_alone
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ktc_header_check)
endif()

# The apps: bad input exits 2 with a one-line message; good input exits 0.
if(KTC_BUILD_APPS)
  function(ktc_app_test name expected_rc)
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DEXPECTED=${expected_rc} "-DCMD=${ARGN}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake)
  endfunction()
  # Bounded work: a tiny budget prints its table and exits 3; --version on every app.
  ktc_app_test(app_viscosity_budget_exhausted 3 $<TARGET_FILE:ktc-viscosity> --potential lj --dim 3 --T 1
               --max-evaluations 2000000)
  ktc_app_test(app_viscosity_lj_dim2 0 $<TARGET_FILE:ktc-viscosity> --potential lj --dim 2 --T 1 --rtol 1e-6)
  foreach(app ktc-scatter ktc-viscosity ktc-virial ktc-bird ktc-eos ktc-md-transport ktc-mixture ktc-export)
    ktc_app_test(app_version_${app} 0 $<TARGET_FILE:${app}> --version)
  endforeach()
  # JSON parses and carries the metadata (version, units, tolerance, command line).
  add_test(NAME app_json_valid
           COMMAND /usr/bin/python3 -c "import json,subprocess,sys; out=subprocess.run([sys.argv[1],'--E','1','--b','0.5','--format','json','--potential','lucy:h=1','--tol','1e-12'],capture_output=True,text=True,check=True).stdout; m=json.loads(out)['meta']; assert m['ktc_version'] and m['units'] and m['tolerance']=='chi abs_tol 1e-12' and 'lucy:h=1' in m['command'], m"
                   $<TARGET_FILE:ktc-scatter>)
  # ktc-md-transport: small runs of every subcommand; bad input exits 2.
  # (no ";m=" here: CMake splits its arguments at semicolons; the fault suite runs the masses)
  ktc_app_test(app_md_binary_runs 0 $<TARGET_FILE:ktc-md-transport> binary --species A=lucy:h=1 --species B=lucy:h=1.5
               --rule mean-range --rho 0.2 --N 64 --steps 2000 --t-max 2 --t-cut 1.8 --threads 1 --quiet)
  set(MT $<TARGET_FILE:ktc-md-transport>)
  ktc_app_test(app_md_transport_gk 0 ${MT} green-kubo --N 64 --steps 2000 --t-max 1 --t-cut 0.8 --format csv --threads 2)
  ktc_app_test(app_md_transport_shear 0 ${MT} shear --N 64 --steps 1000 --rate 0.2,0.4 --format json)
  ktc_app_test(app_md_transport_shear_rescale 0 ${MT} shear --N 64 --steps 500 --rate 0.5 --thermostat rescale --dim 3)
  ktc_app_test(app_md_transport_enskog 0 ${MT} enskog --N 64 --steps 1000 --rho 1 --rtol 1e-6)
  ktc_app_test(app_md_transport_no_subcommand 2 ${MT})
  ktc_app_test(app_md_transport_bad_rate 2 ${MT} shear --rate -1)
  ktc_app_test(app_md_transport_bad_rho 2 ${MT} green-kubo --rho 0)
  ktc_app_test(app_md_transport_lj 2 ${MT} green-kubo --potential lj)
  ktc_app_test(app_md_transport_tmax 2 ${MT} green-kubo --N 64 --steps 100 --t-max 5)
  # A computation that fails with no result (here "LAMMPS" is /bin/false) exits 4 with the reason.
  ktc_app_test(app_md_transport_engine_failed 4 ${MT} heat --engine lammps --lmp /bin/false --N 256 --steps 1000 --slabs 16)
  set(S $<TARGET_FILE:ktc-scatter>)
  ktc_app_test(app_scatter_ok 0 ${S} --E 1,2.5 --b 0.1,0.5)
  ktc_app_test(app_scatter_csv 0 ${S} --format csv --E 1 --b 0:0.9:4)
  ktc_app_test(app_scatter_json 0 ${S} --format json --E 1 --b 0.5)
  ktc_app_test(app_scatter_fig2 0 ${S} --fig2)
  ktc_app_test(app_scatter_quiet 0 ${S} --E 1 --b 0.5 --quiet)
  ktc_app_test(app_scatter_bad_E 2 ${S} --E -1 --b 0.5)
  ktc_app_test(app_scatter_nan_E 2 ${S} --E nan --b 0.5)
  ktc_app_test(app_scatter_bad_b 2 ${S} --E 1 --b -0.5)
  ktc_app_test(app_scatter_bad_potential 2 ${S} --potential nosuch)
  ktc_app_test(app_scatter_bad_parameter 2 ${S} --potential lucy:h=-1)
  ktc_app_test(app_scatter_bad_key 2 ${S} --potential lucy:foo=1)
  ktc_app_test(app_scatter_bad_format 2 ${S} --format xml)
  ktc_app_test(app_scatter_empty_list 2 ${S} --E "")
  ktc_app_test(app_scatter_bad_range 2 ${S} --b 0:1:0)
  set(V $<TARGET_FILE:ktc-viscosity>)
  ktc_app_test(app_viscosity_table4 0 ${V} --rtol 1e-8)
  ktc_app_test(app_viscosity_csv 0 ${V} --format csv --T 0.5,2)
  ktc_app_test(app_viscosity_json 0 ${V} --format json --T 1 --threads 1)
  ktc_app_test(app_viscosity_3d 0 ${V} --potential lucy:dim=3 --T 1)
  ktc_app_test(app_viscosity_dim 0 ${V} --dim 3 --T 1)
  ktc_app_test(app_viscosity_hard_disk 0 ${V} --potential hard-disk --T 1)
  ktc_app_test(app_viscosity_limits 0 ${V} --limits)
  ktc_app_test(app_viscosity_refit 0 ${V} --refit --T log:0.01:10:7 --rtol 1e-8)
  ktc_app_test(app_viscosity_bad_T 2 ${V} --T -1)
  ktc_app_test(app_viscosity_nan_T 2 ${V} --T nan)
  ktc_app_test(app_viscosity_bad_dim 2 ${V} --dim 4)
  ktc_app_test(app_viscosity_bad_rtol 2 ${V} --rtol 0)
  ktc_app_test(app_viscosity_bad_potential 2 ${V} --potential nosuch)
  ktc_app_test(app_viscosity_not_converged 3 ${V} --rtol 1e-15 --T 1)
  ktc_app_test(app_viscosity_overflow 3 ${V} --T 1e300)
  ktc_app_test(app_viscosity_order 0 ${V} --order 4 --T 1)
  ktc_app_test(app_viscosity_order_table 0 ${V} --order 3 --T 0.3,3 --format csv)
  ktc_app_test(app_viscosity_converged 0 ${V} --order converged --T 1,3 --rtol 1e-8)
  ktc_app_test(app_viscosity_converged_0 0 ${V} --order 0 --T 1 --rtol 1e-8 --format json)
  ktc_app_test(app_viscosity_not_converged_order 3 ${V} --order converged --max-order 3 --T 1)
  ktc_app_test(app_viscosity_sequence 0 ${V} --sequence --T 1 --max-order 5)
  ktc_app_test(app_viscosity_sequence_3d 0 ${V} --sequence --potential hard-sphere --T 1 --max-order 4)
  ktc_app_test(app_viscosity_bad_order 2 ${V} --order 12)
  ktc_app_test(app_viscosity_bad_order_text 2 ${V} --order two)
  ktc_app_test(app_viscosity_bad_max_order 2 ${V} --order converged --max-order 0)
  ktc_app_test(app_viscosity_bad_order_tol 2 ${V} --order converged --order-tol -1)
  set(B $<TARGET_FILE:ktc-bird>)
  ktc_app_test(app_bird_equilibrium 0 ${B} equilibrium --T 1 --N 2000 --collisions 20000)
  ktc_app_test(app_bird_equilibrium_csv 0 ${B} equilibrium --T 0.1,1 --N 2000 --collisions 20000 --format csv --threads 2)
  ktc_app_test(app_bird_equilibrium_3d 0 ${B} equilibrium --potential lucy:dim=3 --T 1 --N 2000 --collisions 20000)
  ktc_app_test(app_bird_shear 0 ${B} shear --T 1 --rate 0.05 --N 500 --collisions 200000 --format json)
  ktc_app_test(app_bird_no_subcommand 2 ${B})
  ktc_app_test(app_bird_bad_T 2 ${B} equilibrium --T -1)
  ktc_app_test(app_bird_bad_N 2 ${B} equilibrium --N 1)
  ktc_app_test(app_bird_bad_rate 2 ${B} shear --T 1 --rate 0)
  ktc_app_test(app_bird_rate_needed 2 ${B} shear --T 2)
  ktc_app_test(app_bird_infinite_range 2 ${B} equilibrium --potential lennard-jones --T 1)
  ktc_app_test(app_bird_bad_blocks 2 ${B} equilibrium --blocks 1)
  ktc_app_test(app_bird_si_needs_T 2 ${B} equilibrium --units si)
  ktc_app_test(app_bird_bad_units 2 ${B} equilibrium --units cgs --T 1)
  set(M $<TARGET_FILE:ktc-eos>)
  ktc_app_test(app_eos_isokinetic 0 ${M} --rho 4 --T 1 --N 64 --steps 200)
  ktc_app_test(app_eos_isoenergetic 0 ${M} --rho 1,4 --E 2 --N 64 --steps 200 --format csv --threads 2)
  ktc_app_test(app_eos_verlet_virial 0 ${M} --rho 1 --T 1 --N 64 --steps 200 --integrator verlet --dt 0.01 --virial --format json)
  ktc_app_test(app_eos_3d 0 ${M} --potential lucy:dim=3 --rho 1 --T 1 --N 64 --steps 100)
  ktc_app_test(app_eos_bad_rho 2 ${M} --rho -1 --T 1)
  ktc_app_test(app_eos_T_and_E 2 ${M} --rho 1 --T 1 --E 1)
  ktc_app_test(app_eos_rho_alone 2 ${M} --rho 1)
  ktc_app_test(app_eos_bad_table 2 ${M} --table 4)
  ktc_app_test(app_eos_bad_integrator 2 ${M} --rho 1 --T 1 --integrator euler)
  ktc_app_test(app_eos_small_box 2 ${M} --rho 10 --T 1 --N 16)
  ktc_app_test(app_eos_low_energy 2 ${M} --rho 4 --E -5 --N 64)
  ktc_app_test(app_scatter_h 0 ${S} --h 2 --E 0.25 --b 1 --m 3)
  ktc_app_test(app_scatter_bad_m 2 ${S} --m 0)

  # The paper reproduction in reduced form (scripts/paper.py --quick), then its checks (in the
  # Release build: under the sanitizers it would only rerun the apps the tests above exercise).
  if(NOT KTC_SANITIZE)
    add_test(NAME paper_quick
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/paper.py --quick --threads 2
                     --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/paper_quick)
    set_tests_properties(paper_quick PROPERTIES FIXTURES_SETUP paper)
    add_test(NAME paper_check
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_paper.py ${CMAKE_BINARY_DIR}/paper_quick
                     ${CMAKE_BINARY_DIR})
    set_tests_properties(paper_check PROPERTIES FIXTURES_REQUIRED paper)
    set_tests_properties(paper_quick PROPERTIES COST 500)
  endif()
  set(VI $<TARGET_FILE:ktc-virial>)
  ktc_app_test(app_virial_default 0 ${VI})
  ktc_app_test(app_virial_rho 0 ${VI} --rho 1,4,7,10 --format csv)
  ktc_app_test(app_virial_json 0 ${VI} --format json --T 1 --threads 1)
  ktc_app_test(app_virial_3d 0 ${VI} --potential hard-sphere --T 1)
  ktc_app_test(app_virial_lj 0 ${VI} --potential lj --T 1,2,5 --rtol 1e-8)
  ktc_app_test(app_virial_bad_T 2 ${VI} --T 0)
  ktc_app_test(app_virial_bad_rho 2 ${VI} --rho -1)
  ktc_app_test(app_virial_bad_dim 2 ${VI} --dim 1)
  ktc_app_test(app_virial_bad_potential 2 ${VI} --potential nope)
  ktc_app_test(app_virial_h 0 ${VI} --h 2 --T 0.25)
  ktc_app_test(app_viscosity_h_m 0 ${V} --h 2 --m 0.0625 --T 0.25)
  ktc_app_test(app_viscosity_bad_m 2 ${V} --m 0)
  ktc_app_test(app_viscosity_bad_h 2 ${V} --h -1)
  ktc_app_test(app_viscosity_h_not_a_kernel 2 ${V} --potential lj --h 2)
endif()

# The fault and bad-input suite (tests/faults, docs/faults.md): one driver over a case file per
# app, run in both builds (the sanitizer build is where a crash is found). One ctest test per file,
# so that they run in parallel.
if(KTC_BUILD_APPS)
  set(KTC_FAULT_APPS)
  foreach(app ktc-scatter ktc-viscosity ktc-virial ktc-bird ktc-eos ktc-md-transport ktc-mixture ktc-export)
    list(APPEND KTC_FAULT_APPS --app ${app}=$<TARGET_FILE:${app}>)
  endforeach()
  set(KTC_FAULT_CASES scatter viscosity virial bird eos md_transport mixture export tables lammps io signals)
  if(TARGET _ktc)  # the registry's state-point methods, their option kinds from ktc._ktc.methods()
    add_test(NAME faults_methods
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/faults/run_faults.py ${KTC_FAULT_APPS}
                     --report ${CMAKE_BINARY_DIR}/faults_report.jsonl --methods ${CMAKE_BINARY_DIR}/python)
    set_tests_properties(faults_methods PROPERTIES COST 100 TIMEOUT 900
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
  endif()
  foreach(c IN LISTS KTC_FAULT_CASES)
    add_test(NAME faults_${c}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/faults/run_faults.py ${KTC_FAULT_APPS}
                     --report ${CMAKE_BINARY_DIR}/faults_report.jsonl ${CMAKE_CURRENT_SOURCE_DIR}/faults/${c}.json)
    set_tests_properties(faults_${c} PROPERTIES COST 300 TIMEOUT 900
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
  endforeach()
endif()

# Every potential of the catalogue on the dilute-theory apps' defaults (tests/defaults, issue 21):
# exit 0 or the documented refusal. Bird, EOS and MD run by hand (run_defaults.py --app ... for
# them: their reduced runs cost 1 … 3 s each, too much for 20 potentials in the suite). Release
# only: exit statuses on valid defaults; the sanitizers see these paths in the fault suite (34 s there).
if(KTC_BUILD_APPS AND NOT KTC_SANITIZE)
  add_test(NAME app_defaults_catalogue
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/defaults/run_defaults.py
                   --app ktc-scatter=$<TARGET_FILE:ktc-scatter> --app ktc-viscosity=$<TARGET_FILE:ktc-viscosity>
                   --app ktc-virial=$<TARGET_FILE:ktc-virial>)
  set_tests_properties(app_defaults_catalogue PROPERTIES COST 60 TIMEOUT 600)
  # The README's examples are what the apps print (scripts/readme_examples.py --check: every
  # "$ ktc-..." command of its code blocks run afresh, the difference printed; ~20 s in all, each
  # example shortened to a few seconds). Release only: the sanitizer build prints the same digits.
  add_test(NAME readme_examples
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/readme_examples.py --check
                   --apps $<TARGET_FILE_DIR:ktc-viscosity> --readme ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(readme_examples PROPERTIES COST 60 TIMEOUT 600)
endif()

# OpenFOAM as the client of ktc-export (tests/openfoam, docs/openfoam.md): its rhoPimpleFoam reads
# the exported transport dictionaries and its mu, kappa must be ktc's within the stated fit error.
# Release only (the sanitizers see ktc-export in its own tests); skipped (exit 77, with a message)
# where OpenFOAM is not installed.
if(KTC_BUILD_APPS AND NOT KTC_SANITIZE)
  add_test(NAME openfoam_client
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/run_openfoam.py
                   --export $<TARGET_FILE:ktc-export> --viscosity $<TARGET_FILE:ktc-viscosity>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/openfoam_client)
  set_tests_properties(openfoam_client PROPERTIES SKIP_RETURN_CODE 77 COST 100 TIMEOUT 300)
endif()

# The Python package (lib/python): pytest against the apps of this build tree (docs/python.md).
if(KTC_PYTHON AND KTC_BUILD_APPS)
  add_test(NAME python_package
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_package PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KTC_BUILD_DIR=${CMAKE_BINARY_DIR}"
                       COST 1000)  # the longest single test: scheduled first, not last
  # The exports read back by their consumers' grammar and evaluation rules (docs/exports.md).
  add_test(NAME export_consumers
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/exports)
  set_tests_properties(export_consumers PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KTC_BUILD_DIR=${CMAKE_BINARY_DIR}"
                       COST 200)
  # The noble gases exported on ktc-export's defaults, 200-2000 K in SI (issue 31): helium and argon,
  # the two that failed (a sub-step's status on every value; a units trap in the table), in the
  # Release suite (~25 s of CPU each: Lennard-Jones at the converged order); the whole grid, five
  # gases and two formats, is `tests/exports/noble_gases.py --app build/apps/ktc-export` (docs/exports.md).
  if(NOT KTC_SANITIZE)
    add_test(NAME export_noble_gases
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exports/noble_gases.py
                     --app $<TARGET_FILE:ktc-export> --gases He,Ar --formats openfoam-polynomial)
    set_tests_properties(export_noble_gases PROPERTIES COST 500 TIMEOUT 900)
  endif()
  # Golden outputs (issue 32: moving code changes no number): a fixed set of app and Python calls,
  # every app and subcommand, CSV at full precision (tests/golden/cases.txt; ~15 s). Release only.
  if(NOT KTC_SANITIZE)
    add_test(NAME golden_outputs
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/golden_outputs.py --check
                     --apps $<TARGET_FILE_DIR:ktc-viscosity> --python ${CMAKE_BINARY_DIR}/python)
    set_tests_properties(golden_outputs PROPERTIES COST 100 TIMEOUT 600)
    # The page that follows from the methods' descriptions: docs/method_reference.md, rewritten by
    # scripts/method_docs.py.
    add_test(NAME method_docs
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/method_docs.py --check --python ${CMAKE_BINARY_DIR}/python)
  endif()
  # PySPH as the client (docs/sph.md): its accelerations are the pair forces of phi = 2Km^2 W from
  # ktc's kernel, its shear-wave eta ktc's Green-Kubo eta. Skipped, with a warning, without PySPH.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pysph" RESULT_VARIABLE ktc_pysph_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(ktc_pysph_missing)
    message(STATUS "ktc: WARNING: `import pysph` fails under ${Python3_EXECUTABLE}: the test pysph_client will be skipped (install python3-pysph, scripts/install-deps.sh)")
  endif()
  add_test(NAME pysph_client COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pysph_client.py)
  set_tests_properties(pysph_client PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;KTC_BUILD_DIR=${CMAKE_BINARY_DIR};OMP_NUM_THREADS=1"
                       SKIP_RETURN_CODE 77 TIMEOUT 300 COST 500)
endif()

# A downstream project finds the installed package with find_package(ktc) and links ktc::ktc.
# (Not in the sanitizer build: the downstream project is built without -fsanitize.)
if(NOT KTC_SANITIZE)
add_test(NAME downstream_find_package
         COMMAND ${CMAKE_COMMAND}
                 -DKTC_BUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 600)
endif()
