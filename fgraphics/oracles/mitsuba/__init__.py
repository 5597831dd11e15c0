"""Mitsuba 3 oracles: its warps and BSDFs (:mod:`.sampling`), its renders with per-pixel variance (:mod:`.render`),
the test scenes as Mitsuba scene dicts (:mod:`.scenes`) and the notes' lobe as an oracle-side BSDF (:mod:`.lobe`)."""
