"""Low-density simulated scans shared by the simulator tests (each costs well under a second)."""

from __future__ import annotations

import dataclasses

import pytest

from hardware.sim import SimScan, make_scene, simulate_scan
from hardware.sim.scene import LEGACY, Scene

DENSITY = 0.05


@pytest.fixture(scope="session")
def scene() -> Scene:
    # pinned to the flat load and the old parking: these tests are about the scan, not the load
    return make_scene("table1-1", 3, side="left", rear="near", **LEGACY)


@pytest.fixture(scope="session")
def sim(scene: Scene) -> SimScan:
    return simulate_scan(scene, density=DENSITY, seed=11)


@pytest.fixture(scope="session")
def quiet_sim(scene: Scene) -> SimScan:
    """The scene scanned by a noise-free, pencil-beam LiDAR: surfaces are exact, so faces can be
    told apart."""
    lidar = dataclasses.replace(scene.lidar, range_noise=0.0, divergence_h=0.0, divergence_v=0.0)
    quiet = dataclasses.replace(scene, lidar=lidar)
    return simulate_scan(quiet, density=0.1, seed=11)
