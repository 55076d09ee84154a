"""ktc — kinetic transport coefficients for smooth-particle pair potentials, from Python.

The C++ library ktc (Hoover & Hess, Physica A 231 (1996) 425, and beyond) with numpy arrays in
and out: every function broadcasts its array arguments against each other as numpy does, returns
float64 arrays of the broadcast shape, releases the GIL while it computes and shares the elements
among ``threads`` workers. Every result carries its error estimates and a status per element;
a status other than "ok" is never an exception — the values are returned and a
:class:`ConvergenceWarning` is issued. Bad input raises ``ValueError`` with ktc's own message.

Units: reduced (m = k = 1, the potential's own length and energy) unless ``m=`` and ``k_B=`` are
given; see docs/python.md.
"""
import os as _os
import warnings as _warnings

import numpy as _np

from . import _ktc

__version__ = _ktc.__version__
__all__ = ["potential", "tabulated_potential", "potentials", "deflection", "cross_section", "omega", "transport", "virial",
           "interpolation_formula", "limits", "Result", "ConvergenceWarning", "Potential", "k_B", "u"]

Potential = _ktc.Potential
InvalidArgument = _ktc.InvalidArgument  #: a ValueError: ktc refused an argument (its message says which)
Error = _ktc.Error                      #: a RuntimeError: a computation failed
k_B = 1.380649e-23          #: Boltzmann's constant, J/K (exact, SI 2019)
u = 1.66053906660e-27       #: atomic mass constant, kg (CODATA 2018)
_DEFAULT_THREADS = _os.cpu_count() or 1
_ALIASES = {"epsilon": "eps"}


class ConvergenceWarning(UserWarning):
    """Some element did not reach its tolerance (see the result's ``status``)."""


class Result:
    """Named float64 arrays of one shape, plus ``status`` (strings) and ``ok`` (booleans)."""

    def __init__(self, columns, shape, what):
        self._names = []
        for name, values in columns.items():
            arr = _np.asarray(values, dtype=_np.float64).reshape(shape)
            if name == "status":
                codes = arr.astype(int)
                arr = _np.array(_ktc.status_names, dtype=object)[codes] if codes.size else _np.empty(shape, dtype=object)
                setattr(self, "ok", _np.asarray(codes == 0).reshape(shape))
            elif name.endswith("_order") or name == "evaluations":
                arr = arr.astype(_np.int64)
            setattr(self, name, arr)
            self._names.append(name)
        if hasattr(self, "ok") and not _np.all(self.ok):
            bad = sorted(set(_np.asarray(self.status).ravel()) - {"ok"})
            _warnings.warn(f"ktc.{what}: {int(_np.size(self.ok) - _np.count_nonzero(self.ok))} of {_np.size(self.ok)} "
                           f"values did not reach their tolerance (status {', '.join(bad)}); the values are returned",
                           ConvergenceWarning, stacklevel=3)

    def to_dict(self):
        """The arrays by name (status as strings)."""
        return {n: getattr(self, n) for n in self._names}

    def to_pandas(self):
        """A pandas DataFrame of the flattened arrays (pandas is not a dependency of ktc)."""
        import pandas
        return pandas.DataFrame({n: _np.ravel(getattr(self, n)) for n in self._names})

    def __repr__(self):
        return "ktc.Result(" + ", ".join(self._names) + ")"


def potential(spec="lucy", **params):
    """A potential from ktc's catalogue: ``potential("lucy", h=2)``, ``potential("lj", dim=3)``.

    ``spec`` is a name or a full spec ``"name:key=value,..."``; keyword arguments add keys
    (``epsilon`` is accepted for ``eps``). See :func:`potentials` for the names and keys.
    """
    def text(v):
        return f"{v:.17g}" if isinstance(v, float) else str(v)

    keys = ",".join(f"{_ALIASES.get(k, k)}={text(v)}" for k, v in params.items())
    if keys:
        spec = spec + ("," if ":" in spec else ":") + keys
    return _ktc.parse_potential(spec)


def tabulated_potential(r, phi, dim=2):
    """A potential from a table of φ(r), r from 0 to the range (φ = 0 there), interpolated in C++
    (no Python call per evaluation): a clamped cubic spline, evaluated as the lowest-degree
    Chebyshev series within four times the spline's error (``chebyshev_degree`` in ``info``; 0 when
    the data are too rough and the spline itself is used). The result works wherever a potential
    does and carries ``interpolation_error`` (absolute, in φ's units: what results computed with it
    can be trusted to beyond their own errors) and ``info`` (also ``max_phi``, ``points``,
    ``uniform``, ``chebyshev_degree``). The same table from a file for the apps: ``--potential table:file=PATH,dim=D``."""
    pot, info = _ktc.tabulated_potential(_np.ascontiguousarray(r, dtype=_np.float64).ravel(),
                                         _np.ascontiguousarray(phi, dtype=_np.float64).ravel(), int(dim))
    return TabulatedPotential(pot, info)


class TabulatedPotential:
    """A tabulated potential (a :class:`Potential`) and the table's ``info`` dict."""

    def __init__(self, pot, info):
        self.potential, self.info = pot, info
        self.interpolation_error = info["interpolation_error"]

    def __getattr__(self, name):
        return getattr(self.potential, name)


def _pot(p):
    return p.potential if isinstance(p, TabulatedPotential) else p


def potentials():
    """The catalogue: a list of dicts with ``name``, ``aliases``, ``keys``, ``description``."""
    return _ktc.catalogue()


def _broadcast(*args):
    arrays = _np.broadcast_arrays(*[_np.asarray(a, dtype=_np.float64) for a in args])
    shape = arrays[0].shape
    return shape, [_np.ascontiguousarray(a).ravel() for a in arrays]


def deflection(pot, E, b, abs_tol=1e-13, threads=None):
    """χ(E, b) with error: ``.chi, .chi_err, .r0, .status, .ok, .evaluations`` (E, b broadcast)."""
    shape, (e, bb) = _broadcast(E, b)
    return Result(_ktc.deflection(_pot(pot), e, bb, abs_tol, threads or _DEFAULT_THREADS), shape, "deflection")


def cross_section(pot, E, l=2, rtol=1e-10, threads=None):
    """Q^(l)(E): ``.Q, .Q_err, .status, .ok``."""
    shape, (e,) = _broadcast(E)
    return Result(_ktc.cross_section(_pot(pot), e, int(l), rtol, threads or _DEFAULT_THREADS), shape, "cross_section")


def omega(pot, T, l=2, s=2, rtol=1e-10, m=1.0, k_B=1.0, max_evaluations=2_000_000_000, threads=None):
    """Ω^(l,s)(T): ``.omega, .omega_err, .omega_star`` (reduced by the hard body of the
    potential's reference diameter), ``.status, .ok``."""
    shape, (t,) = _broadcast(T)
    return Result(_ktc.omega(_pot(pot), t, int(l), int(s), rtol, m, k_B, int(max_evaluations), threads or _DEFAULT_THREADS),
                  shape, "omega")


def transport(pot, T, order=1, rtol=1e-10, tol=1e-6, m=1.0, k_B=1.0, max_evaluations=2_000_000_000, threads=None):
    """Chapman–Enskog η(T), κ(T) and n·D(T) (number density × self-diffusion) at Sonine ``order``
    (1 … 11, or ``"converged"``: per coefficient): ``.T, .eta, .eta_err, .kappa, .kappa_err, .nD,
    .nD_err, .status, .ok, .eta_order, .kappa_order, .nD_order, .evaluations``. Many temperatures
    share one cross-section table."""
    order = 0 if order in ("converged", 0) else int(order)
    shape, (t,) = _broadcast(T)
    return Result(_ktc.transport(_pot(pot), t, order, rtol, tol, m, k_B, int(max_evaluations), threads or _DEFAULT_THREADS),
                  shape, "transport")


def virial(pot, T, rtol=1e-10, k_B=1.0, max_evaluations=2_000_000_000, threads=None):
    """B2(T), B3(T) and their T-derivatives: ``.B2, .B2_err, .B3, .B3_err, .dB2_dT, .dB3_dT, .status, .ok``."""
    shape, (t,) = _broadcast(T)
    return Result(_ktc.virial(_pot(pot), t, rtol, k_B, int(max_evaluations), threads or _DEFAULT_THREADS), shape, "virial")


def interpolation_formula(T, h=1.0, m=1.0):
    """The paper's η ≈ 0.24 (mkT)^½/h + 0.94 (mkT)^½ (kTh²)²/h (Lucy 2D, k = 1), vectorised."""
    return _np.asarray(_ktc.interpolation_formula(_np.asarray(T, dtype=_np.float64), h, m), dtype=_np.float64)


def limits(pot):
    """The cold and hot limits of η: ``{"cold", "hot", "hot_err"}``."""
    return _ktc.limits(_pot(pot))


# ---- stochastic methods: one independent run per element (seed + element index) ------------

def _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, elongation, **extra):
    o = {"N": int(N), "steps": int(steps), "dt": float(dt), "equilibration": int(equilibration), "seed": int(seed),
         "m": float(m), "k_B": float(k_B), "skin": float(skin), "elongation": float(elongation)}
    o.update(extra)
    return o


def bird_equilibrium(pot, T, particles=100000, collisions=1000000, seed=1, m=1.0, k_B=1.0, rtol=1e-6, threads=None):
    """Bird's equilibrium collision chain (ktc-bird equilibrium): ``.eta, .eta_err, .kappa,
    .kappa_err, .collision_rate, .status`` — the first Chapman–Enskog approximation by Monte Carlo.
    Element i uses ``seed + i``; ``rtol`` is the χ table's tolerance in radians (ktc-bird's --rtol:
    cells above it use the exact χ)."""
    shape, (t,) = _broadcast(T)
    return Result(_ktc.bird_equilibrium(_pot(pot), t, int(particles), int(collisions), int(seed), float(m),
                                        float(k_B), float(rtol), threads or _DEFAULT_THREADS), shape, "bird_equilibrium")


def bird_shear(pot, T, rate, particles=2000, collisions=10_000_000, step=0.5, seed=1, m=1.0, k_B=1.0, rtol=1e-6,
               threads=None):
    """Bird's homogeneous shear at 2ε̇/Γ₁ = rate (ktc-bird shear): ``.eta, .eta_err, .pxy_over_p,
    .normal_stress, .relaxation_collisions, .status`` (T, rate broadcast; element i uses seed + i;
    ``rtol`` as for :func:`bird_equilibrium`)."""
    shape, (t, g) = _broadcast(T, rate)
    return Result(_ktc.bird_shear(_pot(pot), t, g, int(particles), int(collisions), float(step), int(seed), float(m),
                                  float(k_B), float(rtol), threads or _DEFAULT_THREADS), shape, "bird_shear")


def refit(T, eta, h=1.0):
    """The paper's formula η = a(mkT)^½/h + c(mkT)^½(kTh²)²/h refitted to (T, η) by weighted least
    squares in ln η: ``{"a", "c", "rms_log_residual", "max_rel_residual", "T_min", "T_max", "points", "status"}``."""
    return _ktc.refit(_np.ravel(_np.asarray(T, dtype=_np.float64)), _np.ravel(_np.asarray(eta, dtype=_np.float64)), float(h))


def md_eos(pot, rho, T, N=256, steps=5000, dt=0.02, equilibration=-1, integrator="rk4", seed=1, m=1.0, k_B=1.0,
           threads=None):
    """The equation of state by isokinetic MD (ktc-eos): ``.E_pot, .E_pot_err, .E_kin, .PV_pot,
    .PV_pot_err, .PV_kin, .T, .energy_drift, .status`` (rho, T broadcast)."""
    shape, (d, t) = _broadcast(rho, T)
    o = _md_options(N, steps, dt, equilibration, seed, m, k_B, 0.3, 1.0, integrator=str(integrator))
    return Result(_ktc.md_eos(_pot(pot), d, t, o, threads or _DEFAULT_THREADS), shape, "md_eos")


def green_kubo(pot, rho, T, N=1024, steps=20000, dt=0.01, equilibration=-1, runs=2, blocks=8, t_max=4.0, t_cut=0.0,
               diffusion=True, seed=1, m=1.0, k_B=1.0, skin=0.3, engine="native", lmp="lmp", threads=None):
    """η, κ, D of the dense fluid by Green–Kubo (ktc-md-transport green-kubo): ``.eta, .eta_err,
    .kappa, .kappa_err, .D, .D_err, .D_msd, .D_msd_err, .t_cut_eta, .t_cut_kappa, .T_measured,
    .PV_pot, .energy_drift, .status``. State points one after the other, the runs of each on
    ``threads``. ``engine="lammps"`` runs each run in LAMMPS (``lmp``; reduced units, D not
    computed: NaN). See docs/md_transport.md (the automatic cut-off, the 2D tails)."""
    shape, (d, t) = _broadcast(rho, T)
    o = _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, 1.0, runs=int(runs), blocks=int(blocks),
                    t_max=float(t_max), t_cut=float(t_cut), diffusion=bool(diffusion), engine=str(engine), lmp=str(lmp))
    return Result(_ktc.green_kubo(_pot(pot), d, t, o, threads or _DEFAULT_THREADS), shape, "green_kubo")


def sllod_shear(pot, rho, T, rate, N=1024, steps=20000, dt=0.01, equilibration=-1, blocks=16, thermostat="gaussian",
                seed=1, m=1.0, k_B=1.0, skin=0.3, engine="native", lmp="lmp", threads=None):
    """η(γ̇), N1, N2 by SLLOD with Lees–Edwards boundaries (ktc-md-transport shear): ``.eta,
    .eta_err, .P_xy, .P_xy_err, .N1, .N1_err, .N2, .N2_err, .T_measured, .PV_pot, .status``
    (rho, T, rate broadcast). ``engine="lammps"``: LAMMPS' deforming box (docs/md_transport.md)."""
    shape, (d, t, g) = _broadcast(rho, T, rate)
    o = _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, 1.0, blocks=int(blocks), thermostat=str(thermostat),
                    engine=str(engine), lmp=str(lmp))
    return Result(_ktc.sllod_shear(_pot(pot), d, t, g, o, threads or _DEFAULT_THREADS), shape, "sllod_shear")


def heat_flow(pot, rho, T, N=1024, steps=20000, dt=0.01, equilibration=-1, elongation=4.0, slabs=32, swap_every=20,
              blocks=8, seed=1, m=1.0, k_B=1.0, skin=0.3, engine="native", lmp="lmp", threads=None):
    """κ by Müller-Plathe's heat flow (ktc-md-transport heat): ``.kappa, .kappa_err, .flux,
    .flux_err, .gradient, .gradient_err, .T_hot, .T_cold, .T_measured, .status``.
    ``engine="lammps"``: LAMMPS' fix thermal/conductivity."""
    shape, (d, t) = _broadcast(rho, T)
    o = _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, elongation, slabs=int(slabs), swap_every=int(swap_every),
                    blocks=int(blocks), engine=str(engine), lmp=str(lmp))
    return Result(_ktc.heat_flow(_pot(pot), d, t, o, threads or _DEFAULT_THREADS), shape, "heat_flow")


def enskog_ratios(dim, b_rho, chi):
    """Enskog's η/η0, κ/κ0, D/D0 for hard disks (2D) or spheres (3D): ``{"eta", "kappa", "D"}``."""
    return _ktc.enskog_ratios(int(dim), float(b_rho), float(chi))


def equivalent_hard_body(dim, rho, thermal_pressure_ratio):
    """The hard body with 1 + bρχ = (1/ρk)(∂P/∂T)_V: sigma, packing, chi, b_rho, the Enskog ratios, status."""
    return _ktc.equivalent_hard_body(int(dim), float(rho), float(thermal_pressure_ratio))


__all__ += ["bird_shear", "refit", "bird_equilibrium", "md_eos", "green_kubo", "sllod_shear", "heat_flow", "enskog_ratios", "equivalent_hard_body"]
