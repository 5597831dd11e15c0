"""Mitsuba 3 oracles: its warps and BSDFs (:mod:`.sampling`), its renders with per-pixel variance of its own scenes
built from a case's arrays (:mod:`.render`) and the notes' lobe as an oracle-side BSDF (:mod:`.lobe`); the stock
test scenes are :mod:`fgraphics.rendering.scenes`."""
