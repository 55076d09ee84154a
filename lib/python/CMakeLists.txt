# The Python package `ktc` (docs/python.md): the compiled module _ktc (pybind11) and the pure-Python
# layer ktc/__init__.py, assembled in ${CMAKE_BINARY_DIR}/python/ktc so that the tests import it from
# the build tree (PYTHONPATH=${CMAKE_BINARY_DIR}/python), and installed to
# <prefix>/lib/python3.X/dist-packages/ktc — on Debian's python3 path for the default prefix
# /usr/local — or to KTC_PYTHON_INSTALL_DIR (relative to the prefix, so --prefix is honoured).
# Link-time optimisation by CMake's IPO (GCC: -flto=auto), not pybind11's plain -flto, which GCC's
# lto-wrapper ran serially with a warning on every build ("using serial compilation of 8 LTRANS
# jobs"): pybind11_add_module leaves LTO alone when CMAKE_INTERPROCEDURAL_OPTIMIZATION is defined.
include(CheckIPOSupported)
check_ipo_supported(RESULT KTC_PYTHON_IPO LANGUAGES CXX)
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_ktc ktc_python.cpp ktc_md.cpp ktc_defaults.cpp ktc_mixture.cpp ktc_export.cpp ktc_sph.cpp)
if(KTC_PYTHON_IPO)
  set_target_properties(_ktc PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON INTERPROCEDURAL_OPTIMIZATION_MINSIZEREL ON)
endif()
target_link_libraries(_ktc PRIVATE ktc::ktc)
# Not a unity build: one translation unit of the six binding sources made the sanitizer build
# 47 s slower in CI (it compiles alone at the end, one core idle), the Release build 10 s faster.
set_target_properties(_ktc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/ktc)
# The package's Python files: __init__.py (the public names) and its private modules.
set(KTC_PYTHON_FILES ktc/__init__.py ktc/_arguments.py ktc/_results.py ktc/_dilute.py ktc/_mixtures.py ktc/_md.py ktc/_export.py ktc/_sph.py)
foreach(f IN LISTS KTC_PYTHON_FILES)
  configure_file(${f} ${CMAKE_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

set(KTC_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
    "where cmake --install puts the Python package ktc (relative to the prefix)")
install(TARGETS _ktc LIBRARY DESTINATION ${KTC_PYTHON_INSTALL_DIR}/ktc)
install(FILES ${KTC_PYTHON_FILES} DESTINATION ${KTC_PYTHON_INSTALL_DIR}/ktc)
