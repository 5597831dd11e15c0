"""Registry, chapters 1.2–1.5 and 2.1.1–2.1.2: manifolds, surfaces, curves on surfaces, implicit geometry."""

from .core import not_computational, planned

_ISSUE = "planned: the surfaces issue (fgraphics/surfaces.py, fgraphics/implicit.py)"

DERIVATIONS = (
    not_computational(
        "def-1.2.1", "Definition 1.2.1", "Topology",
        "a set-theoretic structure (open sets) with nothing to compute; the combinatorial topology of a mesh "
        "(Def 2.1.3) is its computational counterpart",
    ),
    planned("def-1.2.2", "Definition 1.2.2", "Manifold", "planned: the mesh issue reads it as the manifold test of a "
            "triangle mesh (edges in ≤ 2 faces, one fan per vertex)"),
    planned("def-1.2.3", "Definition 1.2.3", "Differentiable manifold",
            _ISSUE + "; read as the smoothness (invertible Jacobian) of the transition map between two charts"),
    planned("def-1.2.4", "Definition 1.2.4", "Differential (Jacobian) of a map", _ISSUE),
    planned("def-1.2.5", "Definition 1.2.5", "Tangent space", _ISSUE),
    planned("def-1.2.6", "Definition 1.2.6", "Differential map between manifolds", _ISSUE),
    planned("def-1.2.7", "Definition 1.2.7", "Gauss map", _ISSUE),
    planned("thm-1.2.1", "Theorem 1.2.1", "The tangent space is independent of the chart", _ISSUE),
    planned("thm-1.2.2", "Theorem 1.2.2", "Tangent basis of a parameterised manifold", _ISSUE),
    planned("def-1.3.1", "Definition 1.3.1", "First fundamental form", _ISSUE),
    planned("def-1.3.2", "Definition 1.3.2", "Second fundamental form and shape operator", _ISSUE),
    planned("def-1.4.1", "Definition 1.4.1", "Normal curvature", _ISSUE),
    planned("thm-1.4.1", "Theorem 1.4.1", "Normal curvature from the fundamental forms", _ISSUE),
    planned("def-1.4.2", "Definition 1.4.2", "Principal curvatures and directions", _ISSUE),
    planned("thm-1.4.2", "Theorem 1.4.2", "Euler's formula", _ISSUE),
    planned("def-1.4.3", "Definition 1.4.3", "Gaussian and mean curvatures", _ISSUE),
    planned("def-1.5.1", "Definition 1.5.1", "Darboux frame", _ISSUE),
    planned("def-1.5.2", "Definition 1.5.2", "Geodesic curvature", _ISSUE),
    planned("def-1.5.3", "Definition 1.5.3", "Geodesic torsion", _ISSUE),
    planned("def-1.5.4", "Definition 1.5.4", "Geodesic", _ISSUE),
    planned("thm-1.5.1", "Theorem 1.5.1", "Shortest curves on a surface are geodesics", _ISSUE),
    planned("def-2.1.1", "Definition 2.1.1", "Implicit curve and surface", _ISSUE),
    planned("def-2.1.2", "Definition 2.1.2", "Parameterised curve and surface (representation)", _ISSUE),
)
