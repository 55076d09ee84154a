#!/bin/sh
# A program that exits 0 and writes nothing (not LAMMPS at all).
exit 0
