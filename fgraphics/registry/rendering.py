"""Registry, chapter 4: radiometry, BRDFs, the rendering equation and its estimators."""

from .core import planned

_R1 = "planned: the rendering I issue (fgraphics/rendering/)"
_R2 = "planned: the rendering II issue (fgraphics/rendering/integrators.py)"

DERIVATIONS = (
    planned("def-4.1.1", "Definition 4.1.1", "Spectral energy distribution", _R1),
    planned("def-4.1.2", "Definition 4.1.2", "Radiant power (flux)", _R1),
    planned("def-4.1.3", "Definition 4.1.3", "Radiant intensity", _R1),
    planned("def-4.1.4", "Definition 4.1.4", "Radiance", _R1),
    planned("def-4.1.5", "Definition 4.1.5", "Surface and field radiance", _R1),
    planned("def-4.1.6", "Definition 4.1.6", "BRDF", _R1),
    planned("sec-4.1.3-rendering-equation", "§4.1.3", "Reflection and rendering equations (area form)", _R2),
    planned("def-4.2.1", "Definition 4.2.1", "Direct illumination", _R2),
    planned("def-4.2.2", "Definition 4.2.2", "Global illumination", _R2),
    planned("def-4.2.3", "Definition 4.2.3", "Ambient occlusion", _R1),
    planned("sec-4.2.1-uniform-estimator", "§4.2.1", "Uniform hemisphere estimator", _R1),
    planned("sec-4.2.1-stratified-estimator", "§4.2.1", "Stratified estimator", _R1),
    planned("sec-4.2.1-importance-estimator", "§4.2.1", "Importance-sampled estimators", _R1),
    planned("sec-4.2.2-recursive-ray-tracing", "§4.2.2", "Recursive ray tracing", _R2),
    planned("sec-4.2.2-path-tracing", "§4.2.2", "Path tracing", _R2),
)
