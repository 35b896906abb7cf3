# SPDX-License-Identifier: GPL-3.0-or-later
"""Model.boundary against fiv boundary: the same model options give the same CSV, byte for byte, and the
arrays say what the CSV says (each crossing's bracket, stabilities that differ at its two ends, the
bracket as narrow as asked)."""
import csv
import io
import subprocess

import pytest

import fiv

KW = dict(function="E1", modes="pin2,pin3,disc5", kn="2e6", epsN0="10")
# (model options, vary, crossings at least): p_D of four modes loses stability near mu = 0.7621
CASES = [(dict(function="D", modes="pin2,pin3,disc4,disc5"), "mu=0.1:3", 1), (KW, "mu=0.1:2", 0)]


@pytest.mark.parametrize("kw,vary,least", CASES, ids=["D_four_modes", "E1_three_modes"])
def test_boundary_is_fiv_boundary(fiv_binary, kw, vary, least):
    b = fiv.Model.paper().boundary(vary, scan=9, tol=1e-4, **kw)
    assert len(b.lo) >= least
    args = [fiv_binary, "boundary", "--vary", vary, "--scan", "9", "--tol", "1e-4"]
    for k, v in kw.items():
        args += [f"--{k}", v]
    p = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert p.returncode in (0, 1), p.stderr
    assert b.csv == p.stdout
    rows = list(csv.DictReader(io.StringIO(p.stdout)))
    assert len(rows) == len(b.lo)
    for k, row in enumerate(rows):
        assert float(row["lo"]) == b.lo[k] and float(row["hi"]) == b.hi[k]
        assert b.stability_lo[k] == row["stability_lo"] != b.stability_hi[k] == row["stability_hi"]
        assert b.lo[k] < b.hi[k]
        if b.narrowed[k]:
            assert b.hi[k] - b.lo[k] <= 1e-4 * min(abs(b.lo[k]), abs(b.hi[k])) * (1 + 1e-12)


def test_boundary_refusals():
    m = fiv.Model.paper()
    for vary in ("mu=1:1", "nope=0:1", "mu=0.2", "kn=-1:5"):
        with pytest.raises(ValueError) as e:
            m.boundary(vary, **KW)
        assert "\n" not in str(e.value)
