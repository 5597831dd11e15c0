"""Triangle meshes (Def 2.1.3): files in and out, generated test meshes, topology, Laplacians and discrete
curvature. A mesh is a pair (V, F): ``(n, 3)`` float64 vertex positions and ``(m, 3)`` int64 counter-clockwise
vertex indices (outward normals by the right-hand rule).

Every public function of the submodules is re-exported here (``fgraphics.mesh.cotangent_laplacian`` is
``fgraphics.mesh.laplacian.cotangent_laplacian``); the submodules say which notes item each implements.
"""

from . import curvature, generate, io, laplacian, normals, topology
from .curvature import *  # noqa: F401,F403
from .generate import *  # noqa: F401,F403
from .io import *  # noqa: F401,F403
from .laplacian import *  # noqa: F401,F403
from .normals import *  # noqa: F401,F403
from .topology import *  # noqa: F401,F403

__all__ = [*curvature.__all__, *generate.__all__, *io.__all__, *laplacian.__all__, *normals.__all__,
           *topology.__all__]
