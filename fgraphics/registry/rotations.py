"""Registry, chapters 3.3–3.4: quaternions, dual numbers, dual quaternions and screw motion."""

from .core import planned

_Q = "planned: the quaternion issue (fgraphics/quaternion.py)"
_D = "planned: the quaternion issue (fgraphics/dual.py, fgraphics/dualquat.py)"

DERIVATIONS = (
    planned("def-3.3.1", "Definition 3.3.1", "Quaternion and the Hamilton product", _Q),
    planned("def-3.3.2", "Definition 3.3.2", "Quaternion conjugate", _Q),
    planned("def-3.3.3", "Definition 3.3.3", "Quaternion norm", _Q),
    planned("def-3.3.4", "Definition 3.3.4", "Quaternion inverse", _Q),
    planned("def-3.3.5", "Definition 3.3.5", "Quaternion rotation operator", _Q),
    planned("thm-3.3.1", "Theorem 3.3.1", "A unit quaternion rotates by θ about its axis", _Q),
    planned("def-3.3.6", "Definition 3.3.6", "Quaternion exponential", _Q),
    planned("thm-3.3.2", "Theorem 3.3.2", "Closed form of the quaternion exponential", _Q),
    planned("def-3.3.7", "Definition 3.3.7", "Quaternion power", _Q),
    planned("def-3.4.1", "Definition 3.4.1", "Dual number", _D),
    planned("def-3.4.2", "Definition 3.4.2", "Dual number inverse", _D),
    planned("def-3.4.3", "Definition 3.4.3", "Dual quaternion", _D),
    planned("def-3.4.4", "Definition 3.4.4", "Dual conjugate", _D),
    planned("def-3.4.5", "Definition 3.4.5", "Quaternion conjugate of a dual quaternion", _D),
    planned("def-3.4.6", "Definition 3.4.6", "Composite conjugate", _D),
    planned("def-3.4.7", "Definition 3.4.7", "Unit dual quaternion", _D),
    planned("def-3.4.8", "Definition 3.4.8", "Dual quaternion operator", _D),
    planned("thm-3.4.1", "Theorem 3.4.1", "Unit dual quaternions are rigid transformations", _D),
    planned("def-3.4.9", "Definition 3.4.9", "Screw coordinates of a line", _D),
    planned("thm-3.4.2", "Theorem 3.4.2", "Screw axis of a rigid transformation", _D),
    planned("thm-3.4.3", "Theorem 3.4.3", "Screw form of a unit dual quaternion", _D),
    planned("def-3.4.10", "Definition 3.4.10", "Dual quaternion exponential", _D),
    planned("def-3.4.11", "Definition 3.4.11", "Dual quaternion power", _D),
    planned("thm-3.4.4", "Theorem 3.4.4", "Closed form of the dual quaternion exponential", _D),
)
