"""The SPH user's question in their terms (ktc/sph/): an SPH particle fluid's transport."""
import inspect as _inspect

from . import _ktc
from ._arguments import _checked, _described_options
from ._results import Result

__all__ = ['sph_dilute']

_METHOD = _ktc.methods()["sph_dilute"]


def _sph_dilute(**kwargs):
    return Result(_ktc.sph_dilute(_described_options("sph_dilute", kwargs)), (), "sph_dilute")


def _signature():
    """Every option of the description as a keyword, its default the library's."""
    P = _inspect.Parameter
    return _inspect.Signature([P(o["key"], P.KEYWORD_ONLY, default=o["default"]) for o in _METHOD["options"]])


def _doc():
    options = "; ".join(f"``{o['key']}`` {o['help']}" for o in _METHOD["options"])
    columns = ", ".join(f"``.{c['name']}`` ({c['help']})" for c in _METHOD["columns"])
    return (f"{_METHOD['summary'][0].upper()}{_METHOD['summary'][1:]}, in any consistent units (SI in, SI out: kT is an "
            f"energy, k_B does not enter). Keywords: {options}. Columns (0-d arrays): {columns}. See docs/sph.md.")


_sph_dilute.__name__ = _sph_dilute.__qualname__ = "sph_dilute"
_sph_dilute.__signature__ = _signature()
_sph_dilute.__doc__ = _doc()
sph_dilute = _checked()(_sph_dilute)
