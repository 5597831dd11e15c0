"""pytransform3d oracles, one module per pytransform3d module: :mod:`.rotations` (quaternions, slerp) and
:mod:`.transformations` (dual quaternions, screws, ScLERP, DLB, DQS, rigid transforms, the transform manager)."""
