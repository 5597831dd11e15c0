"""A renderer written by someone else is judged by its images' statistics (fgraphics.conformance.images): the
summaries, the tests on them, and the verdicts on right and wrong renderers."""

import numpy as np
import pytest

from fgraphics import conformance, registry
from fgraphics.conformance import images
from fgraphics.rendering import integrators

ITEM = "sec-4.2.2-path-tracing"  # the cheapest rendering item: about 2 s per judged renderer


def test_summaries_are_the_channel_means_of_the_image_and_its_quadrants():
    image = np.arange(4 * 4 * 3, dtype=float).reshape(4, 4, 3)
    s = images.summaries(image)
    assert s.shape == (images.SUMMARIES,)
    np.testing.assert_allclose(s[:3], image.mean((0, 1)))
    np.testing.assert_allclose(s[3:6], image[:2, :2].mean((0, 1)))  # top left
    np.testing.assert_allclose(s[6:9], image[:2, 2:].mean((0, 1)))  # top right
    np.testing.assert_allclose(s[12:], image[2:, 2:].mean((0, 1)))  # bottom right
    assert not np.allclose(images.summaries(image[:, ::-1]), s)  # a mirrored image has other quadrants
    assert images.summaries(np.ones((3, 4, 3))).shape == (3,)  # odd sides: the image mean alone


def test_an_answer_is_read_as_an_image_or_refused():
    image = np.ones((2, 2, 3))
    for answer in (image, (image, image), integrators.Image(image, image, 4), image.tolist()):
        np.testing.assert_array_equal(images.mean_image(answer), image)
    for bad in (np.ones((2, 2)), np.full((2, 2, 3), np.nan), "an image", None):
        with pytest.raises(ValueError):
            images.mean_image(bad)


def test_the_t_tests_see_a_shift_of_a_few_standard_errors_and_not_noise():
    rng = np.random.default_rng(1)
    exact = np.array([1.0, 2.0, 3.0])
    runs = exact + 0.1 * rng.standard_normal((16, 3))
    p, t, still = images.compare(runs, exact, None, 1e-12)
    assert np.all(p > 1e-3) and not np.any(still)
    p, t, _ = images.compare(runs + 0.25, exact, None, 1e-12)  # 10 standard errors of the mean of 16 runs
    assert np.all(p < 1e-4) and np.all(t > 0)
    reference = exact + 0.1 * rng.standard_normal((16, 3))
    assert np.all(images.compare(runs, None, reference, 1e-12)[0] > 1e-3)
    assert np.all(images.compare(runs + 0.3, None, reference, 1e-12)[0] < 1e-4)


def test_runs_that_do_not_vary_must_equal_the_expected_value():
    runs = np.tile([1.0, 2.0, 3.0], (16, 1))
    p, t, still = images.compare(runs, np.array([1.0, 2.0, 3.0 * (1 + 1e-14)]), None, 1e-12)
    assert np.all(still) and np.all(p == 1)
    p, t, _ = images.compare(runs, np.array([1.0, 2.0, 3.0 * (1 + 1e-9)]), None, 1e-12)
    assert p[2] == 0 and t[2] == -np.inf and np.all(p[:2] == 1)


def _judged(function, **options):
    (r,) = conformance.run_derivation(registry.get(ITEM), subject=function, subject_name=function.__name__, **options)
    return r


def test_a_right_renderer_on_its_own_stream_passes_and_the_reference_s_mutants_fail():
    def own_stream(scene, integrator="path", spp=16, *, seed=0, **options):
        return integrators.render(scene, integrator, spp, seed=seed + 104_729, **options)

    assert _judged(own_stream).status == "pass"
    d = registry.get(ITEM)
    for name, (wrong, _) in images.mutants(d).items():
        r = _judged(wrong)
        assert r.status == "fail", (name, r.detail)
    mirrored = _judged(images.mirrored(d.reference))
    assert "room" in mirrored.counterexample["case"] and "quadrant" in mirrored.counterexample["why"]


def test_a_renderer_that_raises_or_returns_no_image_fails_with_a_one_line_reason():
    def broken(scene, integrator="path", spp=16, *, seed=0, **options):
        raise RuntimeError("not written yet")

    def sparse(scene, integrator="path", spp=16, *, seed=0, **options):
        import scipy.sparse

        return scipy.sparse.eye(3)

    assert "raised RuntimeError: not written yet" in _judged(broken).counterexample["why"]
    assert "not an image" in _judged(sparse).counterexample["why"]


def test_an_image_where_the_reference_refuses_is_counted_apart_unless_strict():
    def lenient(scene, integrator="path", spp=16, *, seed=0, **options):
        return integrators.render(scene, integrator, max(spp, 1), seed=seed + 1, **options)

    r = _judged(lenient)
    assert r.status == "pass" and r.undefined_answered == 1 and "not judged without --strict" in r.detail
    assert _judged(lenient, strict=True).status == "fail"


def test_the_spread_test_sees_a_noisier_renderer_and_a_varying_one_where_the_reference_is_exact():
    rng = np.random.default_rng(2)
    reference = 1.0 + 0.1 * rng.standard_normal((16, 3))
    p, F = images.spread(1.0 + 0.1 * rng.standard_normal((16, 3)), reference)
    assert np.all(p > 1e-3)
    p, F = images.spread(1.0 + 0.5 * rng.standard_normal((16, 3)), reference)  # 25× the variance
    assert np.all(p < 1e-4) and np.all(F > 5)
    assert np.all(images.spread(1.0 + 0.01 * rng.standard_normal((16, 3)), reference)[0] > 0.99)  # less noisy: fine
    p, F = images.spread(1.0 + 0.1 * rng.standard_normal((16, 3)), np.ones((16, 3)))
    assert np.all(p == 0) and np.all(np.isinf(F))


@pytest.mark.parametrize("seed", [0, *(pytest.param(s, marks=pytest.mark.slow) for s in (1, 2))])
def test_noise_images_and_too_few_samples_fail_at_every_seed(seed):
    def noise(scene, integrator="path", spp=16, *, seed=0, **options):  # right mean, huge variance
        image = integrators.render(scene, integrator, spp, seed=seed + 104_729, **options).mean
        return image + np.random.default_rng(seed).normal(0, 1e3, image.shape)

    def one_sample(scene, integrator="path", spp=16, *, seed=0, **options):  # ignores spp
        return integrators.render(scene, integrator, 1, seed=seed + 104_729, **options)

    r = _judged(noise, seed=seed, n_cases=5)
    assert r.status == "fail" and ("vary" in r.detail or "noisy" in r.detail), r.detail
    r = _judged(one_sample, seed=seed, n_cases=5)
    assert r.status == "fail" and "too noisy" in r.detail, r.detail
