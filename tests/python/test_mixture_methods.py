"""The mixtures' and the exports' descriptions (ktc/mixture/mixture_method.hpp,
ktc/dense/enskog_mixture_method.hpp, ktc/export/export_method.hpp): Python's keywords, defaults and
result keys and the apps' options and columns follow from them; a templated column (x_NAME,
nD_A_B) stands for one per species or pair."""
import inspect
import os
import subprocess
import warnings

import ktc
from ktc import _ktc

APPS = os.path.join(os.environ.get("KTC_BUILD_DIR", "build"), "apps")
NAMES = ["A", "B"]


def expand(column, names):
    """The names a described column stands for among `names` (as ktc::span_indices, column_name)."""
    span, tmpl = column["span"], column["name"]
    if span == "one":
        return [tmpl]
    if span == "species":
        return [tmpl.replace("NAME", a) for a in names]
    pairs = {"pairs": [(a, b) for i, a in enumerate(names) for b in names[i + 1:]],
             "ordered_pairs": [(a, b) for a in names for b in names if a != b],
             "all_pairs": [(a, b) for i, a in enumerate(names) for b in names[i:]],
             "binary": [tuple(names)] if len(names) == 2 else []}[span]
    return [tmpl.replace("A_B", f"{a}_{b}") for a, b in pairs]


def row(columns, names):
    """Every name of a row in order: each column with those beside it, at each species or pair in turn."""
    groups = []
    for c in columns:
        if c["beside"] and groups:
            groups[-1].append(c)
        else:
            groups.append([c])
    out = []
    for g in groups:
        for k in range(len(expand(g[0], names))):
            out += [expand(c, names)[k] for c in g]
    return out


def test_python_defaults_and_keywords_are_the_descriptions():
    methods, defaults = _ktc.methods(), _ktc.defaults()
    for name in ("mixture_transport", "enskog_mixture_transport", "export"):
        sig = inspect.signature(getattr(ktc, name)).parameters
        for o in methods[name]["options"]:
            assert o["key"] in sig, (name, o["key"])
            assert sig[o["key"]].default == o["default"] == defaults[name][o["key"]], (name, o["key"])
    # the order is written by hand (converged is no option kind); its default still the library's
    assert defaults["mixture_transport"]["order"] == inspect.signature(ktc.mixture_transport).parameters["order"].default
    assert defaults["export"]["order"] == 0


def test_mixture_transport_python_keys_are_the_templates():
    m = _ktc.methods()["mixture_transport"]
    mix = ktc.mixture(["A=hard-disk", "B=hard-disk:sigma=2;m=3"], rule="lorentz-berthelot")
    r = ktc.mixture_transport(mix, 1.0, [0.5, 0.5], order=2, p=1.0)
    expected = {n for c in m["columns"] for n in expand(c, NAMES)}
    assert set(r.to_dict()) == expected | {"T"}


def test_mixture_app_columns_are_the_templates():
    m = _ktc.methods()["mixture_transport"]
    csv = subprocess.run([os.path.join(APPS, "ktc-mixture"), "--species", "A=hard-disk", "--species", "B=hard-disk:sigma=2;m=3",
                          "--rule", "lorentz-berthelot", "--T", "1", "--format", "csv"], capture_output=True, text=True).stdout
    header = [line for line in csv.splitlines() if not line.startswith("#")][0].split(",")
    shown = [c for c in m["columns"] if not c["name"].startswith("D_A_B")]  # D_A_B: with --p
    assert header == ["T"] + row(shown, NAMES)
    out = subprocess.run([os.path.join(APPS, "ktc-mixture"), "--help"], capture_output=True, text=True).stdout
    for o in m["options"]:
        assert o["app_option"] in out, o["key"]


def test_enskog_app_columns_are_the_templates():
    m = _ktc.methods()["enskog_mixture_transport"]
    csv = subprocess.run([os.path.join(APPS, "ktc-mixture"), "--enskog", "--species", "A=hard-disk", "--species",
                          "B=hard-disk:sigma=1.5;m=2", "--density", "0.2", "--T", "1", "--format", "csv"],
                         capture_output=True, text=True).stdout
    header = [line for line in csv.splitlines() if not line.startswith("#")][0].split(",")
    assert header == ["T", "n", "x_A", "x_B"] + row(m["columns"], NAMES)


def test_export_app_options_and_report_are_the_descriptions(tmp_path):
    m = _ktc.methods()["export"]
    out = subprocess.run([os.path.join(APPS, "ktc-export"), "--help"], capture_output=True, text=True).stdout
    for o in m["options"]:
        assert o["app_option"] in out, o["key"]
    csv = subprocess.run([os.path.join(APPS, "ktc-export"), "openfoam-polynomial", "--potential", "lucy", "--T", "1:4:8",
                          "--output", str(tmp_path / "f"), "--format", "csv"], capture_output=True, text=True).stdout
    header = [line for line in csv.splitlines() if not line.startswith("#")][0].split(",")
    assert header == [c["name"] for c in m["columns"]]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        e = ktc.export("openfoam-polynomial", ktc.potential("lucy"), [1.0 + 0.5 * k for k in range(8)], name="gas")
    assert "gas" in e["files"][""]
