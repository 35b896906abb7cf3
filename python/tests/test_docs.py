# SPDX-License-Identifier: GPL-3.0-or-later
"""Docstrings on everything public: the module, its functions, the Model type and its methods, and every
field of the result types."""
import fiv


def test_everything_has_a_docstring():
    missing = []
    assert fiv.__doc__ and len(fiv.__doc__) > 40
    for name in dir(fiv):
        if name.startswith("_"):
            continue
        obj = getattr(fiv, name)
        if callable(obj) and not (obj.__doc__ or "").strip():
            missing.append(name)
    for name in ("paper", "from_csv", "roots", "certify", "poly", "perturb", "boundary"):
        if not (getattr(fiv.Model, name).__doc__ or "").strip():
            missing.append("Model." + name)
    for t in (fiv.Roots, fiv.Certificate, fiv.Perturbation, fiv.Boundary):
        for field in t._fields if hasattr(t, "_fields") else [f for f in dir(t) if not f.startswith("_")]:
            attr = getattr(t, field, None)
            if attr is not None and not callable(attr) and not (getattr(attr, "__doc__", "") or "").strip():
                missing.append(f"{t.__name__}.{field}")
    assert not missing, missing


def test_signatures_are_readable():
    import inspect
    assert list(inspect.signature(fiv.roots).parameters) == ["coeffs", "digits", "method", "descending", "region"]
    assert "function" in inspect.signature(fiv.Model.roots).parameters
