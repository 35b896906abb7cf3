# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared helpers of the fiv module's tests: the fiv program beside the module (FIV_BINARY, set by ctest's
python test), its CSV parsed back, and exact disc checks in fractions.Fraction."""
import csv
import io
import os
import subprocess
from fractions import Fraction

import pytest


@pytest.fixture(scope="session")
def fiv_binary():
    path = os.environ.get("FIV_BINARY")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("FIV_BINARY must name the fiv program (ctest's python test sets it)")
    return path


def run_cli(fiv_binary, args, expect=(0, 1)):
    """Runs fiv with args; returns (rows of its CSV as dicts, stderr). Fails unless the exit status is in expect."""
    p = subprocess.run([fiv_binary] + list(args), capture_output=True, text=True, timeout=600)
    assert p.returncode in expect, f"fiv {' '.join(args)}: exit {p.returncode}: {p.stderr}"
    rows = list(csv.DictReader(io.StringIO(p.stdout))) if p.stdout else []
    return rows, p.stderr, p.returncode


def write_coef_file(path, coeffs):
    """A coef file (one coefficient a line, ascending) of exact texts: ints, Fractions as p/q, complex as 're im'."""
    lines = []
    for c in coeffs:
        if isinstance(c, tuple):
            lines.append(f"{c[0]} {c[1]}")
        else:
            lines.append(str(c))
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def poly_from_roots(roots):
    """Ascending exact coefficients (Fractions, or complex pairs of Fractions) of prod (x - r)."""
    c = [(Fraction(1), Fraction(0))]
    for r in roots:
        rr, ri = (Fraction(r[0]), Fraction(r[1])) if isinstance(r, tuple) else (Fraction(r), Fraction(0))
        nxt = [(Fraction(0), Fraction(0))] * (len(c) + 1)
        for k, (a, b) in enumerate(c):
            # (a + bi) x^(k+1) - (a + bi)(rr + ri i) x^k
            nxt[k + 1] = (nxt[k + 1][0] + a, nxt[k + 1][1] + b)
            nxt[k] = (nxt[k][0] - (a * rr - b * ri), nxt[k][1] - (a * ri + b * rr))
        c = nxt
    return c


def in_disc(root, cre, cim, radius):
    """Exact: |root - (cre + cim i)| <= radius, every number a Fraction (a double converts exactly)."""
    wr, wi = (Fraction(root[0]), Fraction(root[1])) if isinstance(root, tuple) else (Fraction(root), Fraction(0))
    dr, di = wr - Fraction(cre), wi - Fraction(cim)
    r = Fraction(radius)
    return dr * dr + di * di <= r * r
