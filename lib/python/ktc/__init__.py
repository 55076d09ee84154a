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
from . import _ktc

__version__ = _ktc.__version__

Potential = _ktc.Potential
Mixture = _ktc.Mixture
InvalidArgument = _ktc.InvalidArgument  #: a ValueError: ktc refused an argument (its message says which)
Error = _ktc.Error                      #: a RuntimeError: a computation failed
k_B = _ktc.boltzmann_si      #: Boltzmann's constant, J/K (exact, SI 2019; ktc/core/si_units.hpp)
u = _ktc.atomic_mass_unit_si  #: atomic mass constant, kg (CODATA 2018; ktc/core/si_units.hpp)

from ._results import *  # noqa: F401,F403 — the public names of each private module
from ._dilute import *  # noqa: F401,F403
from ._mixtures import *  # noqa: F401,F403
from ._md import *  # noqa: F401,F403
from ._export import *  # noqa: F401,F403
from ._sph import *  # noqa: F401,F403
from . import _results, _dilute, _mixtures, _md, _export, _sph
from ._arguments import TabulatedPotential
from ._export import export, export_formats  # public, not in __all__ (as before)

__all__ = (["Potential", "Mixture", "k_B", "u"] + _results.__all__ + _dilute.__all__ + _mixtures.__all__ + _md.__all__
           + _export.__all__ + _sph.__all__)
