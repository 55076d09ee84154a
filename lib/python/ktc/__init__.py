"""ktc — kinetic transport coefficients for smooth-particle pair potentials, from Python.

The C++ library ktc (Hoover & Hess, Physica A 231 (1996) 425, and beyond) with numpy arrays in
and out: every function broadcasts its array arguments against each other as numpy does, returns
float64 arrays of the broadcast shape, releases the GIL while it computes and shares the elements
among ``threads`` workers. Every result carries its error estimates and a status per element;
a status other than "ok" is never an exception — the values are returned and a
:class:`ConvergenceWarning` is issued. Bad input raises ``ValueError`` with ktc's own message (a
``TypeError`` only for a wrong type); Ctrl-C stops a running call with ``KeyboardInterrupt``.

Units: reduced (m = k = 1, the potential's own length and energy) unless ``m=`` and ``k_B=`` are
given; see docs/python.md.
"""
import functools as _functools
import inspect as _inspect
import numbers as _numbers
import warnings as _warnings

import numpy as _np

from . import _ktc

__version__ = _ktc.__version__
__all__ = ["potential", "tabulated_potential", "potentials", "deflection", "cross_section", "omega", "transport", "virial",
           "interpolation_formula", "limits", "mixture", "mixture_transport", "mixing_rules", "Mixture", "Result",
           "ConvergenceWarning", "Potential", "k_B", "u"]

Potential = _ktc.Potential
Mixture = _ktc.Mixture
InvalidArgument = _ktc.InvalidArgument  #: a ValueError: ktc refused an argument (its message says which)
Error = _ktc.Error                      #: a RuntimeError: a computation failed
k_B = _ktc.boltzmann_si      #: Boltzmann's constant, J/K (exact, SI 2019; ktc/core/si_units.hpp)
u = _ktc.atomic_mass_unit_si  #: atomic mass constant, kg (CODATA 2018; ktc/core/si_units.hpp)
_DEFAULT_THREADS = _ktc.default_threads()  # the library's one default (ktc/core/parallel.hpp), the apps' too
#: The library's defaults by function and keyword: the signatures below read theirs from it.
_D = _ktc.defaults()
_ALIASES = {"epsilon": "eps"}


class ConvergenceWarning(UserWarning):
    """Some element did not end with status "ok" (see the result's ``status``)."""


def _warn_status(what, status):
    """A ConvergenceWarning naming the statuses other than ok among ``status`` (strings), if any."""
    status = _np.asarray(status, dtype=object).ravel()
    bad = status[status != "ok"]
    if bad.size:
        _warnings.warn(f"ktc.{what}: {bad.size} of {status.size} values did not end ok (status "
                       f"{', '.join(sorted(set(bad)))}); the values are returned", ConvergenceWarning, stacklevel=5)  # the caller of the ktc function


def _counts(what):
    """The count columns of the registry's method `what` (its description's column kinds)."""
    return {c["name"] for c in _ktc.methods().get(what, {}).get("columns", []) if c["kind"] == "count"}


class Result:
    """Named float64 arrays of one shape, plus ``status`` (strings) and ``ok`` (booleans)."""

    def __init__(self, columns, shape, what):
        self._names = []
        self._shape = tuple(shape) if _np.ndim(shape) else (int(shape),)
        for name, values in columns.items():
            arr = _np.asarray(values, dtype=_np.float64).reshape(shape)
            if name == "status" or name.endswith("_status"):  # the row's, or one value's own
                codes = arr.astype(int)
                arr = _np.array(_ktc.status_names, dtype=object)[codes] if codes.size else _np.empty(shape, dtype=object)
                if name == "status":
                    setattr(self, "ok", _np.asarray(codes == 0).reshape(shape))
            elif name == "stop":
                codes = arr.astype(int)
                arr = _np.array(_ktc.stop_names, dtype=object)[codes] if codes.size else _np.empty(shape, dtype=object)
            elif name.endswith("_order") or name in ("evaluations", "steps", "collisions") or name in _counts(what):
                arr = arr.astype(_np.int64)
            setattr(self, name, arr)
            self._names.append(name)
        if hasattr(self, "status"):
            _warn_status(what, self.status)

    def to_dict(self):
        """The arrays by name (status as strings)."""
        return {n: getattr(self, n) for n in self._names}

    def to_pandas(self):
        """A pandas DataFrame of the flattened arrays (pandas is not a dependency of ktc)."""
        import pandas
        return pandas.DataFrame({n: _np.ravel(getattr(self, n)) for n in self._names})

    def __repr__(self):
        return _format_table(self._names, [_np.ravel(getattr(self, n)) for n in self._names], self._shape)

    __str__ = __repr__


_TABLE_ROWS = 20  # rows a printed Result shows before it elides the middle


def _format_cell(v):
    if isinstance(v, (float, _np.floating)):
        return f"{v:.6g}"
    return str(v)


def _format_table(names, columns, shape):
    """A Result as text: one column per array, one row per value (flattened), the middle rows
    elided beyond _TABLE_ROWS, and the shape in the first line."""
    n = columns[0].size if columns else 0
    rows = list(range(n))
    if n > _TABLE_ROWS:
        rows = rows[:_TABLE_ROWS // 2] + [None] + rows[n - _TABLE_ROWS // 2:]
    cells = [[_format_cell(c[i]) if i is not None else "..." for c in columns] for i in rows]
    widths = [max([len(name)] + [len(r[j]) for r in cells]) for j, name in enumerate(names)]
    line = lambda items: "  ".join(item.rjust(w) for item, w in zip(items, widths))
    head = f"ktc.Result: {n} row{'s' if n != 1 else ''} (shape {tuple(shape)})"
    return "\n".join([head, line(names)] + [line(r) for r in cells])


def _summary(what, d):
    """A dict result of the library, its status (if any) surfaced as for a Result."""
    if "status" in d:
        _warn_status(what, d["status"])
    return d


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
    """Decorator: every argument converted by its kind (_KINDS, or `overrides` for this function)
    before the body runs; a refusal raises ktc.InvalidArgument (ValueError) or TypeError with ktc's
    message: ``ktc.omega: invalid argument l = 1.5 (must be an integer)``."""
    def wrap(f):
        sig = _inspect.signature(f)
        kinds = {name: overrides.get(name, _KINDS.get(name)) for name in sig.parameters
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


def _spec_value(key, v):
    """A keyword of ktc.potential as spec text: a number (its shortest round-trip form) or text (a
    file path); the library parses and judges it."""
    v = _scalar(v)
    if isinstance(v, str):
        return v
    if _is_bool(v) or not isinstance(v, _numbers.Real):
        raise TypeError(_ktc.invalid_argument_message("ktc.potential", key, _shown(v),
                                                      f"must be a number or text, not {type(v).__name__}"))
    return str(int(v)) if isinstance(v, _numbers.Integral) else f"{float(v):.17g}"


@_checked()
def potential(spec="lucy", **params):
    """A potential from ktc's catalogue: ``potential("lucy", h=2)``, ``potential("lj", dim=3)``.

    ``spec`` is a name or a full spec ``"name:key=value,..."``; keyword arguments add keys
    (``epsilon`` is accepted for ``eps``). See :func:`potentials` for the names and keys.
    """
    keys = ",".join(f"{_ALIASES.get(k, k)}={_spec_value(k, v)}" for k, v in params.items())
    if keys:
        spec = spec + ("," if ":" in spec else ":") + keys
    return _ktc.parse_potential(spec)


@_checked()
def tabulated_potential(r, phi, dim=2):
    """A potential from a table of φ(r), r from 0 to the range (φ = 0 there), interpolated in C++
    (no Python call per evaluation): a clamped cubic spline, evaluated as the lowest-degree
    Chebyshev series within four times the spline's error (``chebyshev_degree`` in ``info``; 0 when
    the data are too rough and the spline itself is used). The result works wherever a potential
    does and carries ``interpolation_error`` (absolute, in φ's units: what results computed with it
    can be trusted to beyond their own errors) and ``info`` (also ``max_phi``, ``points``,
    ``uniform``, ``chebyshev_degree``). The same table from a file for the apps: ``--potential table:file=PATH,dim=D``."""
    pot, info = _ktc.tabulated_potential(_np.ascontiguousarray(r).ravel(), _np.ascontiguousarray(phi).ravel(), dim)
    return TabulatedPotential(pot, info)


class TabulatedPotential:
    """A tabulated potential (a :class:`Potential`) and the table's ``info`` dict."""

    def __init__(self, pot, info):
        self.potential, self.info = pot, info
        self.interpolation_error = info["interpolation_error"]

    def __getattr__(self, name):
        return getattr(self.potential, name)


def _elementwise(method):
    """Potential.phi / dphi with the array rule of every function."""
    @_functools.wraps(method)
    def call(self, r):
        return method(self, _checked_array("Potential." + method.__name__, "r", r))
    return call


def _checked_array(what, name, v):
    try:
        return _array(v)
    except _Refusal as r:
        raise r.error(_ktc.invalid_argument_message(f"ktc.{what}", name, _shown(v), r.why)) from None


Potential.phi, Potential.dphi = _elementwise(_ktc.Potential.phi), _elementwise(_ktc.Potential.dphi)


@_checked()
def potentials():
    """The potential registry: a list of dicts with ``name``, ``aliases``, ``keys`` (every entry
    ends with the truncation keys ``rc`` and ``shift``), ``key_help`` (key: text), ``description``,
    ``default_dim`` (None: the caller's) and ``soft`` (φ(0) finite)."""
    return _ktc.catalogue()


def _broadcast(what, **arrays):
    """The arrays (float64, from _array) broadcast as numpy does: their shape and flat copies; shapes
    that do not broadcast: ktc.InvalidArgument naming them."""
    try:
        shape = _np.broadcast_shapes(*(a.shape for a in arrays.values()))
    except ValueError:
        names = list(arrays)
        shapes = ", ".join(f"{k} {a.shape}" for k, a in arrays.items())
        raise InvalidArgument(_ktc.invalid_argument_message(f"ktc.{what}", names[-1], f"shape {arrays[names[-1]].shape}",
                                                            f"the shapes {shapes} do not broadcast")) from None
    return shape, [_np.ascontiguousarray(_np.broadcast_to(a, shape)).ravel() for a in arrays.values()]


@_checked()
def deflection(pot, E, b, abs_tol=_D["deflection"]["abs_tol"], threads=None):
    """χ(E, b) with error: ``.chi, .chi_error, .r0, .status, .ok, .evaluations`` (E, b broadcast)."""
    shape, (e, bb) = _broadcast("deflection", E=E, b=b)
    return Result(_ktc.deflection(pot, e, bb, abs_tol, threads), shape, "deflection")


@_checked()
def cross_section(pot, E, l=2, rtol=_D["cross_section"]["rtol"], threads=None):
    """Q^(l)(E): ``.Q, .Q_error, .status, .ok``."""
    shape, (e,) = _broadcast("cross_section", E=E)
    return Result(_ktc.cross_section(pot, e, l, rtol, threads), shape, "cross_section")


@_checked()
def omega(pot, T, l=2, s=2, rtol=_D["omega"]["rtol"], m=_D["omega"]["m"], k_B=_D["omega"]["k_B"],
          max_evaluations=_D["omega"]["max_evaluations"], threads=None):
    """Ω^(l,s)(T): ``.omega, .omega_error, .omega_star`` (reduced by the hard body of the
    potential's reference diameter), ``.status, .ok``."""
    _ktc.check_unit_scales(pot, k_B, m if m != _D["omega"]["m"] else 0.0)
    shape, (t,) = _broadcast("omega", T=T)
    return Result(_ktc.omega(pot, t, l, s, rtol, m, k_B, max_evaluations, threads), shape, "omega")


@_checked()
def transport(pot, T, order=_D["transport"]["order"], rtol=_D["transport"]["rtol"], tol=_D["transport"]["tol"],
              m=_D["transport"]["m"], k_B=_D["transport"]["k_B"], max_evaluations=_D["transport"]["max_evaluations"],
              threads=None):
    """Chapman–Enskog η(T), κ(T) and n·D(T) (number density × self-diffusion) at Sonine ``order``
    (1 … 11, or ``"converged"`` or 0: per coefficient): ``.T, .eta, .eta_error, .kappa, .kappa_error, .nD,
    .nD_error, .status, .ok, .eta_order, .kappa_order, .nD_order, .evaluations`` and each value's own
    ``.eta_status, .kappa_status, .nD_status`` (``.status`` is the worst of the three). Many
    temperatures share one cross-section table."""
    _ktc.check_unit_scales(pot, k_B, m if m != _D["transport"]["m"] else 0.0)  # SI-sized numbers in reduced units, Å/K in SI
    shape, (t,) = _broadcast("transport", T=T)
    return Result(_ktc.transport(pot, t, order, rtol, tol, m, k_B, max_evaluations, threads), shape, "transport")


@_checked()
def virial(pot, T, rtol=_D["virial"]["rtol"], k_B=_D["virial"]["k_B"], max_evaluations=_D["virial"]["max_evaluations"],
           threads=None):
    """B2(T), B3(T) and their T-derivatives: ``.B2, .B2_error, .B3, .B3_error, .dB2_dT, .dB3_dT, .status, .ok``."""
    _ktc.check_unit_scales(pot, k_B, 0.0)
    shape, (t,) = _broadcast("virial", T=T)
    return Result(_ktc.virial(pot, t, rtol, k_B, max_evaluations, threads), shape, "virial")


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


@_checked()
def mixing_rules():
    """The names of the mixing rules (ktc.mixture's ``rule``)."""
    return list(_ktc.mixing_rules())


@_checked()
def mixture(species, pairs=None, rule="none", dim=_D["mixture"]["dim"]):
    """A gas mixture: ``species`` as ``"NAME=POTENTIAL[;m=MASS]"`` texts (ktc-mixture's --species)
    or ``(name, potential, mass)`` tuples; ``pairs`` the unlike potentials given (``"A-B=SPEC"``
    texts or ``{("A", "B"): potential}``); the others by ``rule`` (ktc.mixing_rules()). ``dim`` is
    the dimension of specs without ``dim=``."""
    if all(isinstance(x, str) for x in species) and isinstance(pairs, list):
        return _ktc.parse_mixture(species, pairs, rule, dim)
    species = [_ktc.parse_species(x, dim) if isinstance(x, str) else x for x in species]
    names = [x[0] for x in species]
    pots = [x[1] if isinstance(x[1], Potential) else _ktc.parse_potential(x[1], dim) for x in species]
    if isinstance(pairs, list):  # texts with tuple species: the library's parse
        pairs = {(a, b): p for a, b, p in (_ktc.parse_pair(t, pots[0].dim) for t in pairs)}
    unlike = {}
    for (a, b), p in pairs.items():
        if a not in names or b not in names:
            raise InvalidArgument(_ktc.invalid_argument_message("ktc.mixture", "pairs", _shown((a, b)), "names a species not given"))
        unlike[(names.index(a), names.index(b))] = p if isinstance(p, Potential) else _ktc.parse_potential(p, pots[0].dim)
    return _ktc.make_mixture(names, [x[2] for x in species], pots, unlike, rule)


@_checked()
def mixture_transport(mix, T, x, order=_D["mixture_transport"]["order"], max_order=_D["mixture_transport"]["max_order"],
                      tol=_D["mixture_transport"]["tol"], rtol=_D["mixture_transport"]["rtol"],
                      k_B=_D["mixture_transport"]["k_B"], max_evaluations=_D["mixture_transport"]["max_evaluations"],
                      threads=None, p=None):
    """Chapman–Enskog transport of the mixture ``mix`` at temperatures ``T`` and mole fractions
    ``x`` (one composition of shape (S,), or (C, S) for C of them) at Sonine ``order`` (1 … 11, or
    ``"converged"``/0: per value up to ``max_order``). The result's arrays have the shape of T, then
    (C,) when x is 2-D, and ktc-mixture's column names: ``eta, kappa, kappa_prime, nD_A_B,
    fick_A_B, DT_A, kT_A, alphaT_A_B`` (two species: A the first, B the second) with ``_error``,
    ``x_A``, ``status``, the orders used and the work. Diffusion coefficients are times the number
    density (n·D); with a pressure ``p`` (in the units of k_B: Pa, or N/m in 2D, for SI) also
    ``D_A_B`` = n𝒟_AB/n with n = p/(k_B T) (m²/s in SI).

    Sign convention: CONVENTION."""
    t = _np.atleast_1d(T)
    xs = _np.atleast_2d(x)
    if xs.ndim != 2:
        raise InvalidArgument(_ktc.invalid_argument_message("ktc.mixture_transport", "x", _shown(x), "must be 1-D or 2-D"))
    cols = _ktc.mixture_transport(mix, t.ravel().tolist(), xs.tolist(), order, max_order, tol, rtol, k_B, max_evaluations,
                                  threads, p)
    shape = _np.shape(T) + ((xs.shape[0],) if _np.ndim(x) == 2 else ())
    return Result(cols, shape if shape else (1,), "mixture_transport")


# The sign convention of k_T and α_T is the library's text (ktc::thermal_diffusion_convention).
mixture_transport.__doc__ = mixture_transport.__doc__.replace("CONVENTION", _ktc.thermal_diffusion_convention)


@_checked()
def interpolation_formula(T, h=1.0, m=1.0):
    """The paper's η ≈ 0.24 (mkT)^½/h + 0.94 (mkT)^½ (kTh²)²/h (Lucy 2D, k = 1), vectorised."""
    return _np.asarray(_ktc.interpolation_formula(T, h, m), dtype=_np.float64)


@_checked()
def limits(pot):
    """The cold and hot limits of η: ``{"cold", "hot", "hot_error"}``."""
    return _ktc.limits(pot)


# ---- stochastic methods: one independent run per element (seed + element index) ------------
# Element i runs on the seed ktc::state_point_seed(seed, i, streams) of the library (ktc/core/seeds.hpp):
# seed + i, times the runs for green_kubo and green_kubo_binary — the apps' row i, digit for digit.

def _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, elongation, **extra):
    """The MD settings for the compiled layer (already converted by _checked); equilibration None:
    steps/10 (the apps' default)."""
    return {"N": N, "steps": steps, "dt": dt, "equilibration": equilibration, "seed": seed, "m": m, "k_B": k_B,
            "skin": skin, "elongation": elongation, **extra}


@_checked()
def bird_equilibrium(pot, T, particles=_D["bird_equilibrium"]["particles"], collisions=_D["bird_equilibrium"]["collisions"],
                     seed=_D["bird_equilibrium"]["seed"], m=_D["bird_equilibrium"]["m"], k_B=_D["bird_equilibrium"]["k_B"],
                     rtol=_D["bird_equilibrium"]["rtol"], threads=None):
    """Bird's equilibrium collision chain (ktc-bird equilibrium): ``.eta, .eta_error, .kappa,
    .kappa_error, .collision_rate, .status`` — the first Chapman–Enskog approximation by Monte Carlo.
    Element i uses ``seed + i``; ``rtol`` is the χ table's tolerance in radians (ktc-bird's --rtol:
    cells above it use the exact χ)."""
    shape, (t,) = _broadcast("bird_equilibrium", T=T)
    return Result(_ktc.bird_equilibrium(pot, t, particles, collisions, seed, m, k_B, rtol, threads), shape,
                  "bird_equilibrium")


@_checked()
def bird_shear(pot, T, rate, particles=_D["bird_shear"]["particles"], collisions=_D["bird_shear"]["collisions"],
               step=_D["bird_shear"]["step"], seed=_D["bird_shear"]["seed"], m=_D["bird_shear"]["m"],
               k_B=_D["bird_shear"]["k_B"], rtol=_D["bird_shear"]["rtol"], threads=None):
    """Bird's homogeneous shear at 2ε̇/Γ₁ = rate (ktc-bird shear): ``.eta, .eta_error, .pxy_over_p,
    .normal_stress, .relaxation_collisions, .status`` (T, rate broadcast; element i uses seed + i;
    ``rtol`` as for :func:`bird_equilibrium`)."""
    shape, (t, g) = _broadcast("bird_shear", T=T, rate=rate)
    return Result(_ktc.bird_shear(pot, t, g, particles, collisions, step, seed, m, k_B, rtol, threads), shape, "bird_shear")


@_checked()
def refit(T, eta, h=1.0):
    """The paper's formula η = a(mkT)^½/h + c(mkT)^½(kTh²)²/h refitted to (T, η) by weighted least
    squares in ln η: ``{"a", "c", "rms_log_residual", "max_rel_residual", "T_min", "T_max", "points", "status"}``."""
    return _summary("refit", _ktc.refit(_np.ravel(T), _np.ravel(eta), h))


_E, _G, _S, _H = _D["md_eos"], _D["green_kubo"], _D["sllod_shear"], _D["heat_flow"]
_GB = _D["green_kubo_binary"]


@_checked()
def md_eos(pot, rho, T, N=_E["N"], steps=_E["steps"], dt=_E["dt"], equilibration=None, integrator="rk4", seed=_E["seed"],
           m=_E["m"], k_B=_E["k_B"], threads=None):
    """The equation of state by isokinetic MD (ktc-eos): ``.E_pot, .E_pot_error, .E_kin, .PV_pot,
    .PV_pot_error, .PV_kin, .T, .energy_drift, .status`` (rho, T broadcast; ``integrator`` rk4 or verlet)."""
    shape, (d, t) = _broadcast("md_eos", rho=rho, T=T)
    o = _md_options(N, steps, dt, equilibration, seed, m, k_B, _E["skin"], 1.0, integrator=integrator)
    return Result(_ktc.md_eos(pot, d, t, o, threads), shape, "md_eos")


@_checked()
def green_kubo_binary(mix, rho, T, x, N=_GB["N"], steps=_GB["steps"], dt=_GB["dt"], equilibration=None, runs=_GB["runs"],
                      blocks=_GB["blocks"], t_max=_GB["t_max"], t_cut=_GB["t_cut"], diffusion=True, seed=_GB["seed"],
                      k_B=_GB["k_B"], skin=_GB["skin"], threads=None):
    """A binary mixture ``mix`` (ktc.mixture, two species) at mole fractions ``x`` by Green–Kubo
    (ktc-md-transport binary): ``.D12`` (Maxwell–Stefan, from the interdiffusion current), ``.eta``,
    ``.kappa`` (at zero diffusion flux), ``.D_A, .D_B`` (each species' self-diffusion) with
    ``_error`` and ``t_cut_``, ``.x_A, .x_B`` (the counts' fractions: round(x N)),
    ``.energy_per_current``, ``.T_measured, .PV_pot, .energy_drift, .steps, .status``. The species'
    masses are the mixture's; rho and T broadcast, state points one after the other, the runs of
    each on ``threads`` (element i's run r: seed ``seed + i·runs + r``). See docs/md_transport.md ("Mixtures")."""
    shape, (d, t) = _broadcast("green_kubo_binary", rho=rho, T=T)
    o = _md_options(N, steps, dt, equilibration, seed, 1.0, k_B, skin, 1.0, runs=runs, blocks=blocks, t_max=t_max,
                    t_cut=t_cut, diffusion=diffusion)
    return Result(_ktc.green_kubo_binary(mix, d, t, _np.ravel(x).tolist(), o, threads), shape, "green_kubo_binary")


@_checked()
def sllod_shear(pot, rho, T, rate, N=_S["N"], steps=_S["steps"], dt=_S["dt"], equilibration=None, blocks=_S["blocks"],
                thermostat="gaussian", seed=_S["seed"], m=_S["m"], k_B=_S["k_B"], skin=_S["skin"],
                target_error=_S["target_error"], max_steps=_S["max_steps"], engine="native", lmp="lmp", lmp_timeout=None,
                threads=None):
    """η(γ̇), N1, N2 by SLLOD with Lees–Edwards boundaries (ktc-md-transport shear): ``.eta,
    .eta_error, .P_xy, .P_xy_error, .N1, .N1_error, .N2, .N2_error, .T_measured, .PV_pot, .status``
    (rho, T, rate broadcast; element i uses seed + i; ``thermostat`` gaussian, rescale or none) and ``.stop``. ``target_error=E``:
    blocks are added until η's error ≤ E·|η| within ``max_steps`` (as for green_kubo). ``engine="lammps"``: LAMMPS'
    deforming box (docs/md_transport.md)."""
    shape, (d, t, g) = _broadcast("sllod_shear", rho=rho, T=T, rate=rate)
    o = _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, 1.0, blocks=blocks, thermostat=thermostat,
                    target_error=target_error, max_steps=max_steps, engine=engine, lmp=lmp, lmp_timeout=lmp_timeout)
    return Result(_ktc.sllod_shear(pot, d, t, g, o, threads), shape, "sllod_shear")


# ---- the registry's state-point MD methods (ktc/md/md_methods.hpp), generated -----------------

_OPTION_KINDS = {"int": _int, "long": _long, "double": _real, "bool": _flag, "uint64": _seed}
_METHODS = _ktc.methods()


def _method_parameters(name):
    """The signature of ktc.<name>: pot, rho, T, the state's keywords, the method's options (the
    library's description, its defaults), the target's and the engine's when it has them, threads."""
    desc, dflt = _METHODS[name], _D[name]
    P = _inspect.Parameter

    def kw(key, default):
        return P(key, P.POSITIONAL_OR_KEYWORD, default=default)
    params = [P("pot", P.POSITIONAL_OR_KEYWORD), P("rho", P.POSITIONAL_OR_KEYWORD), P("T", P.POSITIONAL_OR_KEYWORD)]
    params += [kw("N", dflt["N"]), kw("steps", dflt["steps"]), kw("dt", dflt["dt"]), kw("equilibration", None),
               kw("elongation", dflt["elongation"])]
    params += [kw(o["key"], o["default"]) for o in desc["options"]]
    params += [kw(k, dflt[k]) for k in ("seed", "m", "k_B", "skin")]
    if desc["target"]:
        params += [kw("target_error", dflt["target_error"]), kw("max_steps", dflt["max_steps"]), kw("target_coefficients", None)]
    if desc["lammps"]:
        params += [kw("engine", "native"), kw("lmp", "lmp"), kw("lmp_timeout", None)]
    return _inspect.Signature(params + [kw("threads", None)])


def _method_doc(name, notes):
    """ktc.<name>'s docstring from the description: summary, options, columns, then `notes`."""
    desc = _METHODS[name]
    options = "; ".join(f"``{o['key']}`` {o['help']}" for o in desc["options"])
    columns = ", ".join(f"``.{c['name']}`` ({c['help']})" for c in desc["columns"])
    text = (f"{desc['summary'][0].upper()}{desc['summary'][1:]} (ktc-md-transport {desc['subcommand']}) at every (rho, T). "
            f"Options: {options}. Columns: {columns}. ")
    if desc["target"]:
        text += (f"``target_error=E`` (relative): blocks are added until the errors of {desc['target_what']} (or of "
                 "``target_coefficients``) are <= E·|value|, within ``max_steps`` production steps; ``.stop`` says what "
                 "ended the run. ")
    if desc["lammps"]:
        text += "``engine=\"lammps\"`` runs it in LAMMPS (``lmp``; reduced units; ``lmp_timeout`` seconds, None: the library's default). "
    return text + notes


def _state_point_function(name, notes=""):
    """ktc.<name> for the registry's method `name`: keywords, defaults, kinds and docstring from the
    library's description; the state points broadcast (rho, T), element i's seeds the app's row i's."""
    sig = _method_parameters(name)

    def body(*args, **kwargs):
        a = sig.bind(*args, **kwargs).arguments
        shape, (d, t) = _broadcast(name, rho=a["rho"], T=a["T"])
        options = {k: v for k, v in a.items() if k not in ("pot", "rho", "T", "threads")}
        return Result(getattr(_ktc, name)(a["pot"], d, t, options, a["threads"]), shape, name)
    body.__name__ = body.__qualname__ = name
    body.__signature__ = sig
    body.__doc__ = _method_doc(name, notes)
    return _checked(**{o["key"]: _OPTION_KINDS[o["type"]] for o in _METHODS[name]["options"]})(body)


green_kubo = _state_point_function("green_kubo", notes=(
    "``.D_inf`` is Yeh–Hummer's infinite-box D (3D cubic boxes). State points one after the other, the runs of each "
    "on ``threads``; element i's run r uses the seed ``seed + i·runs + r``. With the LAMMPS engine D is not computed "
    "(NaN). See docs/md_transport.md (the automatic cut-off, the 2D tails)."))
heat_flow = _state_point_function("heat_flow", notes="With the LAMMPS engine: fix thermal/conductivity.")
for _name in _METHODS:  # every other method of the registry, by its own name
    if _name not in globals():
        globals()[_name] = _state_point_function(_name)
        __all__.append(_name)


@_checked()
def enskog_ratios(dim, b_rho, chi):
    """Enskog's η/η0, κ/κ0, D/D0 for hard disks (2D) or spheres (3D): ``{"eta", "kappa", "D"}``."""
    return _ktc.enskog_ratios(dim, b_rho, chi)


@_checked(rho=_real)
def equivalent_hard_body(dim, rho, thermal_pressure_ratio):
    """The hard body with 1 + bρχ = (1/ρk)(∂P/∂T)_V: sigma, packing, chi, b_rho, the Enskog ratios, status."""
    return _summary("equivalent_hard_body", _ktc.equivalent_hard_body(dim, rho, thermal_pressure_ratio))


@_checked(sigma=_array, mass=_array, n=_array, T=_real, order=_int, chi=_optional(_array))
def enskog_mixture_transport(dim, sigma, mass, n, T, order=_D["enskog_mixture_transport"]["order"], chi=None,
                             k_B=_D["enskog_mixture_transport"]["k_B"], tol=_D["enskog_mixture_transport"]["tol"]):
    """Enskog's (revised) η and κ of a mixture of hard disks (dim 2) or spheres (dim 3) with
    diameters ``sigma``, masses ``mass`` and number densities ``n`` (one per species) at T, Sonine
    orders 1 … ``order`` (the library's ktc::enskog_mixture_transport; ktc-mixture --enskog): a dict
    of ``eta``, ``kappa`` (arrays over the orders, κ at zero diffusion flux) each with ``_error``,
    ``_condition``, ``_converged_order`` (the first order from which every later step is within
    ``tol``; 0: none) and ``_status``; ``eta_maxwellian``, ``kappa_maxwellian`` (the collisional
    transfer of the local Maxwellian, in every order's value); ``K_eta``, ``K_kappa`` (per species);
    ``chi`` (S × S contact values: Jenkins–Mancini in 2D, BMCSL in 3D, or ``chi`` as given) and
    ``diffusion_ratio`` (𝒟_ij/𝒟_ij^0 = 1/χ_ij); ``status``. See docs/mixtures.md."""
    c = [] if chi is None else _np.ravel(chi).tolist()
    return _summary("enskog_mixture_transport", _ktc.enskog_mixture_transport(
        dim, _np.ravel(sigma).tolist(), _np.ravel(mass).tolist(), _np.ravel(n).tolist(), T, order, c, k_B, tol))


__all__ += ["bird_shear", "refit", "bird_equilibrium", "md_eos", "green_kubo", "green_kubo_binary", "sllod_shear", "heat_flow", "enskog_ratios", "equivalent_hard_body", "enskog_mixture_transport"]


_X = _D["export"]


def export_formats():
    """The formats of :func:`export`: a list of (name, description), the library's registry."""
    return list(_ktc.export_formats())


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


@_checked(format=_text, pot=_potential_or_mixture, units=_units, fit_tol=_real, coefficients=_int, T_ref=_real,
          name=_text, output=_optional(_text))
def export(format, pot, T, units="reduced", m=_X["m"], order=_X["order"], rtol=_X["rtol"], tol=_X["tol"],
           fit_tol=_X["fit_tol"], coefficients=_X["coefficients"], T_ref=_X["T_ref"], name=_X["name"],
           output=None, max_evaluations=_X["max_evaluations"], threads=None):
    """ktc's transport coefficients at the temperatures ``T`` written in ``format`` (see
    :func:`export_formats`; the same files as ``ktc-export``): a dict with ``format``, ``files``
    ({suffix: text}; suffix "" for single-file formats) and ``fits`` (per quantity: ``form``,
    ``rule``, ``coefficients``, ``max_rel_error``, ``T_at_max_error``, ``T_min``, ``T_max``,
    ``points``, ``note``). ``units="si"``: the potential in m and J, ``m`` in kg, ``T`` in K.
    A fit above ``fit_tol`` raises ktc.InvalidArgument and nothing is written; with ``output`` the
    files are written to ``output`` + suffix, whole or not at all. ``pot`` may be a
    :func:`mixture` (for ``cantera``): every species' fits and the unlike pairs' binary diffusion
    at the first approximation; its species carry their masses (``m`` and ``name`` do not apply)."""
    shape, (t,) = _broadcast("export", T=T)
    if isinstance(pot, _ktc.Mixture):
        for key, value, default in (("m", m, _X["m"]), ("name", name, _X["name"]), ("T_ref", T_ref, _X["T_ref"])):
            if value != default:
                raise InvalidArgument(_ktc.invalid_argument_message("ktc.export", key, _shown(value),
                                                                    "does not apply to a mixture (its species carry theirs)"))
        return _ktc.export_mixture(format, pot, list(t), order, tol, rtol, max_evaluations, fit_tol, coefficients,
                                   output or "", units == "si", threads)
    return _ktc.export(format, pot, list(t), order, tol, rtol, m, max_evaluations, fit_tol, coefficients, T_ref, name,
                       output or "", units == "si", threads)


# ---- the cache of cross-section tables (ktc/dilute/cross_section_cache.hpp) ----------------------------

def cache_info():
    """What the process-wide cache of cross-section tables holds and has done: a dict with
    ``hits``, ``misses``, ``tables``, ``bytes`` and ``capacity`` (bytes). Repeated calls for the same
    potential, tolerances and temperature range reuse its table and give the same digits."""
    return _ktc.cache_info()


def clear_cache():
    """Forgets every cached cross-section table (and resets the counts)."""
    _ktc.clear_cache()


@_checked(bytes=_integer(0, 2 ** 62))
def set_cache_capacity(bytes):
    """Bounds the cache's memory (0: nothing is kept); the least recently used tables go first."""
    _ktc.set_cache_capacity(bytes)


__all__ += ["cache_info", "clear_cache", "set_cache_capacity"]
