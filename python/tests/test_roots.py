# SPDX-License-Identifier: GPL-3.0-or-later
"""fiv.roots against the fiv program and against exact roots.

Properties checked:
 - every field agrees with `fiv roots --poly` on the same exact coefficients, digit for digit (the texts are
   the CSV's, parsed back from the program's output; the status, digits, cluster_size, stability, real,
   on_axis and count_by columns are the same; the double centre lies in the printed disc);
 - every disc returned, about the double centre and about the printed decimals, holds its roots, decided
   exactly in Fraction arithmetic on polynomials whose roots are known rationals (or Gaussian rationals),
   a cluster's disc holding cluster_size of them;
 - the coefficient types (int, Fraction, Decimal, str, float at its exact value, complex, numpy arrays,
   descending order) give the polynomial they say.
"""
import math
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import fiv
from conftest import in_disc, poly_from_roots, run_cli, write_coef_file

# (name, exact roots, digits): rational, repeated, close, complex and wide-ranging roots
CASES = [
    ("integers", [1, 2, 3, 4, 5, 6, 7], 16),
    ("rationals", [Fraction(1, 3), Fraction(-2, 7), Fraction(5, 2), Fraction(-11, 13)], 30),
    ("double_root", [Fraction(1, 2), Fraction(1, 2), -3], 16),
    ("triple_and_close", [1, 1, 1, Fraction(10**12 + 1, 10**12), -2], 20),
    ("gaussian", [(1, 2), (1, -2), (Fraction(-1, 4), Fraction(1, 8)), 4], 16),
    ("complex_coefficients", [(0, 1), (2, 3), Fraction(-1, 2)], 25),
    ("wide", [Fraction(1, 10**20), 10**15, -7], 16),
    ("wilkinson20", list(range(1, 21)), 16),
]


def cli_file(tmp_path, exact):
    is_complex = any(b != 0 for _, b in exact)
    items = [(f"{a.numerator}/{a.denominator}", f"{b.numerator}/{b.denominator}") if is_complex
             else f"{a.numerator}/{a.denominator}" for a, b in exact]
    return write_coef_file(tmp_path / "p.txt", items)


def module_coeffs(exact):
    """Real polynomials as Fractions; complex ones as Python complex numbers (the cases' parts are doubles)."""
    if all(b == 0 for _, b in exact):
        return [a for a, _ in exact]
    out = []
    for a, b in exact:
        assert Fraction(float(a)) == a and Fraction(float(b)) == b, "a complex case must have double parts"
        out.append(complex(float(a), float(b)))
    return out


@pytest.mark.parametrize("name,roots,digits", CASES, ids=[c[0] for c in CASES])
def test_agrees_with_cli(tmp_path, fiv_binary, name, roots, digits):
    exact = poly_from_roots(roots)
    res = fiv.roots(module_coeffs(exact), digits=digits)
    rows, _, _ = run_cli(fiv_binary, ["roots", "--poly", cli_file(tmp_path, exact), "--digits", str(digits)])
    assert len(rows) == len(res.center) == len(roots)
    for k, row in enumerate(rows):
        assert res.re_text[k] == row["re"] and res.im_text[k] == row["im"], (k, row)
        assert res.radius_text[k] == row["radius"]
        assert res.freq_text[k] == row["freq_hz"] and res.freq_radius_text[k] == row["freq_radius"]
        assert res.status[k] == row["status"]
        assert f"{res.digits[k]:.1f}" == row["digits"]
        assert str(res.cluster_size[k]) == row["cluster_size"]
        assert res.stability[k] == row["stability"] and res.real[k] == row["real"]
        assert ("yes" if res.on_axis[k] else "no") == row["on_axis"]
        assert res.count_by[k] == row["count_by"]
        if row["cond"] != "nan":
            assert f"{res.cond[k]:.3e}" == row["cond"]
        # the double centre lies in the printed disc (both hold the same root)
        assert in_disc((Fraction(res.center[k].real), Fraction(res.center[k].imag)), Fraction(row["re"]),
                       Fraction(row["im"]), Fraction(row["radius"]) + Fraction(res.radius[k]))


def exact_roots(roots):
    return [(Fraction(r[0]), Fraction(r[1])) if isinstance(r, tuple) else (Fraction(r), Fraction(0)) for r in roots]


@pytest.mark.parametrize("name,roots,digits", CASES, ids=[c[0] for c in CASES])
def test_every_disc_holds_its_roots(name, roots, digits):
    exact = poly_from_roots(roots)
    res = fiv.roots(module_coeffs(exact), digits=digits)
    truth = exact_roots(roots)
    for k in range(len(res.center)):
        c = res.center[k]
        assert math.isfinite(res.radius[k]), (name, k, res.status[k])
        inside = [w for w in truth if in_disc(w, c.real, c.imag, res.radius[k])]
        # an ok disc holds exactly one root; a cluster's holds cluster_size of them (with multiplicity)
        assert len(inside) == res.cluster_size[k], (name, k, c, res.radius[k], res.status[k])
        printed = [w for w in truth if in_disc(w, Fraction(res.re_text[k]), Fraction(res.im_text[k]),
                                               Fraction(res.radius_text[k]))]
        assert len(printed) == res.cluster_size[k], (name, k)
        if res.status[k] == "ok":
            assert res.digits[k] >= digits
    # and every root is in some disc
    for w in truth:
        assert any(in_disc(w, res.center[k].real, res.center[k].imag, res.radius[k]) for k in range(len(res.center)))


def test_double_and_gsl_methods_agree_with_cli(tmp_path, fiv_binary):
    exact = poly_from_roots([1, 2, 3, Fraction(1, 3)])
    for method in ("double", "gsl"):
        res = fiv.roots([a for a, _ in exact], method=method)
        rows, _, _ = run_cli(fiv_binary, ["roots", "--poly", cli_file(tmp_path, exact), "--method", method])
        assert res.method == method
        assert [r["re"] for r in rows] == res.re_text and [r["radius"] for r in rows] == res.radius_text
        for k, w in enumerate(sorted(exact_roots([Fraction(1, 3), 1, 2, 3]))):
            assert in_disc(w, res.center[k].real, res.center[k].imag, res.radius[k])


def test_coefficient_types_are_exact():
    # 1/3 - x/2 ... as Fraction, 'p/q' text, Decimal and int: the same polynomial, the same roots bit for bit
    a = fiv.roots([Fraction(-1, 3), Fraction(5, 6), 0, 1])
    b = fiv.roots(["-1/3", "5/6", "0", 1])
    c = fiv.roots([Fraction(-1, 3), "5/6", Decimal(0), np.int64(1)])
    assert a.re_text == b.re_text == c.re_text and a.im_text == b.im_text
    # a float is its exact binary value: 0.1 is not 1/10
    tenth = fiv.roots([0.1, -1], digits=30)
    assert Fraction(tenth.re_text[0]) != Fraction(1, 10)
    assert in_disc(Fraction(0.1), Fraction(tenth.re_text[0]), Fraction(tenth.im_text[0]), Fraction(tenth.radius_text[0]))
    exact_tenth = fiv.roots(["0.1", -1], digits=30)
    assert in_disc(Fraction(1, 10), Fraction(exact_tenth.re_text[0]), 0, Fraction(exact_tenth.radius_text[0]))
    assert not in_disc(Fraction(1, 10), Fraction(tenth.re_text[0]), 0, Fraction(tenth.radius_text[0]))


def test_numpy_arrays_and_descending():
    r = np.array([2.0, -3.0, 1.0])  # numpy's order: x^2 - 3x + 2 read descending is 2x^2 - 3x + 1
    up = fiv.roots(r)
    down = fiv.roots(r, descending=True)
    assert sorted(up.center.real) == [1.0, 2.0]
    assert sorted(down.center.real) == [0.5, 1.0]
    z = fiv.roots(np.array([1, 0, 1], dtype=complex))  # complex dtype, zero imaginary parts: a real polynomial
    assert list(z.im_text) == ["-1.0000000000000000e+00", "1.0000000000000000e+00"]
    assert z.center.dtype == np.complex128 and z.radius.dtype == np.float64


def test_leading_zeros_are_dropped():
    res = fiv.roots([2, -3, 1, 0, 0])
    assert len(res.center) == 2


def test_strerror():
    assert fiv.strerror(0) == "success"
    assert fiv.strerror(2) == "bad input or usage"
    assert fiv.strerror(5) == "cancelled by the caller"
