"""Errors as exceptions: the CLI's message, line and caret, by class (python/tests/test_errors.py)."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

import exactdq as dq

ROOT = Path(__file__).resolve().parents[2]


def cli_error(expr: str) -> str:
    """What `exactdq eval EXPR` writes on standard error."""
    exe = next(
        (ROOT / "target" / p / "exactdq" for p in ("debug", "release")
         if (ROOT / "target" / p / "exactdq").exists()),
        None,
    )
    if exe is None:
        pytest.fail("no target/debug/exactdq: run `cargo build` first (scripts/test does)")
    out = subprocess.run([str(exe), "eval", expr], capture_output=True, text=True, check=False)
    assert out.returncode == 2
    return out.stderr


@pytest.mark.parametrize(
    ("expr", "cls", "kind"),
    [
        ("rotation((1, 0, 0), pi/3", dq.InputError, "syntax error"),
        ("rotatoin((1, 0, 0), pi/3)", dq.InputError, "unknown name"),
        ("sqrt((1, 2, 3))", dq.InputError, "type error"),
        ("rotation((0, 0, 0), pi/3)", dq.MathError, "math error"),
        ("1/0", dq.MathError, "math error"),
        ("2^100000", dq.LimitError, "limit exceeded"),
    ],
)
def test_each_error_is_the_clis(expr: str, cls: type, kind: str) -> None:
    with pytest.raises(cls) as info:
        dq.eval(expr)
    e = info.value
    assert isinstance(e, dq.Error) and e.kind == kind
    assert e.document == "<expression>"
    # word for word what the command line prints (it ends its message with a newline)
    assert str(e) + "\n" == cli_error(expr)


def test_place_and_parts() -> None:
    with pytest.raises(dq.InputError) as info:
        dq.verify("let a = 1\nlet b = rotatoin((1, 0, 0), pi)\n", name="in.dq")
    e = info.value
    assert (e.line, e.column) == (2, 9)
    assert e.document == "in.dq"
    assert e.suggestion == "did you mean `rotation`?"
    assert " --> in.dq:2:9" in str(e) and "^^^^^^^^" in str(e)
    assert isinstance(e, ValueError)


def test_string_arguments_are_read_on_their_own() -> None:
    with pytest.raises(dq.InputError) as info:
        dq.rotation((1, 0, 0), "pi/")
    assert info.value.column == 4 and "pi/" in str(info.value)


def test_limit_errors_name_their_limit() -> None:
    with pytest.raises(dq.LimitError) as info:
        dq.eval("2^100000")
    assert info.value.limit == "exponent"
    with pytest.raises(dq.LimitError) as info:
        dq.eval("(1 + sqrt(2))^999", limits=dq.Limits(bits=64))
    assert info.value.limit == "bits"


def test_the_time_budget_stops_a_long_computation() -> None:
    with pytest.raises(dq.LimitError) as info:
        dq.eval(
            "cos(pi/9)*sqrt(2+cos(pi/14))*sqrt(3+cos(pi/11))",
            limits=dq.Limits(time=0.5),
        )
    assert info.value.limit == "time"
    assert "time budget of 0.5 s" in str(info.value)


def test_a_book_line_error_is_a_verdict_not_an_exception() -> None:
    report = dq.verify("$ x = \\frac{1}{ $\n")
    assert report.outcome == "input error"
    assert report.claims == [] or report.claims[0].verdict in ("error", "not checked")
