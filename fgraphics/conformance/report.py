"""Conformance reports: the terminal table, the JSON contract and a markdown page."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Sequence

from .. import __version__
from .runner import Result

STATUS_STYLE = {"pass": "green", "fail": "bold red", "error": "bold magenta", "skipped": "yellow"}


def _fmt(x) -> str:
    if x is None:
        return "–"
    if isinstance(x, str):
        return x
    return f"{x:.2e}"


def summary(results: Sequence[Result]) -> str:
    counts = Counter(r.status for r in results)
    return ", ".join(f"{counts.get(s, 0)} {s}" for s in ("pass", "fail", "error", "skipped"))


def as_json(results: Sequence[Result]) -> dict:
    """``{"version", "results": [{"id", "notes", "title", "against", "status", "cases", "max_error",
    "tolerance", "seconds", "detail"}]}``."""
    return {"version": __version__, "results": [r.as_json() for r in results]}


def write_json(results: Sequence[Result], path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(as_json(results), indent=2, ensure_ascii=False) + "\n")


def markdown(results: Sequence[Result]) -> str:
    lines = [
        "# fgraphics conformance",
        "",
        f"fgraphics {__version__}: {summary(results)}.",
        "",
        "| id | notes | title | against | status | cases | max error | tolerance | seconds | detail |",
        "| --- | --- | --- | --- | --- | ---: | ---: | ---: | ---: | --- |",
    ]
    for r in results:
        detail = r.detail.replace("|", "\\|").replace("\n", " ")
        lines.append(
            f"| `{r.id}` | {r.notes} | {r.title} | {r.against} | **{r.status}** | {r.cases} | {_fmt(r.max_error)} "
            f"| {_fmt(r.tolerance)} | {r.seconds:.3f} | {detail} |"
        )
    return "\n".join(lines) + "\n"


def write_markdown(results: Sequence[Result], path: str | Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(markdown(results))


def print_table(results: Sequence[Result], console=None) -> None:
    """The results as a table on the terminal (rich when installed, plain text otherwise)."""
    try:
        from rich.console import Console
        from rich.table import Table
    except ImportError:
        for r in results:
            print(f"{r.id:34} {r.against:16} {r.status:8} {r.cases:4} {_fmt(r.max_error):>9} {_fmt(r.tolerance):>9}")
        print(summary(results))
        return
    console = console or Console()
    if not console.is_terminal:
        console.width = max(console.width, 132)  # logs and CI: do not truncate ids
    table = Table(title="fgraphics conformance", show_lines=False)
    for column, justify in (("id", "left"), ("against", "left"), ("status", "left"), ("cases", "right"),
                            ("max error", "right"), ("tolerance", "right"), ("s", "right")):
        table.add_column(column, justify=justify, no_wrap=column in ("id", "against"))
    for r in results:
        style = STATUS_STYLE[r.status]
        table.add_row(r.id, r.against, f"[{style}]{r.status}[/]", str(r.cases), _fmt(r.max_error),
                      _fmt(r.tolerance), f"{r.seconds:.2f}")
    console.print(table)
    for r in results:
        if r.status in ("fail", "error", "skipped"):
            console.print(f"[{STATUS_STYLE[r.status]}]{r.status}[/] {r.id} against {r.against}: {r.detail}",
                          highlight=False, soft_wrap=True)
    console.print(summary(results))
