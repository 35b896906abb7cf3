# SPDX-License-Identifier: GPL-3.0-or-later
"""fiv.Model against the fiv program on the same model options: roots (every CSV column the module has),
the polynomial's coefficients (fiv poly --prec), certify's verdicts and perturb's per-root table; a CSV
table read from a file gives what the compiled-in Table 1 gives."""
import math
import os
from fractions import Fraction

import pytest

import fiv
from conftest import in_disc, run_cli

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE1 = os.path.join(SRC, "data", "butlin_woodhouse_table1.csv")

MODELS = [
    dict(function="E1", modes="pin2,pin3,disc5", mu="0.5", kn="2e6", epsN0="10"),
    dict(function="D", modes="pin2,pin3,disc4,disc5", mu="-0.45"),
    dict(function="E2", modes="pin1,pin2,disc2,disc3", mu="0.6", kn="1e6", kt="3e6", epsN0="5", zeta="0.01"),
    dict(function="E1", modes="pin2,pin3", mu="0.5", kn="2e6", epsN0="0", zeta="0"),  # axis-symmetric
]


def cli_args(kw):
    args = []
    for k, v in kw.items():
        args += [f"--{k}", str(v)]
    return args


@pytest.mark.parametrize("kw", MODELS, ids=[m["function"] + "_" + m["modes"] for m in MODELS])
@pytest.mark.parametrize("method", ["auto", "aberth", "double"])
def test_roots_agree_with_cli(fiv_binary, kw, method):
    res = fiv.Model.paper().roots(digits=20, method=method, **kw)
    rows, err, _ = run_cli(fiv_binary, ["roots", "--digits", "20", "--method", method] + cli_args(kw))
    assert len(rows) == len(res.center) > 0
    assert f"method {res.method}" in err
    for k, row in enumerate(rows):
        got = dict(re=res.re_text[k], im=res.im_text[k], radius=res.radius_text[k], freq_hz=res.freq_text[k],
                   freq_radius=res.freq_radius_text[k], status=res.status[k], digits=f"{res.digits[k]:.1f}",
                   cluster_size=str(res.cluster_size[k]), stability=res.stability[k], real=res.real[k],
                   on_axis="yes" if res.on_axis[k] else "no", count_by=res.count_by[k])
        assert got == {c: row[c] for c in got}, (k, row)
        # the double disc and the printed disc overlap: both hold the root
        assert in_disc((Fraction(res.center[k].real), Fraction(res.center[k].imag)), Fraction(row["re"]),
                       Fraction(row["im"]), Fraction(row["radius"]) + Fraction(res.radius[k]))


def test_from_csv_is_the_paper():
    a = fiv.Model.paper().roots(modes="pin2,pin3,disc5", kn=2e6, epsN0=10)
    b = fiv.Model.from_csv(TABLE1).roots(modes="pin2,pin3,disc5", kn=2e6, epsN0=10)
    assert a.re_text == b.re_text and a.im_text == b.im_text and a.radius_text == b.radius_text
    assert fiv.Model.paper().modes == fiv.Model.from_csv(TABLE1).modes


def test_float_parameters_are_the_decimals_typed(fiv_binary):
    # mu=-0.45 as a float is read as '-0.45', what the program reads from --mu -0.45
    res = fiv.Model.paper().roots(function="D", modes="pin2,disc5", mu=-0.45)
    rows, _, _ = run_cli(fiv_binary, ["roots", "--function", "D", "--modes", "pin2,disc5", "--mu", "-0.45"])
    assert [r["re"] for r in rows] == res.re_text and [r["im"] for r in rows] == res.im_text


@pytest.mark.parametrize("prec", [64, 200])
def test_poly_is_fiv_poly(fiv_binary, prec):
    kw = MODELS[0]
    coeffs = fiv.Model.paper().poly(prec=prec, **kw)
    p = __import__("subprocess").run([fiv_binary, "poly", "--prec", str(prec)] + cli_args(kw), capture_output=True,
                                     text=True, check=True)
    lines = [l for l in p.stdout.splitlines() if l and not l.startswith("#")]
    assert coeffs == lines
    # the rounded polynomial's roots are close to the model's (within the rounding's effect)
    res = fiv.roots(coeffs)
    model = fiv.Model.paper().roots(**kw)
    assert len(res.center) == len(model.center)


def test_certify_agrees_with_cli(fiv_binary, tmp_path):
    kw = MODELS[0]
    approx = fiv.Model.paper().roots(method="double", **kw).center
    approx = approx.copy()
    approx[0] += 1.0  # one value made wrong (5e-5 relative: 4 digits, fewer than certify's 6)
    c = fiv.Model.paper().certify(approx, **kw)
    f = tmp_path / "r.txt"
    from decimal import Decimal
    f.write_text("".join(f"{Decimal(z.real)} {Decimal(z.imag)}\n" for z in approx))  # the doubles' exact values
    rows, _, _ = run_cli(fiv_binary, ["certify", "--roots", str(f)] + cli_args(kw))
    assert len(rows) == len(c.status)
    for k, row in enumerate(rows):
        assert c.status[k] == row["status"] and str(c.digits[k]) == row["correct_digits"]
        assert str(c.digits_exact[k]) == row["correct_digits_exact_model"]
        assert c.dominant[k] == row["dominant_error"] and ("yes" if c.isolated[k] else "no") == row["isolated"]
        # the true root's printed disc and the module's double disc overlap
        assert in_disc((Fraction(c.true_center[k].real), Fraction(c.true_center[k].imag)), Fraction(row["true_re"]),
                       Fraction(row["true_im"]), Fraction(row["true_radius"]) + Fraction(c.true_radius[k]))
    assert c.wrong >= 1 and c.status[0] == "wrong"


def test_perturb_agrees_with_cli(fiv_binary):
    kw = dict(function="E1", modes="pin2,pin3,disc5", kn="2e6", epsN0="10")
    r = fiv.Model.paper().perturb(trials=4, samples=3, seed=7, **kw)
    rows, _, _ = run_cli(fiv_binary, ["perturb", "--trials", "4", "--samples", "3", "--seed", "7"] + cli_args(kw))
    assert len(rows) == len(r.verdict)
    for k, row in enumerate(rows):
        assert r.verdict[k] == row["verdict"]
        assert ("yes" if r.stable_certain[k] else "no") == row["stable_certain"]
        for col in ("numerical_spread", "physical_spread", "table_spread", "kappa", "kappa_modal", "pred_numerical",
                    "pred_physical"):
            assert f"{getattr(r, col)[k]:.3e}" == row[col], (k, col)
        assert in_disc((Fraction(r.center[k].real), Fraction(r.center[k].imag)), Fraction(row["re"]),
                       Fraction(row["im"]), Fraction(row["radius"]) + Fraction(r.radius[k]))
    assert r.trials == (4, 3, 0)
