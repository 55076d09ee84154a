"""What every app prints, decided once in apps/support (docs/apps.md, "Threads", "Choosing
columns"): one --threads default, the library's (ktc::default_threads, Python's threads=None), and
--columns with the row's keys and status always kept."""
import csv
import io
import os
import subprocess

import pytest

import ktc

BUILD = os.environ.get("KTC_BUILD_DIR", "build")

# Each app (with its subcommands) and a cheap valid run.
RUNS = {
    ("ktc-viscosity",): ["--T", "1", "--rtol", "1e-6"],
    ("ktc-virial",): ["--T", "1", "--rtol", "1e-6"],
    ("ktc-bird", "equilibrium"): ["--T", "1", "--N", "500", "--collisions", "2000"],
    ("ktc-eos",): ["--rho", "1", "--T", "1", "--N", "64", "--steps", "100"],
    ("ktc-md-transport", "green-kubo"): ["--N", "64", "--steps", "400", "--t-max", "0.5", "--quiet"],
    ("ktc-md-transport", "binary"): ["--species", "A=lucy", "--species", "B=lucy:h=1.5", "--rule", "mean-range",
                                     "--N", "64", "--steps", "400", "--t-max", "0.5", "--quiet"],
    ("ktc-mixture",): ["--species", "A=hard-disk", "--species", "B=hard-disk:sigma=2;m=3", "--rule",
                       "lorentz-berthelot", "--T", "1"],
    ("ktc-export", "openfoam-polynomial"): ["--T", "log:0.5:2:9", "--rtol", "1e-6", "--order", "1", "--fit-tol", "0.05"],
}


def run(app, *args):
    return subprocess.run([os.path.join(BUILD, "apps", app[0]), *app[1:], *args], capture_output=True, text=True)


def threads_help(app):
    """The --threads line of the subcommand's help, else of the app's (where the option is the app's)."""
    for where in (app, app[:1]):
        lines = [ln.strip() for ln in run(where, "--help").stdout.splitlines() if ln.strip().startswith("--threads")]
        if lines:
            assert len(lines) == 1, (where, lines)
            return lines[0]
    raise AssertionError(f"{app}: no --threads")


def test_every_app_has_the_one_threads_default():
    helps = {app: threads_help(app) for app in RUNS}
    assert len(set(helps.values())) == 1, helps  # ktc-mixture said "(default 1)", the others "all cores"
    assert "default: all cores" in next(iter(helps.values()))
    assert 1 <= ktc._ktc.default_threads() <= 1024
    assert ktc._arguments._DEFAULT_THREADS == ktc._ktc.default_threads()


@pytest.mark.parametrize("app", [a for a in RUNS if a[0] != "ktc-export"])
def test_columns_keeps_the_keys_and_the_status(app):
    full = run(app, *RUNS[app], "--threads", "1", "--format", "csv")
    assert full.returncode in (0, 3), full.stderr
    header = full.stdout.splitlines()[0].split(",")
    wanted = [c for c in header if c.endswith("_error")][:2][::-1]  # two value columns, in reverse order
    chosen = run(app, *RUNS[app], "--threads", "1", "--format", "csv", "--columns", ",".join(wanted))
    assert chosen.returncode == full.returncode, chosen.stderr
    got = chosen.stdout.splitlines()[0].split(",")
    keys = got[:len(got) - len(wanted) - 1]
    assert got[len(keys):] == wanted + ["status"]
    assert keys and all(k in header for k in keys)  # the row's keys, first
    rows, full_rows = list(csv.DictReader(io.StringIO(chosen.stdout))), list(csv.DictReader(io.StringIO(full.stdout)))
    assert [{k: r[k] for k in got} for r in full_rows] == rows  # the same digits as the whole table
    bad = run(app, *RUNS[app], "--threads", "1", "--columns", wanted[0] + "x")
    assert bad.returncode == 2 and bad.stdout == ""
    assert f'did you mean "{wanted[0]}"' in bad.stderr and "its columns: " in bad.stderr


def test_columns_of_the_export_report(tmp_path):
    app = ("ktc-export", "openfoam-polynomial")
    p = run(app, *RUNS[app], "--output", str(tmp_path / "f"), "--columns", "max_rel_error,form", "--format", "csv")
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines()[0] == "quantity,max_rel_error,form"
    bad = tmp_path / "g"
    p = run(app, *RUNS[app], "--output", str(bad), "--columns", "max_rel_eror")
    assert p.returncode == 2 and not bad.exists()  # refused before anything is computed or written
