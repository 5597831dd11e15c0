"""Case families of the registry, one module per chapter file of the registry (public and documented: the tests
and the benchmarks import them too).

A case family is a function ``family(n=20, seed=0) -> list[Case]``: deterministic for its seed, the named closed
forms and the edge cases first, then ``n`` random cases. A family that several items share with a variation is a
factory that takes the variation by name (``pointwise_cases(("gamma_prime",), needs="speed")``), never by a bare
boolean. Undefined labels come from closed forms (a zero speed, an umbilic of a named surface), not from the code
under test.
"""
