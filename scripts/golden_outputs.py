#!/usr/bin/env python3
"""Golden outputs: a fixed set of app and Python calls (tests/golden/cases.txt) and what they
printed (tests/golden/NAME.out), so that moving code (issue 32) is seen to change no number.

    scripts/golden_outputs.py [--apps build/apps] [--python build/python]          # rewrite
    scripts/golden_outputs.py --check [--apps build/apps] [--python build/python]  # ctest golden_outputs

An app case keeps its stdout (CSV at full precision) and its exit status; a Python case the
expression's value: a ktc.Result as its columns (every float with repr's 17 digits), anything
else with repr. --check writes nothing, prints each difference and exits 1 when there is one.
The outputs do not depend on the thread count (ktc's results are bit-for-bit independent of it).
"""
import argparse
import difflib
import json
import os
import shlex
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = os.path.join(ROOT, "tests", "golden", "cases.txt")
PY_RUNNER = r"""
import json, sys
import numpy as np
import ktc
value = eval(sys.argv[1])
if hasattr(value, "to_dict"):
    value = {k: (np.asarray(v).tolist()) for k, v in value.to_dict().items()}
    print(json.dumps(value, indent=0, sort_keys=True))
else:
    print(repr(value))
"""


def cases():
    """[(name, kind, text)] from cases.txt; kind is 'app' or 'python'."""
    out = []
    with open(CASES, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            name, _, rest = line.partition(": ")
            if rest.startswith("python: "):
                out.append((name, "python", rest[len("python: "):]))
            else:
                out.append((name, "app", rest))
    return out


def run(kind, text, apps, python_path):
    """What the case prints, with its exit status on the last line."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if kind == "app":
        argv = shlex.split(text.replace(";", "\\;"))
        argv[0] = os.path.join(apps, argv[0])
    else:
        env["PYTHONPATH"] = python_path + os.pathsep + env.get("PYTHONPATH", "")
        argv = [sys.executable, "-c", PY_RUNNER, text]
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, text=True, timeout=300)
    if kind == "python" and p.returncode != 0:
        sys.stderr.write(p.stderr)
    # The app's own path (an export's "command:" line) is the build's: written as APPS/
    return p.stdout.replace(apps + os.sep, "APPS/") + f"# exit {p.returncode}\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--apps", default=os.path.join(ROOT, "build", "apps"))
    ap.add_argument("--python", default=os.path.join(ROOT, "build", "python"))
    a = ap.parse_args()
    differ = 0
    for name, kind, text in cases():
        start = time.time()
        got = run(kind, text, os.path.abspath(a.apps), os.path.abspath(a.python))
        sys.stderr.write(f"{name}: {time.time() - start:.1f} s\n")
        path = os.path.join(ROOT, "tests", "golden", name + ".out")
        if not a.check:
            with open(path, "w", encoding="utf-8") as f:
                f.write(got)
            continue
        want = open(path, encoding="utf-8").read() if os.path.exists(path) else ""
        if got != want:
            differ += 1
            sys.stdout.writelines(difflib.unified_diff(want.splitlines(True), got.splitlines(True), path, "fresh run"))
    if a.check:
        print(f"golden outputs: {differ} of {len(cases())} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
