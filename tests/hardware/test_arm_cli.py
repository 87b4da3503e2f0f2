"""The technician's commands as a new user runs them: `truckloc arm simulate` on one end of a
socat pty pair, `truckloc arm send` / `status` on the other; bad results refused before anything
is written; device failures are one line and exit 4."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from truckloc_gui.cli import main

CLI = [sys.executable, "-m", "truckloc_gui.cli"]
needs_socat = pytest.mark.skipif(shutil.which("socat") is None, reason="socat not installed")


@pytest.fixture
def socat_pair(tmp_path: Path) -> Iterator[tuple[str, str]]:
    a, b = str(tmp_path / "ttyA"), str(tmp_path / "ttyB")
    proc = subprocess.Popen(
        ["socat", f"pty,raw,echo=0,link={a}", f"pty,raw,echo=0,link={b}"], stderr=subprocess.DEVNULL
    )
    deadline = time.monotonic() + 5
    while not (os.path.exists(a) and os.path.exists(b)) and time.monotonic() < deadline:
        time.sleep(0.02)
    try:
        yield a, b
    finally:
        proc.terminate()
        proc.wait(5)


@pytest.fixture
def simulator(socat_pair: tuple[str, str]) -> Iterator[tuple[str, subprocess.Popen[str]]]:
    a, b = socat_pair
    proc = subprocess.Popen(
        [*CLI, "arm", "simulate", "--port", b, "--parity", "N", "--baud", "115200",
         "--seconds-per-point", "0.15"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )  # fmt: skip
    assert proc.stdout is not None
    line = proc.stdout.readline()
    assert "simulated arm controller" in line, line
    try:
        yield a, proc
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(10)


def _corners_around(points: list[list[float]]) -> list[list[float]]:
    """The contract's c1..c4 of a ground rectangle 1 m around the points."""
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    x0, x1, y0, y1 = min(xs) - 1, max(xs) + 1, min(ys) - 1, max(ys) + 1
    return [[x0, y0, 0.0], [x1, y0, 0.0], [x0, y1, 0.0], [x1, y1, 0.0]]


def _result(tmp_path: Path, **kw: object) -> Path:
    data: dict[str, object] = {
        "schema_version": 1,
        "ok": True,
        "error": None,
        "sampling_points": [[1.0, 2.0, 0.0], [3.25, -1.5, 0.01], [0.0, 0.5, 0.0]],
    }
    data.update(kw)
    points = data["sampling_points"]
    if "corners" not in kw and isinstance(points, list) and points:
        data["corners"] = _corners_around(points)  # type: ignore[arg-type]
    if "sampling_points_arm" not in kw and isinstance(points, list):
        data["sampling_points_arm"] = points  # the identity transform
    path = tmp_path / "result.json"
    path.write_text(json.dumps(data))
    return path


@needs_socat
def test_send_against_simulate_prints_each_point(simulator, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    port, _sim = simulator
    res = _result(
        tmp_path,
        sampling_points=[[1.0, 2.0, 0.0], [2.5, 3.25, 0.0]],
        sampling_points_arm=[[10.0, 20.0, -1.0], [11.5, 21.25, -1.0]],
    )
    run = subprocess.run(
        [*CLI, "arm", "send", str(res), "--port", port, "--parity", "N", "--baud", "115200"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    no_limit = "no depth limit sent (the result has none)"
    assert f"point 1/2 sampled: x=10.000 y=20.000 m; {no_limit}" in lines
    assert f"point 2/2 sampled: x=11.500 y=21.250 m; {no_limit}" in lines
    assert not any("z=" in line for line in lines)
    assert lines[-1] == "plan 1 done: 2 of 2 points sampled"
    status = subprocess.run(
        [*CLI, "arm", "status", "--port", port, "--parity", "N", "--baud", "115200"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert status.returncode == 0 and "ACK_PLAN    1" in status.stdout
    assert "COUNT       2" in status.stdout


@needs_socat
def test_send_prints_the_surface_and_depth_limit(simulator, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    port, _sim = simulator
    res = _result(
        tmp_path,
        sampling_points=[[1.0, 2.0, 0.0]],
        sampling_points_arm=[[10.0, 20.0, 0.0]],
        sampling_surface_arm=[[10.0, 20.0, 2.58]],
        sampling_depth_limit_arm=[[10.0, 20.0, 1.508]],
    )
    run = subprocess.run(
        [*CLI, "arm", "send", str(res), "--port", port, "--parity", "N", "--baud", "115200"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 0, run.stderr
    line = "point 1/1 sampled: x=10.000 y=20.000 m, surface 2.580 m, depth limit 1.508 m"
    assert line in run.stdout.splitlines()
    assert "z=" not in run.stdout  # the ground-plane z is not printed beside the heights


@needs_socat
def test_bad_results_are_refused_before_anything_is_written(
    simulator, tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    port, _sim = simulator
    line = ["--port", port, "--parity", "N", "--baud", "115200"]
    bad = _result(tmp_path, ok=False, error="no truck in the parking area")
    assert main(["arm", "send", str(bad), *line]) == 2
    assert "not ok (no truck in the parking area); nothing was sent" in capsys.readouterr().err
    empty = _result(tmp_path, sampling_points=[])
    assert main(["arm", "send", str(empty), *line]) == 2
    assert "holds no sampling points" in capsys.readouterr().err
    assert main(["arm", "send", str(tmp_path / "missing.json"), *line]) == 2
    assert main(["arm", "status", *line]) == 0
    out = capsys.readouterr().out
    assert "PLAN_ID     0" in out and "COUNT       0" in out


@needs_socat
def test_device_errors_are_one_line_exit_4(
    socat_pair: tuple[str, str], tmp_path: Path, capsys
) -> None:  # type: ignore[no-untyped-def]
    a, _b = socat_pair
    # nobody answers on the other end
    assert main(["arm", "status", "--port", a, "--parity", "N", "--baud", "115200"]) == 4
    err = capsys.readouterr().err.strip()
    assert err.startswith("truckloc: arm controller: no valid answer") and "\n" not in err
    # a pty refuses even parity: the message says what to do
    assert main(["arm", "status", "--port", a]) == 4
    assert "use parity N" in capsys.readouterr().err
    assert main(["arm", "status", "--port", str(tmp_path / "ttyNONE"), "--parity", "N"]) == 4
    err = capsys.readouterr().err
    assert "cannot open" in err and "no such port on this computer (ports here: " in err


def test_simulate_without_port_makes_its_own_pty(tmp_path: Path) -> None:
    proc = subprocess.Popen(
        [*CLI, "arm", "simulate", "--seconds-per-point", "0.1", "--baud", "115200"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert proc.stdout is not None
    try:
        port = ""
        for _ in range(6):
            line = proc.stdout.readline()
            if line.startswith("connect truckloc to: "):
                port = line.split(": ", 1)[1].strip()
                break
        assert port
        res = _result(tmp_path)
        assert (
            main(["arm", "send", str(res), "--port", port, "--parity", "N", "--baud", "115200"])
            == 0
        )
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(10)


def test_ports_lists_or_says_none(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["ports"]) == 0
    assert capsys.readouterr().out.strip()


def test_plan_points_choose_the_arm_frame_and_refuse_bad_results() -> None:
    from core.errors import InputError
    from hardware.arm.plan import plan_points

    scanner = [[1.0, 2.0, 0.0]]
    corners = _corners_around(scanner)
    pts = plan_points(
        {
            "ok": True,
            "corners": corners,
            "sampling_points": scanner,
            "sampling_points_arm": [[5.0, 6.0, 7.0]],
        }
    )
    assert pts.tolist() == [[5.0, 6.0, 7.0]]
    with pytest.raises(InputError, match=r"no arm-frame points: set \[arm\] transform"):
        plan_points({"ok": True, "corners": corners, "sampling_points": scanner})
    for bad in (
        {"ok": False, "error": "x", "sampling_points": scanner},
        {"ok": True},
        {"ok": True, "corners": corners, "sampling_points": [[1.0, "a", 0.0]]},
        {"ok": True, "corners": corners, "sampling_points": [[1.0, float("nan"), 0.0]]},
    ):
        with pytest.raises(InputError, match=r"nothing was sent|not numbers|finite"):
            plan_points(bad)


def _good_result() -> dict[str, object]:
    points = [[1.0, 2.0, 0.0], [2.5, 3.25, 0.0], [0.5, 0.5, 0.0]]
    return {
        "schema_version": 1,
        "ok": True,
        "error": None,
        "corners": _corners_around(points),
        "sampling_points": points,
        "sampling_points_arm": [[p[0] + 9.0, p[1] + 18.0, p[2] - 1.0] for p in points],
    }


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"sampling_points": 5}, "list of"),
        ({"sampling_points_arm": 5}, "list of"),
        ({"sampling_points": [[True, False, True]]}, "triples of numbers"),
        ({"sampling_points": [["1", "2", "3"]]}, "triples of numbers"),
        ({"sampling_points": [[1.0, 2.0, 0.0]] * 33}, "1..32"),
        ({"sampling_points": [[100.0, 100.0, 0.0]]}, "outside the compartment"),
        ({"sampling_points": [[1.0, 2.0, 3.0]]}, "outside the compartment"),
        ({"corners": None}, "no corners"),
        ({"corners": [[0.0, 0.0, 0.0]] * 3}, "4 points"),
        ({"corners": [[-1, -1, 0], [4, -1, 0], [-1, 5, 0], [9, 9, 0]]}, r"c4 != c2 \+ c3 - c1"),
        ({"corners": [[0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]}, "do not span"),
        ({"sampling_points_arm": []}, "0 arm-frame points for 3"),
        ({"sampling_points_arm": [[9.0, 9.0, 9.0]] * 3}, "moved rigidly"),
        ({"schema_version": 2}, "schema_version 2"),
        ({"error": "rear panel not found"}, "also gives an error"),
    ],
)
def test_plan_points_refuse_results_that_do_not_hold_together(
    change: dict[str, object], message: str
) -> None:
    from core.errors import InputError
    from hardware.arm.plan import plan_points

    pts = plan_points(_good_result())
    assert pts.shape == (3, 3)
    bad = {**_good_result(), **change}
    with pytest.raises(InputError, match=message):
        plan_points(bad)


def test_send_refuses_a_hand_edited_result_in_one_line(tmp_path: Path) -> None:
    res = _result(tmp_path, sampling_points=5)
    run = subprocess.run(
        [*CLI, "arm", "send", str(res), "--port", str(tmp_path / "ttyNONE"), "--parity", "N"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1 and "sampling_points" in run.stderr


@needs_socat
def test_ctrl_c_aborts_the_plan(simulator, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    port, _sim = simulator
    res = _result(tmp_path, sampling_points=[[float(k), 0.0, 0.0] for k in range(20)])
    proc = subprocess.Popen(
        [*CLI, "arm", "send", str(res), "--port", port, "--parity", "N", "--baud", "115200"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout is not None
    for line in proc.stdout:
        if line.startswith("point 1/20 sampled"):
            proc.send_signal(signal.SIGINT)
            break
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 4, err
    assert "interrupted: aborting the plan" in out
    assert "aborted after" in err and "of 20 points" in err


@pytest.mark.parametrize(
    ("argv", "code", "message"),
    [
        (["simulate", "--seconds-per-point", "nan"], 2, "--seconds-per-point must be a positive"),
        (["simulate", "--fault-hold", "-1"], 2, "--fault-hold must be 0 or more"),
        (["simulate", "--port", "/dev/ttyNOPE-truckloc"], 4, "no such port"),
        (["status", "--port", "/dev/ttyNOPE-truckloc", "--baud", "99999999999"], 2, "--baud must"),
        (["status", "--port", "/dev/ttyNOPE-truckloc", "--unit", "0"], 2, "0 is Modbus broadcast"),
    ],
)
def test_bad_line_options_are_one_line(
    argv: list[str], code: int, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["arm", *argv]) == code
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
    assert "parity" not in err  # a missing port is not a parity problem


def test_the_built_in_simulated_controller_says_so(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["arm", "status"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert "SIMULATED arm controller" in first and "use --port" in first


def test_sigterm_stops_simulate_and_removes_its_pty_folder() -> None:
    proc = subprocess.Popen(
        [*CLI, "arm", "simulate", "--seconds-per-point", "0.1"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert proc.stdout is not None
    port = ""
    for _ in range(6):
        line = proc.stdout.readline()
        if line.startswith("connect truckloc to: "):
            port = line.split(": ", 1)[1].strip()
            break
    assert port and os.path.exists(os.path.dirname(port))
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=10)
    assert proc.returncode == 0 and "simulated controller stopped" in out
    assert not os.path.exists(os.path.dirname(port))


def test_ctrl_c_stops_a_simulator_started_from_a_background_job() -> None:
    def ignore_ctrl_c() -> None:  # what a shell's background job inherits
        signal.signal(signal.SIGINT, signal.SIG_IGN)

    proc = subprocess.Popen(
        [*CLI, "arm", "simulate", "--seconds-per-point", "0.1", "--baud", "115200"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        preexec_fn=ignore_ctrl_c,
    )
    assert proc.stdout is not None
    assert "simulated arm controller" in proc.stdout.readline()
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(10)
    finally:
        proc.kill()
    assert proc.returncode is not None


@needs_socat
def test_send_says_at_once_when_the_link_is_lost(simulator, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """Finding 13: the arm killed mid-plan; a line on stderr says the link is lost and how long
    it is waited for, long before the one-line error and exit 4."""
    port, sim = simulator
    station = tmp_path / "station.toml"
    text = (Path(__file__).parents[2] / "resources" / "station_sim.toml").read_text()
    station.write_text(
        text.replace("[arm]\n", "[arm]\nlink_lost_timeout = 4.0\ntimeout = 0.2\nretries = 1\n", 1)
    )
    res = _result(tmp_path, sampling_points=[[float(k), 0.0, 0.0] for k in range(20)])
    proc = subprocess.Popen(
        [*CLI, "arm", "send", str(res), "--port", port, "--parity", "N", "--baud", "115200",
         "--station", str(station)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    assert proc.stdout is not None and proc.stderr is not None
    for line in proc.stdout:
        if line.startswith("point 1/20 sampled"):
            sim.kill()
            break
    killed = time.monotonic()
    first = proc.stderr.readline()
    said_after = time.monotonic() - killed
    rest = proc.stderr.read()
    proc.wait(30)
    assert first.startswith("truckloc: arm link lost after "), first
    assert "of 20 points; waiting up to 4 s for it to come back" in first
    assert said_after < 3.0, said_after  # said at the loss, not at the give-up
    assert proc.returncode == 4
    assert "lost the arm link during plan" in rest and len(rest.strip().splitlines()) == 1
