// The LAMMPS engine under faults: fake `lmp` programs that fail, hang, write nothing, write
// truncated or garbage output (ktc/lammps.hpp; docs/faults.md).
#include <catch2/catch.hpp>
