"""Mixtures (docs/mixtures.md): the mixture object and its Chapman–Enskog transport."""

import numpy as _np

from . import _ktc
from ._arguments import InvalidArgument, _D, _checked, _described_options, _shown
from ._results import Result
from ._arguments import Potential

__all__ = ['mixing_rules', 'mixture', 'mixture_transport']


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
    options = _described_options("mixture_transport", locals())
    cols = _ktc.mixture_transport(mix, t.ravel().tolist(), xs.tolist(), order, options, threads, p)
    shape = _np.shape(T) + ((xs.shape[0],) if _np.ndim(x) == 2 else ())
    return Result(cols, shape if shape else (1,), "mixture_transport")


# The sign convention of k_T and α_T is the library's text (ktc::thermal_diffusion_convention).
mixture_transport.__doc__ = mixture_transport.__doc__.replace("CONVENTION", _ktc.thermal_diffusion_convention)
