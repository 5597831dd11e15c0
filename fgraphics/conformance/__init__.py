"""The conformance runner (layer 4): the registry's derivations against oracles, fast paths and subjects."""

from .report import as_json, markdown, print_table, summary, write_json, write_markdown
from .runner import FAST, SUBJECT, Result, load_subject, run, run_derivation, select

__all__ = ["FAST", "SUBJECT", "Result", "as_json", "load_subject", "markdown", "print_table", "run",
           "run_derivation", "select", "summary", "write_json", "write_markdown"]
