# The public API of exactdq, typed. Checked against the package by python/tests/test_stub.py
# (mypy's stubtest) and used by type checkers and editors.
import os
from collections.abc import Mapping
from typing import Any, Optional, Union

from ._errors import Error as Error
from ._errors import InputError as InputError
from ._errors import LimitError as LimitError
from ._errors import MathError as MathError
from ._native import DualNumber as DualNumber
from ._native import DualQuaternion as DualQuaternion
from ._native import Matrix as Matrix
from ._native import Quaternion as Quaternion
from ._native import Record as Record
from ._native import Scalar as Scalar
from ._native import Value as Value
from ._native import Vector as Vector
from ._report import Claim as Claim
from ._report import Diff as Diff
from ._report import Report as Report
from ._report import Step as Step

__version__: str
_default_limits: Optional[Limits]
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

class Limits:
    time: Optional[float]
    memory: Union[int, str, None]
    degree: int
    bits: int
    def __init__(
        self,
        time: Optional[float] = ...,
        memory: Union[int, str, None] = ...,
        degree: int = ...,
        bits: int = ...,
    ) -> None: ...
    def __eq__(self, other: object) -> bool: ...
    __hash__: None  # type: ignore[assignment]
    def _native_tuple(self) -> tuple[Optional[float], Optional[int], int, int]: ...

_LimitsLike = Union[Limits, Mapping[str, Any], None]
_NotationLike = Union[str, Mapping[str, str], None]
# what a value argument may be: an int, a fractions.Fraction, a string in exactdq's syntax,
# a SymPy expression, an exactdq value, or a tuple or list of these
_Exact = Any

def verify(
    text: str,
    *,
    name: str = ...,
    notation: _NotationLike = ...,
    limits: _LimitsLike = ...,
    steps: bool = ...,
    check_f64: bool = ...,
) -> Report: ...
def verify_file(
    path: Union[str, os.PathLike[str]],
    *,
    notation: _NotationLike = ...,
    limits: _LimitsLike = ...,
    steps: bool = ...,
    check_f64: bool = ...,
) -> Report: ...
def run(
    text: str,
    *,
    name: str = ...,
    notation: _NotationLike = ...,
    limits: _LimitsLike = ...,
    steps: bool = ...,
) -> Report: ...
def eval(expr: str, *, limits: _LimitsLike = ..., notation: _NotationLike = ...) -> Value: ...
def function_names() -> list[str]: ...
def set_limits(limits: _LimitsLike = ...) -> Optional[Limits]: ...
def _checked_keys(limits: Mapping[str, Any]) -> Mapping[str, Any]: ...
def call(name: str, *args: _Exact) -> Value: ...
def rotation(axis: _Exact, angle: _Exact, through: _Exact = ...) -> DualQuaternion: ...
def translation(v: _Exact) -> DualQuaternion: ...
def point(v: _Exact) -> DualQuaternion: ...
def transform(q: _Exact, p: _Exact) -> Vector: ...
def screw_params(q: _Exact) -> Record: ...
def matrix(q: _Exact) -> Matrix: ...
def conj1(q: _Exact) -> Value: ...
def conj2(q: _Exact) -> Value: ...
def conj3(q: _Exact) -> Value: ...
def norm(q: _Exact) -> Value: ...
def inv(q: _Exact) -> Value: ...
def sqrt(x: _Exact) -> Value: ...
def cos(x: _Exact) -> Value: ...
def sin(x: _Exact) -> Value: ...
def _bytes(size: Union[int, str, None]) -> Optional[int]: ...
def _limits(limits: _LimitsLike) -> Optional[tuple[Optional[float], Optional[int], int, int]]: ...
def _notation(notation: _NotationLike) -> Optional[str]: ...
