"""``fgraphics catalogue``: every item of the notes with its functions, tests, oracles and status
(:mod:`fgraphics.conformance.catalogue`), printed, filtered, or written as JSON and markdown."""

from __future__ import annotations

import json
import re
import sys

from .expressions import suggest

__all__ = ["add_parser", "EXAMPLES"]

EXAMPLES = """\
examples:
  fgraphics catalogue --chapter 3.4                         the items of §3.4, their functions and oracles
  fgraphics catalogue --search torsion
  fgraphics catalogue --json catalogue.json --markdown catalogue.md   the whole catalogue as files"""


def add_parser(sub) -> None:
    from . import parsers

    k = parsers.command(sub, "catalogue", "every item of the notes with its functions, tests, oracles and status",
                        EXAMPLES, homework=False)
    k.add_argument("--json", nargs="?", const="-", metavar="FILE",
                   help="write the JSON catalogue (stdout with no FILE)")
    k.add_argument("--markdown", metavar="FILE", help="write the markdown catalogue (docs/catalogue.md)")
    k.add_argument("--tests", default="tests", metavar="DIR", help="where to look for tests (default tests)")
    k.add_argument("--chapter", metavar="N", help="only this chapter or section of the notes (1, 3.4, 4.2.1)")
    k.add_argument("--search", metavar="TEXT", help="only items whose id, title or functions contain TEXT")
    k.set_defaults(run=_catalogue)


def _catalogue(args) -> int:
    from ..conformance import catalogue
    from ..registry import derivations

    if args.chapter or args.search:  # a filtered view: printed (or as JSON), the files are always the whole
        items = catalogue.select(derivations(), args.chapter, args.search)
        if not items:
            words = {w.lower() for d in derivations() for w in re.findall(r"[A-Za-z][\w-]{2,}", d.title)}
            hint = suggest(args.search.lower(), words) if args.search else ""
            raise ValueError("no item matches" + (f" --chapter {args.chapter}" if args.chapter else "")
                             + (f" --search {args.search!r}" if args.search else "") + hint)
        data = catalogue.as_json(items)
    else:
        items = derivations()
        data = catalogue.write(json_path=None if args.json in (None, "-") else args.json,
                               markdown_path=args.markdown, tests_dir=args.tests)
    if args.json == "-" or (args.json and (args.chapter or args.search)):
        json.dump(data, sys.stdout, indent=2, ensure_ascii=False)
        print()
    elif not args.json and not args.markdown:
        print(catalogue.coverage(items))
        for item in data["items"]:
            checks = ", ".join(item["independent_oracles"]) or "no independent oracle"
            extra = (f"; in-house: {', '.join(item['in_house_checks'])}" if item["in_house_checks"] else "") + (
                "; fast path" if item["fast_path"] else "")
            compared = ", ".join(item["functions_compared"])
            print(f"{item['id']:36} {item['status']:18} {item['title']}"
                  + (f"\n{'':36} {compared} — {checks}{extra}" if item["status"] == "implemented" else ""))
    return 0
