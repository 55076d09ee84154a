"""The Python package under careless input and Ctrl-C (issue 20; docs/python.md, "Rules").

Every public function, every parameter, a list of bad values by kind: each must raise ValueError
(ktc.InvalidArgument, with ktc's message) or TypeError (a wrong type only), never another
exception, a crash or a result. Calls use tiny sizes (N, steps, collisions), so that a value
accepted by mistake still ends fast. A value the library should refuse and does not yet is
marked xfail(strict): it fails the suite once the library's validator exists, to be un-marked.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at the build tree's python/.
"""
import inspect
import math
import os
import signal
import subprocess
import sys
import time
import warnings

import numpy as np
import pytest

import ktc

LUCY = ktc.potential("lucy")
DISK = ktc.potential("hard-disk")  # Bird's chain on hard disks: a χ table in milliseconds

_R = np.linspace(0, 1, 16)
_PHI = np.where(_R < 1, LUCY.phi(_R), 0.0)

# One fast, valid call per public function (threads=1 where there is a choice).
HDMIX = ktc.mixture(["A=hard-disk", "B=hard-disk:sigma=2;m=3"], rule="lorentz-berthelot")  # closed-form Ω
LUCYMIX = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5;m=2"], rule="mean-range")
BASE = {
    "potential": dict(spec="lucy"),
    "potentials": dict(),
    "tabulated_potential": dict(r=_R, phi=_PHI, dim=2),
    "deflection": dict(pot=LUCY, E=1.0, b=0.5, abs_tol=1e-13, threads=1),
    "cross_section": dict(pot=LUCY, E=1.0, l=2, rtol=1e-6, threads=1),
    "omega": dict(pot=LUCY, T=1.0, l=2, s=2, rtol=1e-6, m=1.0, k_B=1.0, max_evaluations=10**8, threads=1),
    "transport": dict(pot=LUCY, T=1.0, order=1, rtol=1e-6, tol=1e-6, m=1.0, k_B=1.0, max_evaluations=10**8, threads=1),
    "virial": dict(pot=LUCY, T=1.0, rtol=1e-6, k_B=1.0, max_evaluations=10**8, threads=1),
    "interpolation_formula": dict(T=1.0, h=1.0, m=1.0),
    "limits": dict(pot=LUCY),
    "mixing_rules": dict(),
    "mixture": dict(species=["A=hard-disk", "B=hard-disk:sigma=2;m=3"], pairs=None, rule="lorentz-berthelot", dim=2),
    "mixture_transport": dict(mix=HDMIX, T=1.0, x=[0.5, 0.5], order=1, max_order=11, tol=1e-6, rtol=1e-6, k_B=1.0,
                              max_evaluations=10**8, threads=1, p=None),
    "bird_equilibrium": dict(pot=DISK, T=1.0, particles=200, collisions=2000, seed=1, m=1.0, k_B=1.0, rtol=0.1, threads=1),
    "bird_shear": dict(pot=DISK, T=1.0, rate=0.05, particles=200, collisions=2000, step=0.5, seed=1, m=1.0, k_B=1.0,
                       rtol=0.1, threads=1),
    "refit": dict(T=[0.1, 1.0, 10.0], eta=[0.1, 1.2, 300.0], h=1.0),
    "md_eos": dict(pot=LUCY, rho=4.0, T=1.0, N=64, steps=20, dt=0.02, equilibration=None, integrator="rk4", seed=1, m=1.0,
                   k_B=1.0, threads=1),
    "green_kubo": dict(pot=LUCY, rho=4.0, T=1.0, N=64, steps=200, dt=0.01, equilibration=None, elongation=1.0, runs=2, blocks=4,
                       t_max=0.2, t_cut=0.0, points=16, diffusion=True, seed=1, m=1.0, k_B=1.0, skin=0.3, target_error=0.0, max_steps=2_000_000,
                       target_coefficients=None, engine="native", lmp="lmp", lmp_timeout=None, threads=1),
    "green_kubo_binary": dict(mix=LUCYMIX, rho=0.5, T=1.0, x=[0.5, 0.5], N=64, steps=200, dt=0.01, equilibration=None, runs=2,
                              blocks=4, t_max=0.2, t_cut=0.0, points=16, diffusion=True, seed=1, k_B=1.0, skin=0.3, threads=1),
    "sllod_shear": dict(pot=LUCY, rho=4.0, T=1.0, rate=0.5, N=64, steps=100, dt=0.01, equilibration=None, blocks=4,
                        thermostat="gaussian", seed=1, m=1.0, k_B=1.0, skin=0.3, target_error=0.0, max_steps=2_000_000,
                        engine="native", lmp="lmp", lmp_timeout=None, threads=1),
    "heat_flow": dict(pot=LUCY, rho=4.0, T=1.0, N=64, steps=200, dt=0.01, equilibration=None, elongation=4.0, slabs=12,
                      swap_every=5, blocks=2, seed=1, m=1.0, k_B=1.0, skin=0.3, target_error=0.0, max_steps=2_000_000,
                      target_coefficients=None, engine="native", lmp="lmp", lmp_timeout=None, threads=1),
    "enskog_ratios": dict(dim=2, b_rho=0.5, chi=1.5),
    "equivalent_hard_body": dict(dim=2, rho=2.5, thermal_pressure_ratio=1.5),
    "enskog_mixture_transport": dict(dim=2, sigma=[1.0, 1.5], mass=[1.0, 2.0], n=[0.1, 0.1], T=1.0, order=2, chi=None,
                                     k_B=1.0, tol=1e-6),
    "cache_info": dict(),
    "clear_cache": dict(),
    "set_cache_capacity": dict(bytes=256 << 20),
}

V, T_ = ValueError, TypeError


def bad(value, error, pending=False):
    return (value, error, pending)


# ---- bad values by kind ---------------------------------------------------------------------
# Type and integrality (Python's rules) first, then the values the library judges.
INT_TYPES = [bad(1.5, V), bad("2", T_), bad(None, T_), bad(True, T_), bad(math.nan, V), bad(math.inf, V), bad(2**70, V),
             bad(2 + 0j, T_), bad([2], T_)]
REAL_TYPES = [bad("x", T_), bad("1.0", T_), bad(None, T_), bad(True, T_), bad(1j, T_), bad([1.0], T_), bad(10**400, V)]
ARRAY_TYPES = [bad("x", T_), bad(["1", "2"], T_), bad([1.0, None], T_), bad(None, T_), bad([True], T_),
               bad([1 + 1j], T_), bad([[1.0, 2.0], [3.0]], V), bad([1, 10**400], V)]
TEXT_TYPES = [bad(3, T_), bad(None, T_), bad(b"rk4", T_)]
NONFINITE = [bad(math.nan, V), bad(math.inf, V), bad(-math.inf, V)]


def optional(values):
    """The bad values of a parameter whose None means the default."""
    return [b for b in values if b[0] is not None]


def positive_int():
    return INT_TYPES + [bad(0, V), bad(-1, V)]


def positive_real():
    return REAL_TYPES + NONFINITE + [bad(0.0, V), bad(-1.0, V)]


def nonnegative_real():
    return REAL_TYPES + NONFINITE + [bad(-1.0, V)]


def positive_array():
    return ARRAY_TYPES + [bad([1.0, math.nan], V), bad(-1.0, V), bad(0.0, V), bad([math.inf], V)]


def threads():
    # The library's validate_threads: 1 … ktc::max_threads (1024).
    return optional(INT_TYPES) + [bad(0, V), bad(-1, V), bad(100000, V)]


def enum(*extra):
    return TEXT_TYPES + [bad("", V), bad("nosuch", V), *extra]


POT = [bad("lucy", T_), bad(None, T_), bad(1.0, T_)]
SEED = INT_TYPES + [bad(-1, V), bad(2**64, V)]
RTOL = positive_real() + [bad(1.0, V), bad(2.0, V)]  # a relative tolerance: in (0, 1), as the apps' --rtol
# Bird's rtol is the χ table's tolerance in radians: in (0, 1) like ktc-bird's --rtol (the library's check).
BIRD_RTOL = positive_real() + [bad(1.0, V), bad(2.0, V)]
MD_COMMON = {
    "pot": POT + [bad(ktc.potential("hard-disk"), V), bad(ktc.potential("lj"), V)],
    "rho": positive_array(), "T": positive_array(), "N": positive_int() + [bad(1, V), bad(10**12, V)],
    "steps": positive_int(), "dt": positive_real() + [bad(5.0, V)], "equilibration": optional(INT_TYPES) + [bad(-1, V), bad(-5, V)],
    "seed": SEED, "m": positive_real(), "k_B": positive_real(), "threads": threads(),
}
MD_TRANSPORT = {**MD_COMMON, "skin": nonnegative_real(), "engine": enum(bad("lamps", V)), "lmp": TEXT_TYPES,
                "lmp_timeout": [bad(-1.0, V), bad(math.nan, V), bad(math.inf, V), bad("1", T_)],
                "blocks": positive_int()}

BAD = {
    "potential": {"spec": enum(bad("lucy:h=", V), bad("lucy:h=-1", V), bad("lucy:dim=2.5", V)),
                  # keyword values (**params) by example: see test_potential_keywords
                  },
    "potentials": {},
    "tabulated_potential": {"r": ARRAY_TYPES + [bad([], V), bad(_R[:8], V), bad(np.where(_R > 0.5, math.nan, _R), V)],
                            "phi": ARRAY_TYPES + [bad(_PHI[:-1], V), bad(np.full(16, math.nan), V), bad(_PHI + 1, V)],
                            "dim": INT_TYPES + [bad(1, V), bad(4, V), bad(2.5, V)]},
    "deflection": {"pot": POT, "E": positive_array(), "b": ARRAY_TYPES + [bad(-0.5, V), bad(math.nan, V)],
                   "abs_tol": positive_real(), "threads": threads()},
    "cross_section": {"pot": POT, "E": positive_array(), "l": positive_int() + [bad(100, V)],
                      "rtol": RTOL, "threads": threads()},
    "omega": {"pot": POT, "T": positive_array(), "l": positive_int() + [bad(100, V)], "s": positive_int() + [bad(100, V)],
              "rtol": RTOL, "m": positive_real(), "k_B": positive_real(),
              "max_evaluations": INT_TYPES, "threads": threads()},
    "transport": {"pot": POT, "T": positive_array(),
                  "order": [bad(0.5, V), bad("nosuch", V), bad("", V), bad(12, V), bad(-1, V), bad(None, T_), bad(True, T_),
                            bad(math.nan, V), bad(2**70, V), bad("2", V)],
                  "rtol": RTOL, "tol": positive_real(),
                  "m": positive_real(), "k_B": positive_real(), "max_evaluations": INT_TYPES, "threads": threads()},
    "virial": {"pot": POT, "T": positive_array(), "rtol": RTOL, "k_B": positive_real(),
               "max_evaluations": INT_TYPES, "threads": threads()},
    "interpolation_formula": {"T": positive_array(), "h": positive_real(), "m": positive_real()},
    "limits": {"pot": POT},
    "mixing_rules": {},
    "mixture": {"species": [bad([], V), bad("A", V), bad(3, T_), bad([("A", "hard-disk")], T_), bad([("A", 3, 1.0)], T_),
                            bad(["A=hard-disk;m=-1", "B=hard-disk"], V), bad(["A=hard-disk", "A=hard-disk"], V),
                            bad(["A=hard-disk", "B=hard-sphere"], V), bad([("A", "hard-disk", "1")], T_)],
                "pairs": [bad(3, T_), bad({"A": "x"}, T_), bad({("A", "C"): "hard-disk"}, V), bad(["A-B=nosuch"], V),
                          bad({("A", "B"): 3}, T_), bad(["A-A=hard-disk"], V)],
                "rule": enum(bad("none", V)), "dim": [bad(1.5, V), bad("2", T_), bad(True, T_), bad(None, T_)]},
    "mixture_transport": {"mix": [bad("m", T_), bad(None, T_), bad(LUCY, T_)], "T": positive_array(),
                          "x": ARRAY_TYPES + [bad([0.5, 0.6], V), bad([0.5], V), bad([[0.5, 0.5, 0.0]], V), bad([-0.5, 1.5], V),
                                              bad([math.nan, 0.5], V), bad([0.0, 1.0], V), bad(np.full((2, 2, 2), 0.5), V)],
                          "order": [bad(0.5, V), bad("nosuch", V), bad("", V), bad(12, V), bad(-1, V), bad(None, T_),
                                    bad(True, T_), bad(math.nan, V), bad(2**70, V), bad("2", V)],
                          "max_order": INT_TYPES + [bad(0, V), bad(12, V)], "tol": positive_real(), "rtol": RTOL,
                          "k_B": positive_real(), "max_evaluations": INT_TYPES, "threads": threads(),
                          "p": [b for b in positive_real() if b[0] is not None]},  # None: no pressure, no D_A_B
    "bird_equilibrium": {"pot": POT + [bad(ktc.potential("lj"), V)], "T": positive_array(),
                         "particles": positive_int() + [bad(1, V), bad(2**40, V)], "collisions": positive_int(),
                         "seed": SEED, "m": positive_real(), "k_B": positive_real(),
                         "rtol": BIRD_RTOL, "threads": threads()},
    "bird_shear": {"pot": POT + [bad(ktc.potential("lj"), V)], "T": positive_array(),
                   "rate": positive_array(),
                   "particles": positive_int() + [bad(1, V)], "collisions": positive_int(), "step": positive_real(),
                   "seed": SEED, "m": positive_real(), "k_B": positive_real(),
                   "rtol": BIRD_RTOL, "threads": threads()},
    "refit": {"T": ARRAY_TYPES + [bad([], V), bad([1.0], V), bad([1.0, math.nan, 3.0], V), bad([-1.0, 1.0, 2.0], V)],
              "eta": ARRAY_TYPES + [bad([1.0, 2.0], V), bad([1.0, math.nan, 3.0], V), bad([0.0, 1.0, 2.0], V)],
              "h": positive_real()},
    "md_eos": {**MD_COMMON, "integrator": enum(bad("rk5", V), bad("gaussian", V))},
    "green_kubo": {**MD_TRANSPORT, "elongation": positive_real(), "runs": positive_int() + [bad(2**31 - 1, V)],
                   "t_max": positive_real() + [bad(100.0, V)], "t_cut": nonnegative_real() + [bad(10.0, V)],
                   "points": positive_int() + [bad(1, V), bad(3, V), bad(2**31 - 1, V)], "diffusion": [bad(1, T_), bad("yes", T_), bad(None, T_), bad(1.0, T_)],
                   "target_error": nonnegative_real() + [bad(1.0, V), bad(1.5, V)], "max_steps": positive_int(),
                   "target_coefficients": [bad(["D"], V), bad(["eta", "nope"], V), bad([1], T_), bad(3, T_)]},
    "green_kubo_binary": {**{k: v for k, v in MD_COMMON.items() if k not in ("pot", "m")},
                          "mix": [bad("m", T_), bad(None, T_), bad(LUCY, T_), bad(HDMIX, V),
                                  bad(ktc.mixture(["A=lucy", "B=lucy:h=2", "C=lucy:h=3"], rule="mean-range"), V)],
                          "x": ARRAY_TYPES + [bad([0.5, 0.6], V), bad([0.5], V), bad([-0.5, 1.5], V), bad([math.nan, 0.5], V),
                                              bad([0.001, 0.999], V)],
                          "skin": nonnegative_real(), "runs": positive_int(), "blocks": positive_int(),
                          "points": positive_int() + [bad(1, V), bad(3, V)],
                          "t_max": positive_real() + [bad(100.0, V)], "t_cut": nonnegative_real() + [bad(10.0, V)],
                          "diffusion": [bad(1, T_), bad("yes", T_), bad(None, T_)]},
    "sllod_shear": {**MD_TRANSPORT, "rate": ARRAY_TYPES + [bad(math.nan, V), bad(math.inf, V)],  # rate 0 is equilibrium SLLOD (eta NaN by definition, documented)
                    "thermostat": enum(bad("nose-hoover", V)),
                    "target_error": nonnegative_real() + [bad(1.0, V)], "max_steps": positive_int()},
    "heat_flow": {**MD_TRANSPORT, "elongation": positive_real(), "slabs": positive_int() + [bad(13, V), bad(2, V)],
                  "swap_every": positive_int(), "blocks": positive_int() + [bad(1, V)],
                  "target_error": nonnegative_real() + [bad(1.0, V)], "max_steps": positive_int(),
                  "target_coefficients": [bad(["eta"], V), bad(["kappa", "nope"], V), bad([1], T_), bad(3, T_)]},
    "enskog_ratios": {"dim": INT_TYPES + [bad(1, V), bad(4, V), bad(2.5, V)], "b_rho": nonnegative_real(),
                      "chi": positive_real()},
    "equivalent_hard_body": {"dim": INT_TYPES + [bad(1, V), bad(4, V)], "rho": positive_real(),
                             "thermal_pressure_ratio": REAL_TYPES + NONFINITE},
    "enskog_mixture_transport": {"dim": INT_TYPES + [bad(1, V), bad(4, V)],
                                 "sigma": ARRAY_TYPES + [bad([1.0], V), bad([1.0, -1.0], V), bad([1.0, math.nan], V), bad([], V)],
                                 "mass": ARRAY_TYPES + [bad([1.0, 0.0], V), bad([1.0, math.inf], V), bad([1.0, 2.0, 3.0], V)],
                                 "n": ARRAY_TYPES + [bad([0.1, -0.1], V), bad([0.0, 0.0], V), bad([5.0, 5.0], V),
                                                     bad([0.1, math.nan], V)],
                                 "T": positive_real(), "order": INT_TYPES + [bad(0, V), bad(12, V), bad(-1, V)],
                                 "chi": optional(ARRAY_TYPES) + [bad([1.0, 2.0], V), bad([[1.3, 1.2], [1.1, 1.1]], V),
                                                                 bad([[1.3, -1.0], [-1.0, 1.1]], V), bad([[1.3, 1.2], [1.2, math.nan]], V)],
                                 "k_B": positive_real(), "tol": positive_real() + [bad(1.0, V), bad(2.0, V)]},
    "cache_info": {},
    "clear_cache": {},
    "set_cache_capacity": {"bytes": [bad(-1, V), bad(1.5, V), bad("1", T_), bad(None, T_), bad(True, T_), bad(math.nan, V),
                                     bad(2**70, V)]}
}


# The registry's other state-point methods (ktc/methods.hpp): a base call and bad values from
# their descriptions (a short run; each option's bad values by its kind), so that a new method is
# covered without an entry here.
_KIND_BAD = {"count": positive_int, "whole": lambda: INT_TYPES + [bad(-1, V)], "positive": positive_real,
             "nonnegative": nonnegative_real, "real": lambda: REAL_TYPES + NONFINITE, "seed": lambda: SEED,
             "flag": lambda: [bad(1, T_), bad("yes", T_), bad(None, T_)]}
for _name, _m in ktc._ktc.methods().items():
    if _name in BASE or not _m["state_point"]:  # the described methods not in the registry have their entries above
        continue
    BASE[_name] = dict(pot=LUCY, rho=4.0, T=1.0, N=64, steps=400, dt=0.01, equilibration=None,
                       elongation=ktc._ktc.defaults()[_name]["elongation"], seed=1, m=1.0, k_B=1.0, skin=0.3, threads=1)
    # the defaults, but a time (a lag, a cut-off) short enough for the short run's blocks
    BASE[_name].update({o["key"]: 0.2 if o["time"] else o["default"] for o in _m["options"]})
    BAD[_name] = {**{k: v for k, v in MD_TRANSPORT.items() if k not in ("engine", "lmp", "lmp_timeout", "blocks")},
                  "elongation": positive_real(), "seed": SEED, "m": positive_real(), "k_B": positive_real(),
                  "threads": threads()}
    BAD[_name].update({o["key"]: _KIND_BAD[o["kind"]]() for o in _m["options"]})
    if _m["target"]:
        BASE[_name].update(target_error=0.0, max_steps=2_000_000, target_coefficients=None)
        BAD[_name].update(target_error=nonnegative_real() + [bad(1.0, V)], max_steps=positive_int(), target_coefficients=[bad(3, T_)])
    if _m["lammps"]:
        BASE[_name].update(engine="native", lmp="lmp", lmp_timeout=None)
        BAD[_name].update({k: MD_TRANSPORT[k] for k in ("engine", "lmp", "lmp_timeout")})


# ktc.sph_dilute: every keyword described (ktc/sph/sph_transport.hpp); its bad values by kind, a
# text's by its words.
_SPH = ktc._ktc.methods()["sph_dilute"]
BASE["sph_dilute"] = {o["key"]: o["default"] for o in _SPH["options"]}
BAD["sph_dilute"] = {o["key"]: _KIND_BAD[o["kind"]]() if o["kind"] != "text" else [bad("nope", V), bad(1, T_), bad(None, T_)]
                     for o in _SPH["options"]}
BAD["sph_dilute"]["dim"] += [bad(1, V), bad(4, V)]
BAD["sph_dilute"]["gamma"] += [bad(0.5, V)]
BAD["sph_dilute"]["rtol"] += [bad(1.0, V)]


def public_functions():
    return {n: getattr(ktc, n) for n in ktc.__all__ if inspect.isfunction(getattr(ktc, n))}


def label(v):
    text = repr(v) if not isinstance(v, np.ndarray) else f"array{v.shape}"
    return text if len(text) < 30 else text[:27] + "..."


def cases():
    for fn, params in BAD.items():
        for name, values in params.items():
            for value, error, pending in values:
                marks = [pytest.mark.xfail(strict=True, reason=pending)] if pending else []
                yield pytest.param(fn, name, value, error, marks=marks, id=f"{fn}-{name}={label(value)}")


def test_every_public_function_and_parameter_has_bad_values():
    functions = public_functions()
    assert set(functions) == set(BAD) == set(BASE)
    for fn, f in functions.items():
        params = [p for p, v in inspect.signature(f).parameters.items() if v.kind is not inspect.Parameter.VAR_KEYWORD]
        assert set(params) == set(BASE[fn]), fn
        assert set(params) == set(BAD[fn]), fn


@pytest.mark.parametrize("fn", sorted(BASE))
def test_the_base_calls_are_valid(fn):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ktc.ConvergenceWarning)  # Bird's short shear run: max_iterations
        getattr(ktc, fn)(**BASE[fn])


def check_refused(call, error):
    """call() raises `error` (ValueError: ktc.InvalidArgument with ktc's message) and nothing else."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ktc.ConvergenceWarning)
        try:
            call()
        except (ValueError, TypeError) as e:
            assert isinstance(e, error), f"{type(e).__name__} where {error.__name__} was due: {e}"
            if error is ValueError:
                assert isinstance(e, ktc.InvalidArgument), f"not ktc's message: {type(e).__name__}: {e}"
            assert "invalid argument" in str(e), str(e)
            return
    pytest.fail(f"accepted: {error.__name__} was due")


@pytest.mark.parametrize("fn, name, value, error", list(cases()))
def test_a_bad_value_is_refused(fn, name, value, error):
    check_refused(lambda: getattr(ktc, fn)(**{**BASE[fn], name: value}), error)


SHAPES = [("deflection", dict(E=np.ones(2), b=np.ones(3))), ("bird_shear", dict(T=np.ones(2), rate=np.ones(3))),
          ("md_eos", dict(rho=np.ones((2, 2)), T=np.ones(3))), ("green_kubo", dict(rho=[4.0, 4.0], T=[1.0, 1.0, 1.0])),
          ("green_kubo_binary", dict(rho=[0.5, 0.5], T=[1.0, 1.0, 1.0])),
          ("sllod_shear", dict(rho=4.0, T=np.ones(2), rate=np.ones(3))), ("heat_flow", dict(rho=np.ones(2), T=np.ones(4)))]


@pytest.mark.parametrize("fn, arrays", SHAPES, ids=[f for f, _ in SHAPES])
def test_shapes_that_do_not_broadcast_are_refused(fn, arrays):
    check_refused(lambda: getattr(ktc, fn)(**{**BASE[fn], **arrays}), ValueError)


@pytest.mark.parametrize("key, value, error", [("h", -1, V), ("h", "abc", V), ("h", math.nan, V), ("h", None, T_),
                                               ("h", True, T_), ("h", 1j, T_), ("dim", 2.7, V), ("dim", 4, V),
                                               ("nosuch", 1, V), ("eps", 0, V), ("qc", -1.0, V)])
def test_potential_keywords(key, value, error):
    spec = "gaussian" if key == "qc" else ("lj" if key == "eps" else "lucy")
    check_refused(lambda: ktc.potential(spec, **{key: value}), error)


@pytest.mark.parametrize("method", ["phi", "dphi"])
@pytest.mark.parametrize("value, error", [("x", T_), (None, T_), ([1.0, None], T_), ([True], T_), ([1j], T_)])
def test_potential_methods_refuse_non_numbers(method, value, error):
    check_refused(lambda: getattr(LUCY, method)(value), error)


def test_integral_floats_and_numpy_integers_are_integers():
    a = ktc.cross_section(LUCY, 1.0, l=2, threads=1).Q
    assert ktc.cross_section(LUCY, 1.0, l=2.0, threads=1).Q == a
    assert ktc.cross_section(LUCY, 1.0, l=np.int32(2), threads=np.int64(1)).Q == a
    assert ktc.cross_section(LUCY, 1.0, l=np.array(2), threads=1).Q == a
    e = ktc.md_eos(LUCY, 4, 1, N=64.0, steps=20.0, seed=np.uint64(1), threads=1)
    assert e.PV_pot == ktc.md_eos(LUCY, 4, 1, N=64, steps=20, threads=1).PV_pot
    c = ktc.transport(LUCY, 1.0, order="converged", rtol=1e-6, threads=1)
    assert ktc.transport(LUCY, 1.0, order=0, rtol=1e-6, threads=1).eta == c.eta
    assert ktc.transport(LUCY, 1.0, order=np.int8(2), rtol=1e-6, threads=1).eta_order == 2


def test_empty_arrays_give_empty_results():
    for r in (ktc.transport(LUCY, []), ktc.deflection(LUCY, [], 0.5), ktc.md_eos(LUCY, [], 1, N=64, steps=20),
              ktc.bird_equilibrium(DISK, [], particles=200, collisions=2000),
              ktc.bird_shear(DISK, [], 0.1, particles=200, collisions=2000)):
        assert r.status.shape == (0,) and r.ok.shape == (0,)
        assert all(getattr(r, n).shape == (0,) for n in r.to_dict())


def test_the_status_names_are_the_librarys():
    names = ktc._ktc.status_names
    assert names[0] == "ok" and len(set(names)) == len(names)
    assert {"max_intervals", "budget_exhausted", "orbiting", "missed_root", "inaccurate", "unstable",
            "interrupted"} <= set(names)


@pytest.mark.parametrize("call, status", [
    (lambda: ktc.transport(ktc.potential("lj", dim=3), 1.0, max_evaluations=2_000_000), "budget_exhausted"),
    (lambda: ktc.bird_shear(DISK, 1.0, 0.05, particles=200, collisions=2000, threads=1), "max_iterations"),
    # at the largest dt the library lets through, the unthermostatted stretch drifts
    (lambda: ktc.green_kubo(LUCY, 4, 1, N=64, steps=2000, dt=0.113, blocks=4, t_max=0.2, threads=1), "unstable"),
    # issue 20: a non-finite position became a cell index and killed the interpreter (SIGSEGV)
    (lambda: ktc.sllod_shear(LUCY, 4, 1, 1e10, N=64, steps=200, threads=1), "unstable"),
])
def test_a_status_other_than_ok_warns_and_returns_the_values(call, status):
    with pytest.warns(ktc.ConvergenceWarning, match=status):
        r = call()
    assert status in set(np.ravel(r.status)) and not np.all(r.ok)


CTRL_C = """
import sys, time, ktc
print("started", flush=True)
try:
    CALL
    print("finished")
except KeyboardInterrupt:  # and the next call runs: the request was withdrawn
    print("KeyboardInterrupt", ktc.transport(ktc.potential("lucy"), 1.0, threads=1).status, flush=True)
"""
LONG_CALLS = {  # each runs for minutes unless stopped
    "green_kubo": 'ktc.green_kubo(ktc.potential("lucy"), 4, 1, N=256, steps=10**8, threads=1)',
    "transport": 'ktc.transport(ktc.potential("lj", dim=3), [0.6, 0.8, 1, 2, 3, 5, 8, 10] * 10, rtol=1e-13, '
                 'order="converged", threads=1)',
}


@pytest.mark.parametrize("name", sorted(LONG_CALLS))
def test_ctrl_c_stops_a_long_call_with_keyboard_interrupt(name):
    child = subprocess.Popen([sys.executable, "-c", CTRL_C.replace("CALL", LONG_CALLS[name])], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "started"
        time.sleep(1.0)
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=30)
        latency = time.monotonic() - sent
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert out.strip() == "KeyboardInterrupt ok", (out, err)
    assert latency < 2.0, f"KeyboardInterrupt {latency:.2f} s after SIGINT"


def test_a_potential_at_nan_is_nan():
    # It returned 0 (and phi(-1) a value of the polynomial outside its domain): the binding checks r.
    assert np.all(np.isnan(LUCY.phi([math.nan]))) and np.all(np.isnan(LUCY.dphi([math.nan])))
    with pytest.raises(ValueError, match="must be >= 0"):
        LUCY.phi([0.5, -1.0])


def test_lmp_timeout_is_the_librarys():
    for bad in (-1.0, math.nan):
        with pytest.raises(ValueError):
            ktc.green_kubo(LUCY, 4, 1, N=64, steps=400, t_max=0.2, engine="lammps", lmp_timeout=bad, threads=1)
    with pytest.raises(TypeError):
        ktc.heat_flow(LUCY, 4, 1, N=256, steps=400, slabs=16, engine="lammps", lmp_timeout="1", threads=1)
