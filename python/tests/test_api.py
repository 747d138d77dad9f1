"""The Python API: documents, reports, values, operators, displays (python/tests/test_api.py).

Expected values come from the paper (Kureš, Example 1), from hand computation, or from the
command line run on the same input (the package must say what `exactdq` says)."""

from __future__ import annotations

import json
import os
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

import exactdq as dq

ROOT = Path(__file__).resolve().parents[2]

THIRD = Fraction(1, 3)
U = (THIRD, Fraction(2, 3), Fraction(2, 3))


def cli() -> Path:
    """The `exactdq` binary `cargo test` built (scripts/test runs it before pytest)."""
    for profile in ("debug", "release"):
        exe = ROOT / "target" / profile / "exactdq"
        if exe.exists():
            return exe
    pytest.fail("no target/debug/exactdq: run `cargo build` first (scripts/test does)")


def run_cli(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(cli()), *args], input=stdin, capture_output=True, text=True, cwd=ROOT, check=False
    )


# ---------------------------------------------------------------- documents


def test_paper_verifies_with_every_claim(paper: Path) -> None:
    report = dq.verify_file(paper)
    assert report.ok and report.outcome == "passed"
    verdicts = [c.verdict for c in report.claims]
    assert verdicts.count("holds") == 17 and verdicts.count("not checked") == 1
    assert all(c.mark == "✓" for c in report.claims if c.holds)
    # the paper's result, exactly
    assert report.values["\\tilde{X}"].exact == ("-1/3", "1/3 + sqrt(3)", "4/3 - sqrt(3)")


def test_report_text_is_the_clis(paper: Path) -> None:
    rel = os.path.relpath(paper, ROOT)
    out = run_cli("verify", rel, "--steps")
    assert out.returncode == 0, out.stderr
    old = os.getcwd()
    os.chdir(ROOT)
    try:
        report = dq.verify_file(rel)
    finally:
        os.chdir(old)
    assert report.to_text() == out.stdout
    assert str(report) == out.stdout
    latex = run_cli("verify", rel, "--steps", "--format", "latex").stdout
    assert report.to_latex() == latex


def test_failed_claim_has_its_diffs() -> None:
    text = "let x = sqrt(12)\nclaim x = 2*sqrt(3)\nclaim x = 3\n"
    report = dq.verify(text, name="two.txt", steps=False)
    assert not report.ok and report.outcome == "failed"
    held, failed = report.claims
    assert held.holds and held.line == 2 and held.text == "2*sqrt(3)"
    assert failed.verdict == "fails" and failed.mark == "✗"
    assert failed.diffs == [dq.Diff("value", "3", "2*sqrt(3)")]
    assert report.to_text() == run_cli("verify", "-", stdin=text).stdout.replace("-:", "two.txt:")


def test_not_checked_and_book_errors_are_reported_in_place() -> None:
    text = "let x = 2\n$ x = y $\n$ x = \\frac{1}{0} $\n"
    report = dq.verify(text)
    unbound, broken = report.claims
    assert unbound.verdict == "not checked" and "y" in (unbound.reason or "")
    assert broken.verdict == "error" and "division by zero" in (broken.reason or "")
    assert report.outcome == "input error" and not report.ok


def test_notation_sets_the_meaning_from_the_first_line() -> None:
    book = "let a = 1\n$ (1, 2, 3, 4) = 1 + 2i + 3j + 4k $\n"
    assert dq.verify(book).ok  # a 4-tuple is (w, x, y, z) by default
    as_xyzw = dq.verify(book, notation="tuple = xyzw")
    (claim,) = as_xyzw.claims
    assert claim.verdict == "fails" and claim.line == 2  # the document's own line numbers
    assert claim.diffs[0] == dq.Diff("1", "1", "4")
    assert dq.verify(book, notation={"tuple": "wxyz"}).ok
    assert not dq.verify(book, notation="notation tuple = xyzw\n# a comment\n").ok
    with pytest.raises(dq.InputError) as e:
        dq.verify(book, notation="\\times = wedge")
    assert "`wedge` is not a value of `\\times`" in str(e.value)
    assert e.value.document == "<notation>"
    with pytest.raises(dq.InputError, match="not a `let` statement"):
        dq.verify(book, notation="let x = 1")


def test_run_and_its_values() -> None:
    report = dq.run("let q = rotation((0, 0, 1), pi/2)\nprint q * q\n")
    assert report.ok
    (name, q), (unnamed, qq) = report.entries
    assert name == "q" and unnamed is None
    assert list(report.values) == ["q"]
    assert qq.plain() == "k"
    assert report.values["q"] == q
    assert report.to_text() == "q = sqrt(2)/2 + sqrt(2)/2*k\nk\n"


def test_steps_record_the_derivation(paper: Path) -> None:
    report = dq.verify_file(paper)
    names = [s.name for s in report.steps]
    assert names[:2] == ["X", "x_1"]
    alpha_r = next(s for s in report.steps if s.name == "alpha_r")
    assert alpha_r.value.exact[:4] == ("sqrt(3)/2", "1/6", "1/3", "1/3")
    assert alpha_r.rule_latex and "\\cos" in alpha_r.rule_latex
    assert dq.verify_file(paper, steps=False).steps == []


def test_json_and_document(paper: Path) -> None:
    report = dq.verify_file(paper)
    data = json.loads(report.to_json())
    assert len(data["claims"]) == len(report.claims)
    doc = report.to_document("Example 1")
    assert doc.startswith("\\documentclass") and "Example 1" in doc


def test_check_f64_is_run() -> None:
    report = dq.verify("let x = cos(pi/6)\nclaim x = sqrt(3)/2\n", check_f64=True)
    assert "f64" in report.to_text()


def test_eval_returns_a_value() -> None:
    v = dq.eval("rotation((1, 1, 1), 2*pi/3)")
    assert isinstance(v, dq.DualQuaternion)
    assert v.plain() == "1/2 + 1/2*i + 1/2*j + 1/2*k"
    assert v.plain() == run_cli("eval", "rotation((1, 1, 1), 2*pi/3)").stdout.strip()
    with pytest.raises(TypeError):
        dq.eval(3)  # type: ignore[arg-type]


# ---------------------------------------------------------------- values


def test_the_paper_motion_built_from_python() -> None:
    r = dq.rotation(U, "pi/3")
    t = dq.translation((-3, -2, -1))
    m = t * r
    moved = dq.transform(m, (4, 2, 2))
    assert isinstance(moved, dq.Vector)
    assert moved.exact == ("-1/3", "1/3 + sqrt(3)", "4/3 - sqrt(3)")
    # the sandwich by hand, with the combined conjugate
    sandwich = m * dq.point((4, 2, 2)) * m.conj3()
    assert sandwich == dq.point(moved)
    assert m.norm() == 1


def test_constructors() -> None:
    q = dq.Quaternion(1, 2, 3, 4)
    assert q.exact == ("1", "2", "3", "4") and q.kind == "quaternion"
    assert dq.Quaternion("1 + 2*i + 3*j + 4*k") == q
    assert dq.Quaternion(2).exact == ("2", "0", "0", "0")
    d = dq.DualNumber(1, Fraction(1, 2))
    assert d.exact == ("1", "1/2") and d.components == ("1", "ε")
    dual_q = dq.DualQuaternion(q, dq.Quaternion(0, 1, 0, 0))
    assert dual_q.exact == ("1", "2", "3", "4", "0", "1", "0", "0")
    assert dq.DualQuaternion(*range(8)).exact == tuple(str(n) for n in range(8))
    assert dq.Vector(1, "sqrt(2)", Fraction(-1, 3)).exact == ("1", "sqrt(2)", "-1/3")
    assert dq.Scalar("sqrt(12)").plain() == "2*sqrt(3)"
    with pytest.raises(TypeError, match="takes 1 or 4 arguments"):
        dq.Quaternion(1, 2)
    with pytest.raises(TypeError, match="not a quaternion"):
        dq.Quaternion("rotation((0, 0, 1), pi/2)")
    # a 3-vector is the pure quaternion, as in the language
    assert dq.Quaternion("(1, 2, 3)").exact == ("0", "1", "2", "3")
    with pytest.raises(dq.InputError, match="type error"):
        dq.Quaternion("sqrt((1, 2, 3))")
    with pytest.raises(TypeError):
        dq.Record()
    with pytest.raises(TypeError, match="base class"):
        dq.Value("1")
    assert isinstance(dq.eval("1"), dq.Scalar) and isinstance(dq.eval("1"), dq.Value)


def test_operators_with_every_kind_of_number() -> None:
    q = dq.Quaternion(1, 2, 3, 4)
    assert (q + 1).exact == ("2", "2", "3", "4")
    assert (1 + q).exact == ("2", "2", "3", "4")
    assert (q - q) == 0
    assert (2 - q).exact == ("1", "-2", "-3", "-4")
    assert (q * Fraction(1, 2)).exact == ("1/2", "1", "3/2", "2")
    assert (q / 2) == q * Fraction(1, 2)
    assert (1 / q) == q.inv() == q**-1
    assert (q * q.inv()) == 1
    assert (-q).exact == ("-1", "-2", "-3", "-4")
    assert +q is q
    assert (q * "sqrt(2)").exact[0] == "sqrt(2)"
    assert q**2 == q * q
    # quaternions do not commute: i j = k, j i = -k
    i, j = dq.Quaternion(0, 1, 0, 0), dq.Quaternion(0, 0, 1, 0)
    assert i * j == dq.Quaternion(0, 0, 0, 1) and j * i == dq.Quaternion(0, 0, 0, -1)
    with pytest.raises(TypeError, match="float"):
        q * 1.5
    with pytest.raises(TypeError):
        q + object()
    with pytest.raises(TypeError, match="bool"):
        q + True


def test_equality_is_exact() -> None:
    assert dq.Scalar("cos(pi/6)") == "sqrt(3)/2"
    assert dq.Scalar("cos(pi/6)") != "1/2"
    assert dq.Scalar(1) == dq.Quaternion(1)
    # values of kinds that cannot be compared are unequal
    assert dq.Vector(1, 0, 0) != dq.Quaternion(1)
    with pytest.raises(TypeError):
        hash(dq.Scalar(1))


def test_conjugates_norm_inverse() -> None:
    q = dq.DualQuaternion(dq.Quaternion(1, 2, 3, 4), dq.Quaternion(5, 6, 7, 8))
    assert q.conj1() == dq.DualQuaternion(dq.Quaternion(1, -2, -3, -4), dq.Quaternion(5, -6, -7, -8))
    assert q.conj2() == dq.DualQuaternion(dq.Quaternion(1, 2, 3, 4), dq.Quaternion(-5, -6, -7, -8))
    assert q.conj3() == dq.DualQuaternion(dq.Quaternion(1, -2, -3, -4), dq.Quaternion(-5, 6, 7, 8))
    assert dq.conj3(q) == q.conj3()
    assert q * q.inv() == 1
    assert dq.inv(q) == q.inv()
    r = dq.rotation((0, 0, 1), "pi/2")
    assert r.norm() == 1 and dq.norm(r) == 1


def test_matrix_and_screw_params() -> None:
    r = dq.rotation((0, 0, 1), "pi/2")
    t = dq.translation((0, 0, 1))
    m = (t * r).matrix()
    assert isinstance(m, dq.Matrix) and m.shape == (4, 4)
    assert m.exact == tuple("0 -1 0 0 1 0 0 0 0 0 1 1 0 0 0 1".split())
    assert m.f64.shape == (4, 4) and m.f64[2, 3] == 1.0
    params = dq.screw_params(t * r)
    assert isinstance(params, dq.Record)
    assert list(params.fields) == ["direction", "moment", "point", "angle", "displacement", "pitch"]
    assert params["angle"].exact == ("pi/2",)
    assert params["displacement"] == 1
    with pytest.raises(KeyError, match="the fields are"):
        params["nothing"]


def test_f64_and_exact() -> None:
    s = dq.Scalar("sqrt(2)")
    assert isinstance(s.f64, float) and s.f64 == 2**0.5 and float(s) == 2**0.5
    q = dq.rotation(U, "pi/3")
    np = pytest.importorskip("numpy")
    assert isinstance(q.f64, np.ndarray) and q.f64.dtype == np.float64
    assert q.f64[0] == 3**0.5 / 2
    assert q.components == ("1", "i", "j", "k", "ε", "εi", "εj", "εk")


def test_rotation_through_a_point_and_call() -> None:
    r = dq.rotation((0, 0, 1), "pi", (1, 0, 0))
    assert dq.transform(r, (0, 0, 0)).exact == ("2", "0", "0")
    half = dq.call("pow", r, Fraction(1, 2))
    assert half * half == r
    assert "rotation" in dq.function_names()
    with pytest.raises(ValueError, match="not a function name"):
        dq.call("rotation(x) + y")


def test_values_print_in_their_angles() -> None:
    c = dq.cos("2*pi/9")
    assert c.plain() == "cos(2*pi/9)"
    assert (c * 2).plain() == "2*cos(2*pi/9)"
    assert dq.sin("pi/4") == dq.sqrt(2) / 2


def test_displays() -> None:
    q = dq.rotation(U, "pi/3")
    assert repr(q) == "DualQuaternion('sqrt(3)/2 + 1/6*i + 1/3*j + 1/3*k')"
    assert str(q) == q.plain()
    assert q.latex() == "\\frac{\\sqrt{3}}{2} + \\frac{1}{6} i + \\frac{1}{3} j + \\frac{1}{3} k"
    assert q._repr_latex_() == f"${q.latex()}$"


def test_report_displays_for_jupyter(paper: Path) -> None:
    report = dq.verify_file(paper)
    latex = report._repr_latex_()
    assert latex.startswith("$$\\begin{align*}") and latex.endswith("\\end{align*}$$")
    assert latex.count("\\checkmark") == 17
    page = report._repr_html_()
    assert page.count("✓") == 17 and "derivation" in page and "\\begin{align*}" in page
    failing = dq.verify("let x = 2\nclaim x = 3\n")
    page = failing._repr_html_()
    assert "✗" in page and "as written <code>3</code>" in page and "computed <code>2</code>" in page
    assert "\\times" in failing._repr_latex_()
    # the input cannot write HTML into the page
    hostile = dq.verify("let x = 2\nclaim x = 3 # <script>\n", name="<b>x</b>")
    assert "<script>" not in hostile._repr_html_() and "<b>x</b>" not in hostile._repr_html_()


def test_limits() -> None:
    assert dq.Limits() == dq.Limits(time=10, memory="1G", degree=256, bits=1 << 20)
    with pytest.raises(dq.LimitError) as e:
        dq.eval("cos(2*pi/17)", limits=dq.Limits(degree=4))
    assert e.value.limit == "degree"
    assert dq.eval("cos(2*pi/17)", limits={"degree": 16}).kind == "scalar"
    with pytest.raises(ValueError, match="not a time limit"):
        dq.eval("1", limits={"time": -1})
    with pytest.raises(ValueError, match="not a memory limit"):
        dq.eval("1", limits={"memory": "1K"})
    with pytest.raises(TypeError, match="unknown limits"):
        dq.eval("1", limits={"seconds": 3})


def test_set_limits_applies_to_values_and_documents() -> None:
    try:
        assert dq.set_limits({"degree": 4}) is None
        with pytest.raises(dq.LimitError) as e:
            dq.cos("2*pi/17")
        assert e.value.limit == "degree"
        with pytest.raises(dq.LimitError):
            dq.Scalar(1) * "cos(2*pi/17)"
        with pytest.raises(dq.LimitError):
            dq.eval("cos(2*pi/17)")
        # a call's own limits win
        assert dq.eval("cos(2*pi/17)", limits={"degree": 16}).kind == "scalar"
        with pytest.raises(ValueError, match="not a field degree limit"):
            dq.set_limits({"degree": 0})
        assert dq.set_limits(None) == dq.Limits(degree=4)
    finally:
        dq.set_limits(None)
    assert dq.cos("2*pi/17").plain() == "cos(2*pi/17)"
