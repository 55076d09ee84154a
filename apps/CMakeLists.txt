# Under the sanitizers the apps' own code (argument parsing, output: CLI11 instantiated in each
# translation unit, 17-22 s each at -O1) is compiled at -O0, still instrumented (13 s); their
# computations are the library's, which keeps the build's -O1.
if(KTC_SANITIZE)
  add_compile_options(-O0)
endif()
# Shared app plumbing: list parsing, output formats, error handling (not installed).
add_library(ktc_app_support STATIC support/app_support.cpp support/app_run.cpp support/common_options.cpp support/table_output.cpp support/columns.cpp support/default_units.cpp support/parallel_rows.cpp support/progress.cpp
            support/method_options.cpp support/suggest_options.cpp support/temperatures.cpp support/threads.cpp)
target_include_directories(ktc_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ktc_app_support PUBLIC ktc::ktc CLI11::CLI11 fmt::fmt)
ktc_set_warnings(ktc_app_support)
# The support library and ktc-md-transport are split by concern into several files, each of which
# instantiates CLI11 (13-22 s a file under the sanitizers): compiled as one unity file each, the
# split costs no build time.
set_target_properties(ktc_app_support PROPERTIES UNITY_BUILD ON)

add_executable(ktc-scatter ktc_scatter.cpp)
target_link_libraries(ktc-scatter PRIVATE ktc_app_support)
ktc_set_warnings(ktc-scatter)

install(TARGETS ktc-scatter RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-viscosity ktc_viscosity.cpp)
target_link_libraries(ktc-viscosity PRIVATE ktc_app_support)
ktc_set_warnings(ktc-viscosity)
install(TARGETS ktc-viscosity RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-virial ktc_virial.cpp)
target_link_libraries(ktc-virial PRIVATE ktc_app_support)
ktc_set_warnings(ktc-virial)
install(TARGETS ktc-virial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-bird ktc_bird.cpp)
target_link_libraries(ktc-bird PRIVATE ktc_app_support)
ktc_set_warnings(ktc-bird)
install(TARGETS ktc-bird RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-eos ktc_eos.cpp)
target_link_libraries(ktc-eos PRIVATE ktc_app_support)
ktc_set_warnings(ktc-eos)
install(TARGETS ktc-eos RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-md-transport ktc_md_transport.cpp md_transport/md_options.cpp md_transport/side_outputs.cpp
               md_transport/shear.cpp md_transport/binary.cpp)
target_include_directories(ktc-md-transport PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/md_transport)
target_link_libraries(ktc-md-transport PRIVATE ktc_app_support)
ktc_set_warnings(ktc-md-transport)
set_target_properties(ktc-md-transport PROPERTIES UNITY_BUILD ON)
install(TARGETS ktc-md-transport RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-mixture ktc_mixture.cpp ktc_mixture_enskog.cpp)
target_link_libraries(ktc-mixture PRIVATE ktc_app_support)
ktc_set_warnings(ktc-mixture)
install(TARGETS ktc-mixture RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ktc-export ktc_export.cpp)
target_link_libraries(ktc-export PRIVATE ktc_app_support)
ktc_set_warnings(ktc-export)
install(TARGETS ktc-export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
