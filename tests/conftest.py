import os

from hypothesis import HealthCheck, settings

# CI runs the same examples every time (derandomize); locally `HYPOTHESIS_PROFILE=explore` searches wider.
settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("explore", max_examples=1000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
