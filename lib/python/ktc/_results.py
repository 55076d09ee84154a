"""Results: named arrays with a status per element, their printing, the warning."""
import warnings as _warnings

import numpy as _np

from . import _ktc

__all__ = ['ConvergenceWarning', 'Result']


class ConvergenceWarning(UserWarning):
    """Some element did not end with status "ok" (see the result's ``status``)."""


def _warn_status(what, status):
    """A ConvergenceWarning naming the statuses other than ok among ``status`` (strings), if any."""
    status = _np.asarray(status, dtype=object).ravel()
    bad = status[status != "ok"]
    if bad.size:
        _warnings.warn(f"ktc.{what}: {bad.size} of {status.size} values did not end ok (status "
                       f"{', '.join(sorted(set(bad)))}); the values are returned", ConvergenceWarning, stacklevel=5)  # the caller of the ktc function


_METHOD_COUNTS = {name: {c["name"] for c in m["columns"] if c["kind"] == "count"} for name, m in _ktc.methods().items()}
# The word columns of the described methods other than stop (e.g. md_eos's ensemble): their words by code.
_METHOD_WORDS = {name: {c["name"]: c["words"] for c in m["columns"] if c["kind"] == "word" and c["name"] != "stop"}
                 for name, m in _ktc.methods().items()}


def _counts(what):
    """The count columns of the registry's method `what` (its description's column kinds)."""
    return _METHOD_COUNTS.get(what, set())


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
            elif name in _METHOD_WORDS.get(what, {}):
                codes = arr.astype(int)
                arr = _np.array(_METHOD_WORDS[what][name], dtype=object)[codes] if codes.size else _np.empty(shape, dtype=object)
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
