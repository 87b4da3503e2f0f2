"""The physics of the simulated scan: occlusion, density against range, the VLP-16's beams and
timing, determinism, truth that agrees with the points, and slices that add up to the scan."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from core.errors import InputError
from hardware.sim import SimScan, make_scene, simulate_scan, stream_slices
from hardware.sim.lidar import LASER_RING, RING_ELEVATION_DEG, LidarModel
from hardware.sim.raycast import cast_rays
from hardware.sim.scene import LEGACY, Scene


def _truck_frame(sim: SimScan) -> np.ndarray:
    return sim.scene.truck.to_object(sim.scene.to_ground(sim.cloud.xyz))


def test_far_side_outer_face_is_hidden_and_near_one_is_seen(quiet_sim: SimScan) -> None:
    scene = quiet_sim.scene
    spec = scene.spec
    p = _truck_frame(quiet_sim)
    w2 = spec.width / 2.0
    band = (p[:, 1] > 0.1) & (p[:, 1] < spec.length - 0.1)
    band &= (p[:, 2] > spec.floor_height) & (p[:, 2] < spec.panel_top - 0.02)
    near = band & (np.abs(p[:, 0] + w2) < 0.004)  # side == "left": the scanned side is x = -w/2
    far_outer = band & (np.abs(p[:, 0] - w2) < 0.004)
    far_inner = band & (np.abs(p[:, 0] - (w2 - spec.panel_thickness)) < 0.004)
    assert near.sum() > 2000
    assert far_inner.sum() > 20  # seen from above, over the grain
    assert far_outer.sum() == 0


def test_rays_aimed_at_the_far_outer_face_stop_before_it(scene: Scene) -> None:
    spec = scene.spec
    y, z = np.meshgrid(np.linspace(0.3, spec.length - 0.3, 40),
                       np.linspace(spec.floor_height, spec.panel_top - 0.05, 10))  # fmt: skip
    face = np.column_stack([np.full(y.size, spec.width / 2.0), y.ravel(), z.ravel()])
    targets = scene.truck.to_ground(face)
    origin = scene.scanner_origin
    d = targets - origin
    dist = np.linalg.norm(d, axis=1)
    hits = cast_rays(scene.objects, np.tile(origin, (len(d), 1)), d / dist[:, None])
    assert np.all(hits.t < dist - 0.03)


def test_ground_density_falls_with_range(sim: SimScan) -> None:
    scene = sim.scene
    g = scene.to_ground(sim.cloud.xyz)
    away = np.sign(scene.parking[0, 0]) * g[:, 0] < 0  # the half-plane without the truck
    ground = away & (np.abs(g[:, 2]) < 0.1)
    r = np.hypot(g[ground, 0], g[ground, 1])
    edges = np.array([6.0, 10.0, 15.0, 25.0, 40.0, 60.0])
    counts = np.histogram(r, edges)[0]
    per_m2 = counts / (0.5 * math.pi * np.diff(edges**2))
    assert np.all(np.diff(per_m2) < 0)
    assert per_m2[-1] < 0.05 * per_m2[0]


def test_returns_are_plausible(sim: SimScan) -> None:
    cloud, meta = sim.cloud, sim.cloud.metadata
    lidar = LidarModel()
    assert meta["firings"] == pytest.approx(0.05 * lidar.n_firings, rel=0.01)
    assert 0.35 < len(cloud) / meta["firings"] < 0.6  # the upper half sees the sky
    r = np.linalg.norm(cloud.xyz, axis=1)
    assert r.min() >= 0.95 and r.max() <= 100.1
    assert set(np.unique(cloud.fields["ring"])) == set(range(16))
    inten = cloud.fields["intensity"]
    assert inten.min() >= 0 and inten.max() <= 255 and inten.std() > 3
    t = cloud.fields["time"]
    assert np.all(np.diff(t) >= 0) and t[0] >= 0 and t[-1] < lidar.duration


def test_vlp16_timing_gives_about_300k_firings_per_second_and_0_2_degree_steps() -> None:
    lidar = LidarModel()
    assert lidar.n_firings == 16 * int(40.0 / 55.296e-6)
    assert 280_000 < lidar.firings_per_second < 300_000
    step = math.degrees(lidar.spin_rate * lidar.sequence_s)
    assert step == pytest.approx(0.2, abs=0.002)
    assert lidar.motor_rate * lidar.duration == pytest.approx(2 * math.pi)


def test_each_ring_lies_at_its_elevation_in_the_lidar_frame(scene: Scene) -> None:
    slices = list(stream_slices(scene, density=0.02, seed=4))
    xyz = np.concatenate([s.xyz for s in slices]).astype(np.float64)
    ring = np.concatenate([s.ring for s in slices])
    keys = ("azimuth", "range", "motor_angle", "laser")
    info = {k: np.concatenate([s.info[k] for s in slices]) for k in keys}
    mount = slices[0].info["mount"]
    c, s = np.cos(info["motor_angle"]), np.sin(info["motor_angle"])
    unturned = np.column_stack([c * xyz[:, 0] + s * xyz[:, 1], -s * xyz[:, 0] + c * xyz[:, 1],
                                xyz[:, 2]])  # fmt: skip
    p = (unturned - mount.translation) @ mount.rotation
    rng = np.linalg.norm(p, axis=1)
    elev = np.degrees(np.arcsin(p[:, 2] / rng))
    np.testing.assert_allclose(elev, RING_ELEVATION_DEG[ring], atol=0.01)
    np.testing.assert_allclose(rng, info["range"], atol=2e-4)
    az = np.mod(np.arctan2(p[:, 0], p[:, 1]), 2 * np.pi)
    d_az = np.angle(np.exp(1j * (az - info["azimuth"])))
    assert np.abs(d_az).max() < 1e-4
    assert np.array_equal(LASER_RING[info["laser"]], ring)
    # ranges come in the VLP-16's 2 mm steps
    steps = info["range"] / 0.002
    assert np.abs(steps - np.round(steps)).max() < 1e-6


def test_same_seed_same_scan_other_seed_other_noise(scene: Scene, sim: SimScan) -> None:
    again = simulate_scan(scene, density=0.05, seed=11)
    assert np.array_equal(again.cloud.xyz, sim.cloud.xyz)
    for name in ("intensity", "ring", "time"):
        assert np.array_equal(again.cloud.fields[name], sim.cloud.fields[name])
    other = simulate_scan(scene, density=0.05, seed=12)
    assert len(other.cloud) == pytest.approx(len(sim.cloud), rel=0.02)
    assert not np.array_equal(other.cloud.fields["time"][:1000], sim.cloud.fields["time"][:1000])
    scene2 = make_scene("table1-1", 3, side="left", rear="near")
    assert np.array_equal(scene2.scanner_rotation, scene.scanner_rotation)


@pytest.mark.parametrize("slice_seconds", [0.1, 0.37])
def test_slices_concatenated_equal_the_whole_scan(
    scene: Scene, sim: SimScan, slice_seconds: float
) -> None:
    slices = list(stream_slices(scene, density=0.05, seed=11, slice_seconds=slice_seconds))
    assert len(slices) == math.ceil(40.0 / slice_seconds - 1e-9)
    assert [s.index for s in slices] == list(range(len(slices)))
    assert slices[-1].progress == 1.0
    for s in slices[1:]:
        assert s.t == pytest.approx(s.index * slice_seconds)
        if len(s):
            assert s.t <= s.time[0] < s.t + slice_seconds + 1e-6
    assert np.array_equal(np.concatenate([s.xyz for s in slices]), sim.cloud.xyz)
    assert np.array_equal(np.concatenate([s.ring for s in slices]), sim.cloud.fields["ring"])
    assert np.array_equal(np.concatenate([s.time for s in slices]), sim.cloud.fields["time"])
    firings = sum(s.info["firings"] for s in slices)
    assert firings == sim.cloud.metadata["firings"]


def test_density_keeps_a_uniform_fraction_of_firings_over_the_revolution(scene: Scene) -> None:
    slices = list(stream_slices(scene, density=0.1, seed=2, slice_seconds=4.0))
    per_slice = np.array([s.info["firings"] for s in slices])
    expected = 0.1 * LidarModel().n_firings / 10
    assert np.all(np.abs(per_slice / expected - 1.0) < 0.02)


def test_truth_corners_lie_on_the_outer_walls(quiet_sim: SimScan) -> None:
    scene, truth = quiet_sim.scene, quiet_sim.truth
    c = truth.corners
    assert np.allclose(c[3], c[1] + c[2] - c[0])
    assert np.linalg.norm(c[2] - c[0]) == pytest.approx(truth.length)
    assert np.linalg.norm(c[1] - c[0]) == pytest.approx(truth.width)
    assert np.array_equal(truth.outline, c[[0, 1, 3, 2]])
    # the boxes' outer faces pass through the corners (truck frame)
    local = scene.truck.to_object(scene.to_ground(c))
    boxes = {b.label: b for b in scene.truck.boxes}
    assert local[0, 0] == pytest.approx(boxes["side-left"].lo[0])
    assert local[1, 0] == pytest.approx(boxes["side-right"].hi[0])
    assert local[0, 1] == pytest.approx(boxes["side-left"].lo[1])
    assert local[2, 1] == pytest.approx(boxes["side-left"].hi[1])
    # and the scanned points of the near side's outer face stand on the line c1 -> c3
    g = scene.to_ground(quiet_sim.cloud.xyz)
    cg = scene.to_ground(c)
    u = (cg[2] - cg[0]) / np.linalg.norm(cg[2] - cg[0])
    n = np.array([u[1], -u[0], 0.0])
    n *= np.sign(np.dot(n, cg[0] - cg[1]))  # outward, away from the far side
    off = (g - cg[0]) @ n
    along = (g - cg[0]) @ u
    wall = (off > -0.02) & (off < 0.1) & (along > 0.2) & (along < truth.length - 0.2)
    wall &= (g[:, 2] > scene.spec.floor_height) & (g[:, 2] < scene.spec.panel_top - 0.02)
    assert wall.sum() > 1000
    assert np.abs(off[wall]).max() < 0.005
    # nothing of the compartment stands outside its outline
    local_pts = scene.truck.to_object(g)
    inside = (local_pts[:, 1] > 0.0) & (local_pts[:, 1] < truth.length)
    inside &= local_pts[:, 2] > scene.spec.floor_height
    assert np.abs(local_pts[inside, 0]).max() <= truth.width / 2 + 0.005


def test_ground_truth_plane_fits_the_ground_points(sim: SimScan) -> None:
    truth = sim.truth
    d = sim.cloud.xyz @ truth.ground_normal + truth.ground_offset
    near = np.abs(d) < 0.1
    r = np.linalg.norm(sim.cloud.xyz[:, :2], axis=1)
    pts = sim.cloud.xyz[near & (r < 12)].astype(np.float64)
    centred = pts - pts.mean(axis=0)
    normal = np.linalg.svd(centred, full_matrices=False)[2][-1]
    angle = math.degrees(math.acos(abs(float(normal @ truth.ground_normal))))
    assert angle < 0.05
    noise = sim.scene.lidar.range_noise
    assert 0.5 * noise < np.std(d[near & (r < 12)]) < 1.5 * noise


def test_hard_cases_show_in_the_scan() -> None:
    scene = make_scene("table1-6", 4, hard=["person", "dust", "tarp-bows"], side="right", **LEGACY)
    sim = simulate_scan(scene, density=0.05)
    g = scene.to_ground(sim.cloud.xyz)
    person = scene.objects[1]
    lp = person.to_object(g)
    on_person = np.all((lp > person.lo.min(axis=0) - 0.05) & (lp < person.hi.max(axis=0) + 0.05),
                       axis=1)  # fmt: skip
    assert on_person.sum() > 50
    t = scene.truck.to_object(g)
    w2 = scene.spec.width / 2
    above = (t[:, 2] > scene.spec.panel_top + 0.2) & (np.abs(t[:, 0]) < w2)
    above &= (t[:, 1] > 0) & (t[:, 1] < scene.spec.length)
    assert above.sum() > 100  # the bows
    lo, hi = scene.dust.lo, scene.dust.hi
    in_air = np.all((g > lo) & (g < hi), axis=1) & (g[:, 2] > 0.2)
    outside = np.abs(t[:, 0]) > w2 + 0.5
    assert (in_air & outside).sum() > 20
    assert np.median(sim.cloud.fields["intensity"][in_air & outside]) < 10


def test_mount_of_the_scene_is_used_for_points(scene: Scene) -> None:
    from hardware.mount import LidarMount

    mount = LidarMount(offset=(0.1, 0.0, 0.0), roll=0.01)
    other = dataclasses.replace(scene, mount=mount)
    s = next(iter(stream_slices(other, density=0.1, seed=1)))
    assert s.info["mount"] is mount


@pytest.mark.parametrize("density", [0.0, -0.1, 1.5, float("nan")])
def test_bad_density_is_an_input_error(scene: Scene, density: float) -> None:
    with pytest.raises(InputError, match="density"):
        simulate_scan(scene, density=density)
    with pytest.raises(InputError, match="density"):
        stream_slices(scene, density=density)


def test_beam_footprint_blooms_the_panel_top_edge(scene: Scene, quiet_sim: SimScan) -> None:
    """A 3 x 1.5 mrad beam returns from anywhere in its footprint: points float just above the
    near panel's top edge, which a pencil beam never gives."""
    lidar = dataclasses.replace(scene.lidar, range_noise=0.0)
    wide = simulate_scan(dataclasses.replace(scene, lidar=lidar), density=0.1, seed=11)
    spec = scene.spec
    counts = []
    for sim in (quiet_sim, wide):
        p = _truck_frame(sim)
        band = (np.abs(p[:, 0] + spec.width / 2) < 0.06) & (p[:, 1] > 0.5)
        band &= p[:, 1] < spec.length - 0.5
        counts.append(int((band & (p[:, 2] > spec.panel_top + 0.004)
                           & (p[:, 2] < spec.panel_top + 0.1)).sum()))  # fmt: skip
    assert counts[0] == 0 and counts[1] > 5


def test_rays_follow_the_true_mount_and_points_the_assumed_one(scene: Scene) -> None:
    """A LiDAR that sits off where the assembly assumes: the LiDAR sees the same returns (its
    own frame), the cloud differs by exactly the assembly's view of them."""
    from hardware.mount import LidarMount, lidar_to_scanner
    from hardware.sim.scan import simulate_lidar_turn

    true = LidarMount(offset=(0.02, -0.01, 0.0), roll=0.008, pitch=-0.01, yaw=0.004)
    assumed = LidarMount()
    honest = dataclasses.replace(scene, mount=true)
    off = dataclasses.replace(scene, mount=true, assumed_mount=assumed)
    assert off.assembly_mount is assumed and honest.assembly_mount is true
    q, theta = simulate_lidar_turn(off, density=0.01)
    a = simulate_scan(honest, density=0.01).cloud.xyz
    b = simulate_scan(off, density=0.01).cloud.xyz
    assert len(q) == len(a) == len(b)
    assert np.allclose(lidar_to_scanner(q, theta, true), a, atol=1e-4)
    assert np.allclose(lidar_to_scanner(q, theta, assumed), b, atol=1e-4)
    assert np.abs(a - b).max() > 0.05  # a 0.6 degree error is centimetres at range
