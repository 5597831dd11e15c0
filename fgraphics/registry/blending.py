"""Registry, chapter 3.5 (and §3.1.1): blending rigid transformations and skinning."""

from .core import planned

_ISSUE = "planned: the blending issue (fgraphics/blending.py)"

DERIVATIONS = (
    planned("def-3.1.1", "Definition 3.1.1", "Rigid-body transformation", "planned: the ICP issue (rigid transform type)"),
    planned("sec-3.5.1-matrix-blending", "§3.5.1", "Homogeneous matrix blending", _ISSUE),
    planned("sec-3.5.2-naive-interpolation", "§3.5.2", "Naive axis–angle interpolation", _ISSUE),
    planned("sec-3.5.2-slerp", "§3.5.2", "Slerp", _ISSUE),
    planned("sec-3.5.2-qlb", "§3.5.2", "Quaternion linear blending (QLB)", _ISSUE),
    planned("sec-3.5.3-sclerp", "§3.5.3", "Screw linear interpolation (ScLERP)", _ISSUE),
    planned("sec-3.5.3-dlb", "§3.5.3", "Dual quaternion linear blending (DLB)", _ISSUE),
)
