"""Exports (docs/export.md) and the cache of cross-section tables."""

from . import _ktc
from ._arguments import InvalidArgument, _D, _checked, _described_options, _int, _integer, _optional, _potential_or_mixture, _real, _shown, _text, _units
from ._dilute import _broadcast

# export and export_formats are ktc.export(_formats) but not in ktc.__all__ (as before the split; tests/python/test_faults.py
# covers __all__, tests/python/test_messages.py the export).
__all__ = ['cache_info', 'clear_cache', 'set_cache_capacity']


_X = _D["export"]


def export_formats():
    """The formats of :func:`export`: a list of (name, description), the library's registry."""
    return list(_ktc.export_formats())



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
    options = _described_options("export", locals())  # every key of ktc::export_method()
    if isinstance(pot, _ktc.Mixture):
        for key, value, default in (("m", m, _X["m"]), ("name", name, _X["name"]), ("T_ref", T_ref, _X["T_ref"])):
            if value != default:
                raise InvalidArgument(_ktc.invalid_argument_message("ktc.export", key, _shown(value),
                                                                    "does not apply to a mixture (its species carry theirs)"))
        for key in ("m", "T_ref", "name"):
            del options[key]
        return _ktc.export_mixture(format, pot, list(t), order, options, output or "", units == "si", threads)
    return _ktc.export(format, pot, list(t), order, options, output or "", units == "si", threads)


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
