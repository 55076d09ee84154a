#!/bin/sh
# Parallel runs where one fails (Green–Kubo's runs; a set of rates or state points, each on its own
# seed): run 0 (seed 1: velocity seed 2 in its deck) exits 1 at once, every other run hangs. The
# hanging ones must be stopped as soon as run 0 has failed.
. "${0%/*}/common.sh"
if grep -q "^velocity all create [^ ]* 2 dist" in.ktc; then
  echo "ERROR: run 0 fails (first_fails.sh)" > log.lammps
  exit 1
fi
record_pid
exec sleep 1000
