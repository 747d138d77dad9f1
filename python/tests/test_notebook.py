"""The example notebook, examples/paper-example-1.ipynb, runs clean and shows what it claims.

The notebook is executed headlessly with nbclient, on an IPython kernel of the interpreter that
runs pytest (so the kernel imports the exactdq installed there); the kernel spec is written to a
temporary folder, so no Jupyter installation and no kernel registered on the machine is needed.

The notebook is kept in git without outputs. Outputs stored in the file would be results nobody
re-ran (stale as soon as the code changes), they would bloat every diff, and GitHub would show
them as if they were checked. So the test fails when the stored notebook has outputs or
execution counts, rather than stripping them silently; clean the file with

    python python/tests/test_notebook.py --strip

Each code cell of the notebook carries one tag (its cell id is the same word); the checks below
find the cells by tag, so cells can be moved or added without breaking them.
"""

from __future__ import annotations

import json
import re
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import nbformat
import pytest
from nbclient import NotebookClient

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
NOTEBOOK = EXAMPLES / "paper-example-1.ipynb"

#: The tags of the notebook's code cells, in order.
CODE_TAGS = [
    "setup",
    "report",
    "claims",
    "steps",
    "motion",
    "point",
    "sympy",
    "mislabel",
    "final",
]

#: Seconds a cell may take (the whole notebook takes a few seconds; SymPy is the slow part).
CELL_TIMEOUT = 120
#: Seconds the kernel may take to start.
STARTUP_TIMEOUT = 60

#: The moved point and the motion, in exactdq's plain syntax (what `str(value)` prints).
MOVED_POINT = "(-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3))"
MOTION = (
    "sqrt(3)/2 + 3/4*eps + (1/6 + (-1/6 - 3*sqrt(3)/4)*eps)*i"
    " + (1/3 + (5/12 - sqrt(3)/2)*eps)*j + (1/3 + (-1/3 - sqrt(3)/4)*eps)*k"
)

#: The document's moved point X̃, as the derivation prints and typesets it.
MOVED_POINT_STEP = "X_tilde = [-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3)]"
MOVED_POINT_LATEX = r"\left[-\frac{1}{3}, \frac{1}{3} + \sqrt{3}, \frac{4}{3} - \sqrt{3}\right]"

ANSI = re.compile(r"\x1b\[[0-9;]*m")


def read_notebook() -> Any:
    """The notebook as stored in git, validated against the nbformat schema."""
    nb = nbformat.read(NOTEBOOK, as_version=4)  # type: ignore[no-untyped-call]
    nbformat.validate(nb)
    return nb


def has_outputs(cell: Any) -> bool:
    """Whether a code cell holds anything a run leaves: outputs, a count, timings."""
    return bool(cell.outputs) or cell.execution_count is not None or "execution" in cell.metadata


def strip_outputs(nb: Any) -> bool:
    """Remove what a run leaves from every code cell; True if anything changed."""
    changed = False
    for cell in nb.cells:
        if cell.cell_type == "code" and has_outputs(cell):
            changed = True
            cell.outputs = []
            cell.execution_count = None
            cell.metadata.pop("execution", None)
    return changed


def code_cell(nb: Any, tag: str) -> Any:
    """The one code cell tagged `tag`."""
    cells = [c for c in nb.cells if c.cell_type == "code" and tag in c.metadata.get("tags", [])]
    assert len(cells) == 1, f"expected one code cell tagged {tag!r}, found {len(cells)}"
    return cells[0]


def stdout(cell: Any) -> str:
    """Everything the cell printed on standard output."""
    return "".join(o.text for o in cell.outputs if o.output_type == "stream" and o.name == "stdout")


def rich_outputs(cell: Any) -> Iterator[dict[str, Any]]:
    """The data of the cell's results and displays, one mimetype dict per output."""
    for output in cell.outputs:
        if output.output_type in ("execute_result", "display_data"):
            yield output.data


@pytest.fixture(scope="module")
def executed(tmp_path_factory: pytest.TempPathFactory) -> Any:
    """The notebook executed from examples/ (its working folder), errors recorded in cells."""
    home = tmp_path_factory.mktemp("jupyter")
    kernel_name = "exactdq-notebook-test"
    spec_dir = home / "kernels" / kernel_name
    spec_dir.mkdir(parents=True)
    spec = {
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": f"Python {sys.version_info.major}.{sys.version_info.minor} (test)",
        "language": "python",
    }
    (spec_dir / "kernel.json").write_text(json.dumps(spec), encoding="utf-8")

    with pytest.MonkeyPatch.context() as mp:
        # JUPYTER_PATH comes first in the kernel search, so this kernel is the one found; the
        # runtime files, IPython's profile and the config stay in the temporary folder.
        mp.setenv("JUPYTER_PATH", str(home))
        mp.setenv("JUPYTER_RUNTIME_DIR", str(home / "runtime"))
        mp.setenv("JUPYTER_CONFIG_DIR", str(home / "config"))
        mp.setenv("JUPYTER_PLATFORM_DIRS", "1")
        mp.setenv("IPYTHONDIR", str(home / "ipython"))
        mp.setenv("PYTHONDONTWRITEBYTECODE", "1")
        nb = read_notebook()
        client = NotebookClient(
            nb,
            kernel_name=kernel_name,
            timeout=CELL_TIMEOUT,
            startup_timeout=STARTUP_TIMEOUT,
            allow_errors=True,
            resources={"metadata": {"path": str(EXAMPLES)}},
        )
        client.execute()
    return nb


def test_the_stored_notebook_has_no_outputs() -> None:
    nb = read_notebook()
    dirty = [c.get("id", "?") for c in nb.cells if c.cell_type == "code" and has_outputs(c)]
    assert not dirty, (
        f"{NOTEBOOK.name} is stored with outputs in cells {dirty}; "
        "run `python python/tests/test_notebook.py --strip` before committing"
    )


def test_the_stored_notebook_has_its_cells_and_kernel() -> None:
    nb = read_notebook()
    tags = [c.metadata.get("tags", [None])[0] for c in nb.cells if c.cell_type == "code"]
    assert tags == CODE_TAGS
    # The generic kernel name, so the notebook opens on any Jupyter with a Python kernel.
    assert nb.metadata.kernelspec.name == "python3", "save the notebook with the python3 kernel"
    # Each step is explained: a Markdown cell stands before every code cell but the imports.
    kinds = [c.cell_type for c in nb.cells]
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code" and cell.id != "setup":
            assert kinds[i - 1] == "markdown", f"no Markdown cell before {cell.id!r}"
    # The document is read relative to the notebook, so the notebook runs where it is stored.
    assert 'dq.verify_file("paper-example-1.tex")' in code_cell(nb, "report").source
    assert (EXAMPLES / "paper-example-1.tex").is_file()


def test_no_cell_fails_or_warns(executed: Any) -> None:
    for cell in executed.cells:
        if cell.cell_type != "code":
            continue
        for output in cell.outputs:
            if output.output_type == "error":
                trace = ANSI.sub("", "\n".join(output.traceback))
                pytest.fail(f"cell {cell.id!r} raised {output.ename}: {output.evalue}\n{trace}")
            assert not (output.output_type == "stream" and output.name == "stderr"), (
                f"cell {cell.id!r} wrote to stderr: {output.text}"
            )
    # Every code cell ran, in order.
    counts = [c.execution_count for c in executed.cells if c.cell_type == "code"]
    assert counts == list(range(1, len(CODE_TAGS) + 1))


def test_the_report_shows_as_html_and_latex_with_a_tick_per_claim(executed: Any) -> None:
    import exactdq as dq  # here, so that `--strip` works without the package

    expected = dq.verify_file(str(EXAMPLES / "paper-example-1.tex"))
    holding = sum(1 for c in expected.claims if c.verdict == "holds")
    assert expected.ok and holding >= 17

    (data,) = list(rich_outputs(code_cell(executed, "report")))
    assert "text/html" in data and "text/latex" in data
    html, latex = data["text/html"], data["text/latex"]
    assert html.count("✓") >= holding
    assert "✗" not in html
    assert latex.count(r"\checkmark") >= holding
    assert r"\begin{align*}" in latex
    # The derivation's moved point, as exactdq typesets it (the paper's text has no \left).
    for text in (html, latex):
        assert MOVED_POINT_LATEX in text


def test_the_claims_and_steps_are_listed(executed: Any) -> None:
    claims = stdout(code_cell(executed, "claims"))
    summary = r"^\d+ claims: (1[7-9]|[2-9]\d) hold, 0 fail, 1 not checked$"
    assert re.search(summary, claims, re.M), claims
    assert re.search(r"^\? line 61: ", claims, re.M), claims

    cell = code_cell(executed, "steps")
    lines = stdout(cell).splitlines()
    assert len(lines) >= 10
    assert any(MOVED_POINT_STEP in line for line in lines), lines
    assert any("third kind" in line for line in lines), lines
    (data,) = list(rich_outputs(cell))
    assert data["text/latex"].startswith(r"$\displaystyle \begin{aligned}")


def test_the_motion_and_the_moved_point_are_exact(executed: Any) -> None:
    motion = stdout(code_cell(executed, "motion"))
    assert f"M = {MOTION}\n" in motion
    (data,) = list(rich_outputs(code_cell(executed, "motion")))
    assert "text/latex" in data and r"\varepsilon" in data["text/latex"]

    point = stdout(code_cell(executed, "point"))
    assert point.startswith(f"X moved to {MOVED_POINT}\n")
    assert "as floats: [-0.33333333  2.06538414 -0.39871747]" in point


def test_sympy_agrees(executed: Any) -> None:
    cell = code_cell(executed, "sympy")
    assert "SymPy agrees: Matrix([[-1/3, 1/3 + sqrt(3), 4/3 - sqrt(3)]])" in stdout(cell)
    (data,) = list(rich_outputs(cell))
    assert r"\sqrt{3}" in data["text/latex"]


def test_the_mislabel_is_found(executed: Any) -> None:
    out = stdout(code_cell(executed, "mislabel"))
    assert [int(n) for n in re.findall(r"^✗ line (\d+)", out, re.M)] == [49, 49, 57]
    assert "εi: as written -3/2, computed 3/2" in out


def test_the_final_assertions_ran(executed: Any) -> None:
    final = code_cell(executed, "final")
    assert final is [c for c in executed.cells if c.cell_type == "code"][-1]
    assert stdout(final) == f"all checks passed: X = (4, 2, 2) moves to {MOVED_POINT}\n"


def main(argv: list[str]) -> int:
    """`--strip`: rewrite the notebook without outputs (what git should hold)."""
    if argv != ["--strip"]:
        print(f"usage: {Path(__file__).name} --strip", file=sys.stderr)
        return 2
    nb = read_notebook()
    if strip_outputs(nb):
        nbformat.write(nb, NOTEBOOK)  # type: ignore[no-untyped-call]
        print(f"stripped the outputs of {NOTEBOOK}")
    else:
        print(f"{NOTEBOOK} has no outputs")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
