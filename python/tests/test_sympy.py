"""SymPy conversion both ways, checked against SymPy's own arithmetic.

Every expected value here is computed by SymPy in this file (its quaternions, its cos and sin,
its products and conjugates) or taken from the paper (Kureš, Example 1); none is a result that
exactdq printed. Values are compared exactly (``same_number``): after a 50-digit numerical
filter, the difference expands to 0, or both numbers have the same minimal polynomial and lie
closer together than any two of its roots can (Mahler's bound), or SymPy's simplify gives 0.
"""

from __future__ import annotations

import random
import subprocess
import sys
from fractions import Fraction
from typing import Any

import pytest
import sympy
from sympy import Quaternion as Q

import exactdq as dq
from exactdq import _sympy as conv

pi = sympy.pi
R = sympy.Rational
X = sympy.Symbol("x")

# A dual quaternion on the SymPy side: the pair (real part, dual part) of sympy.Quaternions.
DQ = tuple[Q, Q]


# ----------------------------------------------------------------------------------------
# exact comparison


def sin_cos(e: Any) -> Any:
    """``e`` with tan, cot, sec and csc written through sin and cos (for minimal_polynomial)."""
    e = sympy.sympify(e)
    return (
        e.replace(sympy.tan, lambda t: sympy.sin(t) / sympy.cos(t))
        .replace(sympy.cot, lambda t: sympy.cos(t) / sympy.sin(t))
        .replace(sympy.sec, lambda t: 1 / sympy.cos(t))
        .replace(sympy.csc, lambda t: 1 / sympy.sin(t))
    )


def same_number(a: Any, b: Any) -> bool:
    """Whether the real numbers ``a`` and ``b`` are equal, proved by SymPy.

    Unequal to 50 digits: False. Otherwise equal when a - b expands to 0; else, for algebraic
    numbers, when a and b have the same minimal polynomial P and lie closer together than
    Mahler's lower bound on the distance between two roots of P (P is irreducible with
    integer coefficients, of degree n: its discriminant is a non-zero integer, and two roots
    are at least sqrt(3) n^(-(n+2)/2) ||P||^(1-n) apart), evaluated to enough digits; for
    numbers that are not algebraic (acos(1/3), π), when SymPy's simplify gives 0.
    """
    a, b = sympy.sympify(a), sympy.sympify(b)
    if a == b:
        return True
    if not close(a, b, 50):
        return False
    if sympy.expand(a - b) == 0:
        return True
    try:
        pa = sympy.minimal_polynomial(sin_cos(a), X)
        pb = sympy.minimal_polynomial(sin_cos(b), X)
    except (NotImplementedError, sympy.polys.polyerrors.NotAlgebraic):
        return sympy.simplify(a - b) == 0
    if sympy.expand(pa - pb) != 0:
        return False  # different minimal polynomials: different numbers
    poly = sympy.Poly(pa, X)
    n = poly.degree()
    if n == 1:
        return True  # both are the one root of a linear polynomial
    norm = sympy.sqrt(sum(c**2 for c in poly.all_coeffs()))
    log_sep = sympy.log(sympy.sqrt(3), 10) - sympy.Rational(n + 2, 2) * sympy.log(n, 10)
    log_sep -= (n - 1) * sympy.log(norm, 10)
    # close() compares relative to max(1, |b|): take that factor out of the margin too
    size = int(sympy.ceiling(sympy.log(sympy.Max(1, abs(sympy.N(b, 15))), 10)))
    digits = int(-sympy.floor(sympy.N(log_sep, 30))) + size + 10
    return close(a, b, digits)  # |a - b| < separation / 10**9: the same root


def equal(a: Any, b: Any) -> bool:
    """Exact equality of two numbers, quaternions, pairs, tuples or matrices."""
    if isinstance(a, Q) or isinstance(b, Q):
        assert isinstance(a, Q) and isinstance(b, Q), (a, b)
        return all(same_number(x, y) for x, y in zip(components(a), components(b)))
    if isinstance(a, sympy.MatrixBase) or isinstance(b, sympy.MatrixBase):
        a, b = sympy.Matrix(a), sympy.Matrix(b)
        return a.shape == b.shape and all(same_number(x, y) for x, y in zip(a, b))
    if isinstance(a, tuple) or isinstance(b, tuple):
        return len(a) == len(b) and all(equal(x, y) for x, y in zip(a, b))
    return same_number(a, b)


def components(q: Q) -> tuple[Any, Any, Any, Any]:
    """The coefficients (w, x, y, z) of a sympy.Quaternion."""
    return q.a, q.b, q.c, q.d


def close(a: Any, b: Any, digits: int = 50) -> bool:
    """Whether |a - b| <= 10**-digits * max(1, |b|), by SymPy's evalf (10 guard digits)."""
    da, db = sympy.N(a, digits + 10), sympy.N(b, digits + 10)
    scale = max(abs(db), 1)
    return bool(abs(da - db) <= scale * sympy.Float(10, digits + 10) ** -digits)


# ----------------------------------------------------------------------------------------
# SymPy's own dual quaternions (no exactdq): pairs (r, d) of sympy.Quaternion, r + εd


def sp_rotation(axis: tuple[Any, Any, Any], angle: Any) -> DQ:
    """cos(φ/2) + sin(φ/2)·u for the unit vector u along ``axis``, by SymPy."""
    a = [sympy.sympify(c) for c in axis]
    n = sympy.sqrt(sum(c**2 for c in a))
    half = sympy.sympify(angle) / 2
    s = sympy.sin(half)
    return Q(sympy.cos(half), *(s * c / n for c in a)), Q(0, 0, 0, 0)


def sp_translation(v: tuple[Any, Any, Any]) -> DQ:
    """1 + ε(v/2) as a pure quaternion, by SymPy."""
    return Q(1, 0, 0, 0), Q(0, *(sympy.sympify(c) / 2 for c in v))


def sp_mul(p: DQ, q: DQ) -> DQ:
    """(r1 + εd1)(r2 + εd2) = r1 r2 + ε(r1 d2 + d1 r2), SymPy's quaternion product."""
    return p[0] * q[0], p[0] * q[1] + p[1] * q[0]


def sp_conj3(q: DQ) -> DQ:
    """The combined conjugate r̄ − εd̄."""
    return q[0].conjugate(), -q[1].conjugate()


def sp_move(m: DQ, p: tuple[Any, Any, Any]) -> sympy.Matrix:
    """The image of the point p: m (1 + εp) m̃ = 1 + εp', returned as the column p'."""
    xi = (Q(1, 0, 0, 0), Q(0, *(sympy.sympify(c) for c in p)))
    image = sp_mul(sp_mul(m, xi), sp_conj3(m))
    return sympy.Matrix([image[1].b, image[1].c, image[1].d])


def sp_expand(q: DQ) -> DQ:
    """Each coefficient expanded (keeps the SymPy-side expressions small)."""
    real, dual = (Q(*(sympy.expand(c) for c in components(part))) for part in q)
    return real, dual


# ----------------------------------------------------------------------------------------
# the paper's Example 1 (Kureš): rotate X about u by π/3, then translate by v

PAPER_X = (4, 2, 2)
PAPER_U = (R(1, 3), R(2, 3), R(2, 3))
PAPER_PHI = pi / 3
PAPER_V = (-3, -2, -1)
PAPER_RESULT = sympy.Matrix([R(-1, 3), R(1, 3) + sympy.sqrt(3), R(4, 3) - sympy.sqrt(3)])


def test_paper_example_sympy_side_reproduces_the_paper() -> None:
    """SymPy's own arithmetic (the reference for the next test) gives the paper's X̃."""
    motion = sp_mul(sp_translation(PAPER_V), sp_rotation(PAPER_U, PAPER_PHI))
    assert equal(sp_move(motion, PAPER_X), PAPER_RESULT)


def test_paper_example_exactdq_equals_sympy() -> None:
    """exactdq's rotation, translation, product and transform equal SymPy's, exactly."""
    u = tuple(Fraction(int(c.p), int(c.q)) for c in PAPER_U)
    rot = dq.rotation(u, sympy.pi / 3)
    tra = dq.translation(PAPER_V)
    motion = tra * rot
    sp_rot = sp_rotation(PAPER_U, PAPER_PHI)
    sp_tra = sp_translation(PAPER_V)
    sp_motion = sp_mul(sp_tra, sp_rot)
    assert equal(rot.to_sympy(), sp_rot)
    assert equal(tra.to_sympy(), sp_tra)
    assert equal(motion.to_sympy(), sp_motion)
    image = dq.transform(motion, PAPER_X)
    assert image.kind == "vector"
    assert equal(image.to_sympy(), PAPER_RESULT)
    assert equal(image.to_sympy(), sp_move(sp_motion, PAPER_X))
    # the point as a SymPy column (what to_sympy gives back) is taken as well
    assert equal(dq.transform(motion, sympy.Matrix(PAPER_X)).to_sympy(), PAPER_RESULT)
    # the point as a dual quaternion, moved by q ξ conj3(q) in exactdq: 1 + εX̃
    moved = motion * dq.point(PAPER_X) * motion.conj3()
    real, dual = moved.to_sympy()
    assert equal(real, Q(1, 0, 0, 0))
    assert equal(dual, Q(0, *PAPER_RESULT))


def test_paper_example_rotate_then_translate_is_not_the_other_order() -> None:
    """The order matters (a test of the comparison itself): R·T moves X elsewhere."""
    u = tuple(Fraction(int(c.p), int(c.q)) for c in PAPER_U)
    wrong = dq.rotation(u, "pi/3") * dq.translation(PAPER_V)
    assert not equal(dq.transform(wrong, PAPER_X).to_sympy(), PAPER_RESULT)


# ----------------------------------------------------------------------------------------
# random motions: exactdq against SymPy's own quaternion arithmetic

DENOMINATORS = (1, 2, 3, 4, 6) * 4 + (5, 8, 12)
N_MOTIONS = 100


def random_motions(seed: int, count: int) -> list[dict[str, Any]]:
    """``count`` random motions: an integer axis, an angle kπ/n, a rational translation."""
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        axis = tuple(rng.randint(-3, 3) for _ in range(3))
        if axis == (0, 0, 0):
            continue
        n = rng.choice(DENOMINATORS)
        k = rng.choice([c for c in range(-2 * n + 1, 2 * n) if c != 0])
        shift = tuple(Fraction(rng.randint(-6, 6), rng.randint(1, 4)) for _ in range(3))
        point = tuple(rng.randint(-5, 5) for _ in range(3))
        out.append(
            {
                "axis": axis,
                "angle": R(k, n) * pi,
                "shift": shift,
                "point": point,
                "translate_first": rng.random() < 0.5,
            }
        )
    return out


@pytest.mark.parametrize(
    "case", random_motions(16, N_MOTIONS), ids=lambda c: f"{c['axis']}-{c['angle']}"
)
def test_random_motion(case: dict[str, Any]) -> None:
    """Composite and moved point: exactdq's to_sympy equals SymPy's own computation."""
    shift_sp = tuple(R(s.numerator, s.denominator) for s in case["shift"])
    sp_r = sp_rotation(case["axis"], case["angle"])
    sp_t = sp_translation(shift_sp)
    rot = dq.rotation(case["axis"], case["angle"])  # the angle as a SymPy expression
    tra = dq.translation(case["shift"])  # Fractions
    if case["translate_first"]:
        motion, sp_motion = rot * tra, sp_mul(sp_r, sp_t)
    else:
        motion, sp_motion = tra * rot, sp_mul(sp_t, sp_r)
    sp_motion = sp_expand(sp_motion)
    assert equal(motion.to_sympy(), sp_motion)
    image = dq.transform(motion, case["point"])
    assert equal(image.to_sympy(), sp_move(sp_motion, case["point"]))


# ----------------------------------------------------------------------------------------
# round trips and the public API's SymPy arguments


def test_scalar_round_trip() -> None:
    """A SymPy expression in, the same SymPy expression out."""
    assert dq.Scalar(sympy.sqrt(3) / 2).to_sympy() == sympy.sqrt(3) / 2
    assert dq.Scalar(R(-7, 3)).to_sympy() == R(-7, 3)
    x = dq.Scalar(1 / (1 + sympy.sqrt(2)))
    assert x.to_sympy() == sympy.sqrt(2) - 1


@pytest.mark.parametrize(
    "expr",
    [
        sympy.cos(2 * pi / 7),
        sympy.cos(pi / 9) ** 2 - sympy.sin(pi / 9),
        sympy.sqrt(2 + sympy.sqrt(2)),
        1 / sympy.sqrt(3 + sympy.sqrt(2)),
        sympy.tan(pi / 7),
        sympy.sec(pi / 11),
        sympy.sqrt(5 + sympy.sqrt(5)) * sympy.cos(2 * pi / 7),
        sympy.Integer(2) ** R(3, 4),
    ],
    ids=str,
)
def test_hard_field_scalar_round_trip(expr: Any) -> None:
    """ℚ(cos 2π/7), ℚ(cos π/9), nested roots: read back equal, to 50 digits and exactly."""
    back = dq.Scalar(expr).to_sympy()
    assert close(back, expr, 50)
    assert equal(back, expr)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("cos(2*pi/7)^3", sympy.cos(2 * pi / 7) ** 3),
        ("1/(1 + cos(2*pi/7))", 1 / (1 + sympy.cos(2 * pi / 7))),
        ("sqrt(2 + sqrt(2))", sympy.sqrt(2 + sympy.sqrt(2))),
        ("1/sqrt(2 + sqrt(2))", 1 / sympy.sqrt(2 + sympy.sqrt(2))),
        ("sqrt(3 + sqrt(2))*sqrt(2)", sympy.sqrt(3 + sympy.sqrt(2)) * sympy.sqrt(2)),
        ("cos(pi/9)*sqrt(2) + sin(pi/7)", sympy.cos(pi / 9) * sympy.sqrt(2) + sympy.sin(pi / 7)),
        ("tan(pi/7)", sympy.tan(pi / 7)),
        ("csc(pi/9)", sympy.csc(pi / 9)),
        ("sin(pi/5)", sympy.sin(pi / 5)),
        ("cos(pi/17)", sympy.cos(pi / 17)),
        ("sin(pi/24)", sympy.sin(pi / 24)),
        ("sqrt(cos(2*pi/7))", sympy.sqrt(sympy.cos(2 * pi / 7))),
    ],
)
def test_hard_field_exact_strings_read_back(text: str, expected: Any) -> None:
    """exactdq's exact strings of hard fields sympify to SymPy's own value of the input."""
    value = dq.eval(text)
    assert value.kind == "scalar"
    (plain,) = value.exact
    back = conv.to_sympy_scalar(plain)
    assert back == value.to_sympy()
    assert close(back, expected, 50)
    assert equal(back, expected)


def test_rotation_takes_sympy_angle_and_axis() -> None:
    """``rotation`` reads SymPy arguments: the angle sympy.pi/3, an axis of SymPy numbers."""
    axis = (sympy.Integer(1), sympy.sqrt(2), R(1, 2))
    got = dq.rotation(axis, sympy.pi / 3).to_sympy()
    assert equal(got, sp_rotation(axis, pi / 3))
    got = dq.rotation((0, 0, 1), 2 * sympy.pi / 7).to_sympy()
    assert equal(got, sp_rotation((0, 0, 1), 2 * pi / 7))


def test_comparison_with_sympy_expressions() -> None:
    """``==`` with a SymPy expression on either side is exact."""
    half_root3 = dq.eval("sqrt(3)/2")
    assert half_root3 == sympy.sqrt(3) / 2
    assert sympy.sqrt(3) / 2 == half_root3
    assert half_root3 != sympy.sqrt(2) / 2


@pytest.mark.parametrize(
    "make",
    [
        lambda: dq.Scalar(sympy.Float("0.5")),
        lambda: dq.rotation((1, 0, 0), sympy.Float("1.0471975511965976")),
        lambda: dq.translation((sympy.Float("0.25"), 0, 0)),
        lambda: dq.Scalar(sympy.sqrt(2) + sympy.Float("0.5")),
    ],
)
def test_sympy_float_rejected(make: Any) -> None:
    """A sympy.Float is not exact: TypeError."""
    with pytest.raises(TypeError, match="exact"):
        make()


def test_free_symbol_rejected() -> None:
    """A free symbol is a TypeError that names it."""
    theta = sympy.Symbol("theta")
    with pytest.raises(TypeError, match="theta"):
        dq.rotation((1, 0, 0), theta)
    with pytest.raises(TypeError, match="t_1"):
        dq.Scalar(sympy.sqrt(2) * sympy.Symbol("t_1"))


# ----------------------------------------------------------------------------------------
# to_sympy of every kind


def test_to_sympy_quaternion() -> None:
    """Quaternion → sympy.Quaternion (w, x, y, z)."""
    q = dq.Quaternion(1, Fraction(1, 2), "sqrt(2)", -3).to_sympy()
    assert isinstance(q, Q)
    assert equal(q, Q(1, R(1, 2), sympy.sqrt(2), -3))


def test_to_sympy_dual_number() -> None:
    """DualNumber → (real, dual)."""
    d = dq.DualNumber(Fraction(2, 3), sympy.sqrt(5)).to_sympy()
    assert isinstance(d, tuple)
    assert equal(d, (R(2, 3), sympy.sqrt(5)))


def test_to_sympy_dual_quaternion_and_vector() -> None:
    """DualQuaternion → (Quaternion, Quaternion); Vector → a 3×1 Matrix."""
    m = dq.translation((2, 4, -6)) * dq.rotation((0, 0, 1), "pi/2")
    real, dual = m.to_sympy()
    sp_m = sp_mul(sp_translation((2, 4, -6)), sp_rotation((0, 0, 1), pi / 2))
    assert isinstance(real, Q) and isinstance(dual, Q)
    assert equal((real, dual), sp_m)
    v = dq.Vector(1, "sqrt(3)", Fraction(-1, 2)).to_sympy()
    assert isinstance(v, sympy.MatrixBase) and v.shape == (3, 1)
    assert equal(v, sympy.Matrix([1, sympy.sqrt(3), R(-1, 2)]))


def test_to_sympy_matrix_shapes() -> None:
    """Matrix → a sympy.Matrix of its own shape (4×4 for matrix(q), 2×3 for rows)."""
    m = dq.matrix(dq.rotation((0, 0, 1), sympy.pi / 3)).to_sympy()
    c, s = sympy.cos(pi / 3), sympy.sin(pi / 3)
    expected = sympy.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert m.shape == (4, 4)
    assert equal(m, expected)
    rows = dq.eval("[[1, 2, 3], [4, 5, sqrt(6)]]").to_sympy()
    assert rows.shape == (2, 3)
    assert equal(rows, sympy.Matrix([[1, 2, 3], [4, 5, sympy.sqrt(6)]]))


def test_to_sympy_record() -> None:
    """Record → a dict of each field's to_sympy (screw parameters against SymPy's)."""
    axis = (1, 2, 2)
    motion = dq.call("screw", axis, "pi/3", 5)
    params = motion.screw_params()
    got = params.to_sympy()
    assert isinstance(got, dict)
    assert set(got) == set(params.fields)
    assert equal(got["direction"], sympy.Matrix(axis) / 3)
    assert same_number(got["angle"], pi / 3)
    assert same_number(got["displacement"], 5)
    assert sympy.simplify(got["pitch"] - 5 / (pi / 3)) == 0


# ----------------------------------------------------------------------------------------
# from_sympy and to_sympy_scalar directly (read back by exactdq)


@pytest.mark.parametrize(
    "expr",
    [
        sympy.Integer(-12),
        R(-5, 7),
        sympy.sqrt(3) / 2,
        -sympy.sqrt(2) * sympy.cos(pi / 7) / 3,
        (1 + sympy.sqrt(2)) ** 3,
        (1 + sympy.sqrt(2)) ** -2,
        1 / (1 + sympy.sqrt(3)),
        (1 + sympy.sqrt(3)) ** R(3, 2),
        (1 + sympy.sqrt(3)) ** R(-1, 2),
        sympy.Integer(3) ** R(5, 8),
        sympy.Pow(R(27, 8), R(-2, 3), evaluate=False),
        sympy.Mul(-1, sympy.Pow(sympy.sqrt(2), 3, evaluate=False), evaluate=False),
        sympy.Add(R(1, 3), -(sympy.cos(2 * pi / 7) ** 3), evaluate=False),
        sympy.sec(pi / 7) - sympy.cot(pi / 5),
        sympy.Abs(sympy.cos(2 * pi / 7) - 1, evaluate=False),
        sympy.Abs(1 - sympy.sqrt(3), evaluate=False),
        sympy.GoldenRatio,
    ],
    ids=str,
)
def test_from_sympy_reads_back(expr: Any) -> None:
    """from_sympy's text, evaluated by exactdq, is the SymPy value (exactly)."""
    text = conv.from_sympy(expr)
    assert "**" not in text and "I" not in text and "E" not in text
    back = dq.eval(text).to_sympy()
    assert close(back, expr, 50)
    assert equal(back, expr)


def test_from_sympy_angles_and_inverse_trig() -> None:
    """π only in angles: kπ/n reads as that angle; acos/asin/atan as exactdq's."""
    for angle in (pi / 3, -pi / 3, 2 * pi / 7, pi, -5 * pi / 12):
        text = conv.from_sympy(angle)
        assert same_number(dq.eval(text).to_sympy(), angle)
        # cos of it, by exactdq, is SymPy's cos
        assert equal(dq.eval(f"cos({text})").to_sympy(), sympy.cos(angle))
    for f in (sympy.acos, sympy.asin, sympy.atan):
        expr = f(R(1, 3))
        assert equal(dq.eval(conv.from_sympy(expr)).to_sympy(), expr)
    # SymPy's acos(1/2) is already π/3; exactdq's acos of SymPy's cos(π/5) is π/5
    assert equal(dq.eval(f"acos({conv.from_sympy(sympy.cos(pi / 5))})").to_sympy(), pi / 5)


def test_from_sympy_quaternion_and_tuple() -> None:
    """sympy.Quaternion → w + x i + y j + z k; a SymPy Tuple → an exactdq tuple."""
    q = Q(sympy.sqrt(3) / 2, R(1, 6), R(-1, 3), sympy.cos(2 * pi / 7))
    text = conv.from_sympy(q)
    assert text.endswith("*k")
    got = dq.eval(text)
    assert got.kind == "quaternion"
    assert equal(got.to_sympy(), q)
    v = dq.eval(conv.from_sympy(sympy.Tuple(1, sympy.sqrt(2), R(-1, 2))))
    assert v.kind == "vector"
    assert equal(v.to_sympy(), sympy.Matrix([1, sympy.sqrt(2), R(-1, 2)]))


def test_from_sympy_matrices() -> None:
    """A 3×1 sympy.Matrix is a vector; other shapes are matrices of their rows."""
    column = sympy.Matrix([1, sympy.sqrt(2), R(-1, 2)])
    v = dq.eval(conv.from_sympy(column))
    assert v.kind == "vector"
    assert equal(v.to_sympy(), column)
    square = sympy.Matrix([[1, 2], [R(1, 3), sympy.cos(2 * pi / 7)]])
    m = dq.eval(conv.from_sympy(square))
    assert m.kind == "matrix"
    assert equal(m.to_sympy(), square)
    wide = sympy.ImmutableMatrix([[1, 2, 3, 4, 5], [6, 7, 8, 9, sympy.sqrt(10)]])
    assert equal(dq.eval(conv.from_sympy(wide)).to_sympy(), wide)
    with pytest.raises(TypeError, match="y"):
        conv.from_sympy(sympy.Matrix([1, sympy.Symbol("y"), 0]))


@pytest.mark.parametrize(
    ("expr", "words"),
    [
        (sympy.Float("0.5"), "exact"),
        (sympy.sqrt(2) * sympy.Float("1.5"), "exact"),
        (sympy.Symbol("alpha") + 1, "alpha"),
        (sympy.I + 1, "real"),
        (sympy.sqrt(-2), "real"),
        (sympy.E, "exponential"),
        (sympy.exp(sympy.Integer(2)), "exponential"),
        (sympy.Integer(2) ** sympy.sqrt(2), "rational"),
        (sympy.Integer(2) ** R(1, 3), "square roots"),
        (sympy.Pow(-8, R(1, 3), evaluate=False), "real"),
        (sympy.log(2), "log"),
        (sympy.oo, "oo"),
        (sympy.EulerGamma, "EulerGamma"),
    ],
    ids=str,
)
def test_from_sympy_rejects(expr: Any, words: str) -> None:
    """What exactdq cannot hold exactly is a TypeError that says why."""
    with pytest.raises(TypeError, match=words):
        conv.from_sympy(expr)


def test_from_sympy_rejects_python_float() -> None:
    """A Python float is no more exact than a sympy.Float."""
    with pytest.raises(TypeError, match="exact"):
        conv.from_sympy(0.5)


@pytest.mark.parametrize(
    ("plain", "expected"),
    [
        ("4/3 - sqrt(3)", R(4, 3) - sympy.sqrt(3)),
        ("-1 + 2*cos(2*pi/7)^2", -1 + 2 * sympy.cos(2 * pi / 7) ** 2),
        ("sqrt(2)^3", 2 * sympy.sqrt(2)),
        ("-2^2", sympy.Integer(-4)),
        ("2^3^2", sympy.Integer(512)),
        ("1/2*cos(pi/7)", sympy.cos(pi / 7) / 2),
        ("acos(1/3)", sympy.acos(R(1, 3))),
        ("arctan(2)", sympy.atan(2)),
        ("-9/pi", -9 / pi),
        ("oo", sympy.oo),
    ],
)
def test_to_sympy_scalar(plain: str, expected: Any) -> None:
    """Plain syntax read by SymPy: ^ is a power, exactdq's names are SymPy's functions."""
    assert conv.to_sympy_scalar(plain) == expected


@pytest.mark.parametrize("plain", ["1 + eps", "2*i", "j", "k + 1", "e", "E", "I", "1 +", "abs(2)"])
def test_to_sympy_scalar_rejects(plain: str) -> None:
    """Units, unknown names and bad syntax are no scalar: ValueError."""
    with pytest.raises(ValueError):
        conv.to_sympy_scalar(plain)


def test_is_sympy() -> None:
    """SymPy objects are recognised; ints, strings, Fractions and exactdq values are not."""
    assert conv.is_sympy(sympy.Integer(2))
    assert conv.is_sympy(sympy.pi / 3)
    assert conv.is_sympy(Q(1, 0, 0, 0))
    assert conv.is_sympy(sympy.Matrix([1, 2, 3]))
    for other in (2, "pi/3", Fraction(1, 3), 0.5, dq.eval("1")):
        assert not conv.is_sympy(other)


def test_import_does_not_import_sympy() -> None:
    """``import exactdq`` and is_sympy of plain values leave SymPy unimported."""
    code = (
        "import sys, exactdq, exactdq._sympy as c\n"
        "assert not c.is_sympy(2) and not c.is_sympy('x')\n"
        "assert 'sympy' not in sys.modules, 'sympy imported'\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
