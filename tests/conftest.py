import os

import pytest
from hypothesis import HealthCheck, settings

# CI runs the same examples every time (derandomize); locally `HYPOTHESIS_PROFILE=explore` searches wider.
settings.register_profile("ci", max_examples=60, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("explore", max_examples=1000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture
def fast_backend():
    """Skip a test of a drjit fast path when no usable backend exists (and say why)."""
    from fgraphics import fast

    ok, why = fast.available()
    if not ok:
        pytest.skip(f"no drjit backend: {why}")
