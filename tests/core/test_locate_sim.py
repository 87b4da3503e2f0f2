"""End to end on the simulated station: scans in, corners within 5 cm or a refusal with a
reason, sampling points inside the safe zone, the contract JSON and the CLI's exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from core.locate import locate, write_result_json
from core.reasons import REASONS
from core.sampling import shrink_parallelogram
from core.site import load_site, save_site

sim = pytest.importorskip("hardware.sim")
LEGACY = pytest.importorskip("hardware.sim.scene").LEGACY

DENSITY = 0.3


def _scan(truck: str, seed: int, **kw):
    # pinned to the flat load and the old parking: each scene here was picked for one behaviour
    kw = {**LEGACY, **kw}
    return sim.simulate_scan(sim.make_scene(truck, seed, **kw), density=DENSITY, seed=seed)


def _check(result, scan) -> None:
    assert result.ok, result.error
    err = np.linalg.norm(result.corners - scan.truth.corners, axis=1)
    assert err.max() < 0.05, err
    assert abs(result.length - scan.truth.length) < 0.05
    assert abs(result.width - scan.truth.width) < 0.05
    truth_site = result.levelling.to_site(scan.truth.corners)[:, :2]
    origin, eu, ev = shrink_parallelogram(truth_site[0], truth_site[1], truth_site[2], 0.15)
    st = np.linalg.solve(np.column_stack([eu, ev]), (result.overlay["sampling"] - origin).T).T
    assert (st >= 0).all() and (st <= 1).all()
    # sampling points lie on the ground plane, scanner frame
    n, d = scan.truth.ground_normal, scan.truth.ground_offset
    assert np.abs(result.sampling_points @ n + d).max() < 0.03


@pytest.mark.parametrize(
    ("truck", "seed", "kw"),
    [
        ("table1-9", 11, {"side": "left", "rear": "near"}),
        ("table1-8", 12, {"side": "right", "rear": "far"}),
        ("table1-10", 14, {"side": "left", "rear": "near", "hard": ("person",)}),
        ("table1-8", 16, {"side": "right", "rear": "far", "hard": ("rotated-roi",)}),
    ],
)
def test_simulated_trucks_are_found_within_5_cm(truck: str, seed: int, kw: dict) -> None:
    scan = _scan(truck, seed, **kw)
    _check(locate(scan.cloud, scan.site), scan)


def test_layout_derived_when_the_site_omits_it() -> None:
    scan = _scan("table1-9", 21, side="right", rear="near")
    scan.site.layout.side = None
    scan.site.layout.rear = None
    result = locate(scan.cloud, scan.site)
    assert result.quality["layout"] == {"side": "right", "rear": "near", "derived": True}
    _check(result, scan)


def test_hard_cases_are_right_or_refused() -> None:
    for case, seed in (("cab-gap", 31), ("tarp-bows", 32), ("dust", 33)):
        scan = _scan("table1-9", seed, side="left", rear="near", hard=(case,))
        result = locate(scan.cloud, scan.site)
        if result.ok:
            err = np.linalg.norm(result.corners - scan.truth.corners, axis=1)
            assert err.max() < 0.05, (case, err)
        else:
            assert result.error and result.sampling_points is None


@pytest.mark.parametrize("seed", [106, 107])
def test_a_cab_flush_with_the_side_and_its_roof_off_the_panel_top_is_never_located_wrong(
    seed: int,
) -> None:
    # rear far, a part load: the cab 5-7 cm in front, its side flush with the panel and its roof
    # 9-10 cm off the panel top; the walk bridged the gap and ran on 1.9-2.5 m along the cab
    # (located that far off, with ok, before the side's top edge was read)
    scene = sim.make_scene("random", seed, rear="far", hard=("cab-gap",), load="part")
    scan = sim.simulate_scan(scene, density=1.0, seed=seed)
    result = locate(scan.cloud, scan.site)
    if result.ok:
        err = np.linalg.norm(result.corners - scan.truth.corners, axis=1)
        assert err.max() < 0.05, err
    else:
        assert result.quality["refused_by"] == "top_step", result.error
        assert result.sampling_points is None


@pytest.mark.parametrize("seed", [304, 305])
def test_a_cab_flush_with_the_side_behind_the_front_panel_ends_the_compartment_there(
    seed: int,
) -> None:
    # rear near, heaps: the cab 5 cm in front, its side flush with the panel, its roof within
    # 4 cm of the panel top; the walk ran on 1.8-2.2 m along it (refused as a cross wall before);
    # the front panel's inner face, square across and joining the sides, places the end
    scene = sim.make_scene("random", seed, rear="near", hard=("cab-gap",), load="heaps")
    scan = sim.simulate_scan(scene, density=1.0, seed=seed)
    result = locate(scan.cloud, scan.site)
    assert result.ok, result.error
    assert result.quality["side"]["stop"] == "front_panel"
    err = np.linalg.norm(result.corners - scan.truth.corners, axis=1)
    assert err.max() < 0.05, err


def test_refusal_is_a_value_with_a_reason() -> None:
    scan = _scan("table1-9", 41, side="left", rear="near")
    scan.site.method.max_line_rms = 0.0001
    result = locate(scan.cloud, scan.site)
    assert not result.ok and "straight" in result.error
    d = result.to_json_dict()
    assert d["ok"] is False and d["sampling_points"] is None and d["corners"] is None
    # the reason as an id with its figures (the window translates it), the sentence kept
    assert d["error_id"] == "line_rms" and d["error_args"]["panel"] == "side"
    assert REASONS[d["error_id"]].format(**d["error_args"]) == d["error"]
    q = result.quality
    assert q["refused_by"] == "side_line_rms" and q["refused"] == result.error
    names = [c["name"] for c in q["checks"]]
    assert names[0] == "sampling_density" and "rays_through_walls" in names
    assert next(c["name"] for c in q["checks"] if c["fired"]) == "side_line_rms"


def test_a_located_result_reports_every_check_unfired() -> None:
    scan = _scan("table1-9", 41, side="left", rear="near")
    result = locate(scan.cloud, scan.site)
    d = result.to_json_dict()
    assert d["ok"] and d["error_id"] is None and d["error_args"] == {}
    assert "refused_by" not in result.quality
    checks = d["quality"]["checks"]
    assert len(checks) > 20 and not any(c["fired"] for c in checks)
    assert all(set(c) == {"name", "evidence", "figure", "threshold", "fired"} for c in checks)


def _truckloc(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", *args],
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.fixture(scope="module")
def station(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("station")
    return sim.write_outputs(_scan("table1-9", 51, side="left", rear="near"), out)


def test_cli_locate_writes_the_contract_json(station: dict[str, Path], tmp_path: Path) -> None:
    out = tmp_path / "r.json"
    proc = _truckloc(
        "locate", str(station["scan"]), "--site", str(station["site"]), "--json", str(out)
    )
    assert proc.returncode == 0, proc.stderr
    assert "compartment" in proc.stdout and "time:" in proc.stdout
    data = json.loads(out.read_text())
    assert set(data) >= {
        "schema_version",
        "ok",
        "error",
        "corners",
        "corners_site",
        "length",
        "width",
        "sampling_points",
        "quality",
        "timings",
    }
    assert data["ok"] is True and len(data["corners"]) == 4 and len(data["corners_site"][0]) == 2
    truth = json.loads(station["truth"].read_text())
    err = np.linalg.norm(np.array(data["corners"]) - np.array(truth["corners"]), axis=1)
    assert err.max() < 0.05
    # the arm frame is in the JSON exactly when the site registers the arm
    has_arm = load_site(station["site"]).arm.transform is not None
    assert ("sampling_points_arm" in data) == has_arm


def test_cli_calibrate_ground_then_locate(station: dict[str, Path], tmp_path: Path) -> None:
    site = tmp_path / "site.toml"
    site.write_text("# technician's note\n" + station["site"].read_text())
    proc = _truckloc("calibrate-ground", str(station["scan"]), "--site", str(site))
    assert proc.returncode == 0, proc.stderr
    assert "tilt" in proc.stdout and "RMS" in proc.stdout and "points used" in proc.stdout
    text = site.read_text()
    assert "# technician's note" in text and "normal" in text
    loaded = load_site(site)
    truth = json.loads(station["truth"].read_text())
    assert np.degrees(np.arccos(loaded.ground.normal @ truth["ground_normal"])) < 0.1
    assert abs(loaded.ground.offset - truth["ground_offset"]) < 0.02
    out = tmp_path / "r.json"
    proc = _truckloc("locate", str(station["scan"]), "--site", str(site), "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text())["quality"]["ground"]["source"] == "site"


def test_cli_exit_codes_for_bad_input_and_refusal(station: dict[str, Path], tmp_path: Path) -> None:
    scan, site = str(station["scan"]), str(station["site"])
    cut = tmp_path / "cut.pcd"
    cut.write_bytes(station["scan"].read_bytes()[:5000])
    typo = tmp_path / "typo.toml"
    typo.write_text(station["site"].read_text().replace("min_height", "min_hieght"))
    cases = [
        (["locate", str(tmp_path / "none.pcd"), "--site", site], "not found"),
        (["locate", str(cut), "--site", site], "truncated"),
        (["locate", scan, "--site", str(typo)], "min_hieght"),
        (["locate", scan, "--site", str(tmp_path / "none.toml")], "not found"),
    ]
    for argv, words in cases:
        proc = _truckloc(*argv)
        assert proc.returncode == 2, (argv, proc.stderr)
        assert words in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
        assert "Traceback" not in proc.stderr
    # an ROI somewhere without points is bad input
    empty = load_site(site)
    empty.roi.corners = empty.roi.corners + np.array([200.0, 0.0, 0.0])
    save_site(empty, tmp_path / "empty.toml")
    proc = _truckloc("locate", scan, "--site", str(tmp_path / "empty.toml"))
    assert proc.returncode == 2 and "ROI holds no scan points" in proc.stderr
    # a refusal: exit 3, JSON still written with ok false
    strict = load_site(site)
    strict.method.max_line_rms = 0.0001
    save_site(strict, tmp_path / "strict.toml")
    out = tmp_path / "r.json"
    proc = _truckloc("locate", scan, "--site", str(tmp_path / "strict.toml"), "--json", str(out))
    assert proc.returncode == 3
    assert json.loads(out.read_text())["ok"] is False


def test_result_json_is_written_atomically(tmp_path: Path) -> None:
    scan = _scan("table1-9", 61, side="left", rear="near")
    result = locate(scan.cloud, scan.site)
    write_result_json(result, tmp_path / "r.json")
    assert [p.name for p in tmp_path.iterdir()] == ["r.json"]


def test_arm_transform_maps_the_sampling_points() -> None:
    scan = _scan("table1-9", 71, side="left", rear="near")
    t = np.eye(4)
    t[:3, :3] = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    t[:3, 3] = [1.0, 2.0, -0.5]
    scan.site.arm.transform = t
    result = locate(scan.cloud, scan.site)
    assert result.ok, result.error
    site_pts = np.column_stack([result.overlay["sampling"], np.zeros(len(result.sampling_points))])
    np.testing.assert_allclose(result.sampling_points_arm, site_pts @ t[:3, :3].T + t[:3, 3])
    assert "sampling_points_arm" in result.to_json_dict()
    assert result.seed == scan.site.sampling.seed


def test_a_false_gap_on_a_long_rear_far_truck_is_not_taken() -> None:
    # full density: a scan-line stripe 3.1 m from the rear passed the gap test and the truck
    # came out 3 m long (9.8 m off, ok: true); the rays that crossed the claimed front panel
    # refused it after that. The first walk's line, fitted on the stretch walked before the
    # stripe, was off: walked again along the line refitted on the panel's real ends, the walk
    # reaches the front panel, and the outline found is the truck's
    scene = sim.make_scene("table1-1", 71, side="right", rear="far", **LEGACY)
    scan = sim.simulate_scan(scene, density=1.0, seed=71)
    result = locate(scan.cloud, scan.site)
    assert result.quality["side"]["length"] == pytest.approx(scene.spec.length, abs=0.05)
    truth = result.levelling.to_site(scan.truth.corners)[:, :2]
    err = np.linalg.norm(np.asarray(result.overlay["corners"])[:, :2] - truth, axis=1)
    assert err.max() < 0.02, err


def test_the_walk_and_the_front_face_disagreeing_is_a_refusal_not_a_choice() -> None:
    scan = _scan("table1-9", 11, side="left", rear="near")
    ok = locate(scan.cloud, scan.site)
    face, walk = ok.quality["side"]["front_face"], ok.quality["side"]["length"]
    assert face is not None  # the front panel's inner face was read and placed the end
    scan.site.method.front_face_agreement = 1e-4  # now no reading can agree with the walk
    refused = locate(scan.cloud, scan.site)
    assert not refused.ok and "disagree" in refused.error, refused.error
    assert refused.quality["side"]["front_face_conflict"] is not None
    assert abs(walk - refused.quality["side"]["length"]) < 0.15


def test_a_scan_sparser_than_the_validated_density_is_refused_up_front() -> None:
    from core.method_config import VALIDATED_RETURNS_PER_DEG2, MethodConfig

    assert MethodConfig().min_returns_per_deg2 == VALIDATED_RETURNS_PER_DEG2
    scene = sim.make_scene("table1-9", 41, side="left", rear="near", **LEGACY)
    validated = sim.simulate_scan(scene, density=DENSITY, seed=41)
    validated.site.method.min_returns_per_deg2 = VALIDATED_RETURNS_PER_DEG2
    assert locate(validated.cloud, validated.site).ok
    sparse = sim.simulate_scan(scene, density=0.2, seed=41)
    sparse.site.method.min_returns_per_deg2 = VALIDATED_RETURNS_PER_DEG2
    result = locate(sparse.cloud, sparse.site)
    assert not result.ok and result.error_id == "too_sparse"
    assert result.quality["refused_by"] == "sampling_density"
    assert result.error_args["found"] < VALIDATED_RETURNS_PER_DEG2 == result.error_args["need"]
    assert len(result.quality["checks"]) == 1  # refused before any panel was looked for


def test_the_default_station_truck_part_load_gets_a_plan() -> None:
    """The simulated station's own truck (table1-1, seed 0, its load drawn: a part load with dark
    panel spans) was refused when the pattern's cells lay over the bare floor too; its plan now
    lies on the grain, each point deep enough above its depth limit."""
    scene = sim.make_scene("table1-1", 0)
    assert scene.load is not None and scene.load.kind == "part"
    scan = sim.simulate_scan(scene, density=0.5, seed=0)
    result = locate(scan.cloud, scan.site)
    assert result.ok, result.error
    info = result.quality["sampling"]
    l0, l1 = info["load_extent"]
    assert l1 - l0 < result.length - 2.0  # the bare floor at one end is left out
    depth = np.array([e["depth_limit_z"] for e in result.sampling])
    surface = np.array([e["surface_z"] for e in result.sampling])
    assert np.all(surface - depth >= 0.05)
    assert np.all(depth >= scan.truth.floor_height + scan.site.sampling.floor_clearance - 1e-3)


def test_a_dusty_dark_side_is_located_from_its_walls_or_refused() -> None:
    # dust beside a side panel dark over most of its length, the rear seen edge-on: the side
    # walk ended at a wheel under a dark stretch (the rays through weighed against its few
    # returns) 5.5 m short with ok; its length right, the rear's few points with dust beside
    # them tilted the rear line and put c2 4.7 cm off with ok
    scene = sim.make_scene("random", 7545, side="right", rear="near", hard=("dust",))
    scan = sim.simulate_scan(scene, density=0.3, seed=7545)
    result = locate(scan.cloud, scan.site)
    if result.ok:
        err = np.linalg.norm(result.corners - scan.truth.corners, axis=1)
        assert err.max() < 0.05, err
    else:
        assert result.sampling_points is None
