#!/bin/sh
# Parallel Green–Kubo runs where one fails: run 0 (velocity seed 2 in its deck) exits 1 at once,
# every other run hangs. The hanging ones must be stopped as soon as run 0 has failed.
. "${0%/*}/common.sh"
if grep -q "^velocity all create [^ ]* 2 dist" in.ktc; then
  echo "ERROR: run 0 fails (first_fails.sh)" > log.lammps
  exit 1
fi
record_pid
exec sleep 1000
