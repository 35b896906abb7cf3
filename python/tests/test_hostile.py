# SPDX-License-Identifier: GPL-3.0-or-later
"""Hostile inputs: what the fiv program refuses (NaN, inf, empty, a huge degree, words, the zero polynomial)
raises cleanly from the module: ValueError with the library's one line (TypeError for a wrong type), never
a crash, a hang or a partial result. The program is asked the same where a file can say it, and must
refuse it too (exit 2)."""
import math
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import fiv
from conftest import run_cli

DEGREE_MAX = 100000  # FIV_DEGREE_MAX of fiv/polyio.h


def one_line(e):
    msg = str(e.value)
    assert msg and "\n" not in msg, repr(msg)
    return msg


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, np.float64("nan"), complex(1, math.inf),
                                 complex(math.nan, 0), Decimal("NaN"), Decimal("Infinity")],
                         ids=["nan", "inf", "-inf", "np.nan", "complex_inf", "complex_nan", "Decimal_nan",
                              "Decimal_inf"])
def test_non_finite_coefficients(bad):
    with pytest.raises(ValueError) as e:
        fiv.roots([1, bad, 1])
    assert "coefficient 1" in one_line(e)


@pytest.mark.parametrize("text", ["nan", "inf", "abc", "", " 1", "1e999999", "0x10", "1/0", "1,5", "1 2"])
def test_bad_texts_refused_as_the_program_refuses_them(tmp_path, fiv_binary, text):
    with pytest.raises(ValueError) as e:
        fiv.roots(["1", text, "1"])
    assert "coefficient 1" in one_line(e)
    f = tmp_path / "p.txt"
    f.write_text(f"1\n{text}\n1\n")
    if text and text == text.strip() and "," not in text and " " not in text:  # a line the program reads as one number
        _, err, rc = run_cli(fiv_binary, ["roots", "--poly", str(f)], expect=(2,))
        assert rc == 2 and err.count("\n") == 1


def test_empty_and_zero_polynomials(fiv_binary, tmp_path):
    for coeffs in ([], np.array([]), ()):
        with pytest.raises(ValueError) as e:
            fiv.roots(coeffs)
        assert "no coefficients" in one_line(e)
    with pytest.raises(ValueError) as e:
        fiv.roots([0, 0, 0])
    assert "zero polynomial" in one_line(e)
    f = tmp_path / "z.txt"
    f.write_text("0\n0\n0\n")
    _, err, _ = run_cli(fiv_binary, ["roots", "--poly", str(f)], expect=(2,))
    assert "zero polynomial" in err


def test_huge_degree_refused_at_once():
    with pytest.raises(ValueError) as e:
        fiv.roots([1] * (DEGREE_MAX + 2))
    assert "FIV_DEGREE_MAX" in one_line(e)
    with pytest.raises(ValueError):
        fiv.roots(np.ones(10**7))


@pytest.mark.parametrize("coeffs", [None, 5, "123", b"12", [[1, 2], [3, 4]], np.ones((2, 2)), [1, None, 2],
                                    [1, object(), 2], [True, 1], [1, [2], 3], {1: 2}],
                         ids=["None", "int", "str", "bytes", "nested", "2d", "None_item", "object", "bool", "list_item",
                              "dict"])
def test_wrong_types(coeffs):
    with pytest.raises(TypeError) as e:
        fiv.roots(coeffs)
    one_line(e)


@pytest.mark.parametrize("kw", [dict(digits=0), dict(digits=-5), dict(digits=10**6), dict(method="newton"),
                                dict(method="modal")])
def test_bad_options(kw):
    with pytest.raises(ValueError) as e:
        fiv.roots([2, -3, 1], **kw)
    one_line(e)


def test_certify_hostile():
    with pytest.raises(ValueError):
        fiv.certify([2, -3, 1], [1, math.nan])
    with pytest.raises(ValueError):
        fiv.certify([2, -3, 1], [])
    with pytest.raises(TypeError):
        fiv.certify([2, -3, 1], "1 2")
    with pytest.raises((TypeError, ValueError)):
        fiv.certify([2, -3, 1], [[1, 2], [3, 4]])


def test_model_hostile(tmp_path):
    m = fiv.Model.paper()
    for kw in (dict(mu="nan"), dict(mu=math.inf), dict(kn=-1), dict(kn="0"), dict(zeta=-0.1), dict(epsN0="abc"),
               dict(function="X"), dict(modes="pin99"), dict(modes=""), dict(fmin=1e9)):
        with pytest.raises(ValueError) as e:
            m.roots(**kw)
        one_line(e)
    for kw in (dict(mu=[1]), dict(kn=object()), dict(mu=True)):
        with pytest.raises(TypeError):
            m.roots(**kw)
    with pytest.raises(OSError) as e:
        fiv.Model.from_csv(str(tmp_path / "missing.csv"))
    assert "missing.csv" in str(e.value)
    bad = tmp_path / "bad.csv"
    bad.write_text("subsystem;mode;freq_hz;a11;a12;a22\npin;1;20;1;0;1\n")
    with pytest.raises(ValueError) as e:
        fiv.Model.from_csv(str(bad))
    assert "bad.csv" in one_line(e)
    with pytest.raises(ValueError):
        m.poly(prec=1)
    with pytest.raises(ValueError):
        m.perturb(modes="pin2,pin3", vary="mu=1:0:x", trials=1)
    with pytest.raises(ValueError):
        m.perturb(modes="pin2,pin3", noise=2.0, trials=1)


def test_fraction_with_huge_parts_is_exact():
    # a coefficient far beyond double's range is read exactly, not as inf
    res = fiv.roots([-Fraction(10**400), 1])
    assert res.re_text[0].startswith("1.0000000000000000e+400")
    assert res.status[0] == "ok"
