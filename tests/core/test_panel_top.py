"""The side face's top edge: the compartment's top read on the face itself, and a lasting step
in it where the walk ran on along a cab or a load flush with the panel."""

from __future__ import annotations

import numpy as np
import pytest

from core.lines import LineFit, LineModel
from core.method_config import MethodConfig
from core.panel import PanelFit
from core.panel_top import top_profile, top_step_at

TOP = 2.5


def _face(rng: np.random.Generator, x0: float, x1: float, top: float, n: int) -> np.ndarray:
    """An outer face on y = 0 from x0 to x1, its points uniform in height from 1.2 m to ``top``,
    with 1 cm of noise across the face and along it."""
    x = rng.uniform(x0, x1, n)
    return np.column_stack([x, rng.normal(0, 0.01, n), rng.uniform(1.2, top, n)])


def _side(pts: np.ndarray, end: float) -> PanelFit:
    line = LineModel(np.array([0.0, 0.0]), np.array([1.0, 0.0]))
    fit = LineFit(model=line, inliers=np.ones(len(pts), bool), n_inliers=len(pts), rms=0.01)
    side = PanelFit(line=line, fit=fit, n_band=len(pts), band_ab=pts[:, :2], band_z=pts[:, 2])
    side.end = end
    return side


@pytest.mark.parametrize("cab_top", [TOP + 0.1, TOP + 0.06, TOP - 0.06, TOP - 0.1])
def test_a_cab_flush_with_the_side_steps_its_top_edge(cab_top: float) -> None:
    rng = np.random.default_rng(int(cab_top * 100))
    m = MethodConfig()
    # the compartment's side 0..8 m, a 6 cm gap the walk bridged, the cab's side 8.06..10 m
    pts = np.vstack([_face(rng, 0, 8.0, TOP, 40000), _face(rng, 8.06, 10.0, cab_top, 10000)])
    side = _side(pts, end=10.0)
    profile = top_profile(side, np.zeros(2), 1.85)
    assert profile.top == pytest.approx(TOP, abs=0.02)
    found = top_step_at(profile, side.end, m)
    assert found is not None
    at, off = found
    assert at == pytest.approx(8.0, abs=0.5)
    assert off == pytest.approx(cab_top - TOP, abs=0.02)


def test_a_level_panel_with_posts_and_dust_above_it_has_no_step() -> None:
    rng = np.random.default_rng(5)
    m = MethodConfig()
    face = _face(rng, 0, 10.0, TOP, 50000)
    # tarp-bow posts every 1.5 m rising 0.4 m above the top, and airborne dust: sparse returns
    posts = np.column_stack(
        [
            np.repeat(np.arange(0.5, 10, 1.5), 40) + rng.normal(0, 0.01, 7 * 40),
            rng.normal(0, 0.01, 7 * 40),
            rng.uniform(TOP, TOP + 0.4, 7 * 40),
        ]
    )
    dust = np.column_stack(
        [rng.uniform(6, 10, 300), rng.normal(0, 0.01, 300), rng.uniform(TOP, TOP + 0.5, 300)]
    )
    side = _side(np.vstack([face, posts, dust]), end=10.0)
    profile = top_profile(side, np.zeros(2), 1.85)
    assert profile.top == pytest.approx(TOP, abs=0.02)
    assert top_step_at(profile, side.end, m) is None


def test_the_top_is_the_face_edge_not_a_high_quantile_of_its_heights() -> None:
    # a 1.3 m tall face: a 0.9 quantile of its heights lies 13 cm under its top, lower than a
    # cross wall's band (wall_band 4 cm) reaches, on a grain plateau capped 8 cm under the rim
    rng = np.random.default_rng(9)
    side = _side(_face(rng, 0, 9.0, TOP, 60000), end=9.0)
    profile = top_profile(side, np.zeros(2), 1.85)
    assert profile.top == pytest.approx(TOP, abs=0.02)
    assert float(np.quantile(side.band_z, 0.9)) < TOP - 0.1


def test_a_step_near_the_rear_or_in_the_last_cell_is_not_a_body_in_front() -> None:
    rng = np.random.default_rng(12)
    m = MethodConfig()
    # the panel's last half metre seen from above higher (the front panel's rim at the end)
    pts = np.vstack([_face(rng, 0, 8.5, TOP, 40000), _face(rng, 8.5, 9.0, TOP + 0.06, 3000)])
    side = _side(pts, end=9.0)
    assert top_step_at(top_profile(side, np.zeros(2), 1.85), side.end, m) is None


def test_a_bulged_panel_keeps_its_top_edge() -> None:
    rng = np.random.default_rng(17)
    m = MethodConfig()
    # a 10 m face bulging out of its line by up to 6 cm at its top over 3..10 m (the walk's
    # end stretch refit leaves the line on its straight part): only its lower part stays on
    # the line there, but the face's own top edge is level along it
    pts = _face(rng, 0, 10.0, TOP, 60000)
    x, zz = pts[:, 0], pts[:, 2]
    pts[:, 1] += 0.06 * np.clip((x - 3.0) / 2.0, 0, 1) * (zz - 1.2) / (TOP - 1.2)
    side = _side(pts, end=10.0)
    profile = top_profile(side, np.zeros(2), 1.85)
    assert np.isfinite(profile.edges).all()
    assert np.abs(profile.edges - TOP).max() < 0.03
    assert top_step_at(profile, side.end, m) is None
