"""The dense fluid by MD: the registry's state-point methods (generated from the library's descriptions),
the EOS, the binary mixture, SLLOD, and Enskog's theory."""
import inspect as _inspect

import numpy as _np

from . import _ktc
from ._arguments import _D, _array, _checked, _int, _optional, _real
from ._results import Result, _summary
from ._dilute import _broadcast

__all__ = ['enskog_mixture_transport', 'enskog_ratios', 'equivalent_hard_body', 'green_kubo', 'green_kubo_binary', 'heat_flow', 'md_eos', 'sllod_shear']


# ---- stochastic methods: one independent run per element (seed + element index) ------------
# Element i runs on the seed ktc::state_point_seed(seed, i, streams) of the library (ktc/core/seeds.hpp):
# seed + i·streams (a method's seeds per state point: Green–Kubo's runs, Enskog's 2, else 1) — the
# apps' row i, digit for digit.

def _md_options(N, steps, dt, equilibration, seed, m, k_B, skin, elongation, **extra):
    """The MD settings for the compiled layer (already converted by _checked); equilibration None:
    steps/10 (the apps' default)."""
    return {"N": N, "steps": steps, "dt": dt, "equilibration": equilibration, "seed": seed, "m": m, "k_B": k_B,
            "skin": skin, "elongation": elongation, **extra}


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
                      blocks=_GB["blocks"], t_max=_GB["t_max"], t_cut=_GB["t_cut"], points=_GB["points"], diffusion=True,
                      seed=_GB["seed"],
                      k_B=_GB["k_B"], skin=_GB["skin"], threads=None):
    """A binary mixture ``mix`` (ktc.mixture, two species) at mole fractions ``x`` by Green–Kubo
    (ktc-md-transport binary): ``.D12`` (Maxwell–Stefan, from the interdiffusion current), ``.eta``,
    ``.kappa`` (at zero diffusion flux), ``.D_A, .D_B`` (each species' self-diffusion) with
    ``_error`` and ``t_cut_``, ``.x_A, .x_B`` (the counts' fractions: round(x N)),
    ``.energy_per_current``, ``.T_measured, .PV_pot, .energy_drift, .steps, .status`` (its description's
    columns, docs/method_reference.md; its options are green_kubo's). The species' masses are the mixture's; rho and T broadcast, state points one after the other, the runs of
    each on ``threads`` (element i's run r: seed ``seed + i·runs + r``). See docs/md_transport.md ("Mixtures")."""
    shape, (d, t) = _broadcast("green_kubo_binary", rho=rho, T=T)
    o = _md_options(N, steps, dt, equilibration, seed, 1.0, k_B, skin, 1.0, runs=runs, blocks=blocks, t_max=t_max,
                    t_cut=t_cut, points=points, diffusion=diffusion)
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


# ---- the registry's state-point MD methods (ktc/methods.hpp), generated -----------------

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
    return _checked()(body)  # the kinds of the description's options (_arguments._DESCRIBED_KINDS)


green_kubo = _state_point_function("green_kubo", notes=(
    "``.D_inf`` is Yeh–Hummer's infinite-box D (3D cubic boxes). State points one after the other, the runs of each "
    "on ``threads``; element i's run r uses the seed ``seed + i·runs + r``. With the LAMMPS engine D is not computed "
    "(NaN). See docs/md_transport.md (the automatic cut-off, the 2D tails)."))
heat_flow = _state_point_function("heat_flow", notes="With the LAMMPS engine: fix thermal/conductivity.")
for _name in _METHODS:  # every other method of the registry, by its own name
    if _METHODS[_name]["state_point"] and _name not in globals():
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
