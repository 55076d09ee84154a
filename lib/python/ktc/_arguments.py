"""The arguments: one rule per kind of parameter (docs/python.md, "Rules"), the library's defaults, and the
converters of mixtures' species and pairs and of the export's words."""
import functools as _functools
import inspect as _inspect
import numbers as _numbers

import numpy as _np

from . import _ktc

__all__ = []

Potential = _ktc.Potential
Mixture = _ktc.Mixture
InvalidArgument = _ktc.InvalidArgument


class TabulatedPotential:
    """A tabulated potential (a :class:`Potential`) and the table's ``info`` dict."""

    def __init__(self, pot, info):
        self.potential, self.info = pot, info
        self.interpolation_error = info["interpolation_error"]

    def __getattr__(self, name):
        return getattr(self.potential, name)


_DEFAULT_THREADS = _ktc.default_threads()  # the library's one default (ktc/core/parallel.hpp), the apps' too
#: The library's defaults by function and keyword: the signatures below read theirs from it.
_D = _ktc.defaults()
_ALIASES = {"epsilon": "eps"}

# ---- the arguments: one rule per kind of parameter (docs/python.md, "Rules") -------------------
# Python checks only types and integrality; every range (T > 0, rtol, l, order, ...) is the
# library's, which refuses with ktc.InvalidArgument. A converter returns the value as the library
# takes it or raises _Refusal; _checked names the function, the parameter and the value.

class _Refusal(Exception):
    def __init__(self, why, error=InvalidArgument):
        super().__init__(why)
        self.why, self.error = why, error


def _scalar(v):
    """A 0-d array as its element (so that np.array(2.0) counts as a number)."""
    return v[()] if isinstance(v, _np.ndarray) and v.ndim == 0 else v


def _is_bool(v):
    return isinstance(v, (bool, _np.bool_))


def _real(v):
    """A real number (int, float, numpy's), as float; nan and inf are the library's to judge."""
    v = _scalar(v)
    if _is_bool(v) or not isinstance(v, _numbers.Real):
        raise _Refusal(f"must be a real number, not {type(v).__name__}", TypeError)
    try:
        return float(v)
    except OverflowError:  # an int beyond the doubles
        raise _Refusal("must be within the range of a double") from None


def _integer(lo, hi):
    """An integer in the C type's range [lo, hi]: ints and numpy integers; a float only when
    integral (2.0, 1e5), never truncated (1.5, nan, inf: ValueError); bool or text: TypeError."""
    def convert(v):
        v = _scalar(v)
        if _is_bool(v) or not isinstance(v, _numbers.Real):
            raise _Refusal(f"must be an integer, not {type(v).__name__}", TypeError)
        if not isinstance(v, _numbers.Integral):
            if not float(v).is_integer():
                raise _Refusal("must be an integer")
            v = float(v)
        n = int(v)
        if not lo <= n <= hi:
            raise _Refusal(f"must be an integer in [{lo}, {hi}] (the library's type)")
        return n
    return convert


_int = _integer(-2**31, 2**31 - 1)       # C int
_long = _integer(-2**63, 2**63 - 1)      # C long (64-bit)
_seed = _integer(0, 2**64 - 1)           # std::uint64_t


def _optional(convert):
    """None (the library's default), else convert."""
    return lambda v: None if v is None else convert(v)


def _threads(v):
    """None: every core; else an integer, judged by the library's validate_threads."""
    return _DEFAULT_THREADS if v is None else _ktc.validate_threads(_int(v))


def _order(v):
    """A Sonine order: "converged" (any case, or 0), else an integer (the library judges its range)."""
    if isinstance(v, str):
        if _ktc.match_word(v, ["converged"]) is None:
            hint = _ktc.did_you_mean(v, ["converged"])
            raise _Refusal('must be an integer order or "converged"' + (f"; {hint}" if hint else ""))
        return 0
    return _int(v)


def _flag(v):
    if not _is_bool(v):
        raise _Refusal(f"must be True or False, not {type(v).__name__}", TypeError)
    return bool(v)


def _text(v):
    """Text (a name or a path); which names exist is the library's to say."""
    if not isinstance(v, str):
        raise _Refusal(f"must be a str, not {type(v).__name__}", TypeError)
    return str(v)


def _texts(v):
    """A list of texts (one text is a list of one); names are the library's to judge."""
    if isinstance(v, str):
        return [v]
    if not isinstance(v, (list, tuple)):
        raise _Refusal(f"must be a list of str, not {type(v).__name__}", TypeError)
    return [_text(x) for x in v]


def _array(v):
    """A float64 array of real numbers (lists, scalars, any integer or float dtype): text, None,
    bool or complex elements are refused (TypeError), not turned into nan or truncated."""
    try:
        a = _np.asarray(v)
    except ValueError:  # ragged nesting
        raise _Refusal("must be a rectangular array of real numbers") from None
    if a.dtype.kind == "O":
        bad = [x for x in a.ravel() if _is_bool(x) or not isinstance(x, _numbers.Real)]
        if bad:
            raise _Refusal(f"must be real numbers, not {type(bad[0]).__name__} elements", TypeError)
    elif a.dtype.kind not in "iuf":
        raise _Refusal(f"must be real numbers, not {a.dtype} elements", TypeError)
    try:
        return a.astype(_np.float64)
    except OverflowError:  # ints beyond the doubles
        raise _Refusal("must be within the range of a double") from None


def _potential(v):
    """A ktc potential (a TabulatedPotential stands for its potential)."""
    v = v.potential if isinstance(v, TabulatedPotential) else v
    if not isinstance(v, Potential):
        raise _Refusal(f"must be a ktc.Potential (ktc.potential(...)), not {type(v).__name__}", TypeError)
    return v


#: The kind of every parameter, by name: the same name means the same kind in every function.
_KINDS = {
    "pot": _potential,
    "E": _array, "b": _array, "T": _array, "rho": _array, "rate": _array, "eta": _array, "r": _array, "phi": _array,
    "l": _int, "s": _int, "dim": _int, "runs": _int, "blocks": _int, "points": _int, "slabs": _int, "order": _order, "threads": _threads,
    "N": _long, "steps": _long, "particles": _long, "collisions": _long, "swap_every": _long, "max_evaluations": _long,
    "equilibration": _optional(_long), "seed": _seed,
    "abs_tol": _real, "rtol": _real, "tol": _real, "m": _real, "k_B": _real, "h": _real, "dt": _real, "t_max": _real,
    "t_cut": _real, "step": _real, "skin": _real, "elongation": _real, "b_rho": _real, "chi": _real,
    "thermal_pressure_ratio": _real, "lmp_timeout": _optional(_real), "target_error": _real, "max_steps": _long,
    "target_coefficients": _optional(_texts),
    "diffusion": _flag,
    "spec": _text, "integrator": _text, "thermostat": _text, "engine": _text, "lmp": _text,
    "mix": lambda v: _mixture_object(v), "x": _array, "species": lambda v: _species(v), "pairs": lambda v: _pairs(v),
    "rule": _text, "max_order": _int, "p": _optional(_real),
}


#: A described option's kind by its C++ type (ktc._ktc.methods(): the library's description).
_TYPE_KINDS = {"int": _int, "long": _long, "double": _real, "bool": _flag, "uint64": _seed, "text": _text}
_METHODS = _ktc.methods()
_DESCRIBED_KINDS = {name: {o["key"]: _TYPE_KINDS[o["type"]] for o in m["options"]} for name, m in _METHODS.items()}


def _described_options(name, arguments):
    """The options of the library's description of ktc.<name> among a function's `arguments`, by
    key: what the compiled layer reads into the options struct (every described key: none can be
    left out and silently keep its default)."""
    return {o["key"]: arguments[o["key"]] for o in _METHODS[name]["options"]}


def _shown(v):
    """A value as an error message shows it."""
    text = repr(v)
    return text if len(text) <= 60 else text[:57] + "..."


def _check_keywords(name, sig, kwargs):
    """A keyword the function does not have is a TypeError naming the function, its keywords and
    the closest (ktc::did_you_mean): ``ktc.transport(pot, 1, oder=3)`` → did you mean "order"?"""
    params = sig.parameters
    if any(p.kind is _inspect.Parameter.VAR_KEYWORD for p in params.values()):
        return  # the body judges its own keywords (ktc.potential: the spec's keys)
    words = [k for k, p in params.items() if p.kind is not _inspect.Parameter.POSITIONAL_ONLY]
    for key in kwargs:
        if key not in params:
            hint = _ktc.did_you_mean(key, words)
            why = f"is not a keyword of ktc.{name}({', '.join(words)})" + (f"; {hint}" if hint else "")
            raise TypeError(_ktc.invalid_argument_message(f"ktc.{name}", key, _shown(kwargs[key]), why))


def _checked(**overrides):
    """Decorator: every argument converted by its kind (`overrides` for this function, else its
    description's where ktc.<name> is a described method, else _KINDS) before the body runs; a refusal raises ktc.InvalidArgument (ValueError) or TypeError with ktc's
    message: ``ktc.omega: invalid argument l = 1.5 (must be an integer)``."""
    def wrap(f):
        sig = _inspect.signature(f)
        described = _DESCRIBED_KINDS.get(f.__name__, {})
        kinds = {name: overrides.get(name, described.get(name, _KINDS.get(name))) for name in sig.parameters
                 if sig.parameters[name].kind is not _inspect.Parameter.VAR_KEYWORD}
        missing = [name for name, kind in kinds.items() if kind is None]
        assert not missing, f"ktc.{f.__name__}: no kind for {missing}"

        @_functools.wraps(f)
        def call(*args, **kwargs):
            _check_keywords(f.__name__, sig, kwargs)
            bound = sig.bind(*args, **kwargs)
            bound.apply_defaults()
            for name, convert in kinds.items():
                value = bound.arguments[name]
                try:
                    bound.arguments[name] = convert(value)
                except _Refusal as r:
                    raise r.error(_ktc.invalid_argument_message(f"ktc.{f.__name__}", name, _shown(value), r.why)) from None
            return f(*bound.args, **bound.kwargs)
        return call
    return wrap


# ---- mixtures (docs/mixtures.md) --------------------------------------------------------------

def _species(v):
    """Species as "NAME=POTENTIAL[;m=MASS]" texts or (name, potential, mass) tuples (a potential:
    a ktc.Potential or its spec text)."""
    if isinstance(v, (str, tuple)):
        v = [v]
    if not isinstance(v, list) or not v:
        raise _Refusal("must be a non-empty list of species", TypeError if not isinstance(v, list) else InvalidArgument)
    out = []
    for x in v:
        if isinstance(x, str):
            out.append(x)
            continue
        if not (isinstance(x, tuple) and len(x) == 3 and isinstance(x[0], str)):
            raise _Refusal("must be species texts or (name, potential, mass) tuples", TypeError)
        if not isinstance(x[1], (str, Potential)):
            raise _Refusal(f"species {x[0]!r}: the potential must be a ktc.Potential or a spec text", TypeError)
        out.append((x[0], x[1], _real(x[2])))
    return out


def _pairs(v):
    """Unlike potentials: "A-B=SPEC" texts, or {(name, name): potential or spec} (None: none)."""
    if v is None:
        return []
    if isinstance(v, str):
        return [v]
    if isinstance(v, dict):
        for k, p in v.items():
            if not (isinstance(k, tuple) and len(k) == 2 and all(isinstance(n, str) for n in k)):
                raise _Refusal("keys must be (name, name) tuples", TypeError)
            if not isinstance(p, (str, Potential)):
                raise _Refusal(f"pair {k!r}: the potential must be a ktc.Potential or a spec text", TypeError)
        return v
    if isinstance(v, (list, tuple)) and all(isinstance(x, str) for x in v):
        return list(v)
    raise _Refusal("must be pair texts or a dict {(name, name): potential}", TypeError)


def _mixture_object(v):
    if not isinstance(v, Mixture):
        raise _Refusal(f"must be a ktc.Mixture (ktc.mixture(...)), not {type(v).__name__}", TypeError)
    return v


def _word(words):
    """One of the library's `words`, in any case where unambiguous (ktc::match_word), as the
    library spells it; else the words and the closest (ktc::unknown_word_reason)."""
    def convert(v):
        v = _text(v)
        i = _ktc.match_word(v, words)
        if i is None:
            raise _Refusal(_ktc.unknown_word_reason(v, words))
        return words[i]
    return convert


_units = _word(_ktc.unit_systems())


def _potential_or_mixture(v):
    return v if isinstance(v, _ktc.Mixture) else _potential(v)
