#!/bin/sh
# A LAMMPS that never finishes.
. "${0%/*}/common.sh"
record_pid
exec sleep 1000
