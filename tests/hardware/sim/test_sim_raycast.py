"""The ray caster on hand-made boxes: nearest hit wins, normals face the beam, pruning is exact."""

from __future__ import annotations

import numpy as np

from hardware.sim.raycast import GROUND, MISS, Box, SceneObject, cast_rays
from hardware.sim.scene import yaw_rotation


def _wall(name: str, x0: float, x1: float, group: str = "g") -> Box:
    return Box(name, (x0, -1.0, 0.0), (x1, 1.0, 2.0), 0.5, group)


def _obj(*boxes: Box, yaw: float = 0.0, origin=(0.0, 0.0, 0.0)) -> SceneObject:
    return SceneObject("o", yaw_rotation(yaw), np.array(origin, dtype=float), boxes)


def test_nearest_of_two_walls_wins_and_normal_faces_the_ray() -> None:
    obj = _obj(_wall("far", 5.0, 5.1), _wall("near", 3.0, 3.1))
    o = np.array([[0.0, 0.0, 1.0], [10.0, 0.0, 1.0]])
    d = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    hits = cast_rays((obj,), o, d)
    np.testing.assert_allclose(hits.t, [3.0, 4.9])
    assert list(hits.surface) == [2, 1]  # box k is surface k + 1
    np.testing.assert_allclose(hits.normal, [[-1, 0, 0], [1, 0, 0]])


def test_ground_hit_sky_miss_and_wall_in_front_of_ground() -> None:
    obj = _obj(_wall("w", 3.0, 3.2))
    o = np.tile([0.0, 0.0, 1.5], (3, 1))
    d = np.array([[0.0, 0.6, -0.8], [0.0, 0.0, 1.0], [0.8, 0.0, -0.6]])
    hits = cast_rays((obj,), o, d, reflectivity_ground=0.25)
    assert hits.surface[0] == GROUND and np.isclose(hits.t[0], 1.5 / 0.8)
    assert hits.reflectivity[0] == 0.25
    assert hits.surface[1] == MISS and np.isinf(hits.t[1])
    # the third ray reaches the ground at x = 2 before the wall at x = 3
    assert hits.surface[2] == GROUND and np.isclose(hits.t[2], 2.5)


def test_rotated_object_matches_brute_force_over_random_rays() -> None:
    rng = np.random.default_rng(0)
    boxes = tuple(
        Box(f"b{i}", tuple(lo), tuple(lo + size), 0.4, f"g{i % 3}")
        for i, (lo, size) in enumerate(
            zip(rng.uniform([-3, -3, 0], [3, 3, 6], (12, 3)), rng.uniform(0.1, 1.5, (12, 3)),
                strict=True)
        )
    )  # fmt: skip
    obj = _obj(*boxes, yaw=0.7, origin=(1.0, 2.0, 0.0))
    n = 20000
    o = np.tile([0.0, -8.0, 6.0], (n, 1))
    d = rng.uniform([-3.0, -2.0, -1.0], [5.0, 6.0, 7.0], (n, 3)) - o  # towards the boxes
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    hits = cast_rays((obj,), o, d)
    # brute force: every ray against every box, no pruning
    ol, dl = obj.to_object(o), d @ obj.rotation
    best = np.where(d[:, 2] < 0, -o[:, 2] / np.where(d[:, 2] < 0, d[:, 2], -1), np.inf)
    for b in boxes:
        with np.errstate(divide="ignore", invalid="ignore"):
            a = (np.array(b.lo) - ol) / dl
            c = (np.array(b.hi) - ol) / dl
        t_in = np.minimum(a, c).max(axis=1)
        t_out = np.maximum(a, c).min(axis=1)
        ok = (t_out >= t_in) & (t_in > 0)
        best = np.where(ok & (t_in < best), t_in, best)
    np.testing.assert_allclose(hits.t, best)
    assert (hits.surface > GROUND).sum() > 1000  # the test does hit boxes
    cos = np.einsum("ij,ij->i", hits.normal, d)
    assert np.all(cos[hits.surface != MISS] < 0)  # normals face the incoming ray
