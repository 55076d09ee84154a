"""Errors that say what to do (issue 31, item 4): a wrong keyword names the function and the closest
keyword; words (orders, units, engines, thermostats, rules) in any case, else the accepted words and
the closest — the library's one rule (ktc/core/suggest.hpp) behind the apps and Python alike."""
import pytest

import ktc


def test_a_wrong_keyword_names_the_function_and_suggests_the_closest():
    pot = ktc.potential("lucy")
    with pytest.raises(TypeError, match=r'ktc\.transport: invalid argument oder = 3 \(is not a keyword of '
                                        r'ktc\.transport\(pot, T, order, .*\); did you mean "order"\?\)'):
        ktc.transport(pot, 1, oder=3)
    with pytest.raises(TypeError, match=r"ktc\.virial: invalid argument temperature = 1 \(is not a keyword of ktc\.virial"):
        ktc.virial(pot, temperature=1)  # nothing close: no hint
    with pytest.raises(TypeError, match="did you mean"):
        ktc.omega(pot, 1, 1, 1, rtool=1e-6)


def test_potential_keys_are_the_spec_parsers_to_judge():
    with pytest.raises(ValueError, match='did you mean "sigma"'):
        ktc.potential("lj", sigmaa=1)
    with pytest.raises(ValueError, match=r'lennard-jones \(lj\).*did you mean "lucy"'):
        ktc.potential("lucyy")


def test_words_in_any_case_else_the_words_and_the_closest():
    pot = ktc.potential("lucy")
    assert ktc.transport(pot, 1, order="Converged").eta == ktc.transport(pot, 1, order="converged").eta
    with pytest.raises(ValueError, match=r'must be an integer order or "converged"; did you mean "converged"\?'):
        ktc.transport(pot, 1, order="conv")
    with pytest.raises(ValueError, match=r'units = .SII. \(must be one of reduced, si; did you mean "si"\?\)'):
        ktc.export("openfoam-polynomial", pot, [1, 2], units="SII")
    with pytest.raises(ValueError, match='did you mean "lammps"'):
        ktc.green_kubo(pot, 1, 1, engine="lamps")
    with pytest.raises(ValueError, match='did you mean "lorentz-berthelot"'):
        ktc.mixture(["A=lucy:h=1", "B=lucy:h=2"], rule="lorentz")
    assert ktc.mixture(["A=lucy:h=1", "B=lucy:h=2"], rule="Mean-Range") is not None


def test_mixture_specs_say_how_to_write_them():
    with pytest.raises(ValueError, match=r'the mass goes after a semicolon, "A=lucy:h=1;m=2"'):
        ktc.mixture(["A=lucy:h=1,m=2"])
    with pytest.raises(ValueError, match=r"rule= in Python.*lorentz-berthelot, mean-range, mean-kernel"):
        ktc.mixture(["A=lucy:h=1", "B=lucy:h=2"])


def test_export_refusals_say_what_to_do():
    pot = ktc.potential("lucy")
    T = list(__import__("numpy").geomspace(0.3, 0.6, 40))
    with pytest.raises(ValueError, match=r"mu = relative error .* sutherland is a 2-parameter law, so more "
                                         r"coefficients cannot help: narrow the range of T, use openfoam-polynomial"):
        ktc.export("openfoam-sutherland", pot, T, threads=1)
    mix = ktc.mixture(["A=lucy:h=1", "B=lucy:h=1.5"], rule="mean-range")
    with pytest.raises(ValueError, match=r"has no mixture form: export each species on its own.* or use cantera"):
        ktc.export("openfoam-polynomial", mix, [1, 2])
