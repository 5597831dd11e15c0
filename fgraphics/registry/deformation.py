"""Registry, chapters 3.0–3.2: animation, deformation, keyframing and rigging."""

from .core import planned

DERIVATIONS = (
    planned("def-3.0.1", "Definition 3.0.1", "Animation", "planned: the deformation issue (animation loop)"),
    planned("def-3.2.1", "Definition 3.2.1", "Keyframing", "planned: the blending issue (fgraphics/splines.py)"),
    planned("def-3.2.2", "Definition 3.2.2", "Rigging", "planned: the deformation issue (forward kinematics)"),
)
