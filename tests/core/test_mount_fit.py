"""The mount fit on a synthetic motor turn with a known mounting error: a LiDAR on a motor in a
box-shaped yard (ground, four walls, two blocks), ray-cast with the true mount."""

from __future__ import annotations

import math

import numpy as np
import pytest

from core.errors import InputError
from core.mount_fit import MountPose, fit_mount, half_separation, spin_half

ELEVATION = np.radians(np.arange(-15.0, 16.0, 2.0))
# planes n . p = d in the scanner frame (the LiDAR 5 m above the ground)
PLANES = [
    (np.array([0.0, 0.0, 1.0]), -5.0),
    (np.array([1.0, 0.0, 0.0]), 12.0),
    (np.array([1.0, 0.0, 0.0]), -9.0),
    (np.array([0.0, 1.0, 0.0]), 14.0),
    (np.array([0.0, 1.0, 0.0]), -10.0),
]
# boxes (lo, hi): a truck-like block and a low one, for surfaces at several heights
BOXES = [
    (np.array([3.0, -2.0, -5.0]), np.array([5.5, 8.0, -2.0])),
    (np.array([-6.0, -7.0, -5.0]), np.array([-3.0, -4.0, -4.0])),
]


def _hit(origin: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Distance along each ray (N, 3) to the nearest surface (inf where none)."""
    t = np.full(d.shape[0], np.inf)
    for n, off in PLANES:
        den = d @ n
        with np.errstate(divide="ignore", invalid="ignore"):
            tp = (off - origin @ n) / den
        t = np.where((tp > 0.1) & (tp < t), tp, t)
    for lo, hi in BOXES:
        with np.errstate(divide="ignore", invalid="ignore"):
            a, b = (lo - origin) / d, (hi - origin) / d
        t0 = np.nanmax(np.minimum(a, b), axis=1)
        t1 = np.nanmin(np.maximum(a, b), axis=1)
        tb = np.where((t1 >= t0) & (t0 > 0.1), t0, np.inf)
        t = np.minimum(t, tb)
    return t


def synthetic_turn(true: MountPose, n_motor: int = 360, n_az: int = 180, noise: float = 0.01,
                   seed: int = 0) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """LiDAR-frame points and motor angles of one motor turn seen through ``true``."""
    rng = np.random.default_rng(seed)
    theta = np.repeat(np.linspace(0.0, 2 * math.pi, n_motor, endpoint=False), n_az * 16)
    az = np.tile(np.repeat(np.linspace(0.0, 2 * math.pi, n_az, endpoint=False), 16), n_motor)
    az = az + rng.uniform(0.0, 2 * math.pi / n_az, az.size)
    w = np.tile(ELEVATION, n_motor * n_az)
    u = np.column_stack([np.cos(w) * np.sin(az), np.cos(w) * np.cos(az), np.sin(w)])
    c, s = np.cos(theta), np.sin(theta)
    m = u @ true.rotation.T
    d = np.column_stack([c * m[:, 0] - s * m[:, 1], s * m[:, 0] + c * m[:, 1], m[:, 2]])
    t = true.translation
    origin = np.column_stack([c * t[0] - s * t[1], s * t[0] + c * t[1], np.full_like(c, t[2])])
    rng_m = _hit(origin, d)
    ok = np.isfinite(rng_m) & (rng_m < 40.0)
    measured = rng_m[ok] + rng.normal(0.0, noise, ok.sum())
    return u[ok] * measured[:, None], theta[ok]


@pytest.fixture(scope="module")
def turn() -> tuple[MountPose, np.ndarray, np.ndarray]:
    true = MountPose(
        roll=math.radians(0.6), pitch=math.radians(-0.8), yaw=math.radians(0.4),
        offset=(0.025, -0.02, 0.015),
    )  # fmt: skip
    q, theta = synthetic_turn(true)
    return true, q, theta


def test_fit_finds_roll_pitch_and_the_offset_across_the_axis(turn) -> None:  # type: ignore[no-untyped-def]
    true, q, theta = turn
    start = MountPose(yaw=true.yaw, offset=(0.0, 0.0, true.offset[2]))
    fit = fit_mount(q, theta, start=start)
    p = fit.pose
    assert abs(math.degrees(p.roll - true.roll)) < 0.02
    assert abs(math.degrees(p.pitch - true.pitch)) < 0.02
    assert abs(p.offset[0] - true.offset[0]) < 0.003
    assert abs(p.offset[1] - true.offset[1]) < 0.003
    # the halves stood apart by centimetres and now lie within the range noise
    assert fit.median_before > 0.03
    assert fit.median_after < 0.01
    assert fit.median_after < fit.median_before / 5


def test_yaw_and_height_are_kept_not_guessed(turn) -> None:  # type: ignore[no-untyped-def]
    """Yaw turns both halves alike about the motor axis: the fit keeps the start's, and with a
    wrong one finds the same roll and pitch and the offset turned by the yaw error."""
    true, q, theta = turn
    start = MountPose(yaw=true.yaw + math.radians(1.0), offset=(0.0, 0.0, 0.1))
    fit = fit_mount(q, theta, start=start)
    p = fit.pose
    assert p.yaw == start.yaw and p.offset[2] == 0.1
    assert abs(math.degrees(p.roll - true.roll)) < 0.02
    assert abs(math.degrees(p.pitch - true.pitch)) < 0.02
    dyaw = start.yaw - true.yaw
    turned = np.array([[math.cos(dyaw), -math.sin(dyaw)], [math.sin(dyaw), math.cos(dyaw)]])
    expect = turned @ np.asarray(true.offset[:2])
    assert np.allclose(p.offset[:2], expect, atol=0.003)
    assert set(fit.not_observable) == {"yaw", "offset z"}


def test_separation_without_fitting_tells_a_good_mount_from_a_wrong_one(turn) -> None:  # type: ignore[no-untyped-def]
    true, q, theta = turn
    good, _ = half_separation(q, theta, true)
    wrong, _ = half_separation(q, theta, MountPose(yaw=true.yaw, offset=(0.0, 0.0, 0.0)))
    assert good < 0.005 < 0.03 < wrong


def test_halves_are_told_apart_by_the_sign_of_lidar_x() -> None:
    q = np.array([[1.0, 2.0, 0.0], [-1.0, 2.0, 0.0], [0.5, -3.0, 1.0]])
    assert spin_half(q).tolist() == [True, False, True]


def test_too_little_to_fit_is_refused_in_one_line() -> None:
    q = np.array([[1.0, 2.0, 0.0]] * 30, dtype=float)
    with pytest.raises(InputError, match="too few points in one half"):
        fit_mount(q, np.zeros(30))
    with pytest.raises(InputError, match="one motor angle"):
        fit_mount(np.zeros((5, 3)), np.zeros(4))
