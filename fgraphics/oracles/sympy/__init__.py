"""sympy oracles: each quantity recomputed from its definition in exact arithmetic (``import sympy``)."""
