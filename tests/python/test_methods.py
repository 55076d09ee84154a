"""Methods described once (ktc/core/method.hpp): the app's options and columns, Python's keywords,
defaults and result keys all follow from the library's description (issue 32)."""
import inspect
import os
import subprocess
import warnings

import ktc
from ktc import _ktc

APPS = os.path.join(os.environ.get("KTC_BUILD_DIR", "build"), "apps")


def test_green_kubo_python_follows_the_description():
    m = _ktc.methods()["green_kubo"]
    columns = [c["name"] for c in m["columns"]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ktc.ConvergenceWarning)  # a short run: inaccurate
        r = ktc.green_kubo(ktc.potential("lucy"), 4.0, 1.0, N=64, steps=400, t_max=0.2, runs=1, blocks=2)
    assert sorted(r.to_dict()) == sorted(columns)
    sig = inspect.signature(ktc.green_kubo).parameters
    for o in m["options"]:
        assert o["key"] in sig, o["key"]
        assert sig[o["key"]].default == o["default"], o["key"]


def test_green_kubo_app_follows_the_description():
    m = _ktc.methods()["green_kubo"]
    out = subprocess.run([os.path.join(APPS, "ktc-md-transport"), "green-kubo", "--help"], capture_output=True, text=True).stdout
    for o in m["options"]:  # the library's spelling: --key, a flag on by default --no-key
        assert o["app_option"] == ("--no-" if o["kind"] == "flag" and o["default"] else "--") + o["key"].replace("_", "-")
        assert o["app_option"] in out, o["key"]
    csv = subprocess.run([os.path.join(APPS, "ktc-md-transport"), "green-kubo", "--N", "64", "--steps", "400", "--t-max", "0.2",
                          "--runs", "1", "--blocks", "2", "--format", "csv"], capture_output=True, text=True).stdout
    header = [line for line in csv.splitlines() if not line.startswith("#")][0].split(",")
    assert header == ["rho", "T"] + [c["name"] for c in m["columns"]]
