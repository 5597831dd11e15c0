"""libigl oracles (``import igl``): the mesh operators, skinning and ICP of libigl 2.6, and ``igl.dqs`` from an
isolated libigl 2.5.1 environment (:mod:`.dqs`)."""
