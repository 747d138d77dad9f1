"""exactdq: exact dual quaternions, and derivations verified claim by claim.

Rigid motions computed in exact surds (``4/3 - sqrt(3)`` is *exactly* right), and book
derivations — pasted as LaTeX — checked equality by equality::

    >>> import exactdq as dq
    >>> q = dq.rotation((0, 0, 1), "pi/2")
    >>> q
    DualQuaternion('sqrt(2)/2 + sqrt(2)/2*k')
    >>> dq.transform(q, (1, 0, 0))
    Vector('(0, 1, 0)')
    >>> dq.verify("let x = sqrt(12)\\nclaim x = 2*sqrt(3)\\n").ok
    True

Every computation runs in exactdq's Rust engine, off the GIL, under a time and memory budget
(``limits=``), and Ctrl-C stops it. Errors are :class:`InputError`, :class:`MathError` and
:class:`LimitError`, whose ``str`` is the command line's message with its caret.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

from . import _native
from ._errors import Error, InputError, LimitError, MathError
from ._native import (
    DualNumber,
    DualQuaternion,
    Matrix,
    Quaternion,
    Record,
    Scalar,
    Value,
    Vector,
)
from ._report import Claim, Diff, Report, Step

__version__: str = _native.__version__

__all__ = [
    "Claim",
    "Diff",
    "DualNumber",
    "DualQuaternion",
    "Error",
    "InputError",
    "LimitError",
    "Limits",
    "MathError",
    "Matrix",
    "Quaternion",
    "Record",
    "Report",
    "Scalar",
    "Step",
    "Value",
    "Vector",
    "call",
    "conj1",
    "conj2",
    "conj3",
    "cos",
    "eval",
    "function_names",
    "inv",
    "matrix",
    "norm",
    "point",
    "rotation",
    "run",
    "screw_params",
    "set_limits",
    "sin",
    "sqrt",
    "transform",
    "translation",
    "verify",
    "verify_file",
]

_UNITS = {"": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}


def _bytes(size: Union[int, str, None]) -> Optional[int]:
    """A memory size: bytes as an int, or ``"512M"``, ``"2G"``, ``"1.5G"``, ``"512MiB"``."""
    if size is None or isinstance(size, int) and not isinstance(size, bool):
        return size
    if not isinstance(size, str):
        raise TypeError(f"memory = {size!r}: give bytes as an int or a size such as '2G'")
    text = size.strip().upper().replace("IB", "").replace("B", "")
    unit = text[-1:] if text[-1:] in _UNITS else ""
    number = text[: len(text) - len(unit)].strip()
    try:
        value = float(number)
    except ValueError:
        raise ValueError(
            f"memory = {size!r} is not a size: write bytes or a number with K, M, G or T "
            "('512M', '2G')"
        ) from None
    return int(value * _UNITS[unit])


class Limits:
    """How much a computation may take: ``time`` in seconds and ``memory`` (bytes, or
    ``"512M"``, ``"2G"``) — ``None`` for no bound — and the largest number field ``degree``
    and coefficient size in ``bits``. The defaults are the command line's: 10 s, 1 GiB,
    degree 256, 2^20 bits."""

    __slots__ = ("time", "memory", "degree", "bits")

    def __init__(
        self,
        time: Optional[float] = _native.DEFAULT_TIME,
        memory: Union[int, str, None] = _native.DEFAULT_MEMORY,
        degree: int = _native.DEFAULT_DEGREE,
        bits: int = _native.DEFAULT_BITS,
    ) -> None:
        self.time = time
        self.memory = memory
        self.degree = degree
        self.bits = bits

    def __repr__(self) -> str:
        return (
            f"Limits(time={self.time!r}, memory={self.memory!r}, degree={self.degree!r}, "
            f"bits={self.bits!r})"
        )

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Limits):
            return NotImplemented
        return self._native_tuple() == other._native_tuple()

    __hash__ = None  # type: ignore[assignment]

    def _native_tuple(self) -> Tuple[Optional[float], Optional[int], int, int]:
        time = None if self.time is None else float(self.time)
        return (time, _bytes(self.memory), int(self.degree), int(self.bits))


# the argument types (Limits or a dict; a string or a dict) are spelled out in __init__.pyi:
# `typing` is not imported at run time, which would triple the import's cost


# the limits `set_limits` made the default (None: the command line's)
_default_limits: Optional[Limits] = None


def set_limits(limits: LimitsLike = None) -> Optional[Limits]:
    """Makes ``limits`` (a :class:`Limits` or a dict; ``None``: the command line's defaults)
    the limits of everything that does not give its own: every value operation (operators,
    functions, constructors) and every ``verify``, ``run`` and ``eval`` called without
    ``limits=``. Process-wide, for every thread. Returns the limits it replaces.
    """
    global _default_limits
    previous = _default_limits
    if limits is None:
        _native.set_value_limits(None)
        _default_limits = None
        return previous
    new = limits if isinstance(limits, Limits) else Limits(**_checked_keys(limits))
    _native.set_value_limits(new._native_tuple())
    _default_limits = new
    return previous


def _checked_keys(limits: Mapping[str, Any]) -> Mapping[str, Any]:
    unknown = set(limits) - {"time", "memory", "degree", "bits"}
    if unknown:
        raise TypeError(
            f"unknown limits {sorted(unknown)}: the limits are time, memory, degree, bits"
        )
    return limits


def _limits(limits: LimitsLike) -> Optional[Tuple[Optional[float], Optional[int], int, int]]:
    if limits is None:
        return None if _default_limits is None else _default_limits._native_tuple()
    if isinstance(limits, Limits):
        return limits._native_tuple()
    if isinstance(limits, Mapping):
        return Limits(**_checked_keys(limits))._native_tuple()
    raise TypeError(f"limits = {limits!r}: give an exactdq.Limits or a dict")


def _notation(notation: NotationLike) -> Optional[str]:
    if notation is None or isinstance(notation, str):
        return notation
    if isinstance(notation, Mapping):
        return ", ".join(f"{k} = {v}" for k, v in notation.items())
    raise TypeError(
        f"notation = {notation!r}: give settings as a string ('\\\\cdot = dot') or a dict"
    )


def verify(
    text: str,
    *,
    name: str = "<string>",
    notation: NotationLike = None,
    limits: LimitsLike = None,
    steps: bool = True,
    check_f64: bool = False,
) -> Report:
    """Verifies ``text`` — plain statements (``let``, ``claim``) and book lines (LaTeX) —
    checking every claim exactly.

    ``name`` is what verdicts and errors cite; ``notation`` sets what symbols mean from the
    first line (``"\\\\cdot = dot, \\\\hat = conj2"`` or a dict); ``steps`` records the
    derivation; ``check_f64`` evaluates again in floating point and compares.

    Raises :class:`InputError` when a plain statement cannot be read or evaluated (a book line
    that cannot is a claim with the verdict ``"error"``), :class:`LimitError` past a limit.
    """
    native = _native.document(
        text, name, _notation(notation), _limits(limits), steps, check_f64, False
    )
    return Report(native, name)


def verify_file(
    path: Union[str, os.PathLike[str]],
    *,
    notation: NotationLike = None,
    limits: LimitsLike = None,
    steps: bool = True,
    check_f64: bool = False,
) -> Report:
    """Verifies the file at ``path`` (UTF-8), as ``exactdq verify FILE`` does; the report cites
    the path as given."""
    name = os.fspath(path)
    with open(name, encoding="utf-8") as f:
        text = f.read()
    return verify(
        text, name=name, notation=notation, limits=limits, steps=steps, check_f64=check_f64
    )


def run(
    text: str,
    *,
    name: str = "<string>",
    notation: NotationLike = None,
    limits: LimitsLike = None,
    steps: bool = False,
) -> Report:
    """Runs ``text`` as ``exactdq run`` does: every ``let`` and ``print`` a value (claims are
    checked too)."""
    native = _native.document(text, name, _notation(notation), _limits(limits), steps, False, True)
    return Report(native, name)


def eval(expr: str, *, limits: LimitsLike = None, notation: NotationLike = None) -> Value:  # noqa: A001
    """The exact value of one expression in exactdq's plain syntax, e.g.
    ``eval("rotation((1, 1, 1), 2*pi/3)")``."""
    if not isinstance(expr, str):
        raise TypeError(f"eval takes a string in exactdq's syntax, not {type(expr).__name__}")
    return _native.eval(expr, _limits(limits), _notation(notation))


def function_names() -> list[str]:
    """The builtin functions of exactdq's language (``sqrt``, ``cos``, …, ``rotation``, …)."""
    return list(_native.function_names())


def call(name: str, *args: Any) -> Value:
    """Calls the builtin ``name`` of exactdq's language on ``args`` (ints, Fractions, strings,
    SymPy expressions, values, tuples): ``call("pow", q, Fraction(1, 2))``."""
    return _native.call(name, args, [])


def rotation(axis: Any, angle: Any, through: Any = None) -> Value:
    """The rotation by ``angle`` about ``axis`` (a 3-vector, not necessarily a unit one) through
    the origin, or through the point ``through``: a unit dual quaternion (through the origin,
    its dual part is 0)."""
    if through is None:
        return _native.call("rotation", (axis, angle), ["axis", "angle"])
    return _native.call("rotation", (axis, angle, through), ["axis", "angle", "through"])


def translation(v: Any) -> Value:
    """The translation by the 3-vector ``v``: 1 + (ε/2)(v₁i + v₂j + v₃k)."""
    return _native.call("translation", (v,), ["v"])


def point(v: Any) -> Value:
    """The point ``v`` as a dual quaternion 1 + ε(xi + yj + zk)."""
    return _native.call("point", (v,), ["v"])


def transform(q: Any, p: Any) -> Value:
    """The image of the point ``p`` (a 3-vector or a point) under the motion ``q``: a Vector."""
    return _native.call("transform", (q, p), ["q", "p"])


def screw_params(q: Any) -> Value:
    """The screw parameters of the unit dual quaternion ``q``: a Record (direction, moment,
    point, angle, displacement, pitch)."""
    return _native.call("screw_params", (q,), ["q"])


def matrix(q: Any) -> Value:
    """The homogeneous 4×4 matrix of a motion (3×3 of a rotation)."""
    return _native.call("matrix", (q,), ["q"])


def conj1(q: Any) -> Value:
    """The quaternion conjugate r̄ + εd̄ (first kind)."""
    return _native.call("conj1", (q,), ["q"])


def conj2(q: Any) -> Value:
    """The dual-number conjugate r − εd (second kind)."""
    return _native.call("conj2", (q,), ["q"])


def conj3(q: Any) -> Value:
    """The combined conjugate r̄ − εd̄ (third kind)."""
    return _native.call("conj3", (q,), ["q"])


def norm(q: Any) -> Value:
    """The norm (a dual number for a dual quaternion)."""
    return _native.call("norm", (q,), ["q"])


def inv(q: Any) -> Value:
    """The inverse."""
    return _native.call("inv", (q,), ["q"])


def sqrt(x: Any) -> Value:
    """The exact square root."""
    return _native.call("sqrt", (x,), ["x"])


def cos(x: Any) -> Value:
    """The exact cosine of an angle (``"pi/7"``, ``sympy.pi/7``)."""
    return _native.call("cos", (x,), ["x"])


def sin(x: Any) -> Value:
    """The exact sine of an angle."""
    return _native.call("sin", (x,), ["x"])
