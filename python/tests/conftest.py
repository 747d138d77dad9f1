"""Shared test setup: the repository's root, for the example files."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def paper() -> Path:
    """The paper's Example 1, with its preamble (examples/paper-example-1.tex)."""
    return ROOT / "examples" / "paper-example-1.tex"
