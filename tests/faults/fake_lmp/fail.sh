#!/bin/sh
# A LAMMPS that stops on an error: LAMMPS' ERROR line in its log, exit status 1.
echo "LAMMPS (fake)" > log.lammps
echo "ERROR: Unknown pair style table/fake (fail.sh)" >> log.lammps
exit 1
