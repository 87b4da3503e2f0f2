"""Findings of the QA pass on the command line, one test each: files that once broke it (a BOM,
a FIFO, a symlinked site, a cut scan) and scenes that once gave a wrong result that was not
refused. Each is either read right or refused with one line."""

from __future__ import annotations

import json
import math
import os
import stat
from pathlib import Path

import numpy as np
import pytest
from clihelpers import CORNERS, Scene, cli, make_scene, one_line, site_regex, write_file


@pytest.fixture(scope="module")
def scene(tmp_path_factory: pytest.TempPathFactory) -> Scene:
    return make_scene(tmp_path_factory)


def test_a_site_file_with_a_utf8_bom_is_read(scene: Scene, tmp_path: Path) -> None:
    site = write_file(tmp_path / "bom.toml", b"\xef\xbb\xbf" + scene.site_text.encode())
    proc = cli("locate", str(scene.scan), "--site", str(site), "--quiet")
    assert proc.returncode in (0, 3), proc.stderr  # read; the small scene may be refused


def test_a_tiny_ground_smoothing_is_refused_by_name(scene: Scene, tmp_path: Path) -> None:
    """ground_smoothing = 1e-9 once overflowed core/ground.py's grid size; the site file now
    bounds every [method] value, and says which."""
    site = write_file(
        tmp_path / "s.toml", scene.site_text + "\n[method]\nground_smoothing = 1e-9\n"
    )
    proc = cli("locate", str(scene.scan), "--site", str(site), "--quiet")
    one_line(proc, (2,))
    assert "method.ground_smoothing: must be between" in proc.stderr


def test_a_failed_locate_leaves_no_stale_ok_result(scene: Scene, tmp_path: Path) -> None:
    out = tmp_path / "result.json"
    out.write_text(json.dumps({"ok": True, "sampling_points": [[1.0, 2.0, 0.0]]}))  # last truck's
    broken = write_file(tmp_path / "cut.pcd", scene.raw[: scene.data_offset + 1000])
    proc = cli("locate", str(broken), "--site", str(scene.site), "--json", str(out))
    assert proc.returncode == 2
    assert not out.exists() or json.loads(out.read_text())["ok"] is False


def test_calibrate_ground_updates_a_symlinked_site_in_place(scene: Scene, tmp_path: Path) -> None:
    real = write_file(tmp_path / "real.toml", scene.site_text)
    real.chmod(0o644)
    link = tmp_path / "site.toml"
    link.symlink_to(real.name)
    proc = cli("calibrate-ground", str(scene.scan), "--site", str(link))
    assert proc.returncode == 0, proc.stderr
    assert link.is_symlink() and "normal" in real.read_text()
    assert stat.S_IMODE(real.stat().st_mode) == 0o644


def test_json_to_a_fifo_does_not_replace_it(scene: Scene, tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    proc = cli(
        "locate", str(scene.scan), "--site", str(scene.site), "--json", str(fifo), timeout=30
    )
    assert stat.S_ISFIFO(fifo.lstat().st_mode), "the FIFO was replaced by a regular file"
    assert proc.returncode in (0, 2, 3)


def test_demo_with_a_negative_seed_isone_line(tmp_path: Path) -> None:
    one_line(cli("demo", "--headless", "--seed", "-1", "--out", str(tmp_path / "o")), (2,))


def test_a_refused_demo_says_so_on_stderr(tmp_path: Path) -> None:
    proc = cli("demo", "--headless", "--density", "0.1", "--out", str(tmp_path / "o"))
    if proc.returncode == 0:  # table1-1 seed 1 at 10 % is refused today (rear panel too thin)
        pytest.skip("the demo's truck is no longer refused at this density: pick another")
    one_line(proc, (3,))


def _corner_errors(result: dict[str, object], truth: dict[str, object]) -> list[float]:
    pairs = zip(result["corners"], truth["corners"], strict=True)  # type: ignore[arg-type]
    return [math.dist(a, b) for a, b in pairs]


def test_a_huge_roi_is_refused_or_right(scene: Scene, tmp_path: Path) -> None:
    site = write_file(
        tmp_path / "s.toml",
        site_regex(
            CORNERS,
            "corners = [[-1e6, -1e6, -5.8], [1e6, -1e6, -5.8], [1e6, 1e6, -5.8], "
            "[-1e6, 1e6, -5.8]]\n",
        )(scene.site_text),
    )
    out = tmp_path / "r.json"
    proc = cli("locate", str(scene.scan), "--site", str(site), "--json", str(out), "--quiet")
    if proc.returncode == 0:
        truth = json.loads((scene.folder / "truth.json").read_text())
        assert max(_corner_errors(json.loads(out.read_text()), truth)) <= 0.05
    else:
        one_line(proc, (2, 3))


def _simulate_and_locate(tmp_path: Path, *argv: str) -> tuple[dict, dict]:  # type: ignore[type-arg]
    out = tmp_path / "sim"
    assert cli("simulate", *argv, "--out", str(out)).returncode == 0
    proc = cli(
        "locate",
        str(out / "scan.pcd"),
        "--site",
        str(out / "site.toml"),
        "--json",
        str(out / "r.json"),
        "--quiet",
    )
    assert proc.returncode in (0, 3), proc.stderr
    truth = json.loads((out / "truth.json").read_text())
    return json.loads((out / "r.json").read_text()), truth


def _outside_safe_zone(result: dict, truth: dict, margin: float) -> float:  # type: ignore[type-arg]
    """How far (m) the worst sampling point lies outside the true outline shrunk by margin."""
    c1, c2, c3 = (np.array(c) for c in truth["corners"][:3])
    e1, e2 = c2 - c1, c3 - c1
    l1, l2 = float(np.linalg.norm(e1)), float(np.linalg.norm(e2))
    p = np.array(result["sampling_points"]) - c1
    s, u = p @ e1 / l1, p @ e2 / l2
    return float(
        max(
            np.max(margin - s), np.max(s - l1 + margin), np.max(margin - u), np.max(u - l2 + margin)
        )
    )


def test_a_truck_with_a_false_gap_is_refused_or_right(tmp_path: Path) -> None:
    result, truth = _simulate_and_locate(
        tmp_path, "--truck", "table1-3", "--seed", "115", "--hard", "rotated-roi"
    )
    if result["ok"]:
        assert max(_corner_errors(result, truth)) <= 0.05


def test_a_cab_behind_tarp_bows_is_refused_or_right(tmp_path: Path) -> None:
    result, truth = _simulate_and_locate(
        tmp_path,
        "--truck",
        "random",
        "--seed",
        "215",
        "--hard",
        "cab-gap",
        "tarp-bows",
        "--density",
        "0.3",
    )
    if result["ok"]:
        assert _outside_safe_zone(result, truth, 0.2 - 0.05) <= 0
        assert max(_corner_errors(result, truth)) <= 0.05


def test_a_refusal_names_no_none(tmp_path: Path) -> None:
    result, _truth = _simulate_and_locate(
        tmp_path, "--truck", "table1-4", "--seed", "304", "--density", "0.1"
    )
    if result["ok"]:
        pytest.skip("this scene is no longer refused: pick another")
    assert "None" not in result["error"], result["error"]


def test_a_person_in_the_dust_is_refused_or_right(tmp_path: Path) -> None:
    result, truth = _simulate_and_locate(
        tmp_path, "--truck", "random", "--seed", "419", "--hard", "person", "dust"
    )
    if result["ok"]:
        assert max(_corner_errors(result, truth)) <= 0.05
