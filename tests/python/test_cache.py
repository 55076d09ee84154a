"""The cache of cross-section tables from Python (ktc/dilute/cross_section_cache.hpp, issue 31): a repeated
call is served by it with the same digits and no table work; a different tolerance is a miss."""
import numpy as np

import ktc


def test_repeated_call_reuses_the_table():
    ktc.clear_cache()
    lucy = ktc.potential("lucy", dim=3)
    T = np.linspace(1, 5, 7)
    first = ktc.transport(lucy, T, order=2, rtol=1e-6)
    info = ktc.cache_info()
    assert (info["misses"], info["hits"], info["tables"]) == (1, 0, 1)
    again = ktc.transport(ktc.potential("lucy:dim=3,h=1"), T, order=2, rtol=1e-6)
    assert ktc.cache_info()["hits"] == 1
    assert np.array_equal(first.eta, again.eta) and np.array_equal(first.kappa_error, again.kappa_error)
    assert (first.evaluations > 0).all() and (again.evaluations == 0).all()
    ktc.transport(lucy, T, order=2, rtol=1e-7)
    assert ktc.cache_info()["misses"] == 2


def test_capacity_zero_keeps_nothing():
    ktc.clear_cache()
    ktc.set_cache_capacity(0)
    try:
        ktc.transport(ktc.potential("lucy"), [1, 2], rtol=1e-8)
        assert ktc.cache_info()["tables"] == 0
    finally:
        ktc.set_cache_capacity(256 << 20)
    assert ktc.cache_info()["capacity"] == 256 << 20


def test_units_that_cannot_be_mixed_up():
    """issue 31: SI-sized numbers with k_B = 1 (reduced) gave eta = 1.5e23, status ok; Å and K with
    k_B = ktc.k_B ran into the budget. Both are refused with the way out; the same in SI is taken."""
    import pytest
    si = ktc.potential("lj:sigma=3.405e-10,eps=1.654e-21")
    with pytest.raises(ktc.InvalidArgument, match="give --units si .Python: units=\"si\", or k_B=ktc.k_B"):
        ktc.transport(si, 300)
    with pytest.raises(ktc.InvalidArgument, match=r"sigma 3.405 m \(Å\?"):
        ktc.virial(ktc.potential("lj:sigma=3.405,eps=119.8"), 300, k_B=ktc.k_B)
    with pytest.raises(ktc.InvalidArgument, match="mass 39.948 kg"):
        ktc.omega(si, 300, k_B=ktc.k_B, m=39.948)
    m = 39.948 * ktc.u
    r = ktc.transport(si, [300, 400], k_B=ktc.k_B, m=m, rtol=1e-6)
    # taken, and it is the reduced fluid's eta*(kT/eps) times sqrt(m eps)/sigma^2 (scale covariance)
    eps, sigma = 1.654e-21, 3.405e-10
    reduced = ktc.transport(ktc.potential("lj"), [300 * ktc.k_B / eps, 400 * ktc.k_B / eps], rtol=1e-6)
    scaled = reduced.eta * (m * eps) ** 0.5 / sigma ** 2
    assert r.ok.all() and (abs(r.eta / scaled - 1) <= (r.eta_error / r.eta + reduced.eta_error / reduced.eta) + 1e-12).all()
