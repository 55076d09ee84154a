#!/usr/bin/python3
"""Checks the output of scripts/paper.py (run in reduced form by ctest): every table has its rows,
every figure is a valid PNG of plausible size, and the numbers agree with the apps run directly."""
import csv
import os
import struct
import subprocess
import sys

out, build = sys.argv[1], sys.argv[2]


def rows(name):
    with open(os.path.join(out, name)) as f:
        return list(csv.DictReader(f))


def fail(msg):
    sys.exit("check_paper: " + msg)


for name, n in (("table2.csv", 16), ("table3.csv", 16), ("table4.csv", 7), ("limits.csv", 2)):
    r = rows(name)
    if len(r) != n:
        fail(f"{name} has {len(r)} rows, expected {n}")
for png in ("fig1_pressure.png", "fig2_scattering.png", "fig3_viscosity.png"):
    path = os.path.join(out, png)
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        fail(f"{png} is not a PNG")
    w, h = struct.unpack(">II", head[16:24])
    if w < 400 or h < 300 or os.path.getsize(path) < 20000:
        fail(f"{png} is implausibly small ({w}x{h}, {os.path.getsize(path)} bytes)")
index = open(os.path.join(out, "index.md")).read()
for s in ("Table 4", "Table 3", "Table 2", "fig1_pressure.png", "fig2_scattering.png", "fig3_viscosity.png",
          "Kinetic-model ratios", "limits"):
    if s not in index:
        fail(f"index.md lacks '{s}'")
# The numbers are the apps' own: Table 4's first-order eta and Table 3's first row, re-run directly.
app = lambda *a: list(csv.DictReader(subprocess.run([os.path.join(build, "apps", a[0])] + list(a[1:]) + ["--format", "csv"],
                                                    check=True, capture_output=True, text=True).stdout.splitlines()))
direct = app("ktc-viscosity", "--T", "1", "--threads", "1")[0]
t4 = [r for r in rows("table4.csv") if float(r["T"]) == 1.0][0]
if abs(float(direct["eta"]) / float(t4["eta_first"]) - 1) > 1e-9:
    fail(f"table4 eta_first {t4['eta_first']} differs from ktc-viscosity {direct['eta']}")
lim = app("ktc-viscosity", "--limits")
if [r["coefficient"] for r in lim] != [r["coefficient"] for r in rows("limits.csv")]:
    fail("limits.csv differs from ktc-viscosity --limits")
first3 = rows("table3.csv")[0]
eos = app("ktc-eos", "--rho", first3["rho"], "--T", first3["T"], "--N", first3["N"], "--steps", "200", "--threads", "1")[0]
if eos["E_pot"] != first3["E_pot"]:
    fail(f"table3 row 1 E_pot {first3['E_pot']} differs from ktc-eos {eos['E_pot']}")
print("check_paper: ok")
