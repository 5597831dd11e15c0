"""Registry, chapters 1.6 and 2.1.3–2.1.4: Laplacians, discrete curvature, triangle meshes, point set surfaces."""

from .core import planned

_ISSUE = "planned: the mesh issue (fgraphics/mesh/, fgraphics/pointset.py)"

DERIVATIONS = (
    planned("def-1.6.1", "Definition 1.6.1", "The Laplacian and the Laplace–Beltrami operator", _ISSUE),
    planned("thm-1.6.1", "Theorem 1.6.1", "Laplace–Beltrami of the coordinates is 2H N̂ (sign convention)", _ISSUE),
    planned("sec-1.6.1-uniform-laplacian", "§1.6.1", "Uniform discrete Laplacian", _ISSUE),
    planned("sec-1.6.1-cotangent-laplacian", "§1.6.1", "Cotangent discrete Laplacian and mass matrices", _ISSUE),
    planned("sec-1.6.1-discrete-curvature", "§1.6.1", "Discrete mean and Gaussian curvature", _ISSUE),
    planned("def-2.1.3", "Definition 2.1.3", "Triangle mesh (topology, manifoldness)", _ISSUE),
    planned("def-2.1.4", "Definition 2.1.4", "Point set surface", _ISSUE),
    planned("sec-2.1.4-mls-projection", "§2.1.4", "Moving least squares projection", _ISSUE),
)
