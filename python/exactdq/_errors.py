"""The exceptions of exactdq.

Each carries what the command line shows: ``str(e)`` is the CLI's message word for word, with
the line and the caret under the offending text; the parts are attributes.
"""

from __future__ import annotations




class Error(Exception):
    """An error of exactdq: the input could not be read, computed with, or was past a limit.

    Attributes:
        kind: ``"syntax error"``, ``"unknown name"``, ``"type error"``, ``"math error"``,
            ``"limit exceeded"`` or ``"ambiguous"``.
        message: what was wrong, one sentence.
        line, column: where (1-based), when the error points into a text.
        document: the name of that text (``"<string>"``, a file name, ``"<expression>"``).
        expected: what was expected there, when known.
        suggestion: how to fix it, when known.
        limit: for a limit error, which one (``"time"``, ``"memory"``, ``"degree"``,
            ``"bits"``, ``"input size"``, ``"depth"``, ``"digits"``, ``"exponent"``, …).
    """

    kind: str
    message: str
    line: Optional[int]
    column: Optional[int]
    document: Optional[str]
    expected: Optional[str]
    suggestion: Optional[str]
    limit: Optional[str]

    def __init__(
        self,
        rendered: str,
        *,
        kind: str = "",
        message: str = "",
        line: Optional[int] = None,
        column: Optional[int] = None,
        document: Optional[str] = None,
        expected: Optional[str] = None,
        suggestion: Optional[str] = None,
        limit: Optional[str] = None,
    ) -> None:
        super().__init__(rendered)
        self.kind = kind
        self.message = message or rendered
        self.line = line
        self.column = column
        self.document = document
        self.expected = expected
        self.suggestion = suggestion
        self.limit = limit


class InputError(Error, ValueError):
    """The input could not be read or evaluated: a syntax error, an unknown name, a value of
    the wrong kind, or a text that reads two ways no ``notation`` decides."""


class MathError(InputError):
    """The mathematics failed: a zero axis, a division by zero, a square root not in the
    field, a value with no inverse."""


class LimitError(Error):
    """Past a limit: the time or memory budget, a field's degree or coefficient size, the
    input's size, nesting, digits or exponents (``e.limit`` says which)."""
