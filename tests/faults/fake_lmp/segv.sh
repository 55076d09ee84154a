#!/bin/sh
# A LAMMPS that crashes (killed by SIGSEGV) after writing its output.
. "${0%/*}/common.sh"
play_back
kill -SEGV $$
