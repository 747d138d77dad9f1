"""How fast exactdq is from Python, against SymPy, measured in one run.

    python python/bench/bench_python.py    # from the repository root, in a venv with exactdq
                                           # and sympy (scripts/test-python makes one)

Two things are measured, each against SymPy in the same run, since timings on shared machines
drift: compare the ratios, not the absolute times.

(a) ``import exactdq`` in a fresh process: the wall time of ``python -c "import exactdq"`` minus
    that of ``python -c pass``, best and median of ``--imports`` rounds (the three commands
    interleaved), and ``import sympy`` measured the same way. ``python -X importtime`` adds the
    cumulative time of the package's own import and its slowest submodules.
(b) The paper's Example 1 (examples/paper-example-1.tex), in process, median of ``--repeat``
    calls (``--repeat-sympy`` for SymPy; all the routes take turns, round by round):
    ``exactdq.verify_file`` with the derivation's steps and without; the motion built
    directly (``rotation``, ``translation``, their product, ``transform`` of the point); and
    SymPy doing that same motion the usual way (the rotation quaternion from cos and sin of
    pi/6 and the axis, the translation, their product, the combined conjugate, the sandwich of
    the point, and ``simplify`` of the three coordinates). SymPy caches results between calls,
    so it is timed with its cache cleared before each call (what a fresh computation costs)
    and with the cache warm.

The issue's goals: the import under 50 ms, a verification under 5 ms. The result is a Markdown
table, printed with the command that produced it.
"""

from __future__ import annotations

import argparse
import gc
import os
import platform
import re
import shlex
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "paper-example-1.tex"

#: The moved point of Example 1, exactly (exactdq's plain syntax).
MOVED = ("-1/3", "1/3 + sqrt(3)", "4/3 - sqrt(3)")

#: The issue's goals, in milliseconds.
IMPORT_GOAL_MS = 50.0
VERIFY_GOAL_MS = 5.0


@dataclass
class Timing:
    """The best and the median of a set of measurements, in milliseconds."""

    best: float
    median: float
    runs: int

    @classmethod
    def of(cls, samples_ms: list[float]) -> Timing:
        """Summarise samples (milliseconds)."""
        return cls(min(samples_ms), statistics.median(samples_ms), len(samples_ms))


# ---------------------------------------------------------------- (a) imports


def run_once(code: str) -> float:
    """Wall time, in ms, of a fresh ``python -c code`` (this interpreter, this environment)."""
    start = time.perf_counter_ns()
    subprocess.run([sys.executable, "-c", code], check=True)
    return (time.perf_counter_ns() - start) / 1e6


def import_times(modules: list[str], runs: int) -> dict[str, tuple[Timing, Timing]]:
    """For each module: (the import's cost in a fresh process, the bare process's time).

    The bare process and every import run interleaved, ``runs`` rounds, after one warm-up
    round (which also writes the byte-code caches). The import's best is the best import
    process minus the best bare one; its median is the median over the rounds of the import
    process minus the bare process of the same round (the two ran back to back, so a slow
    spell of the machine slows both). A single difference can be noisy by a few ms either way.
    """
    codes = {"": "pass"} | {m: f"import {m}" for m in modules}
    for code in codes.values():
        run_once(code)
    samples: dict[str, list[float]] = {name: [] for name in codes}
    for _ in range(runs):
        for name, code in codes.items():
            samples[name].append(run_once(code))
    bare = samples[""]
    out = {}
    for m in modules:
        paired = [t - b for t, b in zip(samples[m], bare)]
        best = min(samples[m]) - min(bare)
        out[m] = (Timing(best, statistics.median(paired), runs), Timing.of(bare))
    return out


IMPORTTIME = re.compile(r"^import time:\s+(\d+) \|\s+(\d+) \| (\s*)(\S+)\s*$")


def importtime_breakdown(module: str, runs: int = 5) -> tuple[float, list[tuple[str, float]]]:
    """``python -X importtime``: the median cumulative ms of ``module`` and its 4 slowest parts.

    The parts are the modules imported directly by the package (one level down), by their
    median cumulative time.
    """
    totals: list[float] = []
    parts: dict[str, list[float]] = {}
    for _ in range(runs):
        proc = subprocess.run(
            [sys.executable, "-X", "importtime", "-c", f"import {module}"],
            check=True,
            capture_output=True,
            text=True,
        )
        lines = [IMPORTTIME.match(line) for line in proc.stderr.splitlines()]
        rows = [(len(m[3]), m[4], int(m[2]) / 1000) for m in lines if m]
        # The package's line is the last top-level one naming it; its imports precede it and
        # are indented by two more spaces.
        top = max(i for i, (depth, name, _) in enumerate(rows) if depth == 0 and name == module)
        totals.append(rows[top][2])
        start = top
        while start > 0 and rows[start - 1][0] > 0:
            start -= 1
        for depth, name, ms in rows[start:top]:
            if depth == 2:
                parts.setdefault(name, []).append(ms)
    slowest = sorted(((n, statistics.median(v)) for n, v in parts.items()), key=lambda p: -p[1])
    return statistics.median(totals), slowest[:4]


# ---------------------------------------------------------------- (b) the example, in process


@dataclass
class Route:
    """A call to time: ``before`` runs untimed before each call, ``per_round`` calls a round."""

    fn: Callable[[], Any]
    per_round: int
    before: Callable[[], None] | None = None


def time_interleaved(routes: dict[str, Route], rounds: int) -> dict[str, Timing]:
    """Time every route's calls, in ms, the routes taking turns round by round.

    Other work on a shared machine then slows every route alike, which keeps the ratios fair.
    Each route is called once untimed first; the garbage collector runs between rounds, not
    during a timed call.
    """
    for route in routes.values():
        if route.before:
            route.before()
        route.fn()
    samples: dict[str, list[float]] = {name: [] for name in routes}
    gc_was_on = gc.isenabled()
    gc.disable()
    try:
        for _ in range(rounds):
            for name, route in routes.items():
                for _ in range(route.per_round):
                    if route.before:
                        route.before()
                    start = time.perf_counter_ns()
                    route.fn()
                    samples[name].append((time.perf_counter_ns() - start) / 1e6)
            gc.collect()
    finally:
        if gc_was_on:
            gc.enable()
    return {name: Timing.of(values) for name, values in samples.items()}


def exactdq_routes() -> dict[str, Callable[[], Any]]:
    """The exactdq calls timed, each checked once to give the right answer."""
    import exactdq as dq

    path = str(EXAMPLE)

    def verify_with_steps() -> Any:
        return dq.verify_file(path, steps=True)

    def verify_without_steps() -> Any:
        return dq.verify_file(path, steps=False)

    def motion() -> Any:
        rotation = dq.rotation((Fraction(1, 3), Fraction(2, 3), Fraction(2, 3)), "pi/3")
        translation = dq.translation((-3, -2, -1))
        return dq.transform(translation * rotation, (4, 2, 2))

    with_steps = verify_with_steps()
    assert with_steps.ok and with_steps.steps, "the example does not verify"
    assert verify_without_steps().ok, "the example does not verify without steps"
    assert tuple(motion().exact) == MOVED, motion()
    return {
        "exactdq `verify_file`, with steps": verify_with_steps,
        "exactdq `verify_file`, no steps": verify_without_steps,
        "exactdq motion: `rotation`, `translation`, product, `transform`": motion,
    }


def sympy_motion() -> list[Any]:
    """Example 1's motion in SymPy, the usual way; the moved point's three coordinates.

    A dual quaternion is a pair (real, dual) of ``sympy.Quaternion``s with expression
    coefficients, expanded after every product as one would by hand; the point is moved by the
    sandwich M ξ M̃ with the combined conjugate M̃ = r̄ − ε d̄.
    """
    import sympy as sp
    from sympy.algebras.quaternion import Quaternion

    def mul(a: tuple[Any, Any], b: tuple[Any, Any]) -> tuple[Any, Any]:
        # (a0 + ε a1)(b0 + ε b1) = a0 b0 + ε (a0 b1 + a1 b0)
        return ((a[0] * b[0]).expand(), (a[0] * b[1] + a[1] * b[0]).expand())

    half = (sp.pi / 3) / 2
    c, s = sp.cos(half), sp.sin(half)
    u = [sp.Rational(1, 3), sp.Rational(2, 3), sp.Rational(2, 3)]
    rotation = (Quaternion(c, s * u[0], s * u[1], s * u[2]), Quaternion(0, 0, 0, 0))
    v = [sp.Integer(-3), sp.Integer(-2), sp.Integer(-1)]
    translation = (Quaternion(1, 0, 0, 0), Quaternion(0, *[x / 2 for x in v]))
    motion = mul(translation, rotation)
    conjugate = (motion[0].conjugate(), -motion[1].conjugate())
    xi = (Quaternion(1, 0, 0, 0), Quaternion(0, sp.Integer(4), sp.Integer(2), sp.Integer(2)))
    moved = mul(mul(motion, xi), conjugate)[1]
    return [sp.simplify(x) for x in (moved.b, moved.c, moved.d)]


def check_sympy() -> None:
    """The SymPy route gives Example 1's point."""
    import sympy as sp

    got = sympy_motion()
    assert all(sp.simplify(g - sp.sympify(e)) == 0 for g, e in zip(got, MOVED)), got


def clear_sympy_cache() -> None:
    """Empty SymPy's cache, so the next call computes from scratch."""
    from sympy.core.cache import clear_cache

    clear_cache()


# ---------------------------------------------------------------- the report


def ms(x: float) -> str:
    """Milliseconds for the table: three significant figures, at least one decimal."""
    return f"{x:.2f}" if x < 10 else f"{x:.1f}" if x < 100 else f"{x:.0f}"


def main(argv: list[str] | None = None) -> int:
    """Measure, then print the Markdown table and the command that produced it."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--imports", type=int, default=20, help="fresh processes per import (20)")
    parser.add_argument("--repeat", type=int, default=200, help="exactdq calls timed (200)")
    parser.add_argument("--repeat-sympy", type=int, default=20, help="SymPy calls timed (20)")
    args = parser.parse_args(argv)

    import exactdq
    import sympy

    routes = exactdq_routes()
    check_sympy()
    load_before = os.getloadavg()[0]

    print(f"measuring imports ({args.imports} fresh processes each) ...", file=sys.stderr)
    imports = import_times(["exactdq", "sympy"], args.imports)
    importtime_exactdq, parts = importtime_breakdown("exactdq")
    importtime_sympy, _ = importtime_breakdown("sympy")

    print(f"timing the example ({args.repeat} / {args.repeat_sympy} calls) ...", file=sys.stderr)
    per_round = max(1, args.repeat // args.repeat_sympy)
    timed = {name: Route(fn, per_round) for name, fn in routes.items()}
    timed["sympy cold"] = Route(sympy_motion, 1, before=clear_sympy_cache)
    timed["sympy warm"] = Route(sympy_motion, 1)
    times = time_interleaved(timed, args.repeat_sympy)
    sympy_cold, sympy_warm = times.pop("sympy cold"), times.pop("sympy warm")
    rows = times
    load_after = os.getloadavg()[0]

    command = "python python/bench/bench_python.py" + "".join(
        f" {shlex.quote(a)}" for a in (sys.argv[1:] if argv is None else argv)
    )
    out: list[str] = []
    say = out.append
    say(f"Measured with `{command}` on {time.strftime('%Y-%m-%d')}: Python "
        f"{platform.python_version()}, exactdq {getattr(exactdq, '__version__', '?')}, SymPy "
        f"{sympy.__version__} (ground types {sympy.external.gmpy.GROUND_TYPES}), "
        f"{os.cpu_count()} cores, {platform.machine()}, load average {load_before:.1f} before "
        f"and {load_after:.1f} after. Times in ms; an import's best is the best import process "
        "minus the best `python -c pass`, its median the median of the differences with the "
        "`python -c pass` run just before it.")
    say("")
    say("| what | best | median | goal | SymPy ÷ exactdq (medians) |")
    say("|---|---:|---:|---:|---:|")
    (ex, bare), (sy, _) = imports["exactdq"], imports["sympy"]
    say(f"| `import exactdq`, fresh process, minus `python -c pass` ({ex.runs} runs) "
        f"| {ms(ex.best)} | {ms(ex.median)} | < {IMPORT_GOAL_MS:.0f} "
        f"{'✓' if ex.median < IMPORT_GOAL_MS else '✗'} | {sy.median / ex.median:.0f} |")
    say(f"| `import sympy`, the same way | {ms(sy.best)} | {ms(sy.median)} | | |")
    say(f"| `import exactdq`, `python -X importtime` cumulative (5 runs) | | "
        f"{ms(importtime_exactdq)} | < {IMPORT_GOAL_MS:.0f} "
        f"{'✓' if importtime_exactdq < IMPORT_GOAL_MS else '✗'} "
        f"| {importtime_sympy / importtime_exactdq:.0f} |")
    say(f"| `import sympy`, the same way | | {ms(importtime_sympy)} | | |")
    for name, t in rows.items():
        goal = ""
        if name.startswith("exactdq `verify"):
            goal = f"< {VERIFY_GOAL_MS:.0f} {'✓' if t.median < VERIFY_GOAL_MS else '✗'}"
        say(f"| {name} ({t.runs} calls) | {ms(t.best)} | {ms(t.median)} | {goal} "
            f"| {sympy_cold.median / t.median:.0f} |")
    say(f"| SymPy, the same motion, cache cleared before each call ({sympy_cold.runs} calls) "
        f"| {ms(sympy_cold.best)} | {ms(sympy_cold.median)} | | |")
    say(f"| SymPy, the same motion, cache warm ({sympy_warm.runs} calls) "
        f"| {ms(sympy_warm.best)} | {ms(sympy_warm.median)} | | |")
    say("")
    say(f"`python -c pass` itself: best {ms(bare.best)} ms, median {ms(bare.median)} ms. "
        "The slowest imports under `exactdq` (`-X importtime`, cumulative, median): "
        + ", ".join(f"`{n}` {ms(t)}" for n, t in parts)
        + ". The ratio column divides SymPy's cold-cache "
        "median by each exactdq median; `verify_file` does more than SymPy's route (it reads "
        "the paper's LaTeX and checks its 18 claims), the motion row is the same work.")
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
