"""The LiDAR model's pieces: firing geometry against the mount model, per-firing random draws."""

from __future__ import annotations

import math

import numpy as np

from hardware.mount import lidar_to_scanner
from hardware.sim import counter_rng as crng
from hardware.sim.lidar import VLP16_ELEVATION_DEG, LidarModel, downward_beams, fire
from hardware.sim.scan import _kept_firings
from hardware.sim.scene import SIM_MOUNT


def test_firing_angles_match_the_direct_formulas() -> None:
    lidar = LidarModel(azimuth0=1.0, motor0=2.5)
    index = np.sort(np.random.default_rng(0).choice(lidar.n_firings, 5000, replace=False))
    f = fire(lidar, index)
    t = f.time(lidar)
    np.testing.assert_allclose(f.sin_az, np.sin(1.0 + lidar.spin_rate * t), atol=1e-9)
    np.testing.assert_allclose(f.cos_az, np.cos(1.0 + lidar.spin_rate * t), atol=1e-9)
    np.testing.assert_allclose(f.sin_motor, np.sin(2.5 + lidar.motor_rate * t), atol=1e-12)
    np.testing.assert_allclose(np.sin(f.azimuth(lidar)), f.sin_az, atol=1e-9)
    d = f.dir_lidar()
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0)
    np.testing.assert_allclose(np.degrees(np.arcsin(d[:, 2])), VLP16_ELEVATION_DEG[f.laser])


def test_beams_follow_the_shared_mount_model() -> None:
    lidar = LidarModel(azimuth0=0.3, motor0=1.0)
    f = fire(lidar, np.arange(0, 200_000, 7))
    rot = np.linalg.qr(np.random.default_rng(1).normal(size=(3, 3)))[0]
    rot *= np.sign(np.linalg.det(rot))
    origin = np.array([0.5, -1.0, 5.0])
    beams = downward_beams(f, SIM_MOUNT, rot, origin)
    sub = f.take(beams.sel)
    motor = sub.motor_angle(lidar)
    start = lidar_to_scanner(np.zeros((len(beams.sel), 3)), motor, SIM_MOUNT)
    end = lidar_to_scanner(sub.dir_lidar(), motor, SIM_MOUNT)
    np.testing.assert_allclose(beams.origin, start @ rot.T + origin, atol=1e-9)
    np.testing.assert_allclose(beams.direction, (end - start) @ rot.T, atol=1e-9)
    assert np.all(beams.direction[:, 2] < 0)
    # about half the beams point down
    assert 0.4 < len(beams.sel) / len(f.index) < 0.6


def test_per_firing_draws_are_uniform_independent_and_repeatable() -> None:
    idx = np.arange(200_000)
    u = crng.uniform(5, crng.KEEP, idx)
    assert abs(u.mean() - 0.5) < 0.005 and abs(u.var() - 1 / 12) < 0.002
    assert np.array_equal(u, crng.uniform(5, crng.KEEP, idx))
    v = crng.uniform(6, crng.KEEP, idx)
    w = crng.uniform(5, crng.DETECT, idx)
    assert abs(np.corrcoef(u, v)[0, 1]) < 0.01 and abs(np.corrcoef(u, w)[0, 1]) < 0.01
    assert abs(np.corrcoef(u[:-1], u[1:])[0, 1]) < 0.01
    g1, g2 = crng.normal_pair(5, crng.SPREAD, idx)
    assert abs(g1.std() - 1) < 0.01 and abs(g2.mean()) < 0.01
    assert abs(np.corrcoef(g1, g2)[0, 1]) < 0.01
    assert abs(crng.normal(5, crng.NOISE, idx).std() - 1) < 0.01


def test_density_cuts_nest_and_are_uniform_in_time() -> None:
    lidar = LidarModel()
    n_seq = lidar.n_sequences
    low = _kept_firings(0, n_seq, 0.1, 3)
    high = _kept_firings(0, n_seq, 0.2, 3)
    assert np.isin(low, high).all()
    assert math.isclose(len(low) / lidar.n_firings, 0.1, rel_tol=0.01)
    per_second = np.bincount((low // 16 * lidar.sequence_s).astype(int))
    assert per_second.std() / per_second.mean() < 0.02
