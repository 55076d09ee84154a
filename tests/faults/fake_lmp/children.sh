#!/bin/sh
# A LAMMPS that starts a child and hangs waiting for it: stopping it must stop both.
. "${0%/*}/common.sh"
sleep 1000 &
record_pid $!
record_pid
wait
