"""The dilute gas: potentials, scattering, Chapman–Enskog, virials, the paper's formula, Bird's chain."""
import functools as _functools
import numbers as _numbers

import numpy as _np

from . import _ktc
from ._arguments import InvalidArgument, Potential, TabulatedPotential, _ALIASES, _D, _Refusal, _array, _checked, _described_options, _is_bool, _scalar, _shown
from ._results import Result, _summary

__all__ = ['bird_equilibrium', 'bird_shear', 'cross_section', 'deflection', 'interpolation_formula', 'limits', 'omega', 'potential', 'potentials', 'refit', 'tabulated_potential', 'transport', 'virial']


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
    return Result(_ktc.deflection(pot, e, bb, _described_options("deflection", locals()), threads), shape, "deflection")


@_checked()
def cross_section(pot, E, l=2, rtol=_D["cross_section"]["rtol"], threads=None):
    """Q^(l)(E): ``.Q, .Q_error, .status, .ok``."""
    shape, (e,) = _broadcast("cross_section", E=E)
    return Result(_ktc.cross_section(pot, e, l, _described_options("cross_section", locals()), threads), shape, "cross_section")


@_checked()
def omega(pot, T, l=2, s=2, rtol=_D["omega"]["rtol"], m=_D["omega"]["m"], k_B=_D["omega"]["k_B"],
          max_evaluations=_D["omega"]["max_evaluations"], threads=None):
    """Ω^(l,s)(T): ``.omega, .omega_error, .omega_star`` (reduced by the hard body of the
    potential's reference diameter), ``.status, .ok``."""
    _ktc.check_unit_scales(pot, k_B, m if m != _D["omega"]["m"] else 0.0)
    shape, (t,) = _broadcast("omega", T=T)
    return Result(_ktc.omega(pot, t, l, s, _described_options("omega", locals()), threads), shape, "omega")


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
    return Result(_ktc.transport(pot, t, order, _described_options("transport", locals()), threads), shape, "transport")


@_checked()
def virial(pot, T, rtol=_D["virial"]["rtol"], k_B=_D["virial"]["k_B"], max_evaluations=_D["virial"]["max_evaluations"],
           threads=None):
    """B2(T), B3(T) and their T-derivatives: ``.B2, .B2_error, .B3, .B3_error, .dB2_dT, .dB3_dT, .status, .ok``."""
    _ktc.check_unit_scales(pot, k_B, 0.0)
    shape, (t,) = _broadcast("virial", T=T)
    return Result(_ktc.virial(pot, t, _described_options("virial", locals()), threads), shape, "virial")

@_checked()
def interpolation_formula(T, h=1.0, m=1.0):
    """The paper's η ≈ 0.24 (mkT)^½/h + 0.94 (mkT)^½ (kTh²)²/h (Lucy 2D, k = 1), vectorised."""
    return _np.asarray(_ktc.interpolation_formula(T, h, m), dtype=_np.float64)


@_checked()
def limits(pot):
    """The cold and hot limits of η: ``{"cold", "hot", "hot_error"}``."""
    return _ktc.limits(pot)


@_checked()
def bird_equilibrium(pot, T, particles=_D["bird_equilibrium"]["particles"], collisions=_D["bird_equilibrium"]["collisions"],
                     seed=_D["bird_equilibrium"]["seed"], m=_D["bird_equilibrium"]["m"], k_B=_D["bird_equilibrium"]["k_B"],
                     rtol=_D["bird_equilibrium"]["rtol"], threads=None):
    """Bird's equilibrium collision chain (ktc-bird equilibrium): ``.eta, .eta_error, .kappa,
    .kappa_error, .collision_rate, .status`` — the first Chapman–Enskog approximation by Monte Carlo.
    Element i uses ``seed + i``; ``rtol`` is the χ table's tolerance in radians (ktc-bird's --rtol:
    cells above it use the exact χ)."""
    shape, (t,) = _broadcast("bird_equilibrium", T=T)
    return Result(_ktc.bird_equilibrium(pot, t, _described_options("bird_equilibrium", locals()), threads), shape,
                  "bird_equilibrium")


@_checked()
def bird_shear(pot, T, rate, particles=_D["bird_shear"]["particles"], collisions=_D["bird_shear"]["collisions"],
               step=_D["bird_shear"]["step"], seed=_D["bird_shear"]["seed"], m=_D["bird_shear"]["m"],
               k_B=_D["bird_shear"]["k_B"], rtol=_D["bird_shear"]["rtol"], threads=None):
    """Bird's homogeneous shear at 2ε̇/Γ₁ = rate (ktc-bird shear): ``.eta, .eta_error, .pxy_over_p,
    .normal_stress, .relaxation_collisions, .status`` (T, rate broadcast; element i uses seed + i;
    ``rtol`` as for :func:`bird_equilibrium`)."""
    shape, (t, g) = _broadcast("bird_shear", T=T, rate=rate)
    return Result(_ktc.bird_shear(pot, t, g, _described_options("bird_shear", locals()), threads), shape, "bird_shear")


@_checked()
def refit(T, eta, h=1.0):
    """The paper's formula η = a(mkT)^½/h + c(mkT)^½(kTh²)²/h refitted to (T, η) by weighted least
    squares in ln η: ``{"a", "c", "rms_log_residual", "max_rel_residual", "T_min", "T_max", "points", "status"}``."""
    return _summary("refit", _ktc.refit(_np.ravel(T), _np.ravel(eta), h))
