"""Registry, §2.1.4: point set surfaces — the MLS surface and its projection step, on the unit sphere, an ellipsoid
and a torus."""

from .. import pointset
from ..oracles.closed_form import pointset as closed_form_pointset
from ..oracles.scipy import pointset as scipy_pointset
from . import readers
from .cases import pointset as cases
from .core import Case, Derivation, Oracle, Tolerance
from .equations import Equation


def _on_the_sphere(case: Case) -> bool:
    return not case.undefined and case.data is None


_MLS_CLOSEST = Oracle("scipy-closest-point", scipy_pointset.closest_point,
                      Tolerance(6e-3, "MLS bias and the irregularity of 8000 random samples with h = 0.08 on an "
                                      "ellipsoid and a torus: measured ≤ 3.9e-3 over 96 cases of 12 seeds; a "
                                      "planar (degree 0 or 1) fit is 7.9e-3 off"),
                      ("scipy",), domain=lambda c: not c.undefined and c.data is not None)


def _mls_points(points, r, h):
    return pointset.mls_project(points, r, h)[0]


DERIVATIONS = (
    Derivation("def-2.1.4", "Definition 2.1.4", "Point set surface S_P (the MLS surface of samples)", "implemented",
               reference=_mls_points, public=pointset.mls_project, answer=readers.first,
               functions=(pointset.mls_project,), cases=cases.mls_cases,
               tolerance=Tolerance(1e-9, "fixed point to 1e-10 h"),
               oracles=(Oracle("analytic-sphere", closed_form_pointset.mls_sphere,
                               Tolerance(1e-4, "MLS bias on 6000 lattice samples with h = 0.12 (the lattice's "
                                               "irregularity tilts the fit): measured 5e-5"),
                               (),
                               domain=_on_the_sphere),
                        _MLS_CLOSEST,
                        Oracle("notes-procedure", closed_form_pointset.mls_fixed_point,
                               Tolerance(1e-9, "both stop within 1e-10 h of the fixed point (measured ≤ 5e-16 apart; "
                                               "one step is 3e-7 to 2e-5 away)"), ())),
               equation=Equation(r"S_P = \{\mathbf{x} : F(\mathbf{x}) = \mathbf{x}\},\quad F(\mathbf{r}) ="
                                 r" F(F(\mathbf{r}))")),
    Derivation("sec-2.1.4-mls-projection", "§2.1.4", "Moving least squares projection step", "implemented",
               reference=pointset.mls_step, cases=cases.mls_cases, tolerance=Tolerance(1e-12, "one weighted fit: rounding"),
               oracles=(Oracle("analytic-sphere", closed_form_pointset.mls_sphere,
                               Tolerance(1e-4, "one step from 10% off the sphere already lands within 5e-5 "
                                               "(measured); the iteration then settles the fixed point"), (),
                               domain=_on_the_sphere),
                        _MLS_CLOSEST,
                        Oracle("notes-procedure", closed_form_pointset.mls_step,
                               Tolerance(1e-12, "the same fit computed another way (brute-force neighbours, an SVD "
                                               "plane, a QR solve): rounding, measured ≤ 6e-16; the fixed point is "
                                               "3e-7 to 2e-5 away"), ())),
               equation=Equation(r"\min_{\mathbf{a}, \hat{\mathbf{n}}} \sum_{i=1}^N ((\mathbf{p}_i -"
                                 r" \mathbf{a}) \cdot \hat{\mathbf{n}})^2\, \theta(\|\mathbf{p}_i -"
                                 r" \mathbf{a}\|),\quad \min_g \sum_{i=1}^N (g(x_i, y_i) - z_i)^2\,"
                                 r" \theta(\|\mathbf{p}_i - \mathbf{a}\|),\quad \mathbf{r}' = \mathbf{a} +"
                                 r" g(0, 0)\hat{\mathbf{n}}")),
)
