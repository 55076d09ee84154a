#!/usr/bin/env python3
"""The noble gases as Lennard-Jones fluids, exported on ktc-export's defaults over 200-2000 K in SI
(issue 31): every gas, every format that carries transport coefficients, must write its file
(exit 0) — the defaults work for the catalogue's commonest use. data/noble_gases_lj.csv holds the
parameters. Prints one line per run: gas, format, exit status, seconds, the fit errors.

    noble_gases.py --app build/apps/ktc-export [--formats openfoam-polynomial,cantera] [--gases He,Ar]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

K_B = 1.380649e-23
U = 1.66053906660e-27
HERE = os.path.dirname(os.path.abspath(__file__))


def gases(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(rows))


def run(app, gas, fmt, out):
    sigma = float(gas["sigma_angstrom"]) * 1e-10
    eps = float(gas["eps_over_k_kelvin"]) * K_B
    m = float(gas["mass_u"]) * U
    args = [app, fmt, "--potential", f"lj:sigma={sigma!r},eps={eps!r}", "--m", repr(m), "--units", "si",
            "--T", "log:200:2000:20", "--name", gas["name"], "--output", os.path.join(out, gas["name"] + "." + fmt), "--quiet"]
    t0 = time.time()
    p = subprocess.run(args, capture_output=True, text=True, timeout=900)
    return p, time.time() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--app", required=True)
    ap.add_argument("--formats", default="openfoam-polynomial,cantera")
    ap.add_argument("--gases", default="")
    a = ap.parse_args()
    rows = gases(os.path.join(HERE, "..", "..", "data", "noble_gases_lj.csv"))
    if a.gases:
        rows = [g for g in rows if g["name"] in a.gases.split(",")]
    failed = 0
    with tempfile.TemporaryDirectory() as out:
        for g in rows:
            for fmt in a.formats.split(","):
                p, dt = run(a.app, g, fmt, out)
                errors = [w[3] for w in map(str.split, p.stdout.splitlines()) if len(w) > 3 and w[0] != "quantity" and not w[0].startswith("#")]
                print(f"{g['name']:3s} {fmt:20s} exit {p.returncode}  {dt:6.1f} s  fit errors {' '.join(errors)}", flush=True)
                if p.returncode != 0:
                    failed += 1
                    print("   " + p.stderr.strip().replace("\n", "\n   "))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
