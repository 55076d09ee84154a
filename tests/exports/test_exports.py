"""The exports read back as their consumers read them (docs/exports.md): each file parsed by the
format's documented grammar and evaluated by the consumer's own rule — written here again from
the consumers' documentation and sources, not from ktc's code — against ktc's values, within the
error the file states. OpenFOAM itself reads the dictionaries in tests/openfoam; SPARTA, Cantera and
Mutation++ are not on this machine, so their grammar and formulas are re-implemented here.

Run by ctest (export_consumers) with PYTHONPATH and KTC_BUILD_DIR set to the build tree."""
import math
import os
import re
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

import ktc

APP = os.path.join(os.environ.get("KTC_BUILD_DIR", "build"), "apps", "ktc-export")
K_B, U = 1.380649e-23, 1.66053906660e-27
# First order keeps the suite quick (a converged argon table costs ~4 s); the Cantera test runs converged.
ARGON = ["--potential", "lennard-jones:sigma=3.405e-10,eps=1.65398e-21", "--m", "6.6335e-26", "--units", "si",
         "--rtol", "1e-6", "--order", "1"]
ARGON_POT = ktc.potential("lennard-jones", dim=3, sigma=3.405e-10, eps=1.65398e-21)
M_AR = 6.6335e-26
LUCY = ["--potential", "lucy", "--rtol", "1e-9", "--order", "converged"]
SLACK = 1e-12  # rounding of the rules' evaluations here and in ktc (relative error units; errors compared are >= 1e-7)


def run(fmt, args, T, tmp_path, *extra):
    out = str(tmp_path / fmt)
    p = subprocess.run([APP, fmt, *args, "--T", T, "--output", out, "--format", "csv", *extra],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    rows = [line.split(",") for line in p.stdout.strip().splitlines()]
    report = {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}
    return out, report


def stated(report, quantity):
    return float(report[quantity]["max_rel_error"])


def grid(spec):
    """The temperatures of 'log:a:b:n' and the geometric midpoints between them: where ktc-export
    measures a fit's error (the fit is made at the temperatures only)."""
    _, lo, hi, n = spec.split(":")
    g = np.geomspace(float(lo), float(hi), int(n))
    return np.sort(np.concatenate([g, np.sqrt(g[:-1] * g[1:])]))


def ktc_values(pot, T, m=1.0, k_B=1.0, order=1, rtol=1e-6):
    r = ktc.transport(pot, T, order=order, m=m, k_B=k_B, rtol=rtol)
    assert all(r.ok)
    return r


def openfoam_coefficients(text, keyword):
    m = re.search(keyword + r"<8>\s*\(([^)]*)\)\s*;", text)
    assert m, keyword + " missing"
    a = [float(x) for x in m.group(1).split()]
    assert len(a) == 8  # OpenFOAM reads exactly eight
    return a


def power_sum(a, x):
    """OpenFOAM's Polynomial::value: a_0 + Σ a_k x^k, powers by repeated multiplication."""
    v, p = a[0], 1.0
    for c in a[1:]:
        p *= x
        v += c * p
    return v


@pytest.mark.parametrize("fmt,keyword,rule", [
    ("openfoam-polynomial", "Coeffs", lambda a, T: power_sum(a, T)),
    ("openfoam-logpolynomial", "LogCoeffs", lambda a, T: math.exp(power_sum(a, math.log(T)))),
])
@pytest.mark.parametrize("case", ["argon", "lucy"])
def test_openfoam_polynomials(tmp_path, fmt, keyword, rule, case):
    args, T, pot, m, k = ((ARGON, "log:150:800:30", ARGON_POT, M_AR, K_B) if case == "argon"
                          else (LUCY, "log:0.3:3:40", ktc.potential("lucy"), 1.0, 1.0))
    out, report = run(fmt, args, T, tmp_path)
    text = open(out).read()
    Ts = grid(T)
    ref = ktc_values(pot, Ts, m=m, k_B=k, **({} if case == "argon" else dict(order="converged", rtol=1e-9)))
    for name, values in (("mu", ref.eta), ("kappa", ref.kappa)):
        a = openfoam_coefficients(text, name + keyword)
        worst = max(abs(rule(a, t) / v - 1) for t, v in zip(Ts, values))
        assert abs(worst - stated(report, name)) <= SLACK  # the stated error is the error, not a bound
        assert int(report[name]["checked"]) == len(Ts) == 2 * int(report[name]["points"]) - 1
        assert f"largest relative error against ktc {float(stated(report, name)):.2g}" in text


def test_openfoam_sutherland_with_openfoam_eucken_rule(tmp_path):
    out, report = run("openfoam-sutherland", ARGON, "log:200:600:30", tmp_path, "--fit-tol", "0.02")
    text = open(out).read()
    As = float(re.search(r"\bAs\s+(\S+);", text).group(1))
    Ts_ = float(re.search(r"\bTs\s+(\S+);", text).group(1))
    Ts = grid("log:200:600:30")
    ref = ktc_values(ARGON_POT, Ts, m=M_AR, k_B=K_B)
    R = K_B / M_AR
    Cv = 1.5 * R  # monatomic: OpenFOAM's Cv = Cp - R with Cp = 5/2 R
    mu = As * np.sqrt(Ts) / (1 + Ts_ / Ts)
    kappa = mu * Cv * (1.32 + 1.77 * R / Cv)  # sutherlandTransport::kappa
    assert np.max(np.abs(mu / ref.eta - 1)) == pytest.approx(stated(report, "mu"), rel=1e-9)
    assert np.max(np.abs(kappa / ref.kappa - 1)) == pytest.approx(stated(report, "kappa"), rel=1e-9)


def cantera_fits(path):
    doc = yaml.safe_load(open(path))["ktc-transport-fits"]
    return doc, {k: doc[k]["coefficients"] for k in ("viscosity", "thermal-conductivity", "binary-diffusion")}


@pytest.mark.parametrize("case", ["argon", "lucy"])
def test_cantera_polynomials(tmp_path, case):
    # Lucy's kappa/sqrt(T) grows like T^2 above T ~ 1: Cantera's quartic in ln T carries it to 0.4 % over 0.5 … 2
    args, T, pot, m, k, tol = ((ARGON[:-2], "log:200:2000:30", ARGON_POT, M_AR, K_B, "1e-3") if case == "argon"
                               else (LUCY, "log:0.5:2:30", ktc.potential("lucy"), 1.0, 1.0, "1e-2"))
    out, report = run("cantera", args, T, tmp_path, "--fit-tol", tol)  # converged order (the default)
    doc, c = cantera_fits(out)
    assert len(c["viscosity"]) == 5  # Cantera's degree-4 fits (GasTransport::fitProperties)
    Ts = grid(T)
    ref = ktc_values(pot, Ts, m=m, k_B=k, order="converged", rtol=1e-6 if case == "argon" else 1e-9)
    L = np.log(Ts)
    poly = lambda a: sum(an * L ** n for n, an in enumerate(a))  # Cantera: dot5 with [1, lnT, …, lnT^4]
    eta = (Ts ** 0.25 * poly(c["viscosity"])) ** 2              # sqrt(eta) = T^(1/4) Σ a_n (ln T)^n
    lam = np.sqrt(Ts) * poly(c["thermal-conductivity"])          # lambda = sqrt(T) Σ b_n (ln T)^n
    p = 101325.0 if case == "argon" else 0.7
    D = Ts ** 1.5 / p * poly(c["binary-diffusion"])               # D_ij = T^(3/2)/p Σ c_n (ln T)^n
    D_ktc = ref.nD / (p / (k * Ts))                               # n D / n with n = p/(k T)
    for q, mine, theirs in (("viscosity", eta, ref.eta), ("thermal-conductivity", lam, ref.kappa),
                            ("binary-diffusion", D, D_ktc)):
        worst = np.max(np.abs(mine / theirs - 1))
        assert abs(worst - stated(report, q)) <= SLACK, q
        assert doc[q]["max-rel-error"] == pytest.approx(stated(report, q), rel=1e-12)


def sparta_lines(path):
    """SPARTA's readers: a line whose first non-blank character is # is a comment, blank lines
    are skipped, every other line is whitespace-separated words (particle.cpp, collide_vss.cpp)."""
    lines = [ln.split() for ln in open(path) if ln.strip() and not ln.lstrip().startswith("#")]
    return lines


def test_sparta_vss_files(tmp_path):
    T = "log:250:500:30"
    out, report = run("sparta", ARGON, T, tmp_path, "--fit-tol", "0.02", "--name", "Ar")
    (sp,) = sparta_lines(out + ".species")
    assert len(sp) == 10 and sp[0] == "Ar"  # ID molwt mass rotdof rotrel vibdof vibrel vibtemp specwt charge
    assert float(sp[2]) == M_AR and float(sp[1]) == pytest.approx(M_AR / U, rel=1e-12)
    assert [int(float(x)) for x in (sp[3], sp[5])] == [0, 0]
    (vss,) = sparta_lines(out + ".vss")
    assert len(vss) == 5 and vss[0] == "Ar"
    d, w, Tref, a = map(float, vss[1:])
    m = float(sp[2])
    Ts = grid(T)
    ref = ktc_values(ARGON_POT, Ts, m=M_AR, k_B=K_B)
    # Bird (1994) ch. 4, first Chapman–Enskog approximation of the VSS gas, SPARTA's d_ref convention:
    mu = 5 * (a + 1) * (a + 2) * np.sqrt(m * K_B * Tref / np.pi) / (4 * a * (5 - 2 * w) * (7 - 2 * w) * d * d) * (Ts / Tref) ** w
    nD = 3 * (a + 1) / (4 * (5 - 2 * w) * d * d) * np.sqrt(K_B * Ts / (np.pi * m)) * (Ts / Tref) ** (w - 0.5)
    assert np.max(np.abs(mu / ref.eta - 1)) == pytest.approx(stated(report, "eta"), rel=1e-9)
    assert np.max(np.abs(nD / ref.nD - 1)) == pytest.approx(stated(report, "nD"), rel=1e-9)
    # ω is the slope of ln η: the fitted power law's exponent is between the local slopes at the ends
    slopes = np.diff(np.log(ref.eta)) / np.diff(np.log(Ts))
    assert slopes.min() <= w <= slopes.max()


def test_sparta_vss_cross_section_gives_the_stated_viscosity(tmp_path):
    """SPARTA's collision rule itself — σ_T(c_r) = π d² (2kT_ref/(m_r c_r²))^(ω−1/2)/Γ(5/2−ω) and the
    VSS scattering cos χ = 2U^(1/α) − 1, U uniform (collide_vss.cpp) — integrated here into the
    first Chapman–Enskog viscosity without Bird's closed form: η = (5/8) kT/Ω(2,2) with
    Ω(2,2) = (kT/(2π m_r))^(1/2) ∫ γ^7 e^(−γ²) σ_μ dγ and σ_μ = σ_T ⟨sin²χ⟩."""
    out, _ = run("sparta", ARGON, "log:250:500:30", tmp_path, "--fit-tol", "0.02")
    d, w, Tref, a = map(float, sparta_lines(out + ".vss")[0][1:])
    m, mr, T = M_AR, M_AR / 2, 300.0
    gamma = np.linspace(1e-6, 12, 200001)
    cr = gamma * np.sqrt(2 * K_B * T / mr)
    sigma_T = np.pi * d * d * (2 * K_B * Tref / (mr * cr ** 2)) ** (w - 0.5) / math.gamma(2.5 - w)
    # viscosity cross-section of the VSS scattering law (cos χ = 2 u^(1/α) − 1, u uniform): ∫ sin²χ dσ
    u = np.linspace(0, 1, 200001)
    sin2 = 1 - (2 * u ** (1 / a) - 1) ** 2
    sigma_mu = sigma_T * np.trapz(sin2, u)
    omega22 = np.sqrt(K_B * T / (2 * np.pi * mr)) * np.trapz(gamma ** 7 * np.exp(-gamma ** 2) * sigma_mu, gamma)
    eta_vss = 5 * K_B * T / (8 * omega22)
    eta_closed = 5 * (a + 1) * (a + 2) * np.sqrt(m * K_B * Tref / np.pi) / (4 * a * (5 - 2 * w) * (7 - 2 * w) * d * d) * (T / Tref) ** w
    assert eta_vss == pytest.approx(eta_closed, rel=1e-6)


def mutation_tables(path):
    root = ET.parse(path).getroot()
    assert root.tag == "pair"
    tables = {}
    for node in root:
        rows = [r.split() for r in node.text.strip().split(",")]  # "T1 T2 …, v1 v2 …" (CollisionIntegral.cpp)
        assert node.get("type") == "table" and len(rows) == 2 and len(rows[0]) == len(rows[1])
        tables[node.tag] = (np.array(rows[0], float), np.array(rows[1], float))
    return tables


def test_mutationpp_tables(tmp_path):
    T = "log:300:3000:41"
    out, report = run("mutationpp", ARGON, T, tmp_path)
    tables = mutation_tables(out)
    assert set(tables) == {"Q11", "Q12", "Q13", "Q22", "Bst", "Cst"}
    Ts = grid(T)
    first = ktc_values(ARGON_POT, Ts, m=M_AR, k_B=K_B, order=1)
    # Mutation++ (CollisionDB.cpp): η_i = (5/16) sqrt(π m k T)/Q22, n D_ij = (3/16) sqrt(2π k T/m_r)/Q11, Q in m²
    Q22 = np.interp(Ts, *tables["Q22"]) * 1e-20  # linear in T, clipped at the ends (LinearInterpolator)
    Q11 = np.interp(Ts, *tables["Q11"]) * 1e-20
    eta = 5 / 16 * np.sqrt(np.pi * M_AR * K_B * Ts) / Q22
    nD = 3 / 16 * np.sqrt(2 * np.pi * K_B * Ts / (M_AR / 2)) / Q11
    assert np.max(np.abs(eta / first.eta - 1)) <= stated(report, "Q22") * 1.001 + 1e-9
    assert np.max(np.abs(nD / first.nD - 1)) <= stated(report, "Q11") * 1.001 + 1e-9
    assert stated(report, "Q22") > 0  # halfway points are checked, not only the table's own


def test_collision_table_against_published_lennard_jones_omegas(tmp_path):
    here = os.path.dirname(os.path.abspath(__file__))
    ref = np.genfromtxt(os.path.join(here, "..", "..", "data", "lj_omega_monchick_mason.csv"), delimiter=",",
                        names=True, comments="#")
    Tstar = [1.0, 2.0, 5.0, 10.0]  # T* = 0.5: the table's Omega(2,2)* is 1.2e-3 off (tests/test_collision.cpp)
    p = subprocess.run([APP, "collision-table", "--potential", "lennard-jones", "--rtol", "1e-8",
                        "--T", ",".join(repr(float(t)) for t in Tstar)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    rows = [r for r in p.stdout.splitlines() if not r.startswith("#")]
    names = rows[0].split(",")
    table = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    col = {n: table[:, i] for i, n in enumerate(names)}
    for t, o11, o22 in zip(col["T"], col["omega11_star"], col["omega22_star"]):
        i = list(ref["T_star"]).index(t)
        half = lambda v: 0.5 * 10 ** (math.floor(math.log10(v)) - 3)  # half a unit of the table's 4th digit
        assert abs(o11 - ref["omega11_star"][i]) <= half(ref["omega11_star"][i]) + 1e-9
        assert abs(o22 - ref["omega22_star"][i]) <= half(ref["omega22_star"][i]) + 1e-9
    assert np.allclose(col["A_star"], col["omega22_star"] / col["omega11_star"], rtol=1e-14)


def test_python_writes_the_app_files(tmp_path):
    T = np.geomspace(0.3, 3, 40)
    e = ktc.export("openfoam-polynomial", ktc.potential("lucy"), T, rtol=1e-9)
    out, _ = run("openfoam-polynomial", LUCY, ",".join(repr(float(t)) for t in T), tmp_path)
    strip = lambda s: "\n".join(ln for ln in s.splitlines() if "command:" not in ln)
    assert strip(e["files"][""]) == strip(open(out).read())


def test_refusals_write_nothing(tmp_path):
    out = tmp_path / "f"
    for args in (["openfoam-polynomial", *ARGON, "--T", "log:150:800:30", "--fit-tol", "1e-9"],  # fit above tolerance
                 ["sparta", *LUCY, "--T", "log:0.3:3:20"],                                         # a 2-D fluid
                 ["openfoam-polynomial", *LUCY, "--T", "1"],                                       # one temperature
                 ["openfoam-polynomial", *LUCY, "--T", "0.5,1,2", "--coefficients", "9"],
                 ["mutationpp", *LUCY, "--T", "0.5,1,2"],                                         # a 2-D fluid
                 ["sparta", *ARGON, "--T", "300,400,500", "--coefficients", "3"],                  # a fixed form
                 ["cantera", *LUCY, "--T", "0.5,1,2", "--coefficients", "3"]):                    # exact at 3 points, 4.6 % between
        p = subprocess.run([APP, *args, "--output", str(out)], capture_output=True, text=True, timeout=300)
        assert p.returncode == 2, (args, p.stderr)
        assert p.stdout == "" and p.stderr.startswith("ktc-export: error:")
        assert not os.listdir(tmp_path), args
    with pytest.raises(ValueError, match="tolerance"):
        ktc.export("openfoam-polynomial", ARGON_POT, np.geomspace(150, 800, 30), units="si", m=M_AR, rtol=1e-6,
                   order=1, fit_tol=1e-9, output=str(out))
    assert not os.listdir(tmp_path)
    p = subprocess.run([APP, "cantera", *LUCY, "--T", "log:0.5:2:20", "--fit-tol", "1e-2", "--output", "/nonexistent/dir/f"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 4 and "cannot write" in p.stderr


def test_plain_tables_json_and_csv(tmp_path):
    """The cross-section table against ktc.cross_section, its JSON the same numbers; hard spheres
    have Q* = 1; the collision JSON equals the collision CSV."""
    import json
    E = "log:0.1:10:7"
    p = subprocess.run([APP, "cross-section-json", "--potential", "lucy", "--rtol", "1e-9", "--E", E], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    doc = json.loads(p.stdout)
    assert doc["meta"]["dim"] == 2 and doc["units"]["Q"] == "reduced"
    rows = np.array(doc["rows"])
    cols = {n: rows[:, i] for i, n in enumerate(doc["columns"])}
    q = ktc.cross_section(ktc.potential("lucy"), cols["E"], l=2, rtol=1e-9)
    assert np.allclose(cols["Q2"], q.Q, rtol=1e-12)
    p = subprocess.run([APP, "cross-section-table", "--potential", "hard-sphere", "--E", "0.5,2"], capture_output=True, text=True)
    data = [ln.split(",") for ln in p.stdout.splitlines() if not ln.startswith("#")]
    assert data[0][7:9] == ["Q1_star", "Q2_star"]
    assert all(abs(float(x) - 1) < 1e-13 for row in data[1:] for x in row[7:9])
    a = subprocess.run([APP, "collision-table", "--potential", "lucy", "--T", "0.5,1,2"], capture_output=True, text=True)
    b = subprocess.run([APP, "collision-json", "--potential", "lucy", "--T", "0.5,1,2"], capture_output=True, text=True)
    csv_rows = [[float(x) for x in ln.split(",")] for ln in a.stdout.splitlines() if ln and ln[0].isdigit()]
    assert json.loads(b.stdout)["rows"] == csv_rows


def test_cantera_mixture(tmp_path):
    """A mixture: every species' fits (its own potential and mass) and the unlike pair's binary
    diffusion at the first approximation, against ktc.transport and ktc.mixture_transport; Python's
    mixture export is the app's."""
    species = ["A=lucy:h=1", "B=lucy:h=1.5;m=2"]
    T = "log:0.5:2:20"
    out = str(tmp_path / "mix.yaml")
    p = subprocess.run([APP, "cantera", "--species", species[0], "--species", species[1], "--rule", "mean-range",
                        "--T", T, "--fit-tol", "1e-2", "--rtol", "1e-9", "--output", out, "--format", "csv"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(open(out))["ktc-transport-fits"]
    Ts = grid(T)
    L = np.log(Ts)
    poly = lambda a: sum(an * L ** n for n, an in enumerate(a))
    for entry, h, m in zip(doc["species"], (1.0, 1.5), (1.0, 2.0)):
        ref = ktc.transport(ktc.potential("lucy", h=h), Ts, order="converged", m=m, rtol=1e-9)
        eta = (Ts ** 0.25 * poly(entry["viscosity"]["coefficients"])) ** 2
        assert np.max(np.abs(eta / ref.eta - 1)) == pytest.approx(entry["viscosity"]["max-rel-error"], abs=1e-12)
    (pair,) = doc["pairs"]
    assert pair["species"] == ["A", "B"]
    assert "the mixture A=lucy:dim=2,h=1;m=1, B=lucy:dim=2,h=1.5;m=2, A-B=lucy:dim=2,h=1.25" in open(out).read()
    # the header names every species' mass, never one mass for the mixture (it showed A's, "mass 1")
    (units,) = [ln for ln in open(out).read().splitlines() if ln.startswith("# units:")]
    assert "; masses A 1, B 2, k_B 1" in units and "mass 1," not in units
    mix = ktc.mixture(species, rule="mean-range")
    first = ktc.mixture_transport(mix, Ts, [[0.5, 0.5]], order=1, rtol=1e-9)
    D_p = Ts ** 1.5 * poly(pair["binary-diffusion"]["coefficients"])   # D_AB p, p = 1
    ref = first.nD_A_B[:, 0] * Ts                                         # (n D_AB) k T
    assert np.max(np.abs(D_p / ref - 1)) == pytest.approx(pair["binary-diffusion"]["max-rel-error"], abs=1e-12)
    # at first order D_AB does not depend on the composition (what makes it Cantera's binary coefficient)
    other = ktc.mixture_transport(mix, Ts, [[0.1, 0.9]], order=1, rtol=1e-9)
    assert np.allclose(other.nD_A_B[:, 0], first.nD_A_B[:, 0], rtol=1e-12)
    e = ktc.export("cantera", mix, np.geomspace(0.5, 2, 20), fit_tol=1e-2, rtol=1e-9)  # the temperatures, not the midpoints
    assert e["fits"][-1]["quantity"] == "A-B:binary-diffusion"
    assert np.allclose(e["fits"][-1]["coefficients"], pair["binary-diffusion"]["coefficients"], rtol=1e-8)  # T's last bits differ


def test_cantera_three_species_and_short_fits(tmp_path):
    """The pair index of a three-species mixture (B-C is the third pair), and fits shorter than
    Cantera's five terms padded with zeros (its setters read exactly five)."""
    species = ["A=lucy:h=1", "B=lucy:h=1.5;m=2", "C=lucy:h=0.8;m=0.5"]
    T = "log:0.7:1.4:9"
    out = str(tmp_path / "abc.yaml")
    p = subprocess.run([APP, "cantera", *sum((["--species", x] for x in species), []), "--rule", "mean-range", "--T", T,
                        "--fit-tol", "2e-2", "--coefficients", "4", "--rtol", "1e-9", "--output", out],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(open(out))["ktc-transport-fits"]
    assert [q["species"] for q in doc["pairs"]] == [["A", "B"], ["A", "C"], ["B", "C"]]
    assert all(len(e["viscosity"]["coefficients"]) == 5 and e["viscosity"]["coefficients"][4] == 0 for e in doc["species"])
    Ts = grid(T)
    mix = ktc.mixture(species, rule="mean-range")
    ref = ktc.mixture_transport(mix, Ts, [[1 / 3, 1 / 3, 1 / 3]], order=1, rtol=1e-9).nD_B_C[:, 0] * Ts
    L = np.log(Ts)
    c = doc["pairs"][2]["binary-diffusion"]
    D_p = Ts ** 1.5 * sum(an * L ** n for n, an in enumerate(c["coefficients"]))
    assert np.max(np.abs(D_p / ref - 1)) == pytest.approx(c["max-rel-error"], abs=1e-12)
