"""Bird's two estimators described once (ktc/bird/bird_method.hpp): ktc.bird_equilibrium's and
ktc.bird_shear's keywords, defaults and result keys, and ktc-bird's options, follow the library's
descriptions, each estimator with its own defaults."""
import inspect
import os
import subprocess
import warnings

import pytest

import ktc
from ktc import _ktc

APPS = os.path.join(os.environ.get("KTC_BUILD_DIR", "build"), "apps")
DISK = ktc.potential("hard-disk")  # closed-form chi: no table to build


def quiet(f):
    """f's call without the ConvergenceWarning of a run this short."""
    def call(**kw):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ktc.ConvergenceWarning)
            return f(**kw)
    return call


CALLS = {
    "bird_equilibrium": quiet(lambda **kw: ktc.bird_equilibrium(DISK, [1.0], particles=200, collisions=2000, threads=1, **kw)),
    "bird_shear": quiet(lambda **kw: ktc.bird_shear(DISK, [1.0], 0.05, particles=200, collisions=2000, threads=1, **kw)),
}
SUBCOMMAND = {"bird_equilibrium": "equilibrium", "bird_shear": "shear"}


def help_text(*argv):
    return subprocess.run([os.path.join(APPS, "ktc-bird"), *argv, "--help"], capture_output=True, text=True).stdout


@pytest.mark.parametrize("name", sorted(CALLS))
def test_python_follows_the_description(name):
    m = _ktc.methods()[name]
    assert not m["state_point"]
    sig = inspect.signature(getattr(ktc, name)).parameters
    for o in m["options"]:
        assert o["key"] in sig, o["key"]
        assert sig[o["key"]].default == o["default"] == _ktc.defaults()[name][o["key"]], o["key"]
    assert sorted(_ktc.defaults()[name]) == sorted(o["key"] for o in m["options"])
    assert sorted(k for k in CALLS[name]().to_dict() if k != "ok") == sorted(c["name"] for c in m["columns"])


def test_each_estimator_has_its_own_defaults():
    eq, sh = ({o["key"]: o["default"] for o in _ktc.methods()[n]["options"]} for n in ("bird_equilibrium", "bird_shear"))
    assert sh["particles"] < eq["particles"] and sh["collisions"] > eq["collisions"]
    assert all(sh[k] == eq[k] for k in ("seed", "m", "k_B", "rtol"))


@pytest.mark.parametrize("name", sorted(CALLS))
def test_a_keyword_reaches_the_library(name):
    assert CALLS[name](seed=1).eta[0] != CALLS[name](seed=2).eta[0]


@pytest.mark.parametrize("name", sorted(CALLS))
def test_the_app_takes_the_described_options(name):
    """Each subcommand its own options with its own defaults; the common ones once, on ktc-bird."""
    sub, common = help_text(SUBCOMMAND[name]), help_text()
    for o in _ktc.methods()[name]["options"]:
        assert o["app_option"] in (common if o["common"] else sub), o["key"]
        if not o["common"]:
            default = f"{o['default']:g}" if isinstance(o["default"], float) else str(o["default"])
            assert f"(default {default})" in " ".join(sub.split()), o["key"]
