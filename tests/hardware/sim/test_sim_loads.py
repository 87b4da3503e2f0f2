"""Loads as they come to a depot: heaps at the grain's angle of repose below the rim (above it
only when heaped so), part loads, empty compartments, dark panels; and the exact ray casting of
the heaps' slanted faces."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hardware.sim import make_scene, simulate_scan
from hardware.sim.loads import LOAD_KINDS, REPOSE_DEG, grain_height
from hardware.sim.raycast import GROUND, SceneObject, cast_rays
from hardware.sim.scene import Scene
from hardware.sim.solids import Solid
from hardware.station import CHOICES


def _interior_grid(scene: Scene, n: int = 120) -> tuple[np.ndarray, np.ndarray]:
    spec = scene.spec
    w2, t = spec.width / 2.0, spec.panel_thickness
    x, y = np.meshgrid(np.linspace(-w2 + t, w2 - t, n), np.linspace(t, spec.length - t, 4 * n))
    return x.ravel(), y.ravel()


@pytest.mark.parametrize("kind", ["heaps", "part", "flat"])
def test_the_grain_stays_below_the_rim_unless_heaped_above_it(kind: str) -> None:
    for seed in range(12):
        scene = make_scene("random", seed, load=kind)
        z = grain_height(scene.spec, scene.load, *_interior_grid(scene))
        assert z.max() < scene.spec.panel_top
        assert z.min() >= scene.spec.floor_height


def test_a_load_heaped_above_the_rim_rises_over_it_but_never_over_the_walls() -> None:
    for seed in range(12):
        scene = make_scene("random", seed, load="above-rim")
        spec = scene.spec
        x, y = _interior_grid(scene)
        z = grain_height(spec, scene.load, x, y)
        assert z.max() > spec.panel_top + 0.05
        w2, t = spec.width / 2.0, spec.panel_thickness
        at_wall = (np.abs(x) > w2 - t - 1e-9) | (y < t + 1e-9) | (y > spec.length - t - 1e-9)
        assert at_wall.any() and z[at_wall].max() <= spec.panel_top + 1e-6


def test_heaps_stand_at_the_angle_of_repose_over_a_base_at_30_to_70_percent() -> None:
    seen = set()
    lo, hi = (math.tan(math.radians(a)) for a in REPOSE_DEG)
    for seed in range(16):
        scene = make_scene("random", seed, load="heaps")
        load, spec = scene.load, scene.spec
        assert 1 <= len(load.heaps) <= 3
        frac = (load.base - spec.floor_height) / spec.panel_height
        assert 0.3 - 1e-9 <= frac <= 0.7 + 1e-9
        assert load.cap < spec.panel_top
        seen |= {"ridge" if h.y1 > h.y0 else "cone" for h in load.heaps}
        assert all(REPOSE_DEG[0] <= h.repose_deg <= REPOSE_DEG[1] for h in load.heaps)
        # on the flanks (above the base, below the cap) the surface slopes at the angle of repose
        step = 0.01
        x, y = _interior_grid(scene, 100)
        z = grain_height(spec, load, x, y)
        gx = grain_height(spec, load, x + step, y) - grain_height(spec, load, x - step, y)
        gy = grain_height(spec, load, x, y + step) - grain_height(spec, load, x, y - step)
        slope = np.hypot(gx, gy) / (2 * step)
        flank = (z > load.base + 0.03) & (z < load.cap - 0.03) & np.isfinite(slope)
        assert flank.sum() > 50
        within = (slope[flank] > lo - 0.01) & (slope[flank] < hi + 0.01)
        assert within.mean() > 0.95
    assert seen == {"cone", "ridge"}


def test_part_loads_leave_part_of_the_floor_bare_and_empty_ones_all_of_it() -> None:
    for seed in range(8):
        part = make_scene("random", seed, load="part")
        x, y = _interior_grid(part)
        z = grain_height(part.spec, part.load, x, y)
        bare = np.mean(z <= part.spec.floor_height + 1e-9)
        assert 0.05 < bare < 0.8
        empty = make_scene("random", seed, load="empty")
        assert not empty.truck.solids
        assert not [b for b in empty.truck.boxes if b.label.startswith("grain")]


def test_loads_are_drawn_for_every_truck_and_repeat_for_a_seed() -> None:
    kinds = {make_scene("random", s).load.kind for s in range(40)}
    assert kinds == set(LOAD_KINDS)
    a, b = make_scene("table1-3", 9), make_scene("table1-3", 9)
    assert a.load == b.load and a.parked == b.parked
    assert CHOICES[("sim", "load")] == ("", *LOAD_KINDS)


def test_forcing_the_load_keeps_the_station_as_drawn() -> None:
    a, b = make_scene("table1-2", 4), make_scene("table1-2", 4, load="empty", dark=True)
    assert np.array_equal(a.scanner_rotation, b.scanner_rotation)
    assert np.array_equal(a.truck.origin, b.truck.origin) and a.parked == b.parked
    assert b.load.kind == "empty" and b.load.dark


def test_heaps_are_ray_cast_exactly() -> None:
    """Noise-free pencil beams: every return from the grain lies on the analytic surface."""
    scene = make_scene("random", 2, load="heaps", side="left")
    lidar = dataclasses.replace(scene.lidar, range_noise=0.0, divergence_h=0.0, divergence_v=0.0)
    sim = simulate_scan(dataclasses.replace(scene, lidar=lidar), density=0.05, seed=3)
    local = scene.truck.to_object(scene.to_ground(sim.cloud.xyz))
    spec = scene.spec
    w2, t = spec.width / 2.0, spec.panel_thickness
    inside = (np.abs(local[:, 0]) < w2 - t - 0.01) & (local[:, 1] > t + 0.01)
    inside &= (local[:, 1] < spec.length - t - 0.01) & (local[:, 2] > spec.floor_height + 0.01)
    assert inside.sum() > 200
    z = grain_height(spec, scene.load, local[inside, 0], local[inside, 1])
    assert np.abs(local[inside, 2] - z).max() < 0.002  # float32 points, 2 mm range steps


def test_a_cone_is_hit_at_its_surface_with_its_normal() -> None:
    k = math.tan(math.radians(26.0))
    cone = Solid("c", (-5.0, -5.0, 0.0), (5.0, 5.0, 3.0), 0.35, "g", apex=(0.0, 0.0, 2.0), slope=k)
    obj = SceneObject("o", np.eye(3), np.zeros(3), (), (cone,))
    origins = np.array([[0.5, 0.0, 10.0], [0.0, 0.0, 10.0], [4.5, 0.0, 10.0], [-20.0, 0.0, 1.0]])
    dirs = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, -1.0], [0.0, 0.0, -1.0], [1.0, 0.0, -0.01]])
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    hits = cast_rays((obj,), origins, dirs)
    assert hits.t[0] == pytest.approx(10.0 - (2.0 - 0.5 * k))
    assert hits.t[1] == pytest.approx(8.0)
    assert hits.surface[2] == GROUND and hits.t[2] == pytest.approx(10.0)  # cone below z = 0
    assert list(hits.surface[[0, 1, 3]]) == [1, 1, 1]
    p = origins[3] + hits.t[3] * dirs[3]  # a shallow ray: on the cone's far flank
    assert p[2] == pytest.approx(2.0 - k * math.hypot(p[0], p[1]), abs=1e-9)
    n = hits.normal[0]
    assert n == pytest.approx(np.array([k, 0.0, 1.0]) / math.hypot(k, 1.0))


def test_a_dark_panel_returns_fewer_points() -> None:
    seed = next(
        s for s in range(50)
        if any(d.panel == "side-left" for d in make_scene("table1-1", s, dark=True).load.dark)
    )  # fmt: skip
    ys = {}
    for dark in (False, True):
        scene = make_scene("table1-1", seed, side="left", load="flat", dark=dark)
        sim = simulate_scan(scene, density=0.1, seed=5)
        local = scene.truck.to_object(scene.to_ground(sim.cloud.xyz))
        spec = scene.spec
        on_side = np.abs(local[:, 0] + spec.width / 2) < 0.03
        on_side &= local[:, 2] > spec.floor_height
        ys[dark] = local[on_side, 1]
    spans = [d for d in scene.load.dark if d.panel == "side-left"]
    for d in spans:
        a, b = d.y0 + 0.1, d.y1 - 0.1
        plain = np.count_nonzero((ys[False] > a) & (ys[False] < b))
        dark = np.count_nonzero((ys[True] > a) & (ys[True] < b))
        assert plain > 100 and dark < (d.returns + 0.1) * plain


@pytest.mark.parametrize("kind", ["heaps", "above-rim", "empty", "part"])
def test_a_tarp_roll_and_a_person_rest_on_the_drawn_load(kind: str) -> None:
    # on the load's highest point under them: neither buried in a heap nor floating over it
    for seed in range(6):
        scene = make_scene("random", seed, load=kind, hard=("tarp-roll", "person-on-load"))
        truck = next(o for o in scene.objects if o.name == "truck")
        for label in ("tarp-roll", "load-person-legs"):
            box = next(b for b in truck.boxes if b.label == label)
            x, y = np.meshgrid(
                np.linspace(box.lo[0], box.hi[0], 9), np.linspace(box.lo[1], box.hi[1], 9)
            )
            under = grain_height(scene.spec, scene.load, x, y)
            assert box.lo[2] == pytest.approx(under.max(), abs=0.02), (kind, seed, label)
