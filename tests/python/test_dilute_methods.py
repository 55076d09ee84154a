"""The dilute single-species methods described once (ktc/dilute/dilute_methods.hpp): Python's
keywords, defaults and result keys and the apps' headers follow the library's descriptions."""
import inspect
import os
import subprocess

import pytest

import ktc
from ktc import _ktc

APPS = os.path.join(os.environ.get("KTC_BUILD_DIR", "build"), "apps")
LUCY = ktc.potential("lucy")
CALLS = {
    "deflection": lambda: ktc.deflection(LUCY, 1.0, [0.25, 0.5]),
    "cross_section": lambda: ktc.cross_section(LUCY, [1.0], rtol=1e-8),
    "omega": lambda: ktc.omega(LUCY, [1.0], rtol=1e-8),
    "transport": lambda: ktc.transport(LUCY, [1.0], rtol=1e-7),
    "virial": lambda: ktc.virial(LUCY, [1.0], rtol=1e-8),
}


def columns(name):
    return [c["name"] for c in _ktc.methods()[name]["columns"]]


@pytest.mark.parametrize("name", sorted(CALLS))
def test_python_follows_the_description(name):
    m = _ktc.methods()[name]
    assert not m["state_point"]
    assert sorted(k for k in CALLS[name]().to_dict() if k != "ok") == sorted(columns(name))
    sig = inspect.signature(getattr(ktc, name)).parameters
    for o in m["options"]:
        assert o["key"] in sig, o["key"]
        assert sig[o["key"]].default == o["default"] == _ktc.defaults()[name][o["key"]], o["key"]


def test_an_option_reaches_the_library():
    """A keyword the description names changes the computation (the compiled layer reads it by key)."""
    loose, tight = (ktc.cross_section(LUCY, 1.0, rtol=t) for t in (1e-3, 1e-12))
    assert loose.Q_error > 100 * tight.Q_error


def header(argv):
    out = subprocess.run([os.path.join(APPS, argv[0])] + argv[1:] + ["--format", "csv"], capture_output=True, text=True,
                         check=True).stdout
    return [line for line in out.splitlines() if not line.startswith("#")][0].split(",")


def test_apps_print_the_descriptions_columns():
    assert header(["ktc-scatter", "--E", "1", "--b", "0.5"]) == ["E", "b"] + columns("deflection")
    assert header(["ktc-virial", "--T", "1"]) == ["T"] + columns("virial") + ["evaluations"]
    transport = columns("transport")
    at = transport.index("evaluations")  # the app's cross-section table work before it
    assert header(["ktc-viscosity", "--potential", "lj", "--dim", "3", "--T", "1", "--rtol", "1e-6"]) == \
        transport[:at] + ["cross_sections", "chi_evaluations"] + transport[at:]
