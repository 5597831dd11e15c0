"""Oracles (layer 2): thin adapters to independent implementations, returning the reference's shapes.

One module or subpackage per library, named as ``--against`` names it: :mod:`.sympy`, :mod:`.scipy`, :mod:`.libigl`,
:mod:`.pymeshlab`, :mod:`.mitsuba`, :mod:`.pytransform3d`, :mod:`.numpy_quaternion`, :mod:`.drjit`, :mod:`.trimesh`;
closed forms and quadratures written for a check in :mod:`.closed_form`; convention adapters shared by several
libraries in :mod:`.conventions`. None of these calls fgraphics code (``tests/test_oracle_independence.py`` traces
every call). Second routes that do are *in-house* checks, kept apart in :mod:`.in_house`.

Each adapter imports its library lazily; a missing library makes the conformance runner report *skipped*.
"""
