# Sourced by the fake lmp programs (tests/test_lammps_faults.cpp, tests/faults/lammps.json).
# A fake is started as LAMMPS is: `fake -in in.ktc -log log.lammps -screen none` in ktc's work
# directory. It tells the method from the deck and can play back a real LAMMPS run of it
# (recorded/METHOD: Debian's lmp on the deck recorded/METHOD/deck.in; see recorded/README).
here=${0%/*}

# green-kubo, shear or heat, from the fixes in the deck (read by the shell itself: no process).
method=shear
while IFS= read -r line; do
  case $line in
    *ave/correlate*) method=green-kubo ;;
    *thermal/conductivity*) method=heat ;;
  esac
done < in.ktc

# The output files of the recorded run into the work directory, as if LAMMPS had written them.
play_back() {
  cp "$here/recorded/$method/"*.dat "$here/recorded/$method/log.lammps" .
}

# The windowed or averaged output a fault is put into, per method.
case $method in
  green-kubo) damaged_file=corr.dat ;;
  heat) damaged_file=profile.dat ;;
  shear) damaged_file=shear.dat ;;
esac

# The pid of this process (or of $1) appended to $KTC_FAKE_PIDS, for a test to check it is gone.
record_pid() {
  echo "${1:-$$}" >> "${KTC_FAKE_PIDS:-/dev/null}"
}
