# SPDX-License-Identifier: GPL-3.0-or-later
"""fiv.roots(..., region=R) against `fiv roots --region R` and against exact roots.

Properties checked:
 - the rows returned are the rows the program prints with --region R (or --unstable), text for text, and
   region_out is the count its summary gives ("--region R: N left out");
 - the rows returned and the roots left out add up to the degree, and every exact root that lies in the
   (closed) region lies in a disc returned: a root left out is proven outside, decided in Fraction arithmetic;
 - 'unstable' is 'right' (fiv roots --unstable);
 - a bad region raises ValueError carrying the program's one-line message.
"""
import math
import re
from fractions import Fraction

import pytest

import fiv
from conftest import in_disc, poly_from_roots, run_cli, write_coef_file

# real roots inside and outside the unit disc, conjugate pairs in both half-planes
ROOTS = [2, -3, Fraction(1, 4), (1, 5), (1, -5), (-1, 7), (-1, -7), (Fraction(-1, 2), Fraction(1, 3)),
         (Fraction(-1, 2), Fraction(-1, 3))]
PI = Fraction(math.pi)  # a double: the box bounds below are far from every root, so it suffices

REGIONS = ["right", "left", "upper", "lower", "inside", "outside", "real", "box:-2,2,0,1", "box:-1.5,0,-2,0"]


def exact():
    return poly_from_roots(ROOTS)


def coef_file(tmp_path):
    return write_coef_file(tmp_path / "p.txt", [f"{a.numerator}/{a.denominator}" for a, _ in exact()])


def truth():
    return [(Fraction(r[0]), Fraction(r[1])) if isinstance(r, tuple) else (Fraction(r), Fraction(0)) for r in ROOTS]


def in_region(w, region):
    """The exact root w in the closed region (the box's frequency bounds compared as Im / 2 pi, the roots chosen
    far enough from every bound that pi's double suffices)."""
    re_, im = w
    if region == "right":
        return re_ >= 0
    if region == "left":
        return re_ <= 0
    if region == "upper":
        return im >= 0
    if region == "lower":
        return im <= 0
    if region == "inside":
        return re_ * re_ + im * im <= 1
    if region == "outside":
        return re_ * re_ + im * im >= 1
    if region == "real":
        return im == 0
    r0, r1, f0, f1 = (Fraction(x) for x in region[4:].split(","))
    freq = im / (2 * PI)
    return r0 <= re_ <= r1 and f0 <= freq <= f1


def left_out(stderr, flag):
    m = re.search(re.escape(flag) + r": (\d+) left out", stderr)
    return int(m.group(1)) if m else 0


@pytest.mark.parametrize("region", REGIONS)
def test_agrees_with_cli_region(tmp_path, fiv_binary, region):
    res = fiv.roots([a for a, _ in exact()], region=region)
    rows, err, _ = run_cli(fiv_binary, ["roots", "--poly", coef_file(tmp_path), "--region", region])
    assert len(rows) == len(res.center), (region, err)
    for k, row in enumerate(rows):
        assert (res.re_text[k], res.im_text[k], res.radius_text[k]) == (row["re"], row["im"], row["radius"])
        assert res.freq_text[k] == row["freq_hz"] and res.freq_radius_text[k] == row["freq_radius"]
        assert res.status[k] == row["status"] and f"{res.digits[k]:.1f}" == row["digits"]
        assert res.stability[k] == row["stability"] and res.real[k] == row["real"]
    assert res.region_out == left_out(err, f"--region {region}"), err
    assert len(res.center) + res.region_out == len(ROOTS)


@pytest.mark.parametrize("region", REGIONS)
def test_left_out_roots_are_outside(region):
    res = fiv.roots([a for a, _ in exact()], region=region)
    want = [w for w in truth() if in_region(w, region)]
    assert want, region  # every region of the list holds some root: the test is not empty
    for w in want:
        assert any(in_disc(w, Fraction(res.re_text[k]), Fraction(res.im_text[k]), Fraction(res.radius_text[k]))
                   for k in range(len(res.center))), (region, w)
    # the regions are chosen so that no root is near a boundary: at 16 digits every root outside is left out
    assert len(res.center) == len(want), (region, list(res.re_text))


def test_unstable_is_right(tmp_path, fiv_binary):
    a = fiv.roots([a for a, _ in exact()], region="unstable")
    b = fiv.roots([a for a, _ in exact()], region="right")
    assert a.re_text == b.re_text and a.im_text == b.im_text and a.region_out == b.region_out == 5
    rows, err, _ = run_cli(fiv_binary, ["roots", "--poly", coef_file(tmp_path), "--unstable"])
    assert [r["re"] for r in rows] == a.re_text
    assert a.region_out == left_out(err, "--unstable")


def test_no_region_is_every_root():
    res = fiv.roots([a for a, _ in exact()])
    assert len(res.center) == len(ROOTS) and res.region_out == 0


def test_model_roots_region():
    m = fiv.Model.paper()
    every = m.roots()
    right = m.roots(region="unstable")
    assert len(right.center) + right.region_out == len(every.center)
    assert all(s != "stable" for s in right.stability)
    assert sum(s != "stable" for s in every.stability) == len(right.center)


@pytest.mark.parametrize("bad", ["middle", "box:1,0,0,1", "box:0,1,2", "box:a,1,0,1", "", "Right"])
def test_bad_region_is_the_cli_message(tmp_path, fiv_binary, bad):
    with pytest.raises(ValueError) as e:
        fiv.roots([2, -3, 1], region=bad)
    msg = str(e.value)
    assert "\n" not in msg and msg
    _, err, _ = run_cli(fiv_binary, ["roots", "--poly", coef_file(tmp_path), "--region", bad], expect=(2,))
    assert err.strip() == f"fiv roots: {msg}"
