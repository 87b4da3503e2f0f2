"""The Kabsch fit behind the arm transform: it recovers a known rigid motion, never a mirror,
names the mark that was typed wrong and refuses marks that cannot fix a rotation."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from core.rigid import kabsch_fit


def _truth(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    r = Rotation.random(random_state=rng).as_matrix()
    t = rng.uniform(-5.0, 5.0, 3)
    return r, t


@pytest.mark.parametrize("seed", range(5))
def test_recovers_a_known_rigid_motion(seed: int) -> None:
    r, t = _truth(seed)
    marks = np.random.default_rng(100 + seed).uniform(-3.0, 3.0, (6, 3))
    fit = kabsch_fit(marks, marks @ r.T + t)
    np.testing.assert_allclose(fit.transform[:3, :3], r, atol=1e-9)
    np.testing.assert_allclose(fit.transform[:3, 3], t, atol=1e-9)
    np.testing.assert_allclose(fit.transform[3], [0, 0, 0, 1])
    assert fit.rms < 1e-9 and fit.residuals.shape == (6,)


def test_noise_gives_millimetre_residuals_and_a_proper_rotation() -> None:
    r, t = _truth(7)
    rng = np.random.default_rng(8)
    marks = rng.uniform(-2.0, 2.0, (8, 3))
    arm = marks @ r.T + t + rng.normal(0.0, 0.001, (8, 3))
    fit = kabsch_fit(marks, arm)
    assert fit.rms < 0.003
    assert np.linalg.det(fit.transform[:3, :3]) == pytest.approx(1.0)
    np.testing.assert_allclose(fit.transform[:3, :3], r, atol=5e-3)


def test_mirrored_marks_still_give_a_rotation_not_a_reflection() -> None:
    marks = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    mirrored = marks * np.array([1.0, 1.0, -1.0])
    fit = kabsch_fit(marks, mirrored)
    assert np.linalg.det(fit.transform[:3, :3]) == pytest.approx(1.0)
    assert fit.rms > 0.1  # a mirror cannot be fitted rigidly: the residuals say so


def test_the_mistyped_mark_has_the_largest_residual() -> None:
    r, t = _truth(3)
    marks = np.array([[0.0, 0, 0], [4, 0, 0], [4, 3, 0], [0, 3, 0], [2, 1.5, 1]])
    arm = marks @ r.T + t
    arm[2] += [0.05, 0.0, 0.0]
    fit = kabsch_fit(marks, arm)
    assert int(np.argmax(fit.residuals)) == 2


def test_refuses_collinear_too_few_and_mismatched_marks() -> None:
    p = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]])
    with pytest.raises(ValueError, match="line"):
        kabsch_fit(p, p)
    with pytest.raises(ValueError, match="at least 3"):
        kabsch_fit(p[:2], p[:2])
    with pytest.raises(ValueError, match="same K"):
        kabsch_fit(p, p[:2])
    with pytest.raises(ValueError, match="same K"):
        kabsch_fit(p[:, :2], p[:, :2])
