"""Triangle meshes (Def 2.1.3): files in and out, generated test meshes, and (with the mesh issue) topology,
Laplacians and discrete curvature. A mesh is a pair (V, F): ``(n, 3)`` float64 vertex positions and ``(m, 3)``
int64 counter-clockwise vertex indices (outward normals by the right-hand rule)."""
