"""SymPy conversion, both ways.

``from_sympy`` turns a SymPy expression into exactdq's plain syntax by walking its tree;
``to_sympy_scalar`` reads one of exactdq's exact plain strings back as a SymPy expression, and
``to_sympy`` turns a whole value (by its ``kind``) into the SymPy object the API promises.

SymPy is imported only inside the functions, so ``import exactdq`` never imports it.
"""

from __future__ import annotations

import sys
from typing import Any

__all__ = ["from_sympy", "is_sympy", "to_sympy", "to_sympy_scalar"]

# Binding strength of a piece of plain syntax, loosest first. A piece is wrapped in
# parentheses when its context needs a stronger one.
_ADD = 1  # a + b, a - b
_NEG = 2  # -a (in exactdq `^` binds tighter than unary minus: -x^2 is -(x^2))
_MUL = 3  # a*b, a/b
_POW = 4  # a^n
_ATOM = 5  # 12, pi, f(x), (…)

# SymPy's function classes (by name) and the builtin of exactdq's language that is the same
# function. SymPy's sqrt is a power (x**(1/2)), handled with Pow.
_FUNCTIONS = {
    "cos": "cos",
    "sin": "sin",
    "tan": "tan",
    "cot": "cot",
    "sec": "sec",
    "csc": "csc",
    "acos": "acos",
    "asin": "asin",
    "atan": "atan",
}

# The names exactdq's exact strings may use, and SymPy's object for each (filled lazily).
_READ_NAMES = (
    "sqrt",
    "cos",
    "sin",
    "tan",
    "cot",
    "sec",
    "csc",
    "acos",
    "asin",
    "atan",
    "pi",
    "oo",
)
_READ_ALIASES = {"arccos": "acos", "arcsin": "asin", "arctan": "atan", "π": "pi"}


def is_sympy(obj: object) -> bool:
    """Whether ``obj`` is a SymPy object: a ``sympy.Basic`` or a (mutable) ``sympy.Matrix``.

    SymPy is not imported for this: when it is not in ``sys.modules`` yet, no object can be
    one of its instances.
    """
    sympy = sys.modules.get("sympy")
    if sympy is None:
        return False
    names = ("Basic", "MatrixBase")
    kinds = tuple(k for k in (getattr(sympy, n, None) for n in names) if k is not None)
    return bool(kinds) and isinstance(obj, kinds)


# ----------------------------------------------------------------------------------------
# SymPy -> plain syntax


def from_sympy(expr: Any) -> str:
    """The SymPy expression ``expr`` in exactdq's plain syntax.

    Handles integers, rationals, ``pi``, sums, products, integer powers, square roots (also
    nested, for exponents p/4, p/8, …), cos/sin/tan/cot/sec/csc, acos/asin/atan, ``Abs``,
    ``sympy.Quaternion`` (``(w) + (x)*i + (y)*j + (z)*k``), SymPy tuples, and matrices (a 3×1
    column is the vector ``(x, y, z)``, any other shape its rows ``[[…], …]``, which exactdq
    reads as it reads its own rows). Raises ``TypeError`` for what exactdq cannot hold
    exactly: a ``sympy.Float`` (not exact), a free symbol (named), complex numbers,
    exponentials, infinities, and any function exactdq's language lacks.
    """
    import sympy  # type: ignore[import-untyped, unused-ignore]

    if isinstance(expr, sympy.MatrixBase) and not isinstance(expr, sympy.Basic):
        expr = sympy.ImmutableMatrix(expr)
    if not isinstance(expr, sympy.Basic):
        if isinstance(expr, float):
            raise TypeError(
                f"{expr!r} is a float, not exact: pass a sympy.Rational, a Fraction or a string"
            )
        try:
            expr = sympy.sympify(expr, strict=True)
        except (sympy.SympifyError, TypeError) as err:
            raise TypeError(
                f"cannot convert {type(expr).__name__} to exactdq: not a SymPy expression"
            ) from err
    if expr.atoms(sympy.Float):
        floats = ", ".join(sorted(str(f) for f in expr.atoms(sympy.Float)))
        raise TypeError(
            f"not exact: the SymPy expression {expr} holds the float {floats}; "
            "exactdq computes exactly, so write it as a sympy.Rational "
            "(sympy.nsimplify can find one)"
        )
    free: set[Any] = getattr(expr, "free_symbols", set())
    if free:
        names = ", ".join(sorted(str(s) for s in free))
        word = "symbol" if len(free) == 1 else "symbols"
        raise TypeError(
            f"the SymPy expression {expr} has the free {word} {names}: "
            "exactdq computes with exact numbers, so substitute a value first (expr.subs(...))"
        )
    return _plain(expr, sympy)[0]


def _wrap(piece: tuple[str, int], strength: int) -> str:
    """The text of ``piece``, in parentheses unless it binds at least as tightly as needed."""
    text, own = piece
    return text if own >= strength else f"({text})"


def _plain(expr: Any, sympy: Any) -> tuple[str, int]:
    """The plain syntax of ``expr`` and how tightly it binds (one of the ``_ADD``… levels)."""
    if isinstance(expr, sympy.Quaternion):
        parts = [_plain(c, sympy)[0] for c in (expr.a, expr.b, expr.c, expr.d)]
        return f"({parts[0]}) + ({parts[1]})*i + ({parts[2]})*j + ({parts[3]})*k", _ADD
    if isinstance(expr, sympy.Tuple):
        return "(" + ", ".join(_plain(c, sympy)[0] for c in expr) + ")", _ATOM
    if isinstance(expr, sympy.MatrixBase):
        return _matrix(expr, sympy), _ATOM
    if expr.is_Integer:
        n = int(expr)
        return (str(n), _ATOM) if n >= 0 else (f"-{-n}", _NEG)
    if expr.is_Rational:
        p, q = int(expr.p), int(expr.q)
        return (f"{p}/{q}", _MUL) if p > 0 else (f"-{-p}/{q}", _NEG)
    if expr is sympy.pi:
        return "pi", _ATOM
    if expr is sympy.GoldenRatio:
        return _plain(sympy.Rational(1, 2) + sympy.sqrt(5) / 2, sympy)
    if expr.is_Add:
        return _add(expr, sympy)
    if expr.is_Mul:
        return _mul(expr, sympy)
    if expr.is_Pow or isinstance(expr, sympy.exp):
        return _pow(expr, sympy)
    if isinstance(expr, sympy.Abs):
        # |x| = sqrt(x^2) for a real x; exactdq finds the root in x's field
        return f"sqrt({_wrap(_plain(expr.args[0], sympy), _ATOM)}^2)", _ATOM
    if isinstance(expr, sympy.Function):
        name = _FUNCTIONS.get(type(expr).__name__)
        if name is not None and len(expr.args) == 1:
            return f"{name}({_plain(expr.args[0], sympy)[0]})", _ATOM
        raise TypeError(
            f"exactdq's language has no function {type(expr).__name__} (in {expr}); "
            "its functions of numbers: sqrt, cos, sin, tan, cot, sec, csc, acos, asin, atan"
        )
    _reject(expr, sympy)
    raise AssertionError("unreachable")  # _reject always raises


def _reject(expr: Any, sympy: Any) -> None:
    """Raise the ``TypeError`` that says why exactdq cannot take ``expr``."""
    if expr is sympy.I or expr.has(sympy.I):
        raise TypeError(f"{expr} is not real: exactdq's numbers are real (write a quaternion)")
    if expr is sympy.E:
        raise TypeError("exactdq has no exponentials: E (e^x) is transcendental")
    if expr in (sympy.oo, -sympy.oo, sympy.zoo, sympy.nan):
        raise TypeError(f"{expr} is not a number exactdq computes with")
    if isinstance(expr, sympy.NumberSymbol):
        raise TypeError(f"the constant {expr} is not an exact value exactdq knows (only pi)")
    raise TypeError(f"exactdq has no counterpart of SymPy's {type(expr).__name__} ({expr})")


def _add(expr: Any, sympy: Any) -> tuple[str, int]:
    """A sum, its terms in SymPy's print order, ``a - b`` for a negative term."""
    out = ""
    for term in expr.as_ordered_terms():
        text, strength = _plain(term, sympy)
        if not out:
            out = text if strength > _ADD else f"({text})"
        elif strength == _NEG:
            out += " - " + text[1:]
        elif strength > _ADD:
            out += " + " + text
        else:
            out += f" + ({text})"
    return out, _ADD


def _mul(expr: Any, sympy: Any) -> tuple[str, int]:
    """A product as ``[-]num/den``: factors with a negative exponent go below the line."""
    coeff, factors = expr.as_coeff_mul()
    num: list[Any] = []
    den: list[Any] = []
    for f in factors:
        if f.is_Pow and f.exp.is_Rational and f.exp.is_negative:
            den.append(sympy.Pow(f.base, -f.exp))
        else:
            num.append(f)
    if not coeff.is_Rational:
        _reject(coeff, sympy)
    p, q = abs(int(coeff.p)), int(coeff.q)
    num_texts = [_plain(f, sympy) for f in num]
    if p != 1 or not num_texts:
        num_texts.insert(0, (str(p), _ATOM))
    den_texts = [_plain(f, sympy) for f in den]
    if q != 1:
        den_texts.insert(0, (str(q), _ATOM))
    if len(num_texts) == 1 and not den_texts:
        text, strength = num_texts[0]
    else:
        text = "*".join(_wrap(t, _MUL) for t in num_texts)
        strength = _MUL
    if den_texts:
        if len(den_texts) == 1:
            below = _wrap(den_texts[0], _POW)
        else:
            below = "(" + "*".join(_wrap(t, _MUL) for t in den_texts) + ")"
        text = f"{text}/{below}"
    if coeff.is_negative:
        return "-" + _wrap((text, strength), _MUL), _NEG
    return text, strength


def _pow(expr: Any, sympy: Any) -> tuple[str, int]:
    """A power: ``^n`` for an integer n, nested ``sqrt`` for a denominator 2, 4, 8, ….

    exactdq has exact square roots (nested as deep as needed) but no other roots of
    irrational numbers, so any other fractional exponent is a ``TypeError``, except a q-th
    root of an exact q-th power of a rational, which is that rational.
    """
    base, exp = expr.as_base_exp()
    if base is sympy.E:
        raise TypeError(
            f"exactdq has no exponentials ({expr} is transcendental); "
            "write e^(i*t) as cos(t) + i*sin(t)"
        )
    if not exp.is_Rational:
        raise TypeError(
            f"the exponent of {expr} is not rational: exactdq computes integer powers and "
            "exact square roots only"
        )
    p, q = int(exp.p), int(exp.q)
    if q != 1 and _is_negative(base, sympy):
        raise TypeError(
            f"{expr} is not real (SymPy's principal root of a negative number is complex), "
            "and exactdq's numbers are real"
        )
    depth = q.bit_length() - 1  # q = 2**depth for a square root, a fourth root, …
    if q != 1 << depth:
        if base.is_Rational:
            value = sympy.Pow(base, exp)  # evaluated: SymPy takes out exact q-th powers
            if value.is_Rational:
                return _plain(value, sympy)
        raise TypeError(
            f"{expr}: exactdq has exact square roots only (nested square roots too), "
            f"no root of order {q} of a number other than a rational to the power {q}"
        )
    core = _plain(base, sympy)
    for _ in range(depth):
        core = (f"sqrt({core[0]})", _ATOM)
    if abs(p) != 1:
        core = (f"{_wrap(core, _ATOM)}^{abs(p)}", _POW)
    if p < 0:
        return "1/" + _wrap(core, _POW), _MUL
    return core


def _is_negative(x: Any, sympy: Any) -> bool:
    """Whether the real number ``x`` is negative, by SymPy's assumptions or numerically."""
    known = x.is_extended_negative
    if known is not None:
        return bool(known)
    value = sympy.N(x, 50)
    return bool(value.is_extended_real and value < 0)


def _matrix(m: Any, sympy: Any) -> str:
    """A matrix: a 3×1 column is a vector ``(x, y, z)``, any other shape its rows."""
    rows, cols = m.shape
    if cols == 1 and rows == 3:
        return "(" + ", ".join(_plain(c, sympy)[0] for c in m) + ")"
    return (
        "["
        + ", ".join(
            "[" + ", ".join(_plain(m[r, c], sympy)[0] for c in range(cols)) + "]"
            for r in range(rows)
        )
        + "]"
    )


# ----------------------------------------------------------------------------------------
# plain syntax -> SymPy


def _read_namespace(sympy: Any) -> dict[str, Any]:
    """The names the parser may see: SymPy's numbers and exactdq's function names."""
    names: dict[str, Any] = {
        "Integer": sympy.Integer,
        "Rational": sympy.Rational,
        "Float": sympy.Float,
        "Symbol": sympy.Symbol,
        "Function": sympy.Function,
    }
    for name in _READ_NAMES:
        names[name] = getattr(sympy, name)
    for alias, name in _READ_ALIASES.items():
        names[alias] = getattr(sympy, name)
    names["pow"] = sympy.Pow
    return names


def to_sympy_scalar(plain: str) -> Any:
    """One of exactdq's exact plain strings (a coefficient of ``.exact``) as a SymPy expression.

    ``^`` is a power; exactdq's ``sqrt``, ``cos``, …, ``acos``/``arccos``, ``pi`` and ``oo``
    are SymPy's. The dual unit ``eps`` and ``i``, ``j``, ``k`` have no place in a scalar: a
    string holding them (or any other unknown name) is a ``ValueError``.
    """
    import sympy  # type: ignore[import-untyped, unused-ignore]
    from sympy.parsing.sympy_parser import (  # type: ignore[import-untyped, unused-ignore]
        auto_number,
        auto_symbol,
        convert_xor,
        parse_expr,
    )

    if not isinstance(plain, str):
        raise TypeError(f"expected an exact plain string, not {type(plain).__name__}")
    text = plain.replace("π", "pi").replace("−", "-").replace("·", "*")
    try:
        expr = parse_expr(
            text,
            local_dict={},
            global_dict=_read_namespace(sympy),
            transformations=(auto_symbol, auto_number, convert_xor),
        )
    except (SyntaxError, TypeError, ValueError, sympy.SympifyError) as err:
        raise ValueError(f"cannot read {plain!r} as an exact number: {err}") from err
    if not isinstance(expr, sympy.Basic):
        raise ValueError(f"cannot read {plain!r} as an exact number")
    if expr.free_symbols:
        names = ", ".join(sorted(str(s) for s in expr.free_symbols))
        raise ValueError(f"{plain!r} is not a scalar: it uses {names}")
    if expr.atoms(sympy.Float):
        raise ValueError(f"{plain!r} is not exact: it holds a decimal")
    if expr.atoms(sympy.core.function.AppliedUndef):
        raise ValueError(f"{plain!r} uses a function SymPy does not know here")
    return expr


def _shape(value: Any, count: int) -> tuple[int, int]:
    """The (rows, columns) of a matrix value with ``count`` entries."""
    shape = getattr(value, "shape", None)
    if shape is None:
        shape = getattr(getattr(value, "f64", None), "shape", None)
    if shape is not None and len(shape) == 2 and shape[0] * shape[1] == count:
        return int(shape[0]), int(shape[1])
    plain = getattr(value, "plain", None)
    if callable(plain):
        text = plain().strip()
        if text.startswith("[["):
            rows = text.count("[") - 1
            if rows > 0 and count % rows == 0:
                return rows, count // rows
    side = int(round(count**0.5))
    if side * side == count:
        return side, side
    raise ValueError(f"cannot tell the shape of a matrix of {count} entries")


def to_sympy(value: Any) -> Any:
    """The exactdq value ``value`` as SymPy objects, by its ``kind``.

    scalar (and angle, expression): an expression; quaternion: ``sympy.Quaternion``; dual: a
    pair ``(real, dual)``; dual_quaternion: a pair of ``sympy.Quaternion``; vector: a 3×1
    ``sympy.Matrix``; matrix: a ``sympy.Matrix`` of the value's shape; record: a dict of each
    field's ``to_sympy``; line: (direction, moment) and plane: (normal, offset), the vectors
    as 3×1 matrices; any other kind: a tuple of expressions.
    """
    import sympy  # type: ignore[import-untyped, unused-ignore]

    kind = value.kind
    if kind == "record":
        return {name: to_sympy(field) for name, field in value.fields.items()}
    exact = value.exact
    if not exact:
        raise ValueError(f"this {kind} has no exact value (it is approximate)")
    parts = [to_sympy_scalar(s) for s in exact]
    if kind in ("scalar", "angle", "expression") and len(parts) == 1:
        return parts[0]
    if kind == "quaternion":
        return sympy.Quaternion(*parts)
    if kind == "dual":
        return parts[0], parts[1]
    if kind == "dual_quaternion":
        return sympy.Quaternion(*parts[:4]), sympy.Quaternion(*parts[4:])
    if kind == "vector":
        return sympy.Matrix(parts)
    if kind == "matrix":
        rows, cols = _shape(value, len(parts))
        return sympy.Matrix(rows, cols, parts)
    if kind == "line" and len(parts) == 6:
        return sympy.Matrix(parts[:3]), sympy.Matrix(parts[3:])
    if kind == "plane" and len(parts) == 4:
        return sympy.Matrix(parts[:3]), parts[3]
    return tuple(parts)
