"""``truckloc calibrate-mount`` on a simulated recording of the lane with a known mounting error:
the station file's [mount] is written with what the two halves of the spin show, the rest of the
file (comments, other tables) left as it was; bad input is one line, exit 2, nothing written."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest

from hardware.mount import LidarMount
from hardware.sim import make_scene
from hardware.sim.recording import write_sim_recording
from hardware.station import Station
from truckloc_gui.cli import main

TRUE = LidarMount(
    offset=(0.02, -0.015, 0.01),
    roll=math.radians(0.5),
    pitch=math.radians(-0.6),
    yaw=math.radians(0.3),
)
STATION = """# station at lane 3 (commissioned by J.)
schema_version = 1

[lidar]
source = "pcap"   # the recording's own sensor
model = "VLP16"

[mount]
offset = [0.0, 0.0, 0.0]  # typed in by hand
roll_deg = 0.0
pitch_deg = 0.0
yaw_deg = 0.0
"""


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    scene = make_scene("table1-1", seed=7, mount=TRUE, assumed_mount=LidarMount())
    return write_sim_recording(scene, tmp_path_factory.mktemp("rec"), Station(), density=0.15)


def test_calibrate_mount_writes_the_mount_the_halves_show(
    recording: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    station = tmp_path / "station.toml"
    station.write_text(STATION)
    assert main(["calibrate-mount", str(recording), "--station", str(station)]) == 0
    out = capsys.readouterr().out
    assert "before" in out and "after" in out and "written to" in out
    text = station.read_text()
    assert "# station at lane 3 (commissioned by J.)" in text and "# typed in by hand" in text
    assert 'source = "pcap"   # the recording\'s own sensor' in text
    mount = tomllib.loads(text)["mount"]
    assert abs(mount["roll_deg"] - 0.5) < 0.03
    assert abs(mount["pitch_deg"] + 0.6) < 0.03
    # with yaw kept at 0 the offset found is the true one turned by the yaw error (0.1 mm here)
    assert abs(mount["offset"][0] - 0.02) < 0.003 and abs(mount["offset"][1] + 0.015) < 0.003
    assert mount["yaw_deg"] == 0.0 and mount["offset"][2] == 0.0
    assert "sim" not in tomllib.loads(text)  # only [mount] is written


@pytest.mark.parametrize(
    ("what", "match"),
    [("missing", "is not a directory"), ("empty", "not a truckloc recording")],
)
def test_bad_recording_is_one_line_exit_2_and_nothing_written(
    what: str, match: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    station = tmp_path / "station.toml"
    station.write_text(STATION)
    rec = tmp_path / "rec"
    if what == "empty":
        rec.mkdir()
    assert main(["calibrate-mount", str(rec), "--station", str(station)]) == 2
    err = capsys.readouterr().err
    assert match in err and len(err.strip().splitlines()) == 1
    assert station.read_text() == STATION


def test_bad_station_file_is_one_line_exit_2(
    recording: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    station = tmp_path / "station.toml"
    station.write_text("[mount]\nroll_deg = 'a lot'\n")
    assert main(["calibrate-mount", str(recording), "--station", str(station)]) == 2
    err = capsys.readouterr().err
    assert "roll_deg: must be a number" in err and len(err.strip().splitlines()) == 1
