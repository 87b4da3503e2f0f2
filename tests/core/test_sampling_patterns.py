"""Every sampling pattern and setting: inside the shrunk outline, reproducible from the seed,
spread as the pattern says; and the site file's [sampling] read strictly (bad settings name
their key and line)."""

from __future__ import annotations

import numpy as np
import pytest

from core.errors import SiteError
from core.sampling import draw_sampling_points, shrink_parallelogram
from core.sampling_config import CountStep, SamplingConfig
from core.sampling_patterns import pattern_layout, strata
from core.site import parse_site, render_site

BASE = """[ground]
patch = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
[roi]
corners = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
"""
C1, C2, C3 = np.array([0.0, 0.0]), np.array([2.4, 0.2]), np.array([-0.3, 12.0])


def _zone_fractions(points: np.ndarray, margin: float = 0.2) -> np.ndarray:
    origin, eu, ev = shrink_parallelogram(C1, C2, C3, margin)
    return np.linalg.solve(np.column_stack([ev, eu]), (points - origin).T).T  # (l, w)


def _points(cfg: SamplingConfig, seed: int = 5) -> np.ndarray:
    origin, eu, ev = shrink_parallelogram(C1, C2, C3, cfg.margin)
    layout = pattern_layout(
        cfg, float(np.linalg.norm(ev)), float(np.linalg.norm(eu)), cfg.count_for(12.0),
        np.random.default_rng(seed),
    )  # fmt: skip
    first = layout.candidates[:, 0]
    return origin + first[:, 1:2] * eu + first[:, 0:1] * ev


@pytest.mark.parametrize(
    "cfg",
    [
        SamplingConfig(pattern="random", count=7),
        SamplingConfig(pattern="stratified", count=7),
        SamplingConfig(pattern="stratified", count=32),
        SamplingConfig(pattern="five-point"),
        SamplingConfig(pattern="grid", rows=4, columns=2),
        SamplingConfig(pattern="custom", positions=[(0.0, 0.0), (1.0, 1.0), (0.5, 0.25)]),
    ],
)
def test_every_pattern_stays_inside_the_shrunk_outline_and_repeats_from_its_seed(
    cfg: SamplingConfig,
) -> None:
    pts = _points(cfg)
    st = _zone_fractions(pts)
    assert (st >= -1e-9).all() and (st <= 1 + 1e-9).all()
    assert np.array_equal(pts, _points(cfg))
    assert len(pts) == cfg.count_for(12.0)


def test_random_is_the_papers_draw_for_the_same_seed() -> None:
    old = draw_sampling_points(C1, C2, C3, margin=0.2, count=6, seed=11)
    assert old is not None
    assert np.allclose(_points(SamplingConfig(pattern="random", count=6), seed=11), old.points)


def test_stratified_puts_one_point_in_each_slice_of_the_length() -> None:
    pts = _points(SamplingConfig(pattern="stratified", count=5))
    slices = np.floor(_zone_fractions(pts)[:, 0] * 5).astype(int)
    assert sorted(slices.tolist()) == [0, 1, 2, 3, 4]


def test_stratified_cuts_the_width_too_when_the_count_is_large() -> None:
    cells = strata(32, 11.6, 2.0)
    assert len(cells) == 32
    assert len(np.unique(cells[:, 2])) >= 2  # more than one cell across
    area = (cells[:, 1] - cells[:, 0]) * (cells[:, 3] - cells[:, 2])
    assert np.isclose(area.sum(), 1.0)
    assert len(np.unique(strata(5, 11.6, 2.0)[:, 2])) == 1


def test_five_point_sits_inset_from_the_corners_and_at_the_centre() -> None:
    cfg = SamplingConfig(pattern="five-point", corner_inset=0.5)
    lw = _zone_fractions(_points(cfg))
    _origin, eu, ev = shrink_parallelogram(C1, C2, C3, 0.2)
    metres = lw * [np.linalg.norm(ev), np.linalg.norm(eu)]
    assert np.allclose(metres[:4].min(axis=0), 0.5) and np.allclose(lw[4], 0.5)


def test_grid_is_evenly_spaced_rows_by_columns() -> None:
    lw = _zone_fractions(_points(SamplingConfig(pattern="grid", rows=3, columns=2)))
    assert np.allclose(sorted(set(np.round(lw[:, 0], 9))), [1 / 6, 3 / 6, 5 / 6])
    assert np.allclose(sorted(set(np.round(lw[:, 1], 9))), [1 / 4, 3 / 4])


def test_custom_fractions_count_from_the_rear_and_the_scanned_side() -> None:
    pts = _points(SamplingConfig(pattern="custom", positions=[(0.0, 0.0), (1.0, 0.0)]))
    origin, _eu, ev = shrink_parallelogram(C1, C2, C3, 0.2)
    assert np.allclose(pts[0], origin)  # rear, scanned side: beside c1
    assert np.allclose(pts[1], origin + ev)  # the far end of the scanned side


def test_count_by_length_picks_the_first_row_that_reaches_the_length() -> None:
    cfg = SamplingConfig(
        pattern="stratified", count=9, count_by_length=[CountStep(8.0, 5), CountStep(12.0, 7)]
    )
    assert [cfg.count_for(x) for x in (4.0, 8.0, 10.0, 12.5)] == [5, 5, 7, 9]


def test_the_site_file_reads_and_writes_every_setting() -> None:
    text = BASE + (
        '[sampling]\npattern = "stratified"\ncount = 6\nprobe_radius = 0.06\n'
        "obstacle_clearance = 0.2\nfloor_clearance = 0.15\nfloor_height = 1.3\n"
        "[[sampling.count_by_length]]\nup_to = 8.0\ncount = 5\n"
        "[[sampling.count_by_length]]\nup_to = 12.0\ncount = 7\n"
    )
    site = parse_site(text)
    s = site.sampling
    assert (s.pattern, s.count, s.probe_radius, s.floor_height) == ("stratified", 6, 0.06, 1.3)
    assert s.count_by_length == [CountStep(8.0, 5), CountStep(12.0, 7)]
    assert parse_site(render_site(site)).sampling == s
    for extra in (
        '[sampling]\npattern = "grid"\nrows = 2\ncolumns = 3\n',
        '[sampling]\npattern = "custom"\npositions = [[0.1, 0.9], [0.5, 0.5]]\nmax_move = 0.3\n',
        '[sampling]\npattern = "five-point"\ncorner_inset = 0.8\n',
    ):
        site = parse_site(BASE + extra)
        assert parse_site(render_site(site)).sampling == site.sampling


def test_a_file_without_pattern_keeps_meaning_random() -> None:
    assert parse_site(BASE + "[sampling]\ncount = 4\n").sampling.pattern == "random"
    assert parse_site(BASE).sampling.pattern == "random"


@pytest.mark.parametrize(
    ("extra", "line", "words"),
    [
        ('pattern = "custom"\npositions = [[0.5, 1.2]]', 7, "sampling.positions: fractions"),
        ('pattern = "custom"\npositions = [[-0.1, 0.5]]', 7, "within 0..1"),
        ('pattern = "custom"', 6, "needs positions"),
        ('pattern = "grid"\nrows = 3', 6, "needs columns"),
        ('pattern = "grid"\nrows = 8\ncolumns = 5', 8, "at most 32"),
        ("rows = 3", 6, "applies only to pattern = 'grid'"),
        ('pattern = "spiral"', 6, "must be one of"),
        ("probe_radius = 0.25", 6, "leaves no room inside margin"),
        ("margin = 0.02", 6, "probe_radius = 0.05 m leaves no room"),  # the default radius
        ("probe_radius = 0", 6, "greater than 0"),
        ("floor_clearance = -0.1", 6, "must not be negative"),
        ("probe_radius = 0.05\nfloor_clearnce = 0.1", 7, "did you mean 'floor_clearance'"),
        (
            'pattern = "stratified"\n[[sampling.count_by_length]]\nup_to = 9.0\ncount = 5\n'
            "[[sampling.count_by_length]]\nup_to = 7.0\ncount = 6",
            11,
            "rows must go up in length",
        ),
        (
            'pattern = "stratified"\n[[sampling.count_by_length]]\nup_to = 9.0\ncount = 40',
            9,
            "count_by_length[1].count: must be at most 32",
        ),
        (
            'pattern = "stratified"\n[[sampling.count_by_length]]\nup_to = 9.0\nlimit = 4',
            9,
            "count_by_length[1].limit: unknown key",
        ),
        (
            'pattern = "five-point"\n[[sampling.count_by_length]]\nup_to = 9.0\ncount = 4',
            7,
            "applies only to random and stratified",
        ),
    ],
)
def test_bad_sampling_settings_name_the_key_and_the_line(extra: str, line: int, words: str) -> None:
    with pytest.raises(SiteError) as err:
        parse_site(BASE + "[sampling]\n" + extra + "\n", "site.toml")
    message = str(err.value)
    assert f"site.toml, line {line}:" in message, message
    assert words in message, message
    assert "\n" not in message
