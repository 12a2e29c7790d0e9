"""docs/python.md: every snippet runs, in order, in one namespace, and its reference is the docstrings'."""

import os
import re

import pytest

from conftest import SOURCE

DOC = os.path.join(SOURCE, "docs", "python.md")


def snippets():
    text = open(DOC).read()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_every_snippet_of_the_guide_runs(tmp_path, monkeypatch):
    blocks = snippets()
    assert len(blocks) >= 10
    os.symlink(os.path.join(SOURCE, "scenes"), tmp_path / "scenes")
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for k, code in enumerate(blocks):
        try:
            exec(compile(code, f"docs/python.md snippet {k + 1}", "exec"), namespace)
        except Exception as e:  # name the snippet that failed
            pytest.fail(f"snippet {k + 1} of docs/python.md raised {type(e).__name__}: {e}\n{code}")
    assert (tmp_path / "runs" / "tension" / "stress_strain.png").stat().st_size > 1000


def test_the_reference_is_generated_from_the_docstrings():
    from fracdem import reference

    text = open(DOC).read()
    begin, end = text.index(reference.BEGIN), text.index(reference.END) + len(reference.END)
    assert text[begin:end] + "\n" == reference.markdown(), (
        "docs/python.md's reference is stale: run "
        "PYTHONPATH=build/release/python /usr/bin/python3 -m fracdem.reference and paste it between the markers "
        "(scripts/gen-docs does it)")


def test_every_public_name_has_a_docstring():
    import inspect

    import fracdem

    missing = [n for n in fracdem.__all__ if not inspect.getdoc(getattr(fracdem, n))]
    for cls in (fracdem.Session, fracdem.Run, fracdem.Scene, fracdem.Sweep):
        for name in dir(cls):
            if name.startswith("_"):
                continue
            member = inspect.getattr_static(cls, name)
            doc = inspect.getdoc(member) or ""
            if doc.split("\n")[0].startswith(name + "(") and "\n" not in doc.strip():
                doc = ""  # a pybind11 signature alone is no documentation
            if not doc.strip():
                missing.append(f"{cls.__name__}.{name}")
    assert missing == []
