from typing import Optional

class Error(Exception):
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
        kind: str = ...,
        message: str = ...,
        line: Optional[int] = ...,
        column: Optional[int] = ...,
        document: Optional[str] = ...,
        expected: Optional[str] = ...,
        suggestion: Optional[str] = ...,
        limit: Optional[str] = ...,
    ) -> None: ...

class InputError(Error, ValueError): ...
class MathError(InputError): ...
class LimitError(Error): ...
