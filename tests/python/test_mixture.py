"""ktc.mixture, ktc.mixture_transport and ktc.green_kubo_binary: the same numbers as ktc-mixture,
ktc-md-transport binary and the C++ tests (tests/test_mixture_transport.cpp), the pure fluid as a
mixture of identical species, and the refusals."""
import csv
import io
import math
import os
import subprocess
import warnings

import numpy as np
import pytest

import ktc

BUILD = os.environ.get("KTC_BUILD_DIR", "build")


def app(*args, program="ktc-mixture"):
    out = subprocess.run([os.path.join(BUILD, "apps", program), *map(str, args), "--format", "csv"],
                         capture_output=True, text=True, check=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


def test_equals_the_app_to_the_last_digit():
    args = ["--species", "A=lucy:h=1", "--species", "B=lucy:h=1.5;m=2", "--rule", "mean-range", "--T", "0.5,2",
            "--x", "0.3,0.7", "--x", "0.6,0.4", "--order", "2", "--rtol", "1e-8"]
    rows = app(*args)
    m = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5;m=2"], rule="mean-range")
    r = ktc.mixture_transport(m, [0.5, 2], [[0.3, 0.7], [0.6, 0.4]], order=2, rtol=1e-8, threads=1)
    assert r.eta.shape == (2, 2)
    for name in ["eta", "eta_error", "kappa", "kappa_prime", "nD_A_B", "fick_A_B", "DT_A", "kT_B", "alphaT_A_B"]:
        assert np.ravel(getattr(r, name)).tolist() == [float(x[name]) for x in rows], name
    assert list(np.ravel(r.status)) == [x["status"] for x in rows]


def test_identical_species_are_the_pure_fluid():
    pure = ktc.transport(ktc.potential("lucy"), [0.3, 1.0], order=3, rtol=1e-10, threads=1)
    m = ktc.mixture([("A", "lucy", 1.0), ("B", "lucy", 1.0)], pairs={("A", "B"): "lucy"})
    r = ktc.mixture_transport(m, [0.3, 1.0], [0.25, 0.75], order=3, rtol=1e-10, threads=1)
    np.testing.assert_allclose(r.eta, pure.eta, rtol=1e-9)
    np.testing.assert_allclose(r.kappa, pure.kappa, rtol=1e-9)
    # the mixture controls every Omega (l, s) it uses; ktc.transport does not refine for nD's odd l
    np.testing.assert_allclose(r.nD_A_B, pure.nD, rtol=1e-6)
    assert np.all(np.abs(r.kT_A) < 1e-12)


def test_hard_disks_first_order_in_closed_form():
    m = ktc.mixture(["A=hard-disk", "B=hard-disk:sigma=2.2;m=6.5"], rule="lorentz-berthelot")
    r = ktc.mixture_transport(m, 1.3, [0.2, 0.8], order=1)
    mu = 6.5 / 7.5
    assert r.nD_A_B[0] == pytest.approx(1 / (2 * 1.6) * math.sqrt(1.3 / (2 * math.pi * mu)), rel=1e-14)


def test_refusals():
    m = ktc.mixture(["A=hard-disk", "B=hard-disk:sigma=2;m=3"], rule="lorentz-berthelot")
    with pytest.raises(ValueError, match="sum to 1"):
        ktc.mixture_transport(m, 1.0, [0.3, 0.6])
    with pytest.raises(ValueError, match="one per species"):
        ktc.mixture_transport(m, 1.0, [0.3, 0.3, 0.4])
    with pytest.raises(ValueError, match="no mixing rule"):
        ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5"])
    with pytest.raises(ValueError, match="invalid argument m = "):
        ktc.mixture(["A=lucy:h=1;m=-1", "B=lucy:h=1.5"], rule="mean-range")
    with pytest.raises(ValueError, match="mean-range"):
        ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5"], rule="lorentz-berthelot")
    with pytest.raises(TypeError):
        ktc.mixture_transport("not a mixture", 1.0, [0.5, 0.5])
    with pytest.raises(ValueError):
        ktc.mixture(["A=lucy"], rule="arithmetic")
    assert ktc.mixing_rules() == ["none", "lorentz-berthelot", "mean-range", "mean-kernel"]


def test_not_converged_warns():
    m = ktc.mixture(["A=hard-disk", "B=hard-disk:sigma=2;m=3"], rule="lorentz-berthelot")
    with pytest.warns(ktc.ConvergenceWarning):
        r = ktc.mixture_transport(m, 1.0, [0.5, 0.5], order="converged", max_order=2, tol=1e-12)
    assert not r.ok[0]


def test_si_units_give_he_ar_diffusion_in_m2_per_s():
    # He-Ar, LJ (HCB) + Lorentz-Berthelot, 300 K, 1 atm: the SI run of the app and of Python agree to
    # the digit, and with the reduced-units run of examples/noble_gas_mixtures.py (0.75481 cm^2/s at order 2).
    he = f"He=lj:sigma=2.576e-10,eps={10.22 * ktc.k_B!r};m={4.0026 * ktc.u!r}"
    ar = f"Ar=lj:sigma=3.418e-10,eps={124.0 * ktc.k_B!r};m={39.948 * ktc.u!r}"
    rows = app("--species", he, "--species", ar, "--rule", "lorentz-berthelot", "--units", "si", "--T", 300, "--order", 2,
               "--rtol", "1e-8")
    m = ktc.mixture([he, ar], rule="lorentz-berthelot", dim=3)
    r = ktc.mixture_transport(m, 300.0, [0.5, 0.5], order=2, rtol=1e-8, k_B=ktc.k_B, threads=1)
    assert r.nD_He_Ar[0] == float(rows[0]["nD_He_Ar"])
    n = 101325.0 / (ktc.k_B * 300.0)
    assert r.nD_He_Ar[0] / n * 1e4 == pytest.approx(0.75481, abs=1e-5)


def test_green_kubo_binary_equals_the_app_to_the_last_digit():
    rows = app("binary", "--species", "A=lucy:h=1", "--species", "B=lucy:h=1.5;m=2", "--rule", "mean-range",
               "--rho", "0.2,0.4", "--x", "0.25,0.75", "--N", "64", "--steps", "4000", "--dt", "0.04", "--t-max", "2",
               "--t-cut", "1.8", "--threads", "1", "--quiet", program="ktc-md-transport")
    m = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5;m=2"], rule="mean-range")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ktc.ConvergenceWarning)
        r = ktc.green_kubo_binary(m, [0.2, 0.4], 1.0, [0.25, 0.75], N=64, steps=4000, dt=0.04, t_max=2, t_cut=1.8,
                                  threads=1)
    # the first state point: one seed (Python seeds state point i with seed + i, as ktc.green_kubo; the app uses --seed for all)
    assert r.D12.shape == (2,)
    assert float(rows[0]["x_A"]) == 0.25 and r.x_A[0] == 0.25
    for name in ["D12", "D12_error", "eta", "kappa", "kappa_error", "energy_per_current", "D_A", "D_B", "T_measured"]:
        assert getattr(r, name)[0] == float(rows[0][name]), name
    assert r.status[0] == rows[0]["status"]


def test_green_kubo_binary_refuses_what_is_not_a_binary():
    three = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5", "C=lucy:h=2"], rule="mean-range")
    with pytest.raises(ValueError, match="binary mixture has 2"):
        ktc.green_kubo_binary(three, 0.2, 1.0, [0.2, 0.3, 0.5], N=64, steps=100)
    m = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5;m=2"], rule="mean-range")
    with pytest.raises(ValueError, match="at least 1"):
        ktc.green_kubo_binary(m, 0.2, 1.0, [0.001, 0.999], N=64, steps=100)
    with pytest.raises(ValueError, match="sum to 1"):
        ktc.green_kubo_binary(m, 0.2, 1.0, [0.3, 0.6], N=64, steps=100)


def test_pressure_gives_the_diffusion_coefficient_in_m2_per_s():
    # He-Ar at 300 K and 1 atm, SI: D_He_Ar = nD_He_Ar / n with n = p/(k_B T), beside nD_He_Ar, in
    # Python (p=) and in the app (--p) to the digit; 0.75481 cm^2/s at order 2 (examples/noble_gas_mixtures.py).
    he = f"He=lj:sigma=2.576e-10,eps={10.22 * ktc.k_B!r};m={4.0026 * ktc.u!r}"
    ar = f"Ar=lj:sigma=3.418e-10,eps={124.0 * ktc.k_B!r};m={39.948 * ktc.u!r}"
    m = ktc.mixture([he, ar], rule="lorentz-berthelot", dim=3)
    r = ktc.mixture_transport(m, 300.0, [0.5, 0.5], order=2, rtol=1e-8, k_B=ktc.k_B, threads=1, p=101325.0)
    n = 101325.0 / (ktc.k_B * 300.0)
    assert r.D_He_Ar[0] == pytest.approx(r.nD_He_Ar[0] / n, rel=1e-15)
    assert r.D_He_Ar_error[0] == pytest.approx(r.nD_He_Ar_error[0] / n, rel=1e-15)
    assert r.D_He_Ar[0] * 1e4 == pytest.approx(0.75481, abs=1e-5)
    out = subprocess.run([os.path.join(BUILD, "apps", "ktc-mixture"), "--species", he, "--species", ar, "--rule",
                          "lorentz-berthelot", "--units", "si", "--T", "300", "--order", "2", "--rtol", "1e-8", "--p",
                          "101325", "--format", "csv"], capture_output=True, text=True, check=True).stdout
    header = out.splitlines()[0].split(",")
    assert header.index("D_He_Ar") == header.index("nD_He_Ar_error") + 1  # beside nD_He_Ar
    row = list(csv.DictReader(io.StringIO(out)))[0]
    assert float(row["D_He_Ar"]) == r.D_He_Ar[0] and float(row["D_He_Ar_error"]) == r.D_He_Ar_error[0]
    hs = ktc.mixture(["A=hard-sphere", "B=hard-sphere;m=2"], rule="lorentz-berthelot")
    assert not hasattr(ktc.mixture_transport(hs, 1.0, [0.5, 0.5]), "D_A_B")  # no pressure, no D
    for bad in [0, -1.0, float("nan"), float("inf")]:
        with pytest.raises(ValueError, match="invalid argument p"):
            ktc.mixture_transport(hs, 1.0, [0.5, 0.5], p=bad)


def test_alpha_T_names_its_species_and_its_sign():
    # alphaT_A_B is the factor of A relative to B: swapping the species' order flips its sign, and the
    # light species of a hard-sphere binary goes to the hot side (alphaT_light_heavy < 0).
    light, heavy = "L=hard-sphere", "H=hard-sphere;m=10"
    lh = ktc.mixture_transport(ktc.mixture([light, heavy], rule="lorentz-berthelot"), 1.0, [0.3, 0.7], order=3)
    hl = ktc.mixture_transport(ktc.mixture([heavy, light], rule="lorentz-berthelot"), 1.0, [0.7, 0.3], order=3)
    assert lh.alphaT_L_H[0] < 0 and lh.kT_L[0] < 0
    assert hl.alphaT_H_L[0] == pytest.approx(-lh.alphaT_L_H[0], rel=1e-12)
    assert not hasattr(lh, "alphaT")
    assert ktc._ktc.thermal_diffusion_convention in ktc.mixture_transport.__doc__
    assert "alphaT_A_B > 0: A to the cold side" in ktc.mixture_transport.__doc__


def test_repr_is_the_mixture_as_text():
    m = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5;m=2", "C=lucy:h=0.8;m=0.25"], pairs=["A-C=lucy:h=0.7"], rule="mean-range")
    text = repr(m)
    assert text == ("ktc.mixture(['A=lucy:dim=2,h=1;m=1', 'B=lucy:dim=2,h=1.5;m=2', 'C=lucy:dim=2,h=0.8;m=0.25'], "
                    "pairs=['A-C=lucy:dim=2,h=0.7'], rule='mean-range')")
    back = eval(text, {"ktc": ktc})
    assert repr(back) == text and back.masses == m.masses and back.names == m.names
    assert [back.pair(i, j).spec for i in range(3) for j in range(3)] == [m.pair(i, j).spec for i in range(3) for j in range(3)]
    lj = ktc.mixture([("He", "lj:sigma=2.576,eps=10.22", 4.0026), ("Ar", "lj:sigma=3.418,eps=124", 39.948)],
                     rule="lorentz-berthelot")
    assert repr(lj) == ("ktc.mixture(['He=lennard-jones:dim=3,eps=10.22,sigma=2.576;m=4.0026', "
                        "'Ar=lennard-jones:dim=3,eps=124,sigma=3.418;m=39.948'], rule='lorentz-berthelot')")
    assert repr(eval(repr(lj), {"ktc": ktc})) == repr(lj)


def test_enskog_mixture_gives_the_numbers_of_the_cpp_test():
    # tests/test_enskog_mixture.cpp's reference binary (tools/enskog_mixture_reference.py, an
    # independent derivation in 30-digit mpmath): m = (1, 2), σ = (1, 1.5), n = (0.1, 0.1), kT = 1.
    chi = [[1.3, 1.2], [1.2, 1.1]]
    d3 = ktc.enskog_mixture_transport(3, [1, 1.5], [1, 2], [0.1, 0.1], 1.0, order=2, chi=chi)
    d2 = ktc.enskog_mixture_transport(2, [1, 1.5], [1, 2], [0.1, 0.1], 1.0, order=2, chi=chi)
    assert d3["eta"].shape == (2,) and d3["chi"].shape == (2, 2) and d3["status"] == "ok"
    assert d3["eta"][0] == pytest.approx(0.2995214230177, rel=1e-12)
    assert d3["kappa"][1] == pytest.approx(0.827710266367312, rel=1e-13)
    assert d3["eta_maxwellian"] == pytest.approx(0.0753468961847372, rel=1e-13)
    assert d2["eta"][1] == pytest.approx(0.443892979032975, rel=1e-13)
    assert d2["K_kappa"].tolist() == pytest.approx([1.34950218271186, 1.48792860901066], rel=1e-13)
    assert d3["diffusion_ratio"][0, 1] == pytest.approx(1 / 1.2, rel=1e-15)
    assert d3["eta_error"][0] < 1e-13 * d3["eta"][0]
    # with the library's contact values (BMCSL 3D, Jenkins–Mancini 2D)
    assert ktc.enskog_mixture_transport(3, [1, 1.5], [1, 2], [0.1, 0.1], 1.0)["kappa"][0] == pytest.approx(0.839458588669053, rel=1e-13)
    assert ktc.enskog_mixture_transport(2, [1, 1.5], [1, 2], [0.1, 0.1], 1.0)["eta"][0] == pytest.approx(0.408239393375802, rel=1e-13)


def test_enskog_mixture_of_identical_species_is_the_one_species_fluid():
    # The one-species theory (ktc.equivalent_hard_body, ktc.enskog_ratios; ktc/dense/enskog.hpp): the
    # hard body of the mixture's thermal pressure is σ = 1 with the mixture's χ; D/D0 = 1/χ; η/η0 and
    # κ/κ0 at the converged order within the four digits of the literature's constants, 2e-4 (bρ)²χ
    # (as tests/test_enskog_mixture.cpp).
    for dim in (2, 3):
        packing = 0.3
        n = (4 if dim == 2 else 6) * packing / math.pi
        b_rho = (2 if dim == 2 else 4) * packing
        dense = ktc.enskog_mixture_transport(dim, [1, 1], [1, 1], [0.4 * n, 0.6 * n], 1.0, order=11)
        dilute = ktc.enskog_mixture_transport(dim, [1, 1], [1, 1], [0.4e-20 * n, 0.6e-20 * n], 1.0, order=11)
        chi = dense["chi"][0, 1]
        assert np.all(np.abs(dense["chi"] / chi - 1) < 1e-14)
        hb = ktc.equivalent_hard_body(dim, n, 1 + b_rho * chi)
        assert hb["sigma"] == pytest.approx(1, rel=1e-12) and hb["chi"] == pytest.approx(chi, rel=1e-12)
        one = ktc.enskog_ratios(dim, b_rho, chi)
        assert dense["diffusion_ratio"][0, 1] == pytest.approx(one["D"], rel=1e-14)
        for name in ("eta", "kappa"):
            N, N0 = dense[name + "_converged_order"], dilute[name + "_converged_order"]
            assert N > 0 and N0 > 0, name
            ratio = dense[name][N - 1] / dilute[name][N0 - 1]
            assert abs(ratio - one[name]) < 2e-4 * b_rho**2 * chi, (dim, name, ratio, one[name])


def test_enskog_mixture_equals_ktc_mixture_enskog_to_the_last_digit():
    rows = app("--enskog", "--species", "A=hard-disk:sigma=1", "--species", "B=hard-disk:sigma=1.5;m=2", "--density", "0.2,0.4",
               "--T", 1, "--order", 2)
    assert [float(r["n"]) for r in rows] == [0.2, 0.4]
    for r in rows:
        n = float(r["n"])
        py = ktc.enskog_mixture_transport(2, [1, 1.5], [1, 2], [0.5 * n, 0.5 * n], 1.0, order=2)
        assert float(r["eta"]) == py["eta"][1] and float(r["kappa_error"]) == py["kappa_error"][1]
        assert float(r["chi_A_B"]) == py["chi"][0, 1] and float(r["K_eta_B"]) == py["K_eta"][1]
        assert float(r["Dratio_B_B"]) == py["diffusion_ratio"][1, 1]
        assert r["status"] == py["status"] == "ok" and r["eta_order"] == "2"


def test_enskog_mixture_refusals():
    with pytest.raises(ValueError, match="one of each per species"):
        ktc.enskog_mixture_transport(2, [1, 1.5], [1], [0.1, 0.1], 1.0)
    with pytest.raises(ValueError, match="symmetric"):
        ktc.enskog_mixture_transport(2, [1, 1.5], [1, 2], [0.1, 0.1], 1.0, chi=[[1.3, 1.2], [1.1, 1.1]])
    p = subprocess.run([os.path.join(BUILD, "apps", "ktc-mixture"), "--enskog", "--species", "A=lucy", "--density", "1"],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "hard body" in p.stderr
