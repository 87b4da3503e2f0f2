"""The site file: strict reading that names the key and its line, saving that keeps a
technician's comments, and no traceback whatever the text."""

from __future__ import annotations

import contextlib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.errors import SiteError
from core.site import GroundConfig, RoiConfig, Site, load_site, parse_site, save_site

GOOD = """\
schema_version = 1

[ground]
# picked on the apron
patch = [[0, 0, -5], [2, 0, -5], [2, 3, -5.1]]

[roi]
corners = [[3, 1, -5], [8, 1, -5], [8, 18, -5], [3, 18, -5]]
min_height = 0.3

[layout]
side = "left"
rear = "near"

[sampling]
margin = 0.2
count = 5
seed = 4

[method]
cell = 0.25
"""


def test_good_file_loads_with_defaults() -> None:
    site = parse_site(GOOD)
    assert site.ground.patch.shape == (3, 3)
    assert site.roi.corners.shape == (4, 3)
    assert site.layout.side == "left" and site.layout.rear == "near"
    assert site.sampling.seed == 4 and site.sampling.pattern == "random"
    assert site.method.cell == 0.25 and site.method.lookahead == 3
    assert site.arm.transform is None and site.ground.normal is None


@pytest.mark.parametrize(
    ("old", "new", "expect"),
    [
        (
            "min_height = 0.3",
            "min_hieght = 0.3",
            r"line 9: roi.min_hieght: unknown key; did you mean 'min_height'",
        ),
        ("count = 5", 'count = "5"', r"line 17: sampling.count: must be a whole number"),
        ('side = "left"', 'side = "west"', r"line 12: layout.side: must be one of"),
        ("[roi]", "[rio]", r"line 7: rio: unknown key; did you mean 'roi'"),
        ("cell = 0.25", "cell = -1", r"line 21: method.cell: must be greater than 0"),
        (
            "corners = [[3, 1, -5], [8, 1, -5], [8, 18, -5], [3, 18, -5]]",
            "corner = 1",
            r"line 8: roi.corner: unknown key",
        ),
        (
            "patch = [[0, 0, -5], [2, 0, -5], [2, 3, -5.1]]",
            "patch = [[0, 0, -5], [2, 0, -5]]",
            r"line 5: ground.patch: must hold at least 3 points",
        ),
        ("schema_version = 1", "schema_version = 9", r"line 1: schema_version: version 9 is newer"),
        ("seed = 4", "seed = 4\nseed = 5", r"line \d+: not valid TOML .*seed"),
    ],
)
def test_errors_name_the_key_and_the_line(old: str, new: str, expect: str) -> None:
    assert old in GOOD
    with pytest.raises(SiteError, match=expect):
        parse_site(GOOD.replace(old, new), "site.toml")


def test_missing_required_key_and_table() -> None:
    no_corners = GOOD.replace("corners = [[3, 1, -5], [8, 1, -5], [8, 18, -5], [3, 18, -5]]\n", "")
    with pytest.raises(SiteError, match=r"line 7: \[roi\] is missing the required key 'corners'"):
        parse_site(no_corners, "site.toml")
    with pytest.raises(SiteError, match=r"missing table \[ground\]"):
        parse_site("[roi]\ncorners = [[0,0,0],[1,0,0],[1,1,0],[0,1,0]]\n", "site.toml")


def test_arm_transform_must_be_rigid() -> None:
    with pytest.raises(SiteError, match=r"arm\.transform: the 3x3 part must be a rotation"):
        parse_site(GOOD + "[arm]\ntransform = [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n")
    site = parse_site(GOOD + "[arm]\ntransform = [[1,0,0,1],[0,1,0,2],[0,0,1,0],[0,0,0,1]]\n")
    assert site.arm.transform[1, 3] == 2


def test_save_keeps_comments_and_round_trips(tmp_path: Path) -> None:
    path = tmp_path / "site.toml"
    path.write_text(GOOD)
    site = load_site(path)
    site.ground.normal = np.array([0.01, 0.0, 1.0])
    site.ground.offset = 5.0
    site.method.lookahead = 4
    save_site(site, path)
    text = path.read_text()
    assert "# picked on the apron" in text
    back = load_site(path)
    np.testing.assert_allclose(
        back.ground.normal, site.ground.normal / np.linalg.norm(site.ground.normal)
    )
    assert back.ground.offset == 5.0 and back.method.lookahead == 4 and back.method.cell == 0.25
    assert [p.name for p in tmp_path.iterdir()] == ["site.toml"]


def test_save_new_file_and_reload(tmp_path: Path) -> None:
    site = Site(
        ground=GroundConfig(patch=np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])),
        roi=RoiConfig(corners=np.array([[0, 0, 0], [3, 0, 0], [3, 9, 0], [0, 9, 0.0]])),
    )
    save_site(site, tmp_path / "new.toml")
    back = load_site(tmp_path / "new.toml")
    np.testing.assert_allclose(back.roi.corners, site.roi.corners)
    assert back.layout.side is None and back.sampling.seed is None


def test_unreadable_files() -> None:
    with pytest.raises(SiteError, match="site file not found"):
        load_site("/nonexistent/site.toml")


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=300))
def test_fuzzed_text_raises_only_site_error(text: str) -> None:
    with contextlib.suppress(SiteError):
        parse_site(text)


@settings(max_examples=200, deadline=None)
@given(
    line=st.integers(0, GOOD.count("\n")),
    junk=st.sampled_from(
        [
            "= 1",
            "[x]",
            '"',
            "[[",
            "nan",
            "inf",
            "true",
            "[]",
            "{}",
            "-",
            "1e999",
            "a.b = 2",
            "count = 99",
            "margin = -1",
            "seed = -3",
            "min_height = []",
        ]
    ),
)
def test_fuzzed_edits_of_a_good_file_raise_only_site_error(line: int, junk: str) -> None:
    lines = GOOD.splitlines()
    lines.insert(line, junk)
    try:
        parse_site("\n".join(lines))
    except SiteError as err:
        assert "\n" not in str(err)
