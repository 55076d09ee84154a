"""ktc.sph_dilute: an SPH fluid's dilute transport in its user's terms (ktc/sph/sph_transport.hpp)."""
import math

import pytest

import ktc


def test_quadratic_eos_is_the_kernel_potential():
    # P = K rho^2 with 2 K m^2 = 1: the pair potential is ktc's kernel itself (support 2h in PySPH's convention)
    r = ktc.sph_dilute(kernel="cubic-spline", h=1.3, m=1.0, n=1.0, kT=0.1, eos="quadratic", K=0.5)
    t = ktc.transport(ktc.potential("cubic-spline", h=2.6), 0.1)
    assert r.status == "ok"
    assert abs(float(r.eta) - float(t.eta)) <= float(r.eta_error) + float(t.eta_error)  # within their own errors
    assert float(r.support) == pytest.approx(2.6) and float(r.n_star) == pytest.approx(6.76)
    assert float(r.nu) == pytest.approx(float(r.eta) / 1.0)  # rho = n m = 1
    assert float(r.D) == pytest.approx(float(t.nD) / 1.0, rel=1e-8)


def test_si_in_si_out_with_the_comparisons():
    # the SPH user: h = 0.01 m, m = 1e-4 kg, n h^2 = 4, kT = 1e-6 J; Tait with p_b = B
    h, m, n, rho0, c0 = 0.01, 1e-4, 4 / 0.01**2, 4.0, 10.0
    r = ktc.sph_dilute(kernel="cubic-spline", h=h, m=m, n=n, kT=1e-6, eos="tait", rho0=rho0, c0=c0, gamma=7,
                       background=rho0 * c0**2 / 7, alpha=0.1, nu_physical=1e-6)
    assert r.status == "ok"
    assert float(r.sound_speed) == pytest.approx(c0)  # rho = n m = rho0
    assert float(r.nu_artificial) == pytest.approx(0.1 * h * c0 / 8)
    assert float(r.nu_over_artificial) == pytest.approx(float(r.nu) / float(r.nu_artificial))
    assert float(r.nu_over_physical) == pytest.approx(float(r.nu) / 1e-6)
    # the same fluid in other units (lengths in cm, masses in g): nu scales as L^2/t with t = L (m/E)^1/2
    L, M = 100.0, 1000.0
    E = M * L * L
    s = ktc.sph_dilute(kernel="cubic-spline", h=h * L, m=m * M, n=n / L**2, kT=1e-6 * E, eos="tait", rho0=rho0 * M / L**2,
                       c0=c0 * L, gamma=7, background=rho0 * c0**2 / 7 * E / L**2)
    assert float(s.nu) == pytest.approx(float(r.nu) * L * L * math.sqrt(E / M) / L, rel=1e-8)


def test_bad_input():
    with pytest.raises(ValueError, match="did you mean"):
        ktc.sph_dilute(kernel="cubic-splin")
    with pytest.raises(ValueError, match="no PySPH counterpart"):
        ktc.sph_dilute(kernel="lucy")
    with pytest.raises(ValueError, match="gamma = 0.5"):
        ktc.sph_dilute(eos="tait", gamma=0.5)
    with pytest.raises(ValueError, match="K = -1"):
        ktc.sph_dilute(K=-1)
    with pytest.raises(ValueError, match="convention"):
        ktc.sph_dilute(convention="gadget")
    with pytest.raises(TypeError, match="did you mean"):
        ktc.sph_dilute(aplha=0.1)
