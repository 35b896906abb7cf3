# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's worked example ("Using fiv from Python") runs as printed and prints what its comments say:
Wallis's cubic's three roots certified ok at 30 digits, the 15 numpy roots all ok, the model's 13 roots."""
import contextlib
import io
import os
import re

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def readme_example():
    text = open(os.path.join(SRC, "README.md"), encoding="utf-8").read()
    section = text.split("## Using fiv from Python", 1)[1].split("\n## ", 1)[0]
    m = re.search(r"```python\n(.*?)```", section, re.S)
    assert m, "no python block in the README's section"
    return m.group(1)


def test_readme_example_runs():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(readme_example(), "README.md", "exec"), {})
    lines = out.getvalue().splitlines()
    assert [l.split()[-1] for l in lines[:3]] == ["ok", "ok", "ok"]
    assert "2.094551481542326591482386540579e+00" in lines[1]
    assert any(l.startswith("15 0 ") for l in lines)
    assert any(" 13 roots, 0 unstable" in l for l in lines)
