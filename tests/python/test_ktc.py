"""The Python package against the apps (the same C++ underneath), and its array rules.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at the build tree's python/ and KTC_BUILD_DIR
at the build tree, so the apps there are the reference.
"""
import csv
import io
import json
import os
import subprocess
import warnings

import numpy as np
import pytest

import ktc

BUILD = os.environ.get("KTC_BUILD_DIR", "build")


def app(name, *args):
    out = subprocess.run([os.path.join(BUILD, "apps", name), *map(str, args), "--format", "csv"],
                         capture_output=True, text=True, check=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


def app_rows(name, *args):
    """The rows of a run that may end with exit status 3 (a row's status not ok: short runs)."""
    p = subprocess.run([os.path.join(BUILD, "apps", name), *map(str, args), "--format", "csv", "--quiet"],
                       capture_output=True, text=True)
    assert p.returncode in (0, 3), p.stderr
    return list(csv.DictReader(io.StringIO(p.stdout)))


def test_table4_eta_kappa_equal_the_app_to_the_last_digit():
    T = [0.01, 0.1, 0.3, 1, 3, 10]
    rows = app("ktc-viscosity", "--T", ",".join(map(str, T)), "--threads", 2)
    r = ktc.transport(ktc.potential("lucy"), T, threads=2)
    assert r.eta.tolist() == [float(x["eta"]) for x in rows]
    assert r.kappa.tolist() == [float(x["kappa"]) for x in rows]
    assert r.eta_error.tolist() == [float(x["eta_error"]) for x in rows]
    assert list(r.status) == [x["status"] for x in rows]
    c = ktc.transport(ktc.potential("lucy"), [0.5, 1], order="converged", threads=2)
    rows = app("ktc-viscosity", "--T", "0.5,1", "--order", "converged", "--threads", 2)
    assert c.eta.tolist() == [float(x["eta"]) for x in rows]
    assert c.eta_order.tolist() == [int(x["eta_order"]) for x in rows]
    assert c.nD.tolist() == [float(x["nD"]) for x in rows] and c.nD_error.tolist() == [float(x["nD_error"]) for x in rows]
    assert c.nD_order.tolist() == [int(x["nD_order"]) for x in rows]
    assert c.nD[1] > r.nD[3] and c.nD_order[1] >= 2  # at T = 1: converged above the first order (a variational bound)


def test_lennard_jones_omega22_star_against_the_app():
    # The app controls Ω(1,1) and Ω(2,2) together, ktc.omega the one asked for: both to 1e-10.
    rows = app("ktc-viscosity", "--potential", "lj", "--dim", 3, "--T", "1,2", "--omega")
    o = ktc.omega(ktc.potential("lj", dim=3), [1, 2], 2, 2)
    np.testing.assert_allclose(o.omega_star, [float(x["omega22_star"]) for x in rows], rtol=1e-9)
    assert all(o.ok)


def test_virial_equals_the_app_to_the_last_digit():
    rows = app("ktc-virial", "--T", "0.5,1,2")
    v = ktc.virial(ktc.potential("lucy"), [0.5, 1, 2], threads=1)
    for key in ("B2", "B3", "dB2_dT", "dB3_dT", "B2_error", "B3_error"):
        assert getattr(v, key).tolist() == [float(x[key]) for x in rows], key


def test_deflection_on_a_grid_equals_the_app_to_the_last_digit():
    rows = app("ktc-scatter", "--E", "0.5,1,2.5,10", "--b", "0,0.3,0.6,0.95")
    E = np.array([0.5, 1, 2.5, 10])[:, None]
    b = np.array([0, 0.3, 0.6, 0.95])[None, :]
    d = ktc.deflection(ktc.potential("lucy"), E, b)
    assert d.chi.shape == (4, 4)
    assert d.chi.ravel().tolist() == [float(x["chi"]) for x in rows]
    assert d.r0.ravel().tolist() == [float(x["r0"]) for x in rows]


def test_shapes_dtypes_and_broadcasting():
    p = ktc.potential("lucy", h=2)
    assert p.spec == "lucy:dim=2,h=2"
    assert p.range == 2 and p.dim == 2
    r32 = np.linspace(0, 3, 7, dtype=np.float32).reshape(7, 1)
    phi = p.phi(r32)
    assert phi.dtype == np.float64 and phi.shape == (7, 1)
    assert p.phi(0.0).shape == ()
    assert p.phi([0.5, 1.0]).shape == (2,)
    t = ktc.transport(p, np.float32(1.0))
    assert t.eta.shape == () and t.eta.dtype == np.float64
    t = ktc.transport(p, [[1.0, 2.0]])
    assert t.eta.shape == (1, 2)
    d = ktc.deflection(p, 1.0, [0.1, 0.2, 0.3])
    assert d.chi.shape == (3,) and d.status.shape == (3,)
    assert ktc.interpolation_formula([1.0, 2.0]).shape == (2,)
    assert ktc.interpolation_formula(1.0) == pytest.approx(1.18)
    names = [e["name"] for e in ktc.potentials()]
    assert "lucy" in names and "lennard-jones" in names


def test_bad_input_raises_value_error_with_ktc_message():
    with pytest.raises(ValueError, match="h = -1"):
        ktc.potential("lucy", h=-1)
    with pytest.raises(ValueError, match="unknown potential|nosuch"):
        ktc.potential("nosuch")
    with pytest.raises(ValueError):
        ktc.transport(ktc.potential("lucy"), -1.0)
    with pytest.raises(ValueError):
        ktc.deflection(ktc.potential("lucy"), -1.0, 0.5)


def test_budget_exhausted_returns_values_and_warns():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        r = ktc.transport(ktc.potential("lj", dim=3), 1.0, max_evaluations=2_000_000)
    assert any(issubclass(x.category, ktc.ConvergenceWarning) for x in w)
    assert r.status == "budget_exhausted" and not r.ok
    assert np.isfinite(r.eta) and r.eta_error > 0
    assert abs(r.eta - 0.2803) < max(5 * r.eta_error, 0.01)  # LJ η*(T* = 1), first order


def test_version_and_result_dict():
    assert ktc.__version__
    r = ktc.virial(ktc.potential("lucy"), [1.0])
    d = r.to_dict()
    assert set(d) >= {"B2", "B2_error", "B3", "status"}


def test_tabulated_lucy_reproduces_lucy_eta_within_its_interpolation_error(tmp_path):
    lucy = ktc.potential("lucy")
    r = np.linspace(0, 1, 401)
    phi = lucy.phi(r)
    phi[-1] = 0.0
    tab = ktc.tabulated_potential(r, phi, dim=2)
    assert 0 < tab.interpolation_error < 1e-7
    T = [0.3, 1.0, 3.0]
    a, b = ktc.transport(tab, T), ktc.transport(lucy, T)
    assert np.all(np.abs(a.eta / b.eta - 1) < 20 * tab.interpolation_error / tab.info["max_phi"] + 1e-9)
    # The same table from a file through the app: the same digits as from Python.
    f = tmp_path / "lucy.txt"
    np.savetxt(f, np.column_stack([r, phi]), fmt="%.17g")
    rows = app("ktc-viscosity", "--potential", f"table:file={f},dim=2", "--T", "0.3,1,3")
    assert [float(x["eta"]) for x in rows] == a.eta.tolist()


def test_argon_in_si_units_equals_the_reduced_result_scaled():
    # η_SI(T) = η*(kT/ε) √(mε)/σ² (3D): the chain is scale-covariant, so to rounding.
    sigma, eps, m = 3.405e-10, 119.8 * ktc.k_B, 39.948 * ktc.u
    si = ktc.transport(ktc.potential("lj", dim=3, sigma=sigma, epsilon=eps), 300.0, m=m, k_B=ktc.k_B)
    red = ktc.transport(ktc.potential("lj", dim=3), 300.0 / 119.8)
    assert si.ok and red.ok
    assert si.eta == pytest.approx(red.eta * np.sqrt(m * eps) / sigma**2, rel=1e-12)
    assert 2.2e-5 < si.eta < 2.4e-5  # Pa·s: argon's 22.9 µPa·s at 300 K, to the model's accuracy


@pytest.mark.parametrize("name", ["table4", "argon", "tabulated"])
def test_examples_run(name):
    here = os.path.dirname(os.path.abspath(__file__))
    script = os.path.join(here, "..", "..", "examples", name + ".py")
    package = os.path.dirname(os.path.dirname(os.path.abspath(ktc.__file__)))
    env = {**os.environ, "PYTHONPATH": package + os.pathsep + os.environ.get("PYTHONPATH", "")}
    out = subprocess.run(["/usr/bin/python3", script], capture_output=True, text=True, check=True, env=env)
    assert out.stdout.strip()


def test_md_entry_points_equal_the_apps_for_the_same_seed():
    lucy = ktc.potential("lucy")
    rows = app("ktc-md-transport", "green-kubo", "--N", 64, "--steps", 2000, "--t-max", 0.5, "--t-cut", 0.4, "--blocks", 4,
               "--runs", 2, "--threads", 2)
    g = ktc.green_kubo(lucy, 4, 1, N=64, steps=2000, t_max=0.5, t_cut=0.4, blocks=4, runs=2, threads=2)
    assert g.eta.tolist() == float(rows[0]["eta"]) and g.kappa.tolist() == float(rows[0]["kappa"])
    rows = app("ktc-md-transport", "shear", "--N", 64, "--steps", 1000, "--rate", "0.2,0.4", "--threads", 2)
    s = ktc.sllod_shear(lucy, 4, 1, [0.2, 0.4], N=64, steps=1000, threads=2)
    assert s.eta.tolist() == [float(r["eta"]) for r in rows if r["kind"] == "sllod"]  # run i: seed + i, both
    rows = app("ktc-eos", "--rho", "1,4", "--T", 1, "--N", 64, "--steps", 200)
    e = ktc.md_eos(lucy, [1, 4], 1, N=64, steps=200)
    assert e.PV_pot.tolist() == [float(r["PV_pot"]) for r in rows]
    h = ktc.heat_flow(lucy, 4, 1, N=256, steps=1000, slabs=16, swap_every=20, blocks=4)
    assert h.kappa > 0 and h.T_hot > h.T_cold
    hb = ktc.equivalent_hard_body(2, 2.5, 1.5)
    assert hb["status"] == "ok" and 0 < hb["packing"] < 1
    b = ktc.bird_equilibrium(lucy, 1.0, particles=2000, collisions=20000)
    assert abs(b.eta - 1.2137) < 5 * b.eta_error + 0.05


def test_state_point_i_is_the_apps_row_i_for_the_same_seed():
    # One rule, the library's ktc::state_point_seed (ktc/core/seeds.hpp): state point i runs on seed + i
    # (times the runs for Green–Kubo), in every app as in Python — the same numbers, point by point.
    lucy = ktc.potential("lucy")
    gk = ("--N", 64, "--steps", 1000, "--t-max", 0.5, "--t-cut", 0.4, "--blocks", 4, "--runs", 2, "--seed", 5)
    rows = app_rows("ktc-md-transport", "green-kubo", "--T", "1,2", *gk)
    g = ktc.green_kubo(lucy, 4, [1, 2], N=64, steps=1000, t_max=0.5, t_cut=0.4, blocks=4, runs=2, seed=5, threads=2)
    assert g.eta.tolist() == [float(r["eta"]) for r in rows] and g.kappa.tolist() == [float(r["kappa"]) for r in rows]
    assert g.steps.tolist() == [int(r["steps"]) for r in rows]
    rows = app_rows("ktc-md-transport", "shear", "--rho", "3,4", "--rate", "0.2,0.4", "--N", 64, "--steps", 400, "--seed", 5)
    s = ktc.sllod_shear(lucy, [[3], [4]], 1, [0.2, 0.4], N=64, steps=400, seed=5, threads=2)  # element (p, k): p·2 + k
    assert np.ravel(s.eta).tolist() == [float(r["eta"]) for r in rows if r["kind"] == "sllod"]
    assert np.ravel(s.steps).tolist() == [int(r["steps"]) for r in rows if r["kind"] == "sllod"]
    heat = ("--N", 256, "--steps", 600, "--slabs", 16, "--swap-every", 20, "--blocks", 2, "--seed", 5)
    rows = app_rows("ktc-md-transport", "heat", "--T", "1,2", *heat)
    h = ktc.heat_flow(lucy, 4, [1, 2], N=256, steps=600, slabs=16, swap_every=20, blocks=2, seed=5, threads=2)
    assert h.kappa.tolist() == [float(r["kappa"]) for r in rows]
    mix = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5;m=2"], rule="mean-range")
    rows = app_rows("ktc-md-transport", "binary", "--species", "A=lucy:h=1", "--species", "B=lucy:h=1.5;m=2", "--rule",
               "mean-range", "--rho", 0.5, "--T", "1,2", "--N", 64, "--steps", 400, "--t-max", 0.2, "--blocks", 4,
               "--seed", 5)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ktc.ConvergenceWarning)  # 400 steps: inaccurate, as the app's rows say
        b = ktc.green_kubo_binary(mix, 0.5, [1, 2], [0.5, 0.5], N=64, steps=400, t_max=0.2, blocks=4, seed=5, threads=2)
    assert b.D12.tolist() == [float(r["D12"]) for r in rows]
    rows = app_rows("ktc-bird", "shear", "--T", "0.5,1", "--rate", 0.05, "--collisions", 100000, "--N", 200, "--seed", 5)
    bs = ktc.bird_shear(lucy, [0.5, 1], 0.05, particles=200, collisions=100000, seed=5, threads=2)
    assert bs.eta.tolist() == [float(r["eta"]) for r in rows]
    assert bs.steps.tolist() == [int(r["steps"]) for r in rows]
    assert bs.collisions.tolist() == [int(r["collisions"]) for r in rows]


def test_bird_shear_and_refit_against_the_apps():
    lucy = ktc.potential("lucy")
    rows = app("ktc-bird", "shear", "--T", 1, "--rate", 0.05, "--collisions", 200000, "--N", 500, "--threads", 1)
    b = ktc.bird_shear(lucy, 1.0, 0.05, particles=500, collisions=200000, threads=1)
    assert b.eta.tolist() == float(rows[0]["eta"])
    rows = app("ktc-bird", "equilibrium", "--T", 1, "--collisions", 20000, "--N", 2000, "--rtol", 1e-3, "--threads", 1)
    b = ktc.bird_equilibrium(lucy, 1.0, particles=2000, collisions=20000, rtol=1e-3, threads=1)
    assert b.eta.tolist() == float(rows[0]["eta"])
    T = 0.01 * 1000.0 ** (np.arange(31) / 30.0)
    rows = app("ktc-viscosity", "--refit", "--T", "log:0.01:10:31")
    f = ktc.refit(T, ktc.transport(lucy, T).eta)
    assert f["a"] == pytest.approx(float(rows[0]["a"]), rel=1e-9)
    assert f["c"] == pytest.approx(float(rows[0]["c"]), rel=1e-9)


def test_the_apps_in_si_units_give_pythons_digits():
    sigma, eps, m = 3.405e-10, 119.8 * ktc.k_B, 39.948 * ktc.u
    spec = f"lj:dim=3,sigma={sigma!r},eps={eps!r}"
    rows = app("ktc-viscosity", "--units", "si", "--potential", spec, "--m", repr(m), "--T", "300,500", "--rtol", 1e-6)
    py = ktc.transport(ktc.potential(spec), [300.0, 500.0], m=m, k_B=ktc.k_B, rtol=1e-6)
    assert all(py.ok)
    assert [float(r["eta"]) for r in rows] == py.eta.tolist()
    assert [float(r["kappa"]) for r in rows] == py.kappa.tolist()
    rows = app("ktc-virial", "--units", "si", "--potential", spec, "--T", "300")
    v = ktc.virial(ktc.potential(spec), 300.0, k_B=ktc.k_B)
    assert float(rows[0]["B2"]) == v.B2  # m³
    assert -3e-29 < v.B2 < 0  # argon's B2(300 K) ≈ −16 cm³/mol = −2.6e-29 m³ per molecule


def test_md_apps_in_si_units_are_the_reduced_runs_at_the_same_kT():
    # T = 1/k_B kelvin is kT = 1: the same trajectory, so the same numbers (κ carries one k_B).
    T = repr(1 / ktc.k_B)
    a = app("ktc-eos", "--rho", 4, "--T", 1, "--N", 64, "--steps", 200)[0]
    b = app("ktc-eos", "--units", "si", "--rho", 4, "--T", T, "--N", 64, "--steps", 200)[0]
    assert float(a["PV_pot"]) == float(b["PV_pot"])
    e = ktc.md_eos(ktc.potential("lucy"), 4, 1 / ktc.k_B, N=64, steps=200, k_B=ktc.k_B)
    assert e.PV_pot.tolist() == float(a["PV_pot"])
    a = app("ktc-md-transport", "green-kubo", "--N", 64, "--steps", 1000, "--t-max", 0.5, "--t-cut", 0.4, "--blocks", 4)[0]
    b = app("ktc-md-transport", "green-kubo", "--units", "si", "--T", T, "--N", 64, "--steps", 1000, "--t-max", 0.5, "--t-cut", 0.4,
            "--blocks", 4)[0]
    assert float(b["eta"]) == pytest.approx(float(a["eta"]), rel=1e-12)
    assert float(b["kappa"]) == pytest.approx(float(a["kappa"]) * ktc.k_B, rel=1e-12)
    g = ktc.green_kubo(ktc.potential("lucy"), 4, 1 / ktc.k_B, N=64, steps=1000, t_max=0.5, t_cut=0.4, blocks=4,
                       k_B=ktc.k_B)
    assert g.eta.tolist() == float(b["eta"]) and g.kappa.tolist() == float(b["kappa"])


def md_json(*args):
    """ktc-md-transport's JSON (meta and rows) and its exit status."""
    p = subprocess.run([os.path.join(BUILD, "apps", "ktc-md-transport"), *map(str, args), "--format", "json", "--quiet"],
                       capture_output=True, text=True)
    return (json.loads(p.stdout) if p.stdout else None), p.returncode, p.stderr


def test_md_in_si_units_takes_its_defaults_in_the_potentials_own_units():
    # Issue 31: with --units si the MD apps read their reduced defaults as SI (dt = 0.01 s, t_max = 4 s:
    # refused). They are now the reduced default times the potential's own unit: tau = sigma (m/eps)^1/2
    # for the times. Argon near its triple point (rho* = 0.84, T* = 0.7, where Green-Kubo's default
    # dt = 0.01 tau passes the time-step check), on the default dt and t_max, short.
    sigma, eps, m = 3.405e-10, 119.8 * ktc.k_B, 39.948 * ktc.u
    tau = sigma * (m / eps) ** 0.5
    run = ("--N", 108, "--steps", 3200, "--threads", 2)
    si, rc, err = md_json("green-kubo", "--units", "si", "--potential", f"lj:sigma={sigma!r},eps={eps!r},rc={2.5 * sigma!r}",
                          "--m", repr(m), "--rho", repr(0.84 / sigma ** 3), "--T", repr(0.7 * eps / ktc.k_B), *run)
    assert rc in (0, 3), err  # taken: a table, whatever the statistics say of it
    red, rc_red, err = md_json("green-kubo", "--potential", "lj:rc=2.5", "--rho", 0.84, "--T", 0.7, *run)
    assert rc_red in (0, 3), err
    for key in ("dt", "t_max"):  # L (m/E)^1/2 times the reduced default, as the app computes it (to an ulp)
        assert float(si["meta"][key]) == pytest.approx(float(red["meta"][key]) * tau, rel=4e-16), key
    # the same run in other units: eta* = eta sigma^2/(m eps)^1/2 agrees within the errors (same seed)
    a, b = si["rows"][0], red["rows"][0]
    scale = (m * eps) ** 0.5 / sigma ** 2
    assert abs(a["eta"] / scale - b["eta"]) < 3 * ((a["eta_error"] / scale) ** 2 + b["eta_error"] ** 2) ** 0.5


def test_md_in_si_units_takes_the_default_state_in_the_potentials_own_units():
    # rho and T when not given: 1/L^D and E/k_B times the reduced defaults (L = h, E = 1/h^2 for a
    # unit-integral kernel in 2D), so that the run is the reduced one: PV_pot/(kT) agrees within its
    # standard error (the two runs round differently, and MD amplifies it: 8e-7 apart here).
    h, m = 2e-9, 1e-25
    si, rc, err = md_json("green-kubo", "--units", "si", "--potential", f"lucy:h={h!r}", "--m", repr(m), "--N", 64,
                          "--steps", 1000, "--runs", 1, "--blocks", 2, "--threads", 1)
    red, rc_red, _ = md_json("green-kubo", "--N", 64, "--steps", 1000, "--runs", 1, "--blocks", 2, "--threads", 1)
    assert rc in (0, 3) and rc_red in (0, 3), err
    a, b = si["rows"][0], red["rows"][0]
    assert a["rho"] == pytest.approx(b["rho"] / h ** 2, rel=4e-16)
    assert a["T"] == pytest.approx(b["T"] * (1 / h ** 2) / ktc.k_B, rel=4e-16)
    assert float(si["meta"]["dt"]) == pytest.approx(float(red["meta"]["dt"]) * h * (m * h ** 2) ** 0.5, rel=4e-16)
    pv_si, pv_si_error = a["PV_pot"] / (ktc.k_B * a["T"]), a["PV_pot_error"] / (ktc.k_B * a["T"])
    pv, pv_error = b["PV_pot"] / b["T"], b["PV_pot_error"] / b["T"]
    assert abs(pv_si - pv) < 3 * (pv_si_error ** 2 + pv_error ** 2) ** 0.5


def test_bird_in_si_units_scales_to_the_reduced_run():
    # Hoover–Posch 2D with σ, ε of argon's size at 300 K against the reduced run at kT/ε: η*
    # scales by √(mε)/σ (2D), κ* by k_B√(ε/m)/σ. The two chains see different roundings, so they
    # agree statistically; the χ table must span the SI energies (else every χ would be exact).
    sigma, eps, m, T = 3.4e-10, 1.6e-21, 39.948 * ktc.u, 300.0
    opts = ("--N", 2000, "--collisions", 200000, "--threads", 1)
    si = app("ktc-bird", "equilibrium", "--units", "si", "--potential", f"hp:sigma={sigma!r},eps={eps!r}", "--m", repr(m),
             "--T", T, *opts)[0]
    red = app("ktc-bird", "equilibrium", "--potential", "hp:sigma=1,eps=1", "--T", repr(T * ktc.k_B / eps), *opts)[0]
    eta_scale, kappa_scale = (m * eps) ** 0.5 / sigma, ktc.k_B * (eps / m) ** 0.5 / sigma
    for key, scale in (("eta", eta_scale), ("kappa", kappa_scale)):
        a, ea = float(si[key]) / scale, float(si[key + "_error"]) / scale
        b, eb = float(red[key]), float(red[key + "_error"])
        assert abs(a - b) < 4 * (ea ** 2 + eb ** 2) ** 0.5, key
    assert int(si["exact_chi"]) < 1e-3 * int(si["collisions"])
    py = ktc.bird_equilibrium(ktc.potential(f"hp:sigma={sigma!r},eps={eps!r}"), T, particles=2000, collisions=200000,
                              m=m, k_B=ktc.k_B, threads=1)
    assert py.eta.tolist() == float(si["eta"]) and py.kappa.tolist() == float(si["kappa"])
    with pytest.raises(subprocess.CalledProcessError):
        app("ktc-bird", "equilibrium", "--units", "si")  # Table 4's temperatures are reduced


@pytest.mark.skipif(subprocess.run(["sh", "-c", "command -v lmp"], capture_output=True).returncode != 0,
                    reason="lmp not found (apt-get install lammps)")
def test_md_entry_points_run_in_lammps_with_the_apps_digits():
    lucy = ktc.potential("lucy")
    rows = app("ktc-md-transport", "heat", "--engine", "lammps", "--N", 256, "--steps", 2000, "--slabs", 16,
               "--swap-every", 20, "--blocks", 4, "--threads", 1)
    h = ktc.heat_flow(lucy, 4, 1, N=256, steps=2000, slabs=16, swap_every=20, blocks=4, engine="lammps", threads=1)
    assert h.kappa.tolist() == float(rows[0]["kappa"]) and h.T_hot > h.T_cold
    g = ktc.green_kubo(lucy, 4, 1, N=64, steps=2000, t_max=0.5, t_cut=0.4, blocks=4, runs=1, engine="lammps",
                       threads=1)
    assert np.isfinite(g.eta) and np.isnan(g.D)
    with pytest.raises(ValueError, match="k_B must be 1"):
        ktc.heat_flow(lucy, 4, 1 / ktc.k_B, N=256, steps=2000, k_B=ktc.k_B, engine="lammps")
    with pytest.raises(ValueError, match="must be one of native, lammps"):
        ktc.heat_flow(lucy, 4, 1, N=256, steps=2000, engine="gromacs")


def test_printed_result_is_a_table_of_its_values():
    lucy = ktc.potential("lucy")
    r = ktc.transport(lucy, [0.1, 1.0])
    lines = str(r).splitlines()
    assert lines[0] == "ktc.Result: 2 rows (shape (2,))"
    header = lines[1].split()
    assert header == list(r.to_dict())
    for row, i in zip(lines[2:], range(2)):
        cells = dict(zip(header, row.split()))
        assert float(cells["eta"]) == pytest.approx(r.eta[i], rel=1e-5)
        assert cells["status"] == r.status[i]
    long = ktc.omega(lucy, np.linspace(0.5, 5, 41), 2, 2)
    shown = str(long).splitlines()
    assert len(shown) == 2 + 21 and shown[12].split() == ["..."] * len(long.to_dict())
    assert float(shown[-1].split()[0]) == pytest.approx(long.omega[-1], rel=1e-5)


# Keywords that select what is computed rather than how (no library default stands behind them),
# and the closed forms' reduced units.
_NOT_OPTIONS = {("cross_section", "l"), ("omega", "l"), ("omega", "s"), ("interpolation_formula", "h"),
                ("interpolation_formula", "m"), ("refit", "h"),
                ("tabulated_potential", "dim")}  # the table's dimension: the registry entry's default (2)


def test_every_python_default_is_the_librarys():
    import inspect
    library = ktc._ktc.defaults()
    checked = 0
    for name in dir(ktc):
        f = getattr(ktc, name)
        if name.startswith("_") or not inspect.isfunction(f):
            continue
        for p in inspect.signature(f).parameters.values():
            v = p.default
            if isinstance(v, bool) or not isinstance(v, (int, float)) or (name, p.name) in _NOT_OPTIONS:
                continue
            assert name in library and p.name in library[name], f"ktc.{name}({p.name}={v!r}): a literal default"
            assert v == library[name][p.name], f"ktc.{name}({p.name}={v!r}) but the library's is {library[name][p.name]!r}"
            checked += 1
    assert checked >= 25


def test_green_kubo_target_error_adds_blocks_until_reached():
    lucy = ktc.potential("lucy")
    kw = dict(N=64, steps=1600, equilibration=200, t_max=0.5, t_cut=0.4, blocks=4, diffusion=False, threads=2)
    fixed = ktc.green_kubo(lucy, 4, 1, **kw)
    assert fixed.stop == "steps"
    g = ktc.green_kubo(lucy, 4, 1, target_error=0.1, max_steps=200_000, **kw)
    assert g.stop == "target_reached" and g.status == "ok"
    assert g.eta_error <= 0.1 * g.eta and g.kappa_error <= 0.1 * g.kappa
    e = ktc.green_kubo(lucy, 4, 1, target_error=0.1, target_coefficients=["eta"], **kw)
    assert e.eta_error <= 0.1 * e.eta
    with pytest.warns(ktc.ConvergenceWarning):
        b = ktc.green_kubo(lucy, 4, 1, target_error=0.001, max_steps=4000, **kw)
    assert b.stop == "max_steps" and b.status == "inaccurate"
    for bad in (dict(target_error=1.5), dict(target_error=0.1, target_coefficients=["D"]),
                dict(target_error=0.1, max_steps=10)):
        with pytest.raises(ktc.InvalidArgument):
            ktc.green_kubo(lucy, 4, 1, **kw, **bad)
    with pytest.raises(TypeError):
        ktc.green_kubo(lucy, 4, 1, target_error=0.1, target_coefficients=[1], **kw)
