"""The README's Python examples, run as doctests from the repository's root
(python/tests/test_readme.py): what the README shows is what the package does."""

from __future__ import annotations

import doctest
import os
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def python_section() -> str:
    """The README's "Python and Jupyter" section."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    start = text.index("\n## Python and Jupyter\n")
    end = text.index("\n## ", start + 1)
    return text[start:end]


def test_every_python_example_of_the_readme_runs() -> None:
    blocks = re.findall(r"```python\n(.*?)```", python_section(), re.S)
    assert len(blocks) >= 6, "the section lost its examples"
    parser = doctest.DocTestParser()
    test = parser.get_doctest("\n".join(blocks), {}, "README.md#python-and-jupyter", "README.md", 0)
    assert len(test.examples) >= 25
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    old = os.getcwd()
    os.chdir(ROOT)
    try:
        runner.run(test)
    finally:
        os.chdir(old)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} README examples failed (see the output above)"


def test_the_readme_install_line_is_the_package() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "pip install ./python" in text
    assert (ROOT / "python" / "pyproject.toml").exists()
