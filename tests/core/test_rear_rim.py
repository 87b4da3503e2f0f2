"""A rear seen edge-on or from inside, on constructed data: its top rim seen from above places
the outer face wherever the rear line was found (inner face, the rim itself, the grain's edge)
and whatever the load; a heap at rim height is no rim; a line off square is fitted again on the
rim. The bench's random seed 7125 came out 5.2 cm long at the rear with ok: the line sat on the
rim's outer edge and was moved out by the thickness as if it were on the inner face."""

from __future__ import annotations

import numpy as np
import pytest

from core.lines import LineFit, LineModel
from core.locate import locate
from core.panel import PanelFit
from core.rear_rim import (
    RIM_REACH,
    off_square,
    outer_face_from_rim,
    panel_strip_coverage,
    rear_rim,
    rim_reach,
)
from core.site import MethodConfig

TOP = 2.4
WIDTH = 2.2
SCANNER = np.array([0.1, 5.3, 5.2])  # just past the rear's inner face, beside the truck


def _ray_noise(xyz: np.ndarray, sigma: float, rng: np.random.Generator) -> np.ndarray:
    ray = xyz - SCANNER
    ray /= np.linalg.norm(ray, axis=1)[:, None]
    return xyz + rng.normal(0, sigma, (len(xyz), 1)) * ray


def _grain(load: str, n: int, thickness: float, rng: np.random.Generator) -> np.ndarray:
    a = rng.uniform(thickness, 1.5, n)
    b = rng.uniform(-WIDTH + thickness, -thickness, n)
    if load == "flat":
        h = np.full(n, 1.8)
    elif load == "heaps":  # a cone whose foot reaches the rear panel
        h = 2.2 - 0.45 * np.hypot(a - 0.6, b + 1.1)
    elif load == "above-rim":  # under the rim at the panel, over it 0.4 m inside
        h = np.minimum(TOP - 0.12 + 0.3 * (a - thickness), TOP + 0.25)
    else:  # against-rim: heaped against the rear panel's inner face up to its top
        h = TOP + 0.05 - 0.25 * np.hypot(a - thickness, (b + 1.1) / 3)
    return np.column_stack([a, b, np.maximum(h, 1.0)])


def rear_scene(load: str, thickness: float = 0.06, seed: int = 1, rim: bool = True) -> np.ndarray:
    """A rear panel across y from 0 to -WIDTH, its outer face on x = 0, the compartment at x > 0,
    the side panel on y = 0 (the scanner at +y); the rim from above, the inner face's top and
    the grain, each point with range noise along its ray."""
    rng = np.random.default_rng(seed)
    parts = [_grain(load, 12_000, thickness, rng)]
    if rim:
        n = 900
        parts.append(
            np.column_stack(
                [
                    rng.uniform(0, thickness, n),
                    rng.uniform(-WIDTH, 0, n),
                    rng.normal(TOP, 0.004, n),
                ]
            )
        )
        k = 300  # the inner face, to grazing rays
        parts.append(
            np.column_stack(
                [np.full(k, thickness), rng.uniform(-WIDTH, 0, k), rng.uniform(TOP - 0.3, TOP, k)]
            )
        )
    n = 4000  # the side panel's rim and face
    parts.append(
        np.column_stack([rng.uniform(0, 3, n), rng.uniform(-thickness, 0, n), np.full(n, TOP)])
    )
    parts.append(np.column_stack([rng.uniform(0, 3, n), np.zeros(n), rng.uniform(0.8, TOP, n)]))
    return _ray_noise(np.vstack(parts), 0.02, rng)


def _panel(pts: np.ndarray, line: LineModel, end: float) -> PanelFit:
    fit = LineFit(model=line, inliers=np.ones(len(pts), bool), n_inliers=len(pts), rms=0.01)
    panel = PanelFit(line=line, fit=fit, n_band=len(pts), band_ab=pts[:, :2], band_z=pts[:, 2])
    panel.end, panel.height = end, TOP
    panel.info["rim_height"] = TOP
    return panel


def _side(pts: np.ndarray) -> PanelFit:
    return _panel(pts, LineModel(np.zeros(2), np.array([1.0, 0.0])), 10.0)


@pytest.mark.parametrize("load", ["flat", "heaps", "above-rim"])
@pytest.mark.parametrize("line_at", [0.0, 0.03, 0.06, 0.2])  # outer face, rim, inner face, grain
def test_the_rim_from_above_places_the_outer_face_wherever_the_line_sat(
    load: str, line_at: float
) -> None:
    pts = rear_scene(load)
    m = MethodConfig()
    c1 = np.array([line_at, 0.0])
    found = rear_rim(
        pts[:, :2], pts[:, 2], _side(pts), c1, np.array([0.0, -1.0]), WIDTH, SCANNER, TOP, 0.06, m
    )
    assert found is not None
    assert found.outer == pytest.approx(line_at, abs=0.01)
    assert found.seen()


@pytest.mark.parametrize("load", ["heaps", "above-rim", "against-rim"])
def test_grain_at_rim_height_without_a_rim_is_no_rim(load: str) -> None:
    pts = rear_scene(load, rim=False)  # a dark rear: no returns from its rim
    m = MethodConfig()
    c1 = np.array([0.06, 0.0])
    side = _side(pts)
    found = rear_rim(
        pts[:, :2], pts[:, 2], side, c1, np.array([0.0, -1.0]), WIDTH, SCANNER, TOP, 0.06, m
    )
    assert found is None or not found.seen()
    rear = _panel(pts, LineModel(c1, np.array([0.0, -1.0])), WIDTH)
    c2 = c1 + WIDTH * np.array([0.0, -1.0])
    ab, z = pts[:, :2], pts[:, 2]
    shift = outer_face_from_rim(
        side, rear, c1, c2, ab, z, SCANNER, 0.06, m, np.random.default_rng(0)
    )
    assert shift is None  # the line stays where it was found, and moves out by the thickness


@pytest.mark.parametrize("load", ["flat", "heaps", "above-rim"])
def test_a_line_on_the_grain_off_square_gives_way_to_the_rim(load: str) -> None:
    pts = rear_scene(load)
    m = MethodConfig()
    turn = np.radians(4.5)  # the grain's edge at the panel top, 0.2 m inside, 4.5 deg off
    c1 = np.array([0.2, 0.0])
    line = LineModel(c1, np.array([np.sin(turn), -np.cos(turn)]))
    side, rear = _side(pts), _panel(pts, line, WIDTH)
    c2 = line.at(WIDTH, origin=c1)
    ab, z = pts[:, :2], pts[:, 2]
    assert off_square(side.line, rear.line) > m.max_corner_angle_error
    shift = outer_face_from_rim(
        side, rear, c1, c2, ab, z, SCANNER, 0.06, m, np.random.default_rng(0)
    )
    assert shift is not None
    assert c1[0] - shift == pytest.approx(0.0, abs=0.01)  # c1 on the outer face
    assert off_square(side.line, rear.line) < 0.5
    assert rear.info["rim_line"] < 0.5


def test_grain_heaped_against_the_rim_leaves_the_line_where_it_was() -> None:
    # the rim's strip runs on into grain at its height: no strip to read, the line is not moved
    pts = rear_scene("against-rim")
    m = MethodConfig()
    c1 = np.array([0.06, 0.0])
    side = _side(pts)
    found = rear_rim(
        pts[:, :2], pts[:, 2], side, c1, np.array([0.0, -1.0]), WIDTH, SCANNER, TOP, 0.06, m
    )
    assert found is not None and not found.seen()


@pytest.mark.parametrize("load", ["flat", "heaps", "above-rim"])
def test_a_rim_that_runs_on_to_the_far_side_reaches_it_and_one_that_stops_does_not(
    load: str,
) -> None:
    # seed 7145: the rear walk ended 1.66 m across a 2.26 m rear, where its rim seen from
    # inside thinned out; the rim runs on, sparse, to the far side's face
    pts = rear_scene(load)
    far = pts[:, 1] < -1.4
    thin = np.random.default_rng(5).random(len(pts)) < 0.25
    pts = pts[~far | thin]  # the rim (and all else) four times sparser past 1.4 m
    m = MethodConfig()
    side = _side(pts)
    ab, z = pts[:, :2], pts[:, 2]
    inward = np.array([0.0, -1.0])
    args = (SCANNER, TOP, 0.06, m)
    assert rim_reach(ab, z, side, np.zeros(2), inward, (1.46, 2.0), *args) >= RIM_REACH
    cut = ~((pts[:, 0] < 0.07) & (pts[:, 1] < -1.5) & (np.abs(pts[:, 2] - TOP) < 0.05))
    ab, z = pts[cut, :2], pts[cut, 2]  # no rim past 1.5 m: the rear ends there
    assert rim_reach(ab, z, side, np.zeros(2), inward, (1.46, 2.0), *args) < RIM_REACH


@pytest.mark.parametrize("load", ["flat", "heaps", "empty"])
def test_a_rear_seen_from_inside_is_covered_by_its_rim_and_inner_face_unless_hidden(
    load: str,
) -> None:
    # seed 7116 (empty): the rear line on its outer face held 54 points, "38% visible"
    pts = rear_scene("flat" if load == "empty" else load)
    if load == "empty":
        pts = pts[(pts[:, 2] > 2.0) | (pts[:, 0] < 0.1)]
    m = MethodConfig()
    line = LineModel(np.zeros(2), np.array([0.0, -1.0]))  # normal +x: out of the truck
    outer = np.abs(pts[:, 0]) < 0.005
    rear = _panel(pts[outer], line, WIDTH)  # its band: the few points on the outer face
    ab, z = pts[:, :2], pts[:, 2]
    seen = panel_strip_coverage(rear, ab, z, np.zeros(2), TOP, 0.06, m)
    assert seen > 0.9
    hidden = ~((pts[:, 1] < -0.6) & (pts[:, 1] > -2.0) & (pts[:, 0] < 0.1))  # 1.4 of 2.2 m
    part = panel_strip_coverage(rear, ab[hidden], z[hidden], np.zeros(2), TOP, 0.06, m)
    assert part < m.min_coverage


def _scan_near(load: str, stop: float, side: str):
    sim = pytest.importorskip("hardware.sim")
    from hardware.sim.parking import ParkingChoice

    scene = sim.make_scene(
        "random",
        11,
        side=side,
        rear="near",
        load=load,
        dark=False,
        parking=ParkingChoice(stop=stop),
    )
    scan = sim.simulate_scan(scene, density=0.3, seed=11)
    result = locate(scan.cloud, scan.site)
    err = None
    if result.overlay.get("corners") is not None:
        truth = result.levelling.to_site(scan.truth.corners)[:, :2]
        err = np.linalg.norm(result.overlay["corners"] - truth, axis=1)
    return result, err


@pytest.mark.parametrize(
    ("stop", "side"),
    [
        (0.08, "left"),  # was ok with the far rear corner 8.3 cm off: the line 2 deg off
        (0.08, "right"),  # was refused, the rear line 4 deg off square
        (-0.1, "left"),  # was refused, the rear walk ended 0.5 m short of the far side
    ],
)
def test_a_rear_stopped_at_the_scanner_is_found_by_its_rim(stop: float, side: str) -> None:
    result, err = _scan_near("heaps", stop, side)
    assert result.ok, result.error
    assert err is not None and err.max() < 0.05, err


@pytest.mark.parametrize("load", ["flat", "above-rim", "part"])
def test_a_rear_stopped_at_the_scanner_is_right_or_refused_whatever_the_load(load: str) -> None:
    result, err = _scan_near(load, 0.08, "left")
    if result.ok:
        assert err is not None and err.max() < 0.05, err
