"""mkdocs hook: ``<!-- fgraphics:items 1.1 -->`` in a page becomes the table of the registry's items of §1.1 (notes
item with its catalogue anchor, the equation's title, the functions that implement it, the status), so that the
chapter pages pair every equation with its function without a hand-kept list that could drift."""

from __future__ import annotations

import re

from fgraphics.catalogue import anchor
from fgraphics.registry import derivations

_MARKER = re.compile(r"<!-- fgraphics:items (\d+)\.(\d+) -->")
_SECTION = re.compile(r"^(?:def|thm|sec)-(\d+)\.(\d+)")


def _table(chapter: str, section: str, catalogue: str) -> str:
    rows = ["| notes | equation | implemented by | status |", "| --- | --- | --- | --- |"]
    for d in derivations():
        match = _SECTION.match(d.id)
        if not match or match.groups() != (chapter, section):
            continue
        functions = "<br>".join(f"[`{name}`][{name}]" for name in d.function_names) or "–"
        status = d.status if d.status == "implemented" else f"{d.status}: {d.reason}"
        rows.append(f"| [{d.notes}]({catalogue}#{anchor(d.id)}) | {d.title} | {functions} | {status} |")
    if len(rows) == 2:
        raise ValueError(f"no registry item in §{chapter}.{section}")
    return "\n".join(rows)


def on_page_markdown(markdown: str, page, config, files) -> str:
    catalogue = "../" * page.file.src_uri.count("/") + "catalogue.md"
    return _MARKER.sub(lambda m: _table(m.group(1), m.group(2), catalogue), markdown)
