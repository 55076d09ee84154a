#!/bin/sh
# A LAMMPS that ignores SIGTERM, with a child that ignores it too: only SIGKILL stops them.
. "${0%/*}/common.sh"
trap '' TERM
sleep 1000 &
record_pid $!
record_pid
while :; do wait; done
