#!/bin/sh
# A LAMMPS that works: plays back a recorded real run of the method's deck and exits 0.
. "${0%/*}/common.sh"
play_back
