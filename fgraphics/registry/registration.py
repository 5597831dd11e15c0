"""Registry, chapter 2.2: registration and Horn's quaternion ICP."""

from .core import planned

_ISSUE = "planned: the ICP issue (fgraphics/icp.py)"

DERIVATIONS = (
    planned("def-2.2.1", "Definition 2.2.1", "Registration", _ISSUE),
    planned("thm-2.2.1", "Theorem 2.2.1", "Horn's closed-form absolute orientation", _ISSUE),
    planned("sec-2.2.1-icp", "§2.2.1", "Iterative closest point loop", _ISSUE),
)
