"""A verified or run document: its claims with their verdicts, its values, its derivation, and
its displays (text, LaTeX, JSON, and Jupyter's LaTeX and HTML)."""

from __future__ import annotations

# no `typing` at run time (it is most of an import's cost): the annotations are strings, and
# the types are in the stub files


class _Record:
    """A small immutable record: its fields in ``__slots__``, compared and shown by them (a
    dataclass without importing ``dataclasses``, which would double the import time)."""

    __slots__: Tuple[str, ...] = ()

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        names = self.__slots__
        if len(args) > len(names):
            raise TypeError(f"{type(self).__name__} takes {len(names)} fields")
        values = dict(zip(names, args))
        values.update(kwargs)
        for n in names:
            object.__setattr__(self, n, values.get(n, self._defaults().get(n)))

    @classmethod
    def _defaults(cls) -> Dict[str, Any]:
        return {}

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return all(getattr(self, n) == getattr(other, n) for n in self.__slots__)

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        fields = ", ".join(f"{n}={getattr(self, n)!r}" for n in self.__slots__)
        return f"{type(self).__name__}({fields})"


class Diff(_Record):
    """One component that differs in a failed claim.

    ``as_written`` is the value of the part as the text writes it (the one in doubt);
    ``computed`` is what exactdq computed for the part it is compared with. Both are in
    exactdq's plain syntax.
    """

    __slots__ = ("component", "as_written", "computed")
    component: str
    as_written: str
    computed: str


class Claim(_Record):
    """One part of a chain of equalities, checked against the chain's reference part.

    ``verdict`` is ``"holds"``, ``"fails"``, ``"not checked"`` (names nobody bound),
    ``"ambiguous"`` (reads two ways that no ``notation`` decides) or ``"error"`` (could not be
    read or evaluated); ``reason`` says why for the last three.
    """

    __slots__ = ("line", "text", "compared_with", "part", "parts", "verdict", "diffs", "reason")
    line: int
    text: str
    compared_with: str
    part: int
    parts: int
    verdict: str
    diffs: List[Diff]
    reason: Optional[str]

    @classmethod
    def _defaults(cls) -> Dict[str, Any]:
        return {"diffs": []}

    @property
    def holds(self) -> bool:
        """Whether the claim holds exactly."""
        return self.verdict == "holds"

    @property
    def mark(self) -> str:
        """✓, ✗ or ?, as the CLI marks the verdict."""
        return {"holds": "✓", "fails": "✗"}.get(self.verdict, "?")


class Step(_Record):
    """One step of the derivation: a quantity, the rule that made it, and its exact value."""

    __slots__ = (
        "index",
        "name",
        "symbol",
        "rule",
        "rule_latex",
        "operation",
        "description",
        "value",
    )
    index: int
    name: str
    symbol: str
    rule: Optional[str]
    rule_latex: Optional[str]
    operation: str
    description: str
    value: Any

    def _repr_latex_(self) -> str:
        rule = f" = {self.rule_latex}" if self.rule_latex else ""
        return f"${self.symbol}{rule} = {self.value.latex()}$"


def _claim(c: Dict[str, Any]) -> Claim:
    diffs = [Diff(d["component"], d["as_written"], d["computed"]) for d in c.get("differences", [])]
    verdict = c["verdict"]
    reason: Optional[str] = None
    if "error" in c:
        verdict, reason = "error", c["error"]
    elif "unbound" in c:
        names = ", ".join(c["unbound"])
        reason = f"it uses {names}, which nobody bound"
    elif "readings" in c:
        reason = "; ".join(
            f"{r.get('meaning', '')} ({r.get('notation', '')})" for r in c["readings"]
        )
    return Claim(
        line=c["line"],
        text=c["text"],
        compared_with=c.get("compared_with", ""),
        part=c.get("part", 1),
        parts=c.get("parts", 1),
        verdict=verdict,
        diffs=diffs,
        reason=reason,
    )


class Report:
    """The result of :func:`exactdq.verify`, :func:`exactdq.verify_file` or :func:`exactdq.run`.

    ``str(report)`` and :meth:`to_text` are what ``exactdq verify`` prints; :meth:`to_latex`,
    :meth:`to_json` and :meth:`to_document` are its other formats. In Jupyter a report shows
    its derivation and verdicts (``_repr_html_``, ``_repr_latex_``).
    """

    __slots__ = ("_native", "_json", "_steps", "_entries", "name")

    def __init__(self, native: "_native.NativeReport", name: str) -> None:
        self._native = native
        self._json: Optional[Dict[str, Any]] = None
        self._steps: Optional[List[Step]] = None
        self._entries: Optional[List[Tuple[Optional[str], Any]]] = None
        self.name = name

    def _data(self) -> Dict[str, Any]:
        if self._json is None:
            import json

            self._json = json.loads(self._native.json())
        return self._json

    @property
    def ok(self) -> bool:
        """Whether every claim that could be checked holds and nothing failed to read."""
        return bool(self._native.passed)

    @property
    def outcome(self) -> str:
        """``"passed"``, ``"failed"`` or ``"input error"`` (the CLI's exit status 0, 1, 2)."""
        return str(self._native.outcome)

    @property
    def claims(self) -> List[Claim]:
        """Every claim, in order, with its verdict."""
        return [_claim(c) for c in self._data().get("claims", [])]

    @property
    def entries(self) -> List[Tuple[Optional[str], Any]]:
        """Every value in order (each ``let``, ``print`` and book definition): (name, value),
        the name as the JSON output writes it (``alpha_r``, ``\\tilde{X}``)."""
        if self._entries is None:
            # named as the JSON names them (an accented name as its LaTeX: \tilde{X})
            names = [v.get("name") for v in self._data().get("values", [])]
            native = self._native.entries()
            if len(names) != len(native):
                names = [n for (n, _line, _v) in native]
            self._entries = [(n, v) for n, (_n, _line, v) in zip(names, native)]
        return list(self._entries)

    @property
    def values(self) -> Dict[str, Any]:
        """The named values, in order; a name bound twice keeps its last value."""
        out: Dict[str, Any] = {}
        for n, v in self.entries:
            if n is not None:
                out.pop(n, None)
                out[n] = v
        return out

    @property
    def steps(self) -> List[Step]:
        """The derivation, step by step (empty unless made with ``steps=True``)."""
        if self._steps is None:
            values = self._native.step_values()
            steps = []
            for s, v in zip(self._data().get("steps", []), values):
                rule = s.get("rule")
                steps.append(
                    Step(
                        index=s["index"],
                        name=s["name"],
                        symbol=s["symbol"]["latex"],
                        rule=rule["plain"] if rule else None,
                        rule_latex=rule["latex"] if rule else None,
                        operation=s["operation"],
                        description=s["description"],
                        value=v,
                    )
                )
            self._steps = steps
        return list(self._steps)

    def to_text(self) -> str:
        """The report as ``exactdq verify`` prints it: the derivation (when traced), then one
        line per claim, ✓ or ✗, with the components that differ."""
        return str(self._native.text())

    def to_latex(self) -> str:
        """The derivation as one LaTeX ``align*`` block, the verdicts as ``%`` comments."""
        return str(self._native.latex())

    def to_json(self) -> str:
        """The report as JSON: values (exact strings and floats), claims, steps."""
        return str(self._native.json())

    def to_document(self, title: str = "Derivation") -> str:
        """A standalone LaTeX document (article + amsmath) for pdflatex."""
        return str(self._native.document(title))

    def __str__(self) -> str:
        return self.to_text()

    def __repr__(self) -> str:
        claims = self.claims
        held = sum(c.holds for c in claims)
        failed = sum(c.verdict == "fails" for c in claims)
        return (
            f"<exactdq.Report {self.name!r}: {self.outcome}, {len(claims)} claims, "
            f"{held} hold, {failed} fail>"
        )

    # ------------------------------------------------------------------ Jupyter

    def _derivation_rows(self) -> List[str]:
        rows = []
        for s in self.steps:
            rule = f" = {s.rule_latex}" if s.rule_latex and s.rule_latex != s.symbol else ""
            rows.append(f"{s.symbol}{rule} &= {s.value.latex()}")
        return rows

    def _repr_latex_(self) -> str:
        """The steps as one ``align*``, then each claim with ✓ (``\\checkmark``) or ✗."""
        rows = self._derivation_rows()
        for c in self.claims:
            mark = {"holds": r"\checkmark", "fails": r"\times"}.get(c.verdict, "?")
            label = _latex_text(f"{self.name}:{c.line}")
            rows.append(f"&{mark}\\ \\text{{{label}}}\\quad {c.compared_with} = {c.text}")
        if not rows:
            return "$\\text{(nothing to show)}$"
        return "$$\\begin{align*}\n" + " \\\\\n".join(rows) + "\n\\end{align*}$$"

    def _repr_html_(self) -> str:
        """The verdicts as a table (✓/✗/? with the components that differ), then the
        derivation as LaTeX for the notebook's MathJax."""
        import html

        claims = self.claims
        held = sum(c.holds for c in claims)
        failed = sum(c.verdict == "fails" for c in claims)
        other = len(claims) - held - failed
        color = {"passed": "#1a7f37", "failed": "#cf222e"}.get(self.outcome, "#9a6700")
        out = [
            '<div class="exactdq-report">',
            f'<p><b style="color:{color}">{html.escape(self.outcome)}</b>: '
            f"{len(claims)} claims, {held} hold, {failed} fail, {other} not checked "
            f"<small>({html.escape(self.name)})</small></p>",
        ]
        if claims:
            out.append(
                '<table><thead><tr><th></th><th>line</th><th>claim</th><th>verdict</th>'
                "</tr></thead><tbody>"
            )
            for c in claims:
                tint = {"holds": "#1a7f37", "fails": "#cf222e"}.get(c.verdict, "#9a6700")
                detail = ""
                if c.diffs:
                    items = "".join(
                        f"<li><code>{html.escape(d.component)}</code>: as written "
                        f"<code>{html.escape(d.as_written)}</code>, computed "
                        f"<code>{html.escape(d.computed)}</code></li>"
                        for d in c.diffs
                    )
                    detail = f"<ul>{items}</ul>"
                elif c.reason:
                    detail = f"<br><small>{html.escape(c.reason)}</small>"
                out.append(
                    f'<tr><td style="color:{tint}">{c.mark}</td><td>{c.line}</td>'
                    f"<td><code>{html.escape(c.compared_with)} = {html.escape(c.text)}</code>"
                    f"</td><td>{html.escape(c.verdict)}{detail}</td></tr>"
                )
            out.append("</tbody></table>")
        rows = self._derivation_rows()
        if rows:
            body = html.escape(" \\\\\n".join(rows))
            out.append(
                "<details open><summary>derivation</summary>\n"
                f"$$\\begin{{align*}}\n{body}\n\\end{{align*}}$$\n</details>"
            )
        out.append("</div>")
        return "\n".join(out)


def _latex_text(s: str) -> str:
    """``s`` safe inside ``\\text{…}``."""
    table = {
        "\\": r"\textbackslash{}",
        "{": r"\{",
        "}": r"\}",
        "_": r"\_",
        "%": r"\%",
        "&": r"\&",
        "#": r"\#",
        "$": r"\$",
        "^": r"\^{}",
        "~": r"\~{}",
    }
    return "".join(table.get(ch, ch) for ch in s)
