"""The type stubs match the package (mypy's stubtest), and type-check a user's code
(python/tests/test_stub.py)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def test_stubs_match_the_runtime() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "exactdq"],
        capture_output=True,
        text=True,
        check=False,
        cwd=Path(__file__).resolve().parent,
    )
    assert out.returncode == 0, out.stdout + out.stderr


def test_user_code_type_checks(tmp_path: Path) -> None:
    code = tmp_path / "user.py"
    code.write_text(
        "from fractions import Fraction\n"
        "import exactdq as dq\n"
        "q = dq.rotation((Fraction(1, 3), Fraction(2, 3), Fraction(2, 3)), 'pi/3')\n"
        "v: dq.Vector = dq.transform(dq.translation((-3, -2, -1)) * q, (4, 2, 2))\n"
        "s: tuple[str, ...] = v.exact\n"
        "r: dq.Report = dq.verify('claim 1 = 1')\n"
        "ok: bool = r.ok and all(c.holds for c in r.claims)\n"
        "bad: int = dq.eval('1')\n",
        encoding="utf-8",
    )
    out = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", str(code)],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
    )
    # exactly one error: the last line assigns a Value to an int
    assert out.stdout.count("error:") == 1, out.stdout
    assert 'user.py:8: error: Incompatible types in assignment (expression has type "Value"' in out.stdout


def test_the_package_is_typed() -> None:
    import exactdq

    assert (Path(exactdq.__file__).parent / "py.typed").exists()
    for stub in ("__init__.pyi", "_native.pyi", "_report.pyi", "_errors.pyi"):
        assert (Path(exactdq.__file__).parent / stub).exists(), stub
